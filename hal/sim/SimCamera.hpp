// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Span.hpp"
#include "common/Status.hpp"
#include "hal/Camera.hpp"
#include "hal/Clock.hpp"
#include "hal/sim/FrameRing.hpp"

namespace hal::sim {

// Where a simulator's frame ring lives: a buffer in this process, or a file another process
// maps (RingFile.hpp). map() hands out the ring's bytes or kNotOpen when there is none yet.
class RingSource {
public:
    [[nodiscard]] virtual common::Status map(const uint8_t*& ring, size_t& bytes) noexcept = 0;
    virtual void unmap() noexcept = 0;

protected:
    ~RingSource() = default;
};

// A ring in memory the caller owns (lockstep: the simulator writes it, the App's camera reads it).
class MemoryRingSource final : public RingSource {
public:
    explicit MemoryRingSource(common::ConstByteSpan ring) noexcept : m_ring(ring) {}
    common::Status map(const uint8_t*& ring, size_t& bytes) noexcept override {
        ring = m_ring.data();
        bytes = m_ring.size();
        return ring != nullptr ? common::Status::kOk : common::Status::kNotOpen;
    }
    void unmap() noexcept override {}

private:
    common::ConstByteSpan m_ring;
};

// The simulator's rendered camera as a hal::Camera: the newest frame of a FrameRing, in
// process or from kestrel-sim over a shared file. A publisher that is not there yet is
// kNotOpen (looked for again every retry_us); one that stops publishing for stale_us is
// kIoError on every call until frames come again (and the ring is re-opened every retry_us,
// so a restarted publisher is found); one that closes its ring is kNotOpen. Never blocks.
class SimCamera final : public Camera {
public:
    SimCamera(Clock& clock, RingSource& source, uint32_t stale_us = 1000000, uint32_t retry_us = 250000) noexcept
        : m_clock(clock), m_source(source), m_staleUs(stale_us), m_retryUs(retry_us) {}

    common::Status latest(FrameBuffer& dst) noexcept override;

    uint32_t frames() const noexcept { return m_frames; }
    uint32_t missing() const noexcept { return m_missing; }        // looks that found no publisher
    uint32_t staleOutages() const noexcept { return m_staleOutages; }
    uint32_t raced() const noexcept { return m_raced; }            // copies dropped as torn
    uint32_t badRings() const noexcept { return m_badRings; }
    uint32_t closedSeen() const noexcept { return m_closedSeen; }
    bool stale() const noexcept { return m_stale; }
    uint32_t lastSequence() const noexcept { return m_reader.lastSequence(); }  // of the last frame handed out

private:
    common::Status attach(uint64_t now_us) noexcept;
    void detach() noexcept;

    Clock& m_clock;
    RingSource& m_source;
    uint32_t m_staleUs;
    uint32_t m_retryUs;
    FrameRingReader m_reader;
    uint64_t m_lastFrameUs = 0;
    uint64_t m_nextAttachUs = 0;
    bool m_stale = false;
    uint32_t m_frames = 0;
    uint32_t m_missing = 0;
    uint32_t m_staleOutages = 0;
    uint32_t m_raced = 0;
    uint32_t m_badRings = 0;
    uint32_t m_closedSeen = 0;
};

}  // namespace hal::sim
