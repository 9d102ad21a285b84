// SPDX-License-Identifier: MIT
// The Clock contract run against simulated and real time.
#include "hal/fake/SteppedClock.hpp"
#include "hal/linux/MonotonicClock.hpp"
#include "hal/test/ClockContract.hpp"

#include "CppUTest/TestHarness.h"

namespace {

class SteppedRig final : public hal::test::ClockRig {
public:
    hal::Clock& clock() override { return m_clock; }
    uint64_t shortSleepUs() const override { return 10000; }
    uint64_t promptUs() const override { return 0; }

private:
    hal::fake::SteppedClock m_clock{123456};
};

// Real sleeps of 2 ms; "at once" allows a scheduler hiccup of a whole second on a loaded
// machine, which still fails an implementation that sleeps `deadline` microseconds (hours).
class MonotonicRig final : public hal::test::ClockRig {
public:
    hal::Clock& clock() override { return m_clock; }
    uint64_t shortSleepUs() const override { return 2000; }
    uint64_t promptUs() const override { return 1000000; }

private:
    hal::linux::MonotonicClock m_clock;
};

}  // namespace

TEST_GROUP(ClockContract_Stepped) {
    SteppedRig rig;
};
KESTREL_CLOCK_CONTRACT(ClockContract_Stepped)

TEST_GROUP(ClockContract_Monotonic) {
    MonotonicRig rig;
};
KESTREL_CLOCK_CONTRACT(ClockContract_Monotonic)
