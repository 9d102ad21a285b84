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

uint64_t splitmix64(uint64_t& state) {
    uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

// Standard normal quantile by bisection on the CDF (once per Effects, 4096 times).
double normalQuantile(double p) {
    double lo = -8.0, hi = 8.0;
    for (int i = 0; i < 48; ++i) {
        const double mid = 0.5 * (lo + hi);
        (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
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
    if (look.noise_sigma > 0.0f) {
        m_gauss_16.resize(4096);
        for (size_t i = 0; i < m_gauss_16.size(); ++i) {
            const double z = normalQuantile((static_cast<double>(i) + 0.5) / 4096.0);
            m_gauss_16[i] = static_cast<int16_t>(std::lround(16.0 * static_cast<double>(look.noise_sigma) * z));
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
    // Copied back, not swapped: the caller's buffer must stay the caller's.
    m_scratch.copyTo(bgr);
}

void Effects::gainAndVignette(cv::Mat& bgr, float g) {
    if (m_look.vignetting > 0.0f) {
        cv::multiply(bgr, m_vignette, bgr, static_cast<double>(g) / 255.0);
    } else if (std::fabs(g - 1.0f) > 1e-4f) {
        bgr.convertTo(bgr, -1, static_cast<double>(g));
    }
}

void Effects::noise(cv::Mat& bgr, uint64_t frame_seed) {
    if (m_gauss_16.empty()) return;
    // Each 64-bit draw of splitmix64 picks five Gaussian quantiles (12 bits each): a third of
    // the cost of sampling the normal distribution directly, and the same histogram.
    uint64_t state = frame_seed;
    const size_t row_bytes = static_cast<size_t>(bgr.cols) * bgr.elemSize();
    for (int y = 0; y < bgr.rows; ++y) {
        uint8_t* p = bgr.ptr<uint8_t>(y);
        for (size_t x = 0; x < row_bytes;) {
            uint64_t r = splitmix64(state);
            for (int k = 0; k < 5 && x < row_bytes; ++k, ++x, r >>= 12) {
                const int v = p[x] * 16 + m_gauss_16[static_cast<size_t>(r & 4095u)] + 8;
                p[x] = static_cast<uint8_t>(v < 0 ? 0 : std::min(v >> 4, 255));
            }
        }
    }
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
