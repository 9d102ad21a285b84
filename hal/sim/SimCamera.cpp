// SPDX-License-Identifier: MIT
#include "hal/sim/SimCamera.hpp"

namespace hal::sim {

using common::Status;
using Result = FrameRingReader::Result;

Status SimCamera::attach(uint64_t now_us) noexcept {
    if (now_us < m_nextAttachUs) return m_stale ? Status::kIoError : Status::kNotOpen;
    m_nextAttachUs = now_us + m_retryUs;
    const uint8_t* ring = nullptr;
    size_t bytes = 0;
    if (m_source.map(ring, bytes) != Status::kOk) {
        ++m_missing;
        return Status::kNotOpen;
    }
    if (m_reader.attach(ring, bytes) != Result::kFrame) {
        ++m_badRings;
        m_source.unmap();
        return Status::kIoError;
    }
    if (!m_stale) m_lastFrameUs = now_us;  // a publisher just found gets the whole window to speak
    return Status::kOk;
}

void SimCamera::detach() noexcept {
    m_reader.detach();
    m_source.unmap();
}

Status SimCamera::latest(FrameBuffer& dst) noexcept {
    const uint64_t now_us = m_clock.nowUs();
    if (!m_reader.attached()) {
        const Status s = attach(now_us);
        if (s != Status::kOk) return s;
    }
    switch (m_reader.readNewest(dst)) {
        case Result::kFrame:
            m_lastFrameUs = now_us;
            m_stale = false;
            ++m_frames;
            return Status::kOk;
        case Result::kRaced:
            ++m_raced;
            [[fallthrough]];
        case Result::kNoNewFrame:
            if (now_us - m_lastFrameUs < m_staleUs) return Status::kWouldBlock;
            if (!m_stale) ++m_staleOutages;
            m_stale = true;
            // A restarted publisher writes a new ring: let go of this one now and then to find it.
            if (now_us >= m_nextAttachUs) detach();
            return Status::kIoError;
        case Result::kClosed:
            ++m_closedSeen;
            detach();
            return Status::kNotOpen;
        case Result::kTooSmall:
            return Status::kInvalid;
        case Result::kBadRing:
            break;
    }
    ++m_badRings;
    detach();
    return Status::kIoError;
}

}  // namespace hal::sim
