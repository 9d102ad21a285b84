// SPDX-License-Identifier: MIT
#include "guidance/ParamTable.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace guidance {
namespace {

const ParamInfo kParams[] = {
    {"profile", 0.0f, 1.0f, true, [](const Params& p) { return static_cast<float>(p.profile); },
     [](Params& p, float v) { p.profile = static_cast<Profile>(static_cast<int>(v)); }},
    {"has_net", 0.0f, 1.0f, true, [](const Params& p) { return p.has_net ? 1.0f : 0.0f; },
     [](Params& p, float v) { p.has_net = v >= 0.5f; }},
    {"det_windows", 0.0f, 2.0f, true, [](const Params& p) { return static_cast<float>(p.detect_windows); },
     [](Params& p, float v) { p.detect_windows = static_cast<uint8_t>(v); }},
    {"det_win_zoom", 0.7f, 1.0f, false, [](const Params& p) { return p.detect_window_zoom; },
     [](Params& p, float v) { p.detect_window_zoom = v; }},
    {"t_r_s", 0.1f, 60.0f, false, [](const Params& p) { return p.t_r_s; },
     [](Params& p, float v) { p.t_r_s = v; }},
    {"cam_width_px", 16.0f, 8192.0f, false, [](const Params& p) { return p.camera.width_px; },
     [](Params& p, float v) { p.camera.width_px = v; }},
    {"cam_height_px", 16.0f, 8192.0f, false, [](const Params& p) { return p.camera.height_px; },
     [](Params& p, float v) { p.camera.height_px = v; }},
    {"cam_hfov_deg", 5.0f, 170.0f, false, [](const Params& p) { return p.camera.hfov_deg; },
     [](Params& p, float v) { p.camera.hfov_deg = v; }},
    {"cam_vfov_deg", 5.0f, 170.0f, false, [](const Params& p) { return p.camera.vfov_deg; },
     [](Params& p, float v) { p.camera.vfov_deg = v; }},
    {"cam_cx_px", 0.0f, 8192.0f, false, [](const Params& p) { return p.camera.cx_px; },
     [](Params& p, float v) { p.camera.cx_px = v; }},
    {"cam_cy_px", 0.0f, 8192.0f, false, [](const Params& p) { return p.camera.cy_px; },
     [](Params& p, float v) { p.camera.cy_px = v; }},
    {"cam_k1", -1.0f, 1.0f, false, [](const Params& p) { return p.camera.k1; },
     [](Params& p, float v) { p.camera.k1 = v; }},
    {"cam_k2", -1.0f, 1.0f, false, [](const Params& p) { return p.camera.k2; },
     [](Params& p, float v) { p.camera.k2 = v; }},
    {"cam_pitch_deg", -90.0f, 90.0f, false,
     [](const Params& p) { return p.camera.mount_pitch_deg; },
     [](Params& p, float v) { p.camera.mount_pitch_deg = v; }},
    {"cam_x_m", -2.0f, 2.0f, false, [](const Params& p) { return p.camera.mount_x_m; },
     [](Params& p, float v) { p.camera.mount_x_m = v; }},
    {"cam_y_m", -2.0f, 2.0f, false, [](const Params& p) { return p.camera.mount_y_m; },
     [](Params& p, float v) { p.camera.mount_y_m = v; }},
    {"cam_z_m", -2.0f, 2.0f, false, [](const Params& p) { return p.camera.mount_z_m; },
     [](Params& p, float v) { p.camera.mount_z_m = v; }},
    {"conf_min", 0.0f, 1.0f, false, [](const Params& p) { return p.positioning.confidence_min; },
     [](Params& p, float v) { p.positioning.confidence_min = v; }},
    {"conf_confirm", 0.0f, 1.0f, false, [](const Params& p) { return p.positioning.confidence_confirm; },
     [](Params& p, float v) { p.positioning.confidence_confirm = v; }},
    {"conf_look", 0.0f, 1.0f, false, [](const Params& p) { return p.positioning.confidence_look; },
     [](Params& p, float v) { p.positioning.confidence_look = v; }},
    {"conf_gnd", 0.0f, 1.0f, false, [](const Params& p) { return p.positioning.confidence_ground; },
     [](Params& p, float v) { p.positioning.confidence_ground = v; }},
    {"cls0_w_m", 0.05f, 5.0f, false,
     [](const Params& p) { return p.positioning.class_size[0].width_m; },
     [](Params& p, float v) { p.positioning.class_size[0].width_m = v; }},
    {"cls0_h_m", 0.05f, 5.0f, false,
     [](const Params& p) { return p.positioning.class_size[0].height_m; },
     [](Params& p, float v) { p.positioning.class_size[0].height_m = v; }},
    {"cls1_w_m", 0.05f, 5.0f, false,
     [](const Params& p) { return p.positioning.class_size[1].width_m; },
     [](Params& p, float v) { p.positioning.class_size[1].width_m = v; }},
    {"cls1_h_m", 0.05f, 5.0f, false,
     [](const Params& p) { return p.positioning.class_size[1].height_m; },
     [](Params& p, float v) { p.positioning.class_size[1].height_m = v; }},
    {"cls2_w_m", 0.05f, 5.0f, false,
     [](const Params& p) { return p.positioning.class_size[2].width_m; },
     [](Params& p, float v) { p.positioning.class_size[2].width_m = v; }},
    {"cls2_h_m", 0.05f, 5.0f, false,
     [](const Params& p) { return p.positioning.class_size[2].height_m; },
     [](Params& p, float v) { p.positioning.class_size[2].height_m = v; }},
    {"cls_rel_sigma", 0.0f, 1.0f, false,
     [](const Params& p) { return p.positioning.class_size_rel_sigma; },
     [](Params& p, float v) { p.positioning.class_size_rel_sigma = v; }},
    {"cls_tilt_deg", 0.0f, 45.0f, false,
     [](const Params& p) { return p.positioning.height_tilt_deg; },
     [](Params& p, float v) { p.positioning.height_tilt_deg = v; }},
    {"px_sigma", 0.01f, 50.0f, false, [](const Params& p) { return p.positioning.pixel_sigma_px; },
     [](Params& p, float v) { p.positioning.pixel_sigma_px = v; }},
    {"clip_margin_px", 0.0f, 50.0f, false,
     [](const Params& p) { return p.positioning.clip_margin_px; },
     [](Params& p, float v) { p.positioning.clip_margin_px = v; }},
    {"paper_sigma_m", 0.01f, 20.0f, false,
     [](const Params& p) { return p.positioning.paper_sigma_m; },
     [](Params& p, float v) { p.positioning.paper_sigma_m = v; }},
    {"pap_s1", 0.0f, 1.0f, false, [](const Params& p) { return p.positioning.paper_law.s1; },
     [](Params& p, float v) { p.positioning.paper_law.s1 = v; }},
    {"pap_s2", 0.0f, 1.0f, false, [](const Params& p) { return p.positioning.paper_law.s2; },
     [](Params& p, float v) { p.positioning.paper_law.s2 = v; }},
    {"pap_a0", -10000.0f, 10000.0f, false,
     [](const Params& p) { return p.positioning.paper_law.a[0]; },
     [](Params& p, float v) { p.positioning.paper_law.a[0] = v; }},
    {"pap_b0", -1000.0f, 1000.0f, false,
     [](const Params& p) { return p.positioning.paper_law.b[0]; },
     [](Params& p, float v) { p.positioning.paper_law.b[0] = v; }},
    {"pap_a1", -10000.0f, 10000.0f, false,
     [](const Params& p) { return p.positioning.paper_law.a[1]; },
     [](Params& p, float v) { p.positioning.paper_law.a[1] = v; }},
    {"pap_b1", -1000.0f, 1000.0f, false,
     [](const Params& p) { return p.positioning.paper_law.b[1]; },
     [](Params& p, float v) { p.positioning.paper_law.b[1] = v; }},
    {"pap_a2", -10000.0f, 10000.0f, false,
     [](const Params& p) { return p.positioning.paper_law.a[2]; },
     [](Params& p, float v) { p.positioning.paper_law.a[2] = v; }},
    {"pap_b2", -1000.0f, 1000.0f, false,
     [](const Params& p) { return p.positioning.paper_law.b[2]; },
     [](Params& p, float v) { p.positioning.paper_law.b[2] = v; }},
    {"trk_accel_psd", 0.001f, 1000.0f, false,
     [](const Params& p) { return p.tracker.accel_psd_m2ps3; },
     [](Params& p, float v) { p.tracker.accel_psd_m2ps3 = v; }},
    {"trk_latency_s", 0.0f, 1.0f, false, [](const Params& p) { return p.tracker.latency_s; },
     [](Params& p, float v) { p.tracker.latency_s = v; }},
    {"trk_time_sig_s", 0.0f, 0.5f, false, [](const Params& p) { return p.tracker.time_sigma_s; },
     [](Params& p, float v) { p.tracker.time_sigma_s = v; }},
    {"trk_gate_chi2", 1.0f, 100.0f, false, [](const Params& p) { return p.tracker.gate_chi2; },
     [](Params& p, float v) { p.tracker.gate_chi2 = v; }},
    {"trk_v0_sigma", 0.1f, 50.0f, false,
     [](const Params& p) { return p.tracker.init_speed_sigma_mps; },
     [](Params& p, float v) { p.tracker.init_speed_sigma_mps = v; }},
    {"trk_confirm_m", 1.0f, 16.0f, true,
     [](const Params& p) { return static_cast<float>(p.tracker.confirm_m); },
     [](Params& p, float v) { p.tracker.confirm_m = static_cast<uint8_t>(v); }},
    {"trk_confirm_n", 1.0f, 16.0f, true,
     [](const Params& p) { return static_cast<float>(p.tracker.confirm_n); },
     [](Params& p, float v) { p.tracker.confirm_n = static_cast<uint8_t>(v); }},
    {"k1", 0.0f, 10.0f, false, [](const Params& p) { return p.law.k1; },
     [](Params& p, float v) { p.law.k1 = v; }},
    {"k2", 0.0f, 10.0f, false, [](const Params& p) { return p.law.k2; },
     [](Params& p, float v) { p.law.k2 = v; }},
    {"k_net", 0.0f, 10.0f, false, [](const Params& p) { return p.law.k_net; },
     [](Params& p, float v) { p.law.k_net = v; }},
    {"s_x", 0.0f, 1.0f, false, [](const Params& p) { return p.law.s_x; },
     [](Params& p, float v) { p.law.s_x = v; }},
    {"s_y", 0.0f, 1.0f, false, [](const Params& p) { return p.law.s_y; },
     [](Params& p, float v) { p.law.s_y = v; }},
    {"avd_radius_m", 0.5f, 50.0f, false, [](const Params& p) { return p.law.avoid_radius_m; },
     [](Params& p, float v) { p.law.avoid_radius_m = v; }},
    {"avd_horizon_s", 0.1f, 60.0f, false, [](const Params& p) { return p.law.avoid_horizon_s; },
     [](Params& p, float v) { p.law.avoid_horizon_s = v; }},
    {"avd_closing_mps", 0.0f, 20.0f, false,
     [](const Params& p) { return p.law.avoid_closing_max_mps; },
     [](Params& p, float v) { p.law.avoid_closing_max_mps = v; }},
    {"min_tgo_s", 0.01f, 5.0f, false, [](const Params& p) { return p.law.min_time_to_go_s; },
     [](Params& p, float v) { p.law.min_time_to_go_s = v; }},
    {"net_dist_m", 0.1f, 10.0f, false, [](const Params& p) { return p.law.net_distance_m; },
     [](Params& p, float v) { p.law.net_distance_m = v; }},
    {"net_half_w_m", 0.05f, 10.0f, false, [](const Params& p) { return p.law.net_half_width_m; },
     [](Params& p, float v) { p.law.net_half_width_m = v; }},
    {"net_half_h_m", 0.05f, 10.0f, false, [](const Params& p) { return p.law.net_half_height_m; },
     [](Params& p, float v) { p.law.net_half_height_m = v; }},
    {"appr_min_mps", 0.0f, 20.0f, false, [](const Params& p) { return p.law.approach_min_mps; },
     [](Params& p, float v) { p.law.approach_min_mps = v; }},
    {"appr_max_mps", 0.0f, 20.0f, false, [](const Params& p) { return p.law.approach_max_mps; },
     [](Params& p, float v) { p.law.approach_max_mps = v; }},
    {"lim_speed_mps", 0.1f, 20.0f, false, [](const Params& p) { return p.limits.speed_max_mps; },
     [](Params& p, float v) { p.limits.speed_max_mps = v; }},
    {"lim_climb_mps", 0.1f, 20.0f, false, [](const Params& p) { return p.limits.climb_max_mps; },
     [](Params& p, float v) { p.limits.climb_max_mps = v; }},
    {"lim_desc_mps", 0.1f, 20.0f, false, [](const Params& p) { return p.limits.descent_max_mps; },
     [](Params& p, float v) { p.limits.descent_max_mps = v; }},
    {"lim_accel_mps2", 0.1f, 20.0f, false, [](const Params& p) { return p.limits.accel_max_mps2; },
     [](Params& p, float v) { p.limits.accel_max_mps2 = v; }},
    {"lim_alt_min_m", -100.0f, 1000.0f, false, [](const Params& p) { return p.limits.alt_floor_m; },
     [](Params& p, float v) { p.limits.alt_floor_m = v; }},
    {"lim_alt_max_m", -100.0f, 1000.0f, false,
     [](const Params& p) { return p.limits.alt_ceiling_m; },
     [](Params& p, float v) { p.limits.alt_ceiling_m = v; }},
    {"fence_n_min_m", -10000.0f, 10000.0f, false,
     [](const Params& p) { return p.limits.fence_north_min_m; },
     [](Params& p, float v) { p.limits.fence_north_min_m = v; }},
    {"fence_n_max_m", -10000.0f, 10000.0f, false,
     [](const Params& p) { return p.limits.fence_north_max_m; },
     [](Params& p, float v) { p.limits.fence_north_max_m = v; }},
    {"fence_e_min_m", -10000.0f, 10000.0f, false,
     [](const Params& p) { return p.limits.fence_east_min_m; },
     [](Params& p, float v) { p.limits.fence_east_min_m = v; }},
    {"fence_e_max_m", -10000.0f, 10000.0f, false,
     [](const Params& p) { return p.limits.fence_east_max_m; },
     [](Params& p, float v) { p.limits.fence_east_max_m = v; }},
    {"lim_lookahead_s", 0.1f, 10.0f, false, [](const Params& p) { return p.limits.lookahead_s; },
     [](Params& p, float v) { p.limits.lookahead_s = v; }},
    {"stream_hz", 2.5f, 100.0f, false, [](const Params& p) { return p.mode.stream_rate_hz; },
     [](Params& p, float v) { p.mode.stream_rate_hz = v; }},
    {"preroll_s", 0.1f, 5.0f, false, [](const Params& p) { return p.mode.preroll_s; },
     [](Params& p, float v) { p.mode.preroll_s = v; }},
    {"t_d_s", 0.0f, 5.0f, false, [](const Params& p) { return p.mode.t_d_s; },
     [](Params& p, float v) { p.mode.t_d_s = v; }},
    {"retry_init_s", 0.05f, 10.0f, false, [](const Params& p) { return p.mode.retry_initial_s; },
     [](Params& p, float v) { p.mode.retry_initial_s = v; }},
    {"retry_max_s", 0.05f, 60.0f, false, [](const Params& p) { return p.mode.retry_max_s; },
     [](Params& p, float v) { p.mode.retry_max_s = v; }},
    {"mode_confirm_s", 0.1f, 10.0f, false, [](const Params& p) { return p.mode.mode_confirm_s; },
     [](Params& p, float v) { p.mode.mode_confirm_s = v; }},
    {"avd_passed_s", 0.0f, 10.0f, false, [](const Params& p) { return p.mode.passed_s; },
     [](Params& p, float v) { p.mode.passed_s = v; }},
    {"track_acc_mps2", 0.0f, 20.0f, false, [](const Params& p) { return p.mode.track_accel_mps2; },
     [](Params& p, float v) { p.mode.track_accel_mps2 = v; }},
};
constexpr size_t kParamCount = sizeof(kParams) / sizeof(kParams[0]);

bool rowOk(const ParamInfo& info, float v) noexcept {
    if (!std::isfinite(v) || v < info.min || v > info.max) return false;
    return !info.integral || std::floor(v) == v;
}

// Constraints between values; the name reported is the one that must change.
const char* crossCheck(const Params& p) noexcept {
    if (p.camera.cx_px > p.camera.width_px) return "cam_cx_px";
    if (p.camera.cy_px > p.camera.height_px) return "cam_cy_px";
    if (p.tracker.confirm_m > p.tracker.confirm_n) return "trk_confirm_m";
    if (p.positioning.paper_law.s2 < p.positioning.paper_law.s1) return "pap_s2";
    if (p.law.approach_min_mps > p.law.approach_max_mps) return "appr_min_mps";
    if (p.limits.alt_ceiling_m < p.limits.alt_floor_m + 1.0f) return "lim_alt_max_m";
    if (p.limits.fence_north_max_m < p.limits.fence_north_min_m + 1.0f) return "fence_n_max_m";
    if (p.limits.fence_east_max_m < p.limits.fence_east_min_m + 1.0f) return "fence_e_max_m";
    if (p.mode.retry_max_s < p.mode.retry_initial_s) return "retry_max_s";
    return nullptr;
}

}  // namespace

size_t paramCount() noexcept { return kParamCount; }

const ParamInfo& paramInfo(size_t index) noexcept {
    return kParams[index < kParamCount ? index : 0];
}

size_t paramIndex(const char* name) noexcept {
    if (name == nullptr) return kParamCount;
    for (size_t i = 0; i < kParamCount; ++i) {
        if (std::strncmp(kParams[i].name, name, 16) == 0) return i;
    }
    return kParamCount;
}

bool paramSet(Params& params, size_t index, float value) noexcept {
    if (index >= kParamCount || !rowOk(kParams[index], value)) return false;
    Params trial = params;
    kParams[index].set(trial, value);
    if (!validate(trial).ok) return false;
    params = trial;
    return true;
}

ParamCheck validate(const Params& p) noexcept {
    for (const ParamInfo& info : kParams) {
        if (!rowOk(info, info.get(p))) return {false, info.name};
    }
    const char* bad = crossCheck(p);
    return {bad == nullptr, bad};
}

}  // namespace guidance
