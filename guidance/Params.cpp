// SPDX-License-Identifier: MIT
#include "guidance/Params.hpp"

#include <cmath>

namespace guidance {
namespace {

struct Range {
    const char* name;
    float value;
    float lo;
    float hi;
};

bool inRange(const Range& r) noexcept {
    return std::isfinite(r.value) && r.value >= r.lo && r.value <= r.hi;
}

// First failing row of a check table, or nullptr.
template <size_t N>
const char* firstBad(const Range (&rows)[N]) noexcept {
    for (const Range& r : rows) {
        if (!inRange(r)) return r.name;
    }
    return nullptr;
}

const char* checkCamera(const CameraParams& c) noexcept {
    const Range rows[] = {
        {"cam_width_px", c.width_px, 16.0f, 8192.0f},
        {"cam_height_px", c.height_px, 16.0f, 8192.0f},
        {"cam_hfov_deg", c.hfov_deg, 5.0f, 170.0f},
        {"cam_vfov_deg", c.vfov_deg, 5.0f, 170.0f},
        {"cam_cx_px", c.cx_px, 0.0f, c.width_px},
        {"cam_cy_px", c.cy_px, 0.0f, c.height_px},
        {"cam_k1", c.k1, -1.0f, 1.0f},
        {"cam_k2", c.k2, -1.0f, 1.0f},
        {"cam_mount_pitch_deg", c.mount_pitch_deg, -90.0f, 90.0f},
        {"cam_mount_x_m", c.mount_x_m, -2.0f, 2.0f},
        {"cam_mount_y_m", c.mount_y_m, -2.0f, 2.0f},
        {"cam_mount_z_m", c.mount_z_m, -2.0f, 2.0f},
    };
    return firstBad(rows);
}

const char* checkPositioning(const PositioningParams& p) noexcept {
    static const char* const kWidthNames[kClassCount] = {"cls0_width_m", "cls1_width_m",
                                                         "cls2_width_m"};
    static const char* const kHeightNames[kClassCount] = {"cls0_height_m", "cls1_height_m",
                                                          "cls2_height_m"};
    for (size_t i = 0; i < kClassCount; ++i) {
        if (!inRange({kWidthNames[i], p.class_size[i].width_m, 0.05f, 5.0f})) return kWidthNames[i];
        if (!inRange({kHeightNames[i], p.class_size[i].height_m, 0.05f, 5.0f}))
            return kHeightNames[i];
    }
    const Range rows[] = {
        {"confidence_min", p.confidence_min, 0.0f, 1.0f},
        {"class_size_rel_sigma", p.class_size_rel_sigma, 0.0f, 1.0f},
        {"pixel_sigma_px", p.pixel_sigma_px, 0.01f, 50.0f},
        {"clip_margin_px", p.clip_margin_px, 0.0f, 50.0f},
        {"paper_sigma_m", p.paper_sigma_m, 0.01f, 20.0f},
    };
    return firstBad(rows);
}

const char* checkTracker(const TrackerParams& t) noexcept {
    if (t.confirm_n < 1 || t.confirm_n > 16) return "confirm_n";
    if (t.confirm_m < 1 || t.confirm_m > t.confirm_n) return "confirm_m";
    const Range rows[] = {
        {"accel_psd", t.accel_psd_m2ps3, 0.001f, 1000.0f},
        {"gate_chi2", t.gate_chi2, 1.0f, 100.0f},
        {"init_speed_sigma_mps", t.init_speed_sigma_mps, 0.1f, 50.0f},
    };
    return firstBad(rows);
}

const char* checkLaw(const LawParams& l) noexcept {
    const Range rows[] = {
        {"k1", l.k1, 0.0f, 10.0f},
        {"k2", l.k2, 0.0f, 10.0f},
        {"k_net", l.k_net, 0.0f, 10.0f},
        {"s_x", l.s_x, 0.0f, 1.0f},
        {"s_y", l.s_y, 0.0f, 1.0f},
        {"avoid_radius_m", l.avoid_radius_m, 0.5f, 50.0f},
        {"avoid_horizon_s", l.avoid_horizon_s, 0.1f, 60.0f},
        {"avoid_closing_max_mps", l.avoid_closing_max_mps, 0.0f, 20.0f},
        {"min_time_to_go_s", l.min_time_to_go_s, 0.01f, 5.0f},
        {"net_distance_m", l.net_distance_m, 0.1f, 10.0f},
        {"approach_min_mps", l.approach_min_mps, 0.0f, l.approach_max_mps},
        {"approach_max_mps", l.approach_max_mps, 0.0f, 20.0f},
    };
    return firstBad(rows);
}

const char* checkLimits(const LimitParams& l) noexcept {
    const Range rows[] = {
        {"speed_max_mps", l.speed_max_mps, 0.1f, 20.0f},
        {"accel_max_mps2", l.accel_max_mps2, 0.1f, 20.0f},
        {"alt_floor_m", l.alt_floor_m, -100.0f, 1000.0f},
        {"alt_ceiling_m", l.alt_ceiling_m, l.alt_floor_m + 1.0f, 1000.0f},
        {"fence_north_min_m", l.fence_north_min_m, -10000.0f, 10000.0f},
        {"fence_north_max_m", l.fence_north_max_m, l.fence_north_min_m + 1.0f, 10000.0f},
        {"fence_east_min_m", l.fence_east_min_m, -10000.0f, 10000.0f},
        {"fence_east_max_m", l.fence_east_max_m, l.fence_east_min_m + 1.0f, 10000.0f},
        {"lookahead_s", l.lookahead_s, 0.1f, 10.0f},
    };
    return firstBad(rows);
}

const char* checkMode(const ModeParams& m) noexcept {
    const Range rows[] = {
        {"stream_rate_hz", m.stream_rate_hz, 2.5f, 100.0f},
        {"preroll_s", m.preroll_s, 0.1f, 5.0f},
        {"t_d_s", m.t_d_s, 0.0f, 5.0f},
        {"retry_initial_s", m.retry_initial_s, 0.05f, 10.0f},
        {"retry_max_s", m.retry_max_s, m.retry_initial_s, 60.0f},
        {"mode_confirm_s", m.mode_confirm_s, 0.1f, 10.0f},
    };
    return firstBad(rows);
}

}  // namespace

ParamCheck validate(const Params& p) noexcept {
    if (p.profile != Profile::kPaper && p.profile != Profile::kCorrected) return {false, "profile"};
    if (!inRange({"t_r_s", p.t_r_s, 0.1f, 60.0f})) return {false, "t_r_s"};
    const char* bad = checkCamera(p.camera);
    if (bad == nullptr) bad = checkPositioning(p.positioning);
    if (bad == nullptr) bad = checkTracker(p.tracker);
    if (bad == nullptr) bad = checkLaw(p.law);
    if (bad == nullptr) bad = checkLimits(p.limits);
    if (bad == nullptr) bad = checkMode(p.mode);
    return {bad == nullptr, bad};
}

}  // namespace guidance
