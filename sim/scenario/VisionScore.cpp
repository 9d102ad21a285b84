// SPDX-License-Identifier: MIT
#include "sim/scenario/VisionScore.hpp"

#include <algorithm>

namespace sim::scenario {

float iou(const OnboardDetections::Box& a, const TruthBox& b) {
    const float ix = std::max(0.0f, std::min(a.x1_px, b.x1_px) - std::max(a.x0_px, b.x0_px));
    const float iy = std::max(0.0f, std::min(a.y1_px, b.y1_px) - std::max(a.y0_px, b.y0_px));
    const float inter = ix * iy;
    const float area_a = std::max(0.0f, a.x1_px - a.x0_px) * std::max(0.0f, a.y1_px - a.y0_px);
    const float area_b = std::max(0.0f, b.x1_px - b.x0_px) * std::max(0.0f, b.y1_px - b.y0_px);
    const float uni = area_a + area_b - inter;
    return uni > 0.0f ? inter / uni : 0.0f;
}

void VisionScore::onCameraFrame(uint32_t sequence, const std::vector<TruthBox>& truth) {
    m_recent.emplace_back(sequence, truth);
    if (m_recent.size() > 16) m_recent.pop_front();
}

VisionScore::Verdict VisionScore::onDetections(const OnboardDetections& d, std::vector<float>* best_iou) {
    if (best_iou != nullptr) best_iou->assign(d.boxes.size(), -1.0f);
    const auto it = std::find_if(m_recent.begin(), m_recent.end(),
                                 [&](const auto& r) { return r.first == d.frame_sequence; });
    if (it == m_recent.end()) {
        ++m_stats.unmatched_frames;  // the detector ran on a frame we no longer remember
        return {};
    }
    ++m_stats.frames;
    bool any_truth = false, frame_matched = false;
    // Only enemies inside the region the detector ran on (a window shows part of the frame).
    const auto& v = d.view;
    for (const TruthBox& t : it->second) {
        const float cx = 0.5f * (t.x0_px + t.x1_px), cy = 0.5f * (t.y0_px + t.y1_px);
        const bool in_view = cx >= v.x0_px && cx <= v.x1_px && cy >= v.y0_px && cy <= v.y1_px;
        if (t.visible && t.range_m <= m_maxRange_m && in_view) any_truth = true;
    }
    bool any_false = false;
    for (size_t k = 0; k < d.boxes.size(); ++k) {
        const OnboardDetections::Box& b = d.boxes[k];
        ++m_stats.boxes;
        float best = 0.0f;
        for (const TruthBox& t : it->second) {
            if (t.visible) best = std::max(best, iou(b, t));
        }
        if (best_iou != nullptr) (*best_iou)[k] = best;
        if (best >= kMatchIou) {
            ++m_stats.boxes_matched;
            m_iouSum += best;
            frame_matched = true;
        } else {
            any_false = true;
        }
    }
    if (any_truth) ++m_stats.frames_with_truth;
    if (any_truth && frame_matched) ++m_stats.frames_matched;
    // A box on an enemy beyond the scored range is no false alarm; one on nothing is.
    if (any_false) ++m_stats.frames_false_alarm;
    m_stats.mean_matched_iou = m_stats.boxes_matched > 0 ? m_iouSum / m_stats.boxes_matched : -1.0;
    Verdict verdict;
    verdict.false_alarm = any_false;
    verdict.missed = any_truth && !frame_matched;
    return verdict;
}

}  // namespace sim::scenario
