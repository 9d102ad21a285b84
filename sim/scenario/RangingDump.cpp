// SPDX-License-Identifier: MIT
#include "sim/scenario/RangingDump.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "sim/render/CameraModel.hpp"
#include "sim/scenario/GroundTruth.hpp"
#include "sim/world/Frames.hpp"
#include "sim/world/World.hpp"

namespace sim::scenario {
namespace {

constexpr float kDeg = 3.14159265358979f / 180.0f;

world::SizeClass sizeClassOf(int i) {
    return i == 0 ? world::SizeClass::kSmall : (i == 1 ? world::SizeClass::kMedium : world::SizeClass::kLarge);
}

// One row of a box: jittered (sigma_px times a unit normal, so 0 gives the exact box) and
// clamped as the oracle detector reports it.
void writeBox(FILE* f, const render::CameraModel& cam, const TruthBox& b, float aspect, std::mt19937& rng,
              std::normal_distribution<float>& unit, float sigma_px) {
    const float w = static_cast<float>(cam.width_px), h = static_cast<float>(cam.height_px);
    auto jitter = [&](std::mt19937& g) { return sigma_px * unit(g); };
    float x0 = std::clamp(b.x0_px + jitter(rng), 0.0f, w), x1 = std::clamp(b.x1_px + jitter(rng), 0.0f, w);
    float y0 = std::clamp(b.y0_px + jitter(rng), 0.0f, h), y1 = std::clamp(b.y1_px + jitter(rng), 0.0f, h);
    if (x1 - x0 < 1.0f) x1 = std::min(w, x0 + 1.0f), x0 = x1 - 1.0f;
    if (y1 - y0 < 1.0f) y1 = std::min(h, y0 + 1.0f), y0 = y1 - 1.0f;
    std::fprintf(f, "%d,%d,%.3f,%.3f,%.3f,%.3f,%d,%.4f,%d,%.1f", cam.width_px, cam.height_px, x0, y0, x1, y1,
                 b.size_class, b.range_m, b.clipped ? 1 : 0, aspect);
}

bool writeTracks(const RangingDumpOptions& o, const std::string& path, std::string* error) {
    FILE* f = std::fopen(path.c_str(), "w");
    if (f == nullptr) {
        if (error) *error = "cannot write " + path;
        return false;
    }
    const render::CameraModel cam = render::CameraModel::piCameraV2(o.width_px, o.height_px);
    std::mt19937 rng(o.seed * 7919u + 17u);
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    auto uni = [&](float a, float b) { return a + (b - a) * u01(rng); };
    std::normal_distribution<float> unit(0.0f, 1.0f);
    const uint32_t n = o.sequences != 0 ? o.sequences : std::max(20u, o.count / 250u);
    std::fprintf(f, "image_w_px,image_h_px,x0_px,y0_px,x1_px,y1_px,class,range_m,truth_clipped,aspect_deg,"
                    "seq,t_s,cam_n_m,cam_e_m,cam_d_m\n");
    const Eigen::Quaternionf level = Eigen::Quaternionf::Identity();  // heading north, level
    for (uint32_t s = 0; s < n; ++s) {
        const float v_ally = uni(0.0f, 5.0f), v_enemy = uni(3.0f, 8.0f);
        const float dz_m = uni(-2.0f, 2.0f);  // one draw per statement (sim/world/Draws.hpp)
        const Eigen::Vector3f start(40.0f, uni(-3.0f, 3.0f), -20.0f + dz_m);
        world::World scene;
        scene.enemies.emplace_back(sizeClassOf(static_cast<int>(s % 3)),
                                   world::Trajectory::constantVelocity(start, Eigen::Vector3f(-v_enemy, 0.0f, 0.0f)));
        const GroundTruth truth(cam, scene);
        for (uint32_t k = 0;; ++k) {
            const double t = k / 30.0;
            const Eigen::Vector3f p_cam(v_ally * static_cast<float>(t), 0.0f, -20.0f);
            const std::vector<TruthBox> boxes =
                truth.compute(world::cameraPoseFromVehicle(p_cam, level, 0.0f), t, std::vector<bool>{true});
            if (boxes.empty() || boxes[0].range_m < 1.5f || !boxes[0].visible) break;
            writeBox(f, cam, boxes[0], 180.0f, rng, unit, o.jitter_px);
            std::fprintf(f, ",%u,%.4f,%.3f,%.3f,%.3f\n", s, t, p_cam.x(), p_cam.y(), p_cam.z());
        }
    }
    if (std::fclose(f) != 0) {
        if (error) *error = "cannot write " + path;
        return false;
    }
    return true;
}

}  // namespace

std::string tracksPathOf(const std::string& path) {
    const size_t dot = path.rfind(".csv");
    return (dot == std::string::npos ? path : path.substr(0, dot)) + "_tracks.csv";
}

bool dumpRanging(const RangingDumpOptions& o, std::string* error) {
    FILE* f = std::fopen(o.path.c_str(), "w");
    if (f == nullptr) {
        if (error) *error = "cannot write " + o.path;
        return false;
    }
    const render::CameraModel cam = render::CameraModel::piCameraV2(o.width_px, o.height_px);
    std::mt19937 rng(o.seed);
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    auto uni = [&](float a, float b) { return a + (b - a) * u01(rng); };
    std::normal_distribution<float> unit(0.0f, 1.0f);
    const float w = static_cast<float>(cam.width_px), h = static_cast<float>(cam.height_px);
    std::fprintf(f, "image_w_px,image_h_px,x0_px,y0_px,x1_px,y1_px,class,range_m,truth_clipped,aspect_deg\n");
    for (uint32_t written = 0; written < o.count;) {
        // A level-ish camera (the ally cruising), one enemy somewhere in (or just off) its frame.
        // One draw per statement, in the order GCC took them when this was one expression each
        // (sim/world/Draws.hpp), so the dump is the same under every compiler.
        const float down_m = uni(10.0f, 40.0f);
        const float east_m = uni(-100, 100);
        const Eigen::Vector3f p(uni(-100, 100), east_m, -down_m);
        const float heading = uni(-180, 180) * kDeg;
        const float cam_pitch = uni(-10, 10) * kDeg;
        const Eigen::Quaternionf q = world::quatFromEuler(uni(-10, 10) * kDeg, cam_pitch, heading);
        const world::CameraPose pose = world::cameraPoseFromVehicle(p, q, 0.0f);
        const float range = std::exp(uni(std::log(o.min_range_m), std::log(o.max_range_m)));
        const float v_px = uni(-0.05f, 1.05f) * h;
        const Eigen::Vector3f at = cam.pointAt(pose, uni(-0.05f, 1.05f) * w, v_px, range);
        // Face-on or side-on to the line of sight, within 10 degrees, tilted as it flies.
        const Eigen::Vector3f los = at - pose.p_ned;
        float aspect = 0.0f;
        if (o.any_heading) {
            aspect = uni(-180.0f, 180.0f);
        } else {
            const float side_deg = 90.0f * std::floor(uni(0.0f, 4.0f));
            aspect = side_deg + uni(-10.0f, 10.0f);
        }
        const float yaw = std::atan2(los.y(), los.x()) + aspect * kDeg;
        const int cls = static_cast<int>(u01(rng) * 3.0f) % 3;
        world::World scene;
        world::EnemyUav e(sizeClassOf(cls), world::Trajectory::hover(at));
        e.has_fixed_attitude = true;
        const float tilt_pitch = uni(-20, 20) * kDeg;
        e.fixed_q_body_to_ned = world::quatFromEuler(uni(-20, 20) * kDeg, tilt_pitch, yaw);
        scene.enemies.push_back(e);
        const GroundTruth truth(cam, scene);
        const std::vector<TruthBox> boxes = truth.compute(pose, 0.0, std::vector<bool>{true});
        if (boxes.empty() || !boxes[0].visible) continue;  // draw again: every row is a box
        writeBox(f, cam, boxes[0], aspect, rng, unit, o.jitter_px);
        std::fputc('\n', f);
        ++written;
    }
    if (std::fclose(f) != 0) {
        if (error) *error = "cannot write " + o.path;
        return false;
    }
    return writeTracks(o, tracksPathOf(o.path), error);
}

}  // namespace sim::scenario
