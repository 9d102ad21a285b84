// SPDX-License-Identifier: MIT
#pragma once
// Helpers shared by the renderer's tests: level poses, single-enemy worlds, image hashes and
// horizon finding.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/render/Renderer.hpp"

namespace sim::render::test {

// A camera 20 m up, level, facing north, at the given body attitude and mount pitch.
inline world::CameraPose northPose(float roll_rad = 0.0f, float pitch_rad = 0.0f, float mount_pitch_rad = 0.0f) {
    return world::cameraPoseFromVehicle(Eigen::Vector3f(0.0f, 0.0f, -20.0f),
                                        world::quatFromEuler(roll_rad, pitch_rad, 0.0f), mount_pitch_rad);
}

// A world with one hovering, level enemy at p_ned (nose north).
inline world::World oneEnemy(const Eigen::Vector3f& p_ned, world::SizeClass size = world::SizeClass::kMedium) {
    world::World w;
    w.enemies.emplace_back(size, world::Trajectory::hover(p_ned), 0.0f);
    return w;
}

// FNV-1a over every pixel byte.
inline uint64_t imageHash(const cv::Mat& img) {
    uint64_t h = 1469598103934665603ULL;
    for (int y = 0; y < img.rows; ++y) {
        const uint8_t* row = img.ptr<uint8_t>(y);
        for (size_t x = 0; x < img.cols * img.elemSize(); ++x) h = (h ^ row[x]) * 1099511628211ULL;
    }
    return h;
}

// Image y coordinate (continuous, see CameraModel) where column col crosses from sky to ground:
// the green channel crosses halfway between its value at the top and at the bottom.
inline float horizonY(const cv::Mat& img, int col) {
    const float top = img.at<cv::Vec3b>(0, col)[1];
    const float bottom = img.at<cv::Vec3b>(img.rows - 1, col)[1];
    const float mid = 0.5f * (top + bottom);
    for (int r = 0; r + 1 < img.rows; ++r) {
        const float a = img.at<cv::Vec3b>(r, col)[1];
        const float b = img.at<cv::Vec3b>(r + 1, col)[1];
        if ((a - mid) * (b - mid) <= 0.0f && a != b) return static_cast<float>(r) + 0.5f + (mid - a) / (b - a);
    }
    return -1.0f;
}

}  // namespace sim::render::test
