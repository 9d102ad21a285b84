// SPDX-License-Identifier: MIT
#include "sim/render/Effects.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/render/Texture.hpp"

namespace sim::render {
namespace {

constexpr float kMinStreak_px = 0.6f;   // shorter streaks are invisible
constexpr int kMaxKernel_px = 31;
constexpr float kAutoExposureTarget = 0.45f;

// Smooth seeded drift in [-1, 1]: two incommensurate sinusoids with seeded phases.
float drift(uint32_t seed, double t_s) {
    const double p1 = static_cast<double>(hash32(seed) % 6283u) * 1e-3;
    const double p2 = static_cast<double>(hash32(seed + 1u) % 6283u) * 1e-3;
    return static_cast<float>(0.6 * std::sin(0.37 * t_s + p1) + 0.4 * std::sin(1.13 * t_s + p2));
}

}  // namespace

Effects::Effects(const CameraModel& camera, const Appearance& look) : m_camera(camera), m_look(look) {
    m_vignette.create(camera.height_px, camera.width_px, CV_8UC3);
    const float rmax2 = camera.cx_px * camera.cx_px + camera.cy_px * camera.cy_px;
    for (int y = 0; y < camera.height_px; ++y) {
        auto* row = m_vignette.ptr<uint8_t>(y);
        for (int x = 0; x < camera.width_px; ++x) {
            const float dx = static_cast<float>(x) + 0.5f - camera.cx_px;
            const float dy = static_cast<float>(y) + 0.5f - camera.cy_px;
            const float r2 = (dx * dx + dy * dy) / rmax2;
            const float g = 1.0f - look.vignetting * r2 * r2 * 0.5f - look.vignetting * 0.5f * r2;
            const auto v = static_cast<uint8_t>(std::clamp(g, 0.0f, 1.0f) * 255.0f + 0.5f);
            row[3 * x] = row[3 * x + 1] = row[3 * x + 2] = v;
        }
    }
}

Eigen::Vector2f Effects::blurStreak_px(const Eigen::Vector3f& w_cam_radps) const {
    // Turning about camera y (down) sweeps the image sideways; about camera x (right), up and down.
    return Eigen::Vector2f(m_camera.fx_px * w_cam_radps.y(), -m_camera.fy_px * w_cam_radps.x()) * m_look.exposure_s;
}

float Effects::gain(float scene_mean, double t_s) const {
    float ev = m_look.exposure_ev + m_look.exposure_wobble_ev * drift(m_look.effects_seed, t_s);
    if (m_look.auto_exposure > 0.0f && scene_mean > 1e-3f) {
        ev += m_look.auto_exposure * std::clamp(std::log2(kAutoExposureTarget / scene_mean), -2.0f, 2.0f);
    }
    return std::exp2(ev);
}

void Effects::motionBlur(cv::Mat& bgr, const Eigen::Vector2f& streak_px) {
    const float len = std::min(streak_px.norm(), static_cast<float>(kMaxKernel_px - 1));
    if (len < kMinStreak_px) return;
    const Eigen::Vector2f dir = streak_px.normalized();
    const int half = static_cast<int>(std::ceil(0.5f * len)) + 1;
    const int size = 2 * half + 1;
    m_kernel = cv::Mat::zeros(size, size, CV_32F);
    // Splat points along the streak bilinearly so sub-pixel lengths and angles count.
    const int steps = std::max(2, static_cast<int>(len * 4.0f));
    for (int k = 0; k <= steps; ++k) {
        const Eigen::Vector2f p = dir * (len * (static_cast<float>(k) / static_cast<float>(steps) - 0.5f)) +
                                  Eigen::Vector2f::Constant(static_cast<float>(half));
        const int ix = static_cast<int>(std::floor(p.x()));
        const int iy = static_cast<int>(std::floor(p.y()));
        const float ax = p.x() - static_cast<float>(ix);
        const float ay = p.y() - static_cast<float>(iy);
        m_kernel.at<float>(iy, ix) += (1 - ax) * (1 - ay);
        m_kernel.at<float>(iy, ix + 1) += ax * (1 - ay);
        m_kernel.at<float>(iy + 1, ix) += (1 - ax) * ay;
        m_kernel.at<float>(iy + 1, ix + 1) += ax * ay;
    }
    m_kernel /= cv::sum(m_kernel)[0];
    cv::filter2D(bgr, m_scratch, -1, m_kernel, cv::Point(-1, -1), 0.0, cv::BORDER_REFLECT);
    std::swap(bgr, m_scratch);
}

void Effects::gainAndVignette(cv::Mat& bgr, float g) {
    if (m_look.vignetting > 0.0f) {
        cv::multiply(bgr, m_vignette, bgr, static_cast<double>(g) / 255.0);
    } else if (std::fabs(g - 1.0f) > 1e-4f) {
        bgr.convertTo(bgr, -1, static_cast<double>(g));
    }
}

void Effects::noise(cv::Mat& bgr, uint64_t frame_seed) {
    if (m_look.noise_sigma <= 0.0f) return;
    cv::RNG rng(frame_seed);
    m_noise.create(bgr.size(), CV_16SC3);
    rng.fill(m_noise, cv::RNG::NORMAL, 0.0, static_cast<double>(m_look.noise_sigma));
    cv::add(bgr, m_noise, bgr, cv::noArray(), CV_8U);
}

void Effects::jpeg(cv::Mat& bgr) {
    if (m_look.jpeg_quality <= 0) return;
    std::vector<uint8_t> bytes;
    cv::imencode(".jpg", bgr, bytes, {cv::IMWRITE_JPEG_QUALITY, std::clamp(m_look.jpeg_quality, 1, 100)});
    cv::imdecode(bytes, cv::IMREAD_COLOR, &bgr);
}

void Effects::apply(cv::Mat& bgr, const Eigen::Vector3f& w_cam_radps, float scene_mean, double t_s) {
    if (m_look.motion_blur) motionBlur(bgr, blurStreak_px(w_cam_radps));
    gainAndVignette(bgr, gain(scene_mean, t_s));
    const auto t_us = static_cast<uint64_t>(std::llround(t_s * 1e6));
    noise(bgr, (static_cast<uint64_t>(m_look.effects_seed) << 32) ^ (t_us * 0x9e3779b97f4a7c15ULL) ^ 1u);
    jpeg(bgr);
}

}  // namespace sim::render
