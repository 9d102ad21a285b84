// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "guidance/TargetPositioning.hpp"

namespace fw {

constexpr size_t kMaxBoxesPerFrame = 8;  // = guidance::kMaxMeasurementsPerScan

// Detector output, whoever produced it (the int8 engine, the NCS2, or an external detector
// over UDP), per processed frame.
struct DetectionFrame {
    uint32_t sequence = 0;
    uint64_t rx_us = 0;       // when the boxes arrived (module clock)
    uint64_t capture_us = 0;  // when the image was taken (module clock); 0: the source cannot say
    guidance::ViewWindow view;  // the region the detector ran on (whole frame by default)
    size_t count = 0;
    guidance::BoxDetection boxes[kMaxBoxesPerFrame];
};

// The frames published since guidance last took them, oldest first. Guidance ticks at 20 Hz
// and a detector may publish at 30: each frame is a scan the tracker's M-of-N confirmation
// counts, so none is dropped unless guidance falls kDepth frames behind (the oldest goes,
// counted).
class DetectionBuffer {
public:
    static constexpr size_t kDepth = 4;

    void publish(const DetectionFrame& frame) noexcept {
        if (m_count == kDepth) {
            m_head = (m_head + 1u) % kDepth;
            --m_count;
            ++m_overwritten;
        }
        m_frames[(m_head + m_count) % kDepth] = frame;
        ++m_count;
        ++m_published;
        if (m_count > m_highWater) m_highWater = m_count;
    }
    // The oldest untaken frame, once: true when there was one.
    bool take(DetectionFrame& out) noexcept {
        if (m_count == 0) return false;
        out = m_frames[m_head];
        m_head = (m_head + 1u) % kDepth;
        --m_count;
        return true;
    }
    uint32_t published() const noexcept { return m_published; }
    uint32_t overwritten() const noexcept { return m_overwritten; }
    size_t highWater() const noexcept { return m_highWater; }  // most frames waiting at once

private:
    DetectionFrame m_frames[kDepth];
    size_t m_head = 0;
    size_t m_count = 0;
    size_t m_highWater = 0;
    uint32_t m_published = 0;
    uint32_t m_overwritten = 0;
};

}  // namespace fw
