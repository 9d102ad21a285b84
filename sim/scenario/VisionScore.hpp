// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

#include "sim/scenario/FirmwareSide.hpp"
#include "sim/scenario/GroundTruth.hpp"
#include "sim/scenario/Metrics.hpp"

namespace sim::scenario {

// Scores the firmware's own detector against the truth of the very frame it ran on: a box
// matches an enemy when their IoU reaches kMatchIou. Frames are remembered by the camera
// sequence the frame ring gave them; a result names its frame by the sequence the detector
// recorded when it took it (Int8DetectTask::lastResultSequence), not by the camera's newest.
class VisionScore {
public:
    static constexpr float kMatchIou = 0.3f;

    explicit VisionScore(double max_range_m) : m_maxRange_m(max_range_m) {}
    void onCameraFrame(uint32_t sequence, const std::vector<TruthBox>& truth);
    struct Verdict {
        bool false_alarm = false;  // a box on nothing
        bool missed = false;       // a drone in the region it ran on, and no box on it
    };
    // best_iou (when given) gets each box's best IoU with a visible enemy of its frame, in the
    // boxes' order (-1 for every box when the frame is no longer remembered).
    Verdict onDetections(const OnboardDetections& d, std::vector<float>* best_iou = nullptr);
    const VisionStats& stats() const { return m_stats; }

private:
    double m_maxRange_m;
    std::deque<std::pair<uint32_t, std::vector<TruthBox>>> m_recent;
    VisionStats m_stats;
    double m_iouSum = 0;
};

float iou(const OnboardDetections::Box& a, const TruthBox& b);

}  // namespace sim::scenario
