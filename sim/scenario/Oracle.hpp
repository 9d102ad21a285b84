// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "firmware/detect/Detections.hpp"
#include "sim/scenario/GroundTruth.hpp"
#include "sim/scenario/Scenario.hpp"

namespace sim::scenario {

// A detector made from ground truth, with the faults a real one has: box jitter, misses, false
// positives and latency. Guidance can be tested without the vision pipeline.
class OracleDetector {
public:
    OracleDetector(const OracleSpec& spec, uint32_t seed, int width_px, int height_px);
    // One camera frame: what the detector would report, released latency_ms later.
    void onFrame(uint64_t t_us, uint32_t sequence, const std::vector<TruthBox>& truth);
    // The next frame whose release time has come.
    bool release(uint64_t now_us, fw::DetectionFrame& out);

    uint32_t truePositives() const { return m_tp; }
    uint32_t misses() const { return m_misses; }
    uint32_t falsePositives() const { return m_fp; }
    uint32_t reportable() const { return m_reportable; }

private:
    struct Pending {
        uint64_t release_us;
        fw::DetectionFrame frame;
    };
    OracleSpec m_spec;
    std::mt19937 m_rng;
    int m_w, m_h;
    std::deque<Pending> m_queue;
    uint32_t m_tp = 0, m_misses = 0, m_fp = 0, m_reportable = 0;
};

}  // namespace sim::scenario
