// SPDX-License-Identifier: MIT
#include "sim/scenario/Oracle.hpp"

#include <algorithm>

namespace sim::scenario {

OracleDetector::OracleDetector(const OracleSpec& spec, uint32_t seed, int width_px, int height_px)
    : m_spec(spec), m_rng(seed ^ 0x0DEC0DEu), m_w(width_px), m_h(height_px) {}

void OracleDetector::onFrame(uint64_t t_us, uint32_t sequence, const std::vector<TruthBox>& truth) {
    std::normal_distribution<float> jitter(0.0f, static_cast<float>(m_spec.box_jitter_px));
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::normal_distribution<float> score_noise(0.0f, 0.04f);
    fw::DetectionFrame f;
    f.sequence = sequence;
    const float w = static_cast<float>(m_w), h = static_cast<float>(m_h);
    for (const TruthBox& t : truth) {
        if (!t.visible || t.range_m > m_spec.max_range_m) continue;
        ++m_reportable;
        if (u01(m_rng) < m_spec.miss_rate) {
            ++m_misses;
            continue;
        }
        if (f.count >= fw::kMaxBoxesPerFrame) break;
        float x0 = t.x0_px + jitter(m_rng), y0 = t.y0_px + jitter(m_rng);
        float x1 = t.x1_px + jitter(m_rng), y1 = t.y1_px + jitter(m_rng);
        x0 = std::clamp(x0, 0.0f, w);
        x1 = std::clamp(x1, 0.0f, w);
        y0 = std::clamp(y0, 0.0f, h);
        y1 = std::clamp(y1, 0.0f, h);
        if (x1 - x0 < 1.0f) x1 = std::min(w, x0 + 1.0f), x0 = x1 - 1.0f;
        if (y1 - y0 < 1.0f) y1 = std::min(h, y0 + 1.0f), y0 = y1 - 1.0f;
        const float score = std::clamp(static_cast<float>(m_spec.score) + score_noise(m_rng), 0.05f, 0.999f);
        f.boxes[f.count++] = {static_cast<uint8_t>(t.size_class), score, x0 / w, y0 / h, x1 / w, y1 / h};
        ++m_tp;
    }
    if (m_spec.false_positives_per_frame > 0.0 && u01(m_rng) < m_spec.false_positives_per_frame &&
        f.count < fw::kMaxBoxesPerFrame) {
        std::uniform_real_distribution<float> pos(0.05f, 0.9f);
        const float x = pos(m_rng), y = pos(m_rng), s = 0.01f + 0.03f * static_cast<float>(u01(m_rng));
        f.boxes[f.count++] = {1, 0.75f, x, y, x + s, y + s};
        ++m_fp;
    }
    m_queue.push_back({t_us + static_cast<uint64_t>(m_spec.latency_ms * 1000.0), f});
}

bool OracleDetector::release(uint64_t now_us, fw::DetectionFrame& out) {
    if (m_queue.empty() || m_queue.front().release_us > now_us) return false;
    out = m_queue.front().frame;
    m_queue.pop_front();
    return true;
}

}  // namespace sim::scenario
