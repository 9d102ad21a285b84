// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "guidance/TargetPositioning.hpp"

namespace fw {

constexpr size_t kMaxBoxesPerFrame = 8;  // = guidance::kMaxMeasurementsPerScan

// The newest frame's detector output, whoever produced it (the int8 engine, the NCS2, or an
// external detector over UDP). Latest-value: a newer frame replaces an unread one (counted).
struct DetectionFrame {
    uint32_t sequence = 0;
    uint64_t rx_us = 0;       // when the boxes arrived (module clock)
    uint64_t capture_us = 0;  // when the image was taken (module clock); 0: the source cannot say
    size_t count = 0;
    guidance::BoxDetection boxes[kMaxBoxesPerFrame];
};

class DetectionBuffer {
public:
    void publish(const DetectionFrame& frame) noexcept {
        if (m_fresh) ++m_overwritten;
        m_frame = frame;
        m_fresh = true;
        ++m_published;
    }
    // The frame, once: true when there was a new one.
    bool take(DetectionFrame& out) noexcept {
        if (!m_fresh) return false;
        out = m_frame;
        m_fresh = false;
        return true;
    }
    uint32_t published() const noexcept { return m_published; }
    uint32_t overwritten() const noexcept { return m_overwritten; }

private:
    DetectionFrame m_frame;
    bool m_fresh = false;
    uint32_t m_published = 0;
    uint32_t m_overwritten = 0;
};

}  // namespace fw
