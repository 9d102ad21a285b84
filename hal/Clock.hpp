// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace hal {

// Monotonic time in microseconds. sleepUntil() takes an absolute deadline so a periodic loop
// cannot drift by accumulating relative sleeps.
class Clock {
public:
    virtual uint64_t nowUs() noexcept = 0;
    virtual void sleepUntilUs(uint64_t deadline_us) noexcept = 0;

protected:
    ~Clock() = default;
};

}  // namespace hal
