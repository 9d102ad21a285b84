// SPDX-License-Identifier: MIT
#include "hal/linux/MonotonicClock.hpp"

#include <cerrno>
#include <ctime>

namespace hal::linux {

namespace {
constexpr uint64_t kUsPerS = 1000000u;
constexpr uint64_t kNsPerUs = 1000u;
}  // namespace

uint64_t MonotonicClock::nowUs() noexcept {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<uint64_t>(ts.tv_sec) * kUsPerS + static_cast<uint64_t>(ts.tv_nsec) / kNsPerUs;
}

void MonotonicClock::sleepUntilUs(uint64_t deadline_us) noexcept {
    timespec deadline{};
    deadline.tv_sec = static_cast<time_t>(deadline_us / kUsPerS);
    deadline.tv_nsec = static_cast<long>((deadline_us % kUsPerS) * kNsPerUs);
    // clock_nanosleep returns the error instead of setting errno. A deadline in the past returns
    // 0 at once. Only EINTR is worth retrying; EINVAL cannot happen with a normalised timespec.
    // The loop ends: each retry either reaches the deadline or is cut by another signal.
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
        ++m_interrupted;
    }
}

}  // namespace hal::linux
