// SPDX-License-Identifier: MIT
#include "sim/scenario/CameraFeed.hpp"

#include <algorithm>

namespace sim::scenario {
namespace {

// BT.601 limited range in 8-bit fixed point (the inverse of the firmware's YUYV -> RGB).
inline uint8_t lumaOf(int r, int g, int b) { return static_cast<uint8_t>(((66 * r + 129 * g + 25 * b + 128) >> 8) + 16); }
inline uint8_t chroma(int v) { return static_cast<uint8_t>(std::clamp(((v + 128) >> 8) + 128, 16, 240)); }

}  // namespace

void bgrToYuyv(const cv::Mat& bgr, std::vector<uint8_t>& yuyv) {
    const int w = bgr.cols & ~1, h = bgr.rows;
    yuyv.resize(static_cast<size_t>(w) * static_cast<size_t>(h) * 2);
    for (int y = 0; y < h; ++y) {
        const uint8_t* src = bgr.ptr<uint8_t>(y);
        uint8_t* dst = yuyv.data() + static_cast<size_t>(y) * static_cast<size_t>(w) * 2;
        for (int x = 0; x < w; x += 2, src += 6, dst += 4) {
            const int b0 = src[0], g0 = src[1], r0 = src[2], b1 = src[3], g1 = src[4], r1 = src[5];
            // One chroma pair per two pixels, from their average.
            const int r = (r0 + r1 + 1) >> 1, g = (g0 + g1 + 1) >> 1, b = (b0 + b1 + 1) >> 1;
            dst[0] = lumaOf(r0, g0, b0);
            dst[1] = chroma(-38 * r - 74 * g + 112 * b);
            dst[2] = lumaOf(r1, g1, b1);
            dst[3] = chroma(112 * r - 94 * g - 18 * b);
        }
    }
}

CameraFeed::CameraFeed(int width_px, int height_px, uint32_t seed)
    : m_renderer(render::CameraModel::piCameraV2(width_px, height_px), render::Appearance::randomised(seed)) {}

hal::sim::Image CameraFeed::render(const world::CameraPose& pose, const world::World& world, double t_s) {
    m_renderer.render(pose, world, t_s, m_bgr, m_truth);
    bgrToYuyv(m_bgr, m_yuyv);
    ++m_frames;
    const uint32_t w = static_cast<uint32_t>(m_bgr.cols & ~1);
    return hal::sim::Image{m_yuyv.data(), w, static_cast<uint32_t>(m_bgr.rows), w * 2, hal::PixelFormat::kYuyv};
}

}  // namespace sim::scenario
