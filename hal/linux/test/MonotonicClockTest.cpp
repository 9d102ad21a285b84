// SPDX-License-Identifier: MIT
// Linux-only clock behaviour; the shared clock contract lives in hal/test.
#include <signal.h>
#include <sys/time.h>

#include <ctime>

#include "hal/linux/MonotonicClock.hpp"

#include "CppUTest/TestHarness.h"

namespace {
volatile sig_atomic_t g_alarms = 0;
void onAlarm(int) { g_alarms = g_alarms + 1; }
}  // namespace

TEST_GROUP(MonotonicClock) {
    hal::linux::MonotonicClock clock;
};

TEST(MonotonicClock, ReadsClockMonotonicInMicroseconds) {
    // GIVEN the kernel's CLOCK_MONOTONIC read just before and after
    timespec a{};
    timespec b{};
    clock_gettime(CLOCK_MONOTONIC, &a);
    const uint64_t now_us = clock.nowUs();
    clock_gettime(CLOCK_MONOTONIC, &b);
    // THEN nowUs() lies between them, in microseconds (not ns, not ms)
    const uint64_t a_us = static_cast<uint64_t>(a.tv_sec) * 1000000u + static_cast<uint64_t>(a.tv_nsec) / 1000u;
    const uint64_t b_us = static_cast<uint64_t>(b.tv_sec) * 1000000u + static_cast<uint64_t>(b.tv_nsec) / 1000u;
    CHECK(now_us >= a_us);
    CHECK(now_us <= b_us);
}

TEST(MonotonicClock, SignalsDuringTheSleepDoNotWakeItEarly) {
    // GIVEN a 1 ms interval timer whose handler does not restart system calls
    struct sigaction sa {};
    sa.sa_handler = onAlarm;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    struct sigaction old {};
    sigaction(SIGALRM, &sa, &old);
    g_alarms = 0;
    itimerval every_ms{{0, 1000}, {0, 1000}};
    setitimer(ITIMER_REAL, &every_ms, nullptr);
    // WHEN the clock sleeps 30 ms to an absolute deadline
    const uint64_t deadline_us = clock.nowUs() + 30000;
    clock.sleepUntilUs(deadline_us);
    const uint64_t woke_us = clock.nowUs();
    itimerval off{};
    setitimer(ITIMER_REAL, &off, nullptr);
    sigaction(SIGALRM, &old, nullptr);
    // THEN it woke no earlier than the deadline although signals arrived meanwhile
    CHECK(g_alarms > 0);
    CHECK(woke_us >= deadline_us);
    CHECK(clock.interruptedSleeps() > 0);
}
