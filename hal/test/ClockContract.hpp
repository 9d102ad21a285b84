// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/Clock.hpp"

namespace hal::test {

class ClockRig {
public:
    virtual Clock& clock() = 0;
    // A sleep length that is quick to run but long enough to be observable.
    virtual uint64_t shortSleepUs() const = 0;
    // The most a call that must "return at once" may let the clock move (0 for simulated time).
    virtual uint64_t promptUs() const = 0;

protected:
    ~ClockRig() = default;
};

void clockNeverGoesBackwards(ClockRig& rig);
void clockSleepReachesTheDeadline(ClockRig& rig);
void clockPastDeadlineReturnsAtOnce(ClockRig& rig);
void clockDeadlinesAreAbsolute(ClockRig& rig);

}  // namespace hal::test

#define KESTREL_CLOCK_CONTRACT(group)                                                       \
    TEST(group, NeverGoesBackwards) { hal::test::clockNeverGoesBackwards(rig); }            \
    TEST(group, SleepReachesTheDeadline) { hal::test::clockSleepReachesTheDeadline(rig); }  \
    TEST(group, PastDeadlineReturnsAtOnce) { hal::test::clockPastDeadlineReturnsAtOnce(rig); } \
    TEST(group, DeadlinesAreAbsolute) { hal::test::clockDeadlinesAreAbsolute(rig); }
