// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "sim/render/Appearance.hpp"
#include "sim/render/CameraModel.hpp"

namespace sim::render {

// The camera's own contribution to a frame, in the order a sensor and its encoder add it:
// motion blur from the camera's rotation during the exposure, gain (fixed, drifting and
// automatic exposure) with vignetting, Gaussian sensor noise, and a JPEG round trip.
// Every random choice comes from effects_seed and the frame time, so a run repeats exactly.
class Effects {
public:
    Effects(const CameraModel& camera, const Appearance& look);

    // w_cam_radps: camera angular rate in the camera frame; scene_mean: mean brightness of the
    // background in [0, 1] (for auto exposure); t_s: frame time.
    void apply(cv::Mat& bgr, const Eigen::Vector3f& w_cam_radps, float scene_mean, double t_s);

    // The gain the frame at t_s gets for a scene of brightness scene_mean.
    float gain(float scene_mean, double t_s) const;
    // Blur streak, pixels (x, y), for a camera turning at w_cam_radps.
    Eigen::Vector2f blurStreak_px(const Eigen::Vector3f& w_cam_radps) const;

private:
    void motionBlur(cv::Mat& bgr, const Eigen::Vector2f& streak_px);
    void gainAndVignette(cv::Mat& bgr, float gain);
    void noise(cv::Mat& bgr, uint64_t frame_seed);
    void jpeg(cv::Mat& bgr);

    CameraModel m_camera;
    Appearance m_look;
    cv::Mat m_vignette;   // CV_8UC3, 255 = no loss
    std::vector<int16_t> m_gauss_16;  // 4096 quantiles of N(0, sigma^2), in 1/16 levels
    cv::Mat m_kernel;
    cv::Mat m_scratch;
};

}  // namespace sim::render
