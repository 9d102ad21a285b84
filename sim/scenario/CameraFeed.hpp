// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "hal/sim/Image.hpp"
#include "sim/render/Renderer.hpp"
#include "sim/world/Frames.hpp"
#include "sim/world/World.hpp"

namespace sim::scenario {

// BGR (OpenCV's order) to YUYV 4:2:2 with BT.601 limited-range integers: what the Pi Camera V2
// gives through V4L2 and what the firmware's preprocessing turns back into RGB.
void bgrToYuyv(const cv::Mat& bgr, std::vector<uint8_t>& yuyv);

// The camera the firmware's vision pipeline sees: each frame rendered at the Pi Camera V2's
// 640x480 and converted to YUYV, ready for the sim camera's frame ring.
class CameraFeed {
public:
    CameraFeed(int width_px, int height_px, uint32_t seed);
    // Renders the view from `pose` at t_s; the image views this feed's buffer until the next call.
    hal::sim::Image render(const world::CameraPose& pose, const world::World& world, double t_s);
    const cv::Mat& lastBgr() const { return m_bgr; }
    const std::vector<render::GroundTruth>& lastTruth() const { return m_truth; }  // of lastBgr()
    uint32_t frames() const { return m_frames; }

private:
    render::Renderer m_renderer;
    cv::Mat m_bgr;
    std::vector<render::GroundTruth> m_truth;
    std::vector<uint8_t> m_yuyv;
    uint32_t m_frames = 0;
};

}  // namespace sim::scenario
