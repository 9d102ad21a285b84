// SPDX-License-Identifier: MIT
#pragma once
#include <cmath>

#include <Eigen/Core>

#include "sim/world/Frames.hpp"

namespace sim::render {

// Pinhole camera in the camera frame (x right, y down, z forward). Image coordinates are
// continuous with the image spanning [0, width] x [0, height]: pixel (i, j) covers
// [i, i+1) x [j, j+1) and its centre is (i + 0.5, j + 0.5), so the principal point of a
// centred sensor is (width/2, height/2).
struct CameraModel {
    int width_px = 640;
    int height_px = 480;
    float fx_px = 0.0f;
    float fy_px = 0.0f;
    float cx_px = 0.0f;
    float cy_px = 0.0f;

    // The Raspberry Pi Camera V2 (62.2 x 48.8 degrees full field of view) at any resolution.
    // A 4:3 image sees the whole field; any other shape is taken as a crop of the 62.2 degree
    // width with square pixels (fy = fx), as the sensor's wide video modes are.
    static CameraModel piCameraV2(int width_px = 640, int height_px = 480) {
        CameraModel m = fromFov(width_px, height_px, 62.2f, 48.8f);
        if (std::abs(3 * width_px - 4 * height_px) > width_px / 50) m.fy_px = m.fx_px;
        return m;
    }
    static CameraModel fromFov(int width_px, int height_px, float hfov_deg, float vfov_deg) {
        constexpr float kDegToRad = 3.14159265358979f / 180.0f;
        CameraModel m;
        m.width_px = width_px;
        m.height_px = height_px;
        m.fx_px = 0.5f * static_cast<float>(width_px) / std::tan(0.5f * hfov_deg * kDegToRad);
        m.fy_px = 0.5f * static_cast<float>(height_px) / std::tan(0.5f * vfov_deg * kDegToRad);
        m.cx_px = 0.5f * static_cast<float>(width_px);
        m.cy_px = 0.5f * static_cast<float>(height_px);
        return m;
    }

    // Image point of a camera-frame point with z > 0.
    Eigen::Vector2f project(const Eigen::Vector3f& p_cam) const {
        return Eigen::Vector2f(cx_px + fx_px * p_cam.x() / p_cam.z(), cy_px + fy_px * p_cam.y() / p_cam.z());
    }
    // Camera-frame direction (not normalised, z = 1) through image point (u, v).
    Eigen::Vector3f ray(float u_px, float v_px) const {
        return Eigen::Vector3f((u_px - cx_px) / fx_px, (v_px - cy_px) / fy_px, 1.0f);
    }
    // The world point range_m from the camera that images at (u, v): where to put an object so
    // that it appears there (dataset scenes).
    Eigen::Vector3f pointAt(const world::CameraPose& pose, float u_px, float v_px, float range_m) const {
        return pose.p_ned + pose.r_cam_to_ned * (ray(u_px, v_px).normalized() * range_m);
    }
    // Image point of a world point (valid when it lies in front of the camera).
    Eigen::Vector2f projectWorld(const world::CameraPose& pose, const Eigen::Vector3f& p_ned) const {
        return project(pose.r_cam_to_ned.transpose() * (p_ned - pose.p_ned));
    }
};

}  // namespace sim::render
