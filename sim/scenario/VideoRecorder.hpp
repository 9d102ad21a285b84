// SPDX-License-Identifier: MIT
#pragma once
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <memory>
#include <string>
#include <vector>

#include "sim/scenario/FirmwareSide.hpp"
#include "sim/render/Renderer.hpp"
#include "sim/scenario/GroundTruth.hpp"
#include "sim/vehicle/Px4Vehicle.hpp"

namespace sim::scenario {

// The annotated run video: the rendered camera view with the enemy's true box, the range the
// firmware's tracker holds, kestrel's mode and the commanded velocity (MJPEG in AVI, which
// every OpenCV build can write).
class VideoRecorder {
public:
    VideoRecorder(const std::string& path, double fps, int width_px, int height_px, uint32_t seed);
    bool due(double t_s) const { return t_s + 1e-9 >= m_next_s; }
    // onboard: the firmware's own detector's latest boxes (--detector vision), drawn in orange.
    void frame(const world::CameraPose& pose, const world::World& world, double t_s, const std::vector<TruthBox>& truth,
               const FirmwareView& firmware, const Px4Vehicle& vehicle, const OnboardDetections* onboard = nullptr);
    void close();
    bool ok() const { return m_writer.isOpened(); }
    uint32_t frames() const { return m_frames; }

private:
    double m_period_s;
    double m_next_s = 0;
    int m_w, m_h;
    render::Renderer m_renderer;
    cv::VideoWriter m_writer;
    cv::Mat m_bgr;
    std::vector<render::GroundTruth> m_truth;
    uint32_t m_frames = 0;
};

}  // namespace sim::scenario
