// SPDX-License-Identifier: MIT
#include "hal/test/ClockContract.hpp"

#include "CppUTest/TestHarness.h"

namespace hal::test {

void clockNeverGoesBackwards(ClockRig& rig) {
    // GIVEN many reads, some around sleeps THEN no read is earlier than the one before
    Clock& c = rig.clock();
    uint64_t last = c.nowUs();
    for (int i = 0; i < 2000; ++i) {
        if (i % 500 == 0) c.sleepUntilUs(last + rig.shortSleepUs() / 4);
        const uint64_t now = c.nowUs();
        CHECK(now >= last);
        last = now;
    }
}

void clockSleepReachesTheDeadline(ClockRig& rig) {
    // GIVEN a deadline a short sleep ahead WHEN sleeping until it THEN the clock has reached it
    Clock& c = rig.clock();
    for (int i = 0; i < 3; ++i) {
        const uint64_t deadline_us = c.nowUs() + rig.shortSleepUs();
        c.sleepUntilUs(deadline_us);
        CHECK(c.nowUs() >= deadline_us);
    }
}

void clockPastDeadlineReturnsAtOnce(ClockRig& rig) {
    // GIVEN deadlines already passed (just now, and the epoch) WHEN sleeping until them
    Clock& c = rig.clock();
    c.sleepUntilUs(c.nowUs() + rig.shortSleepUs());  // so that "now - 1" is a real time
    const uint64_t t0 = c.nowUs();
    c.sleepUntilUs(t0 - 1);
    c.sleepUntilUs(0);
    // THEN the calls come straight back: no sleep of "deadline" microseconds, no stepping
    CHECK(c.nowUs() - t0 <= rig.promptUs());
}

void clockDeadlinesAreAbsolute(ClockRig& rig) {
    // GIVEN one sleep to a deadline WHEN sleeping to the same deadline again THEN it returns at
    // once: a relative implementation would sleep a second time and drift a periodic loop
    Clock& c = rig.clock();
    const uint64_t deadline_us = c.nowUs() + rig.shortSleepUs();
    c.sleepUntilUs(deadline_us);
    const uint64_t t1 = c.nowUs();
    c.sleepUntilUs(deadline_us);
    CHECK(c.nowUs() - t1 <= rig.promptUs());
}

}  // namespace hal::test
