// SPDX-License-Identifier: MIT
// Test helpers: pinhole-rendered boxes of a target and a seeded Gaussian source, so every
// test that needs "what the detector would report" builds it the same way.
#pragma once
#include <cmath>
#include <cstdint>
#include <random>

#include "guidance/CameraModel.hpp"
#include "guidance/Frames.hpp"
#include "guidance/TargetPositioning.hpp"
#include "guidance/Tracker.hpp"

namespace guidance {
namespace test {

// Box of a target centred at p_cam_m whose extent across the line of sight is width x height
// (a multirotor is about as deep as it is wide, so it shows that extent from any bearing),
// through the lens (edge midpoints, the extremes of a barrel-distorted outline). Optional edge
// noise in px.
inline BoxDetection renderBox(const CameraModel& cam, const Vec3f& p_cam_m, float width_m,
                              float height_m, uint8_t class_id = 1, float noise_px = 0.0f,
                              std::mt19937* rng = nullptr) {
    const Vec3f right = Vec3f::UnitY().cross(p_cam_m).normalized();  // across the LOS, level
    const Vec3f down = p_cam_m.normalized().cross(right);
    const Vec3f hw = right * (0.5f * width_m);
    const Vec3f hh = down * (0.5f * height_m);
    // Centred on the centre's image, so the box's centre is the target's bearing exactly.
    const Vec2f c = cam.project(p_cam_m);
    const float half_u = 0.5f * (cam.project(p_cam_m + hw).x() - cam.project(p_cam_m - hw).x());
    const float half_v = 0.5f * (cam.project(p_cam_m + hh).y() - cam.project(p_cam_m - hh).y());
    const float u0 = c.x() - half_u;
    const float u1 = c.x() + half_u;
    const float v0 = c.y() - half_v;
    const float v1 = c.y() + half_v;
    float e[4] = {u0, u1, v0, v1};
    if (rng != nullptr && noise_px > 0.0f) {
        std::normal_distribution<float> n(0.0f, noise_px);
        for (float& x : e) x += n(*rng);
    }
    BoxDetection b;
    b.class_id = class_id;
    b.confidence = 0.9f;
    b.x_min = e[0] / cam.width();
    b.x_max = e[1] / cam.width();
    b.y_min = e[2] / cam.height();
    b.y_max = e[3] / cam.height();
    return b;
}

// Camera-frame position of a NED point seen from a vehicle (inverse of the tracker's chain).
inline Vec3f nedToCamera(const Vec3f& p_target_ned, const VehicleState& veh,
                         const CameraParams& cam) {
    const Mat3f r_cb = rotationCameraToBody(degToRad(cam.mount_pitch_deg));
    const Mat3f r_nb = veh.q_body_to_ned.toRotationMatrix();
    const Vec3f offset(cam.mount_x_m, cam.mount_y_m, cam.mount_z_m);
    return r_cb.transpose() * (r_nb.transpose() * (p_target_ned - veh.p_ned_m) - offset);
}

// The table of the geometry tests' targets: each class as tall as it is wide, flown level, so
// width and height both carry the range (the defaults hold flat multirotors that tilt).
inline PositioningParams squareTable() {
    PositioningParams p;
    for (ClassSize& c : p.class_size) c.height_m = c.width_m;
    p.height_tilt_deg = 0.0f;
    return p;
}

inline Quatf yawQuat(float yaw_rad) { return Quatf(Eigen::AngleAxisf(yaw_rad, Vec3f::UnitZ())); }

}  // namespace test
}  // namespace guidance
