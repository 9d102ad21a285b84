// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/Clock.hpp"

namespace hal::linux {

// CLOCK_MONOTONIC in microseconds. sleepUntilUs() sleeps to an absolute deadline with
// clock_nanosleep(TIMER_ABSTIME), so a periodic loop does not drift, and re-sleeps to the same
// deadline when a signal interrupts it (EINTR), so the caller never wakes early.
class MonotonicClock final : public Clock {
public:
    uint64_t nowUs() noexcept override;
    void sleepUntilUs(uint64_t deadline_us) noexcept override;

    // How many times a signal cut a sleep short and the clock went back to sleep.
    uint32_t interruptedSleeps() const noexcept { return m_interrupted; }

private:
    uint32_t m_interrupted = 0;
};

}  // namespace hal::linux
