// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/Clock.hpp"

namespace hal::fake {

// Simulated time for tests and lockstep SITL: time moves only when someone advances it or
// sleeps to a later deadline, so runs are deterministic and faster than real time.
class SteppedClock final : public Clock {
public:
    explicit SteppedClock(uint64_t start_us = 0) noexcept : m_now_us(start_us) {}
    uint64_t nowUs() noexcept override { return m_now_us; }
    void sleepUntilUs(uint64_t deadline_us) noexcept override {
        if (deadline_us > m_now_us) m_now_us = deadline_us;
        ++m_sleeps;
    }
    void advanceUs(uint64_t dt_us) noexcept { m_now_us += dt_us; }
    uint32_t sleeps() const noexcept { return m_sleeps; }

private:
    uint64_t m_now_us;
    uint32_t m_sleeps = 0;
};

}  // namespace hal::fake
