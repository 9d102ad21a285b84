// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/Camera.hpp"
#include "hal/SerialPort.hpp"
#include "hal/fake/SteppedClock.hpp"

namespace no_heap {

// Serial port that drops out for `outage` reads every `period` reads: a lost autopilot link.
class FlakySerial final : public hal::SerialPort {
public:
    FlakySerial(hal::SerialPort& inner, uint32_t period, uint32_t outage) : m_inner(inner), m_period(period), m_outage(outage) {}
    common::Status read(common::ByteSpan dst, size_t& n) noexcept override {
        if (++m_calls % m_period < m_outage) {
            n = 0;
            return common::Status::kIoError;
        }
        return m_inner.read(dst, n);
    }
    common::Status write(common::ConstByteSpan src, size_t& n) noexcept override { return m_inner.write(src, n); }

private:
    hal::SerialPort& m_inner;
    uint32_t m_period;
    uint32_t m_outage;
    uint32_t m_calls = 0;
};

// Camera whose every `period`-th call stalls for `stall_us` (an overrun and a frame slip), and
// which disappears for a while once (a missing camera).
class StallingCamera final : public hal::Camera {
public:
    StallingCamera(hal::Camera& inner, hal::fake::SteppedClock& clock, uint32_t period, uint32_t stall_us)
        : m_inner(inner), m_clock(clock), m_period(period), m_stall_us(stall_us) {}
    common::Status latest(hal::FrameBuffer& dst) noexcept override {
        ++m_calls;
        if (m_calls % m_period == 0) m_clock.advanceUs(m_stall_us);
        if (m_calls > 1000 && m_calls < 1100) return common::Status::kNotOpen;
        return m_inner.latest(dst);
    }

private:
    hal::Camera& m_inner;
    hal::fake::SteppedClock& m_clock;
    uint32_t m_period;
    uint32_t m_stall_us;
    uint32_t m_calls = 0;
};

}  // namespace no_heap
