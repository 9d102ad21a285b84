// SPDX-License-Identifier: MIT
#include "firmware/Executive.hpp"

#include "CppUTest/TestHarness.h"
#include "hal/fake/SteppedClock.hpp"

namespace {

// A task that costs a fixed time on the stepped clock and remembers when it ran.
class CostTask final : public fw::Runnable {
public:
    CostTask(hal::fake::SteppedClock& clock, uint32_t cost_us) : m_cost_us(cost_us), m_clock(clock) {}
    void run(const fw::Tick& tick) noexcept override {
        if (m_runs < 64) m_frames[m_runs] = tick.frame_index;
        ++m_runs;
        m_lastStart_us = m_clock.nowUs();
        m_clock.advanceUs(m_cost_us);
    }
    uint32_t m_runs = 0;
    uint64_t m_frames[64]{};
    uint64_t m_lastStart_us = 0;
    uint32_t m_cost_us;

private:
    hal::fake::SteppedClock& m_clock;
};

constexpr uint32_t kPeriod = 10000;

}  // namespace

TEST_GROUP(Executive) {
    hal::fake::SteppedClock clock{1000};
};

TEST(Executive, RatesAndOffsetsFollowTheTable) {
    // GIVEN a table with divisors 1, 2 (offset 1) and 5 (offset 3)
    static constexpr fw::TaskRow kRows[] = {
        {"every", 0, 1, 0, 100}, {"half", 1, 2, 1, 100}, {"fifth", 2, 5, 3, 100}};
    static_assert(fw::majorFrame(kRows) == 10, "lcm of 1, 2, 5");
    CostTask a(clock, 10), b(clock, 10), c(clock, 10);
    fw::Runnable* runnables[] = {&a, &b, &c};
    fw::Executive exec(clock, kRows, 3, runnables, kPeriod, fw::majorFrame(kRows));
    // WHEN 20 frames run
    exec.start();
    for (int i = 0; i < 20; ++i) exec.runFrame();
    // THEN each task ran exactly in the frames its divisor and offset select
    LONGS_EQUAL(20, a.m_runs);
    LONGS_EQUAL(10, b.m_runs);
    for (uint32_t i = 0; i < b.m_runs; ++i) LONGS_EQUAL(2 * i + 1, b.m_frames[i]);
    LONGS_EQUAL(4, c.m_runs);
    LONGS_EQUAL(3, c.m_frames[0]);
    LONGS_EQUAL(8, c.m_frames[1]);
    LONGS_EQUAL(13, c.m_frames[2]);
    LONGS_EQUAL(18, c.m_frames[3]);
    LONGS_EQUAL(0, exec.frameSlips());
    // AND frames start on absolute deadlines: 20 frames after a start at 1000 us
    LONGS_EQUAL(1000 + 19 * kPeriod, a.m_lastStart_us);
}

TEST(Executive, OverrunIsCountedPerTask) {
    static constexpr fw::TaskRow kRows[] = {{"slow", 0, 1, 0, 500}, {"fast", 1, 1, 0, 500}};
    CostTask slow(clock, 501), fast(clock, 499);
    fw::Runnable* runnables[] = {&slow, &fast};
    fw::Executive exec(clock, kRows, 2, runnables, kPeriod, 1);
    exec.start();
    for (int i = 0; i < 7; ++i) exec.runFrame();
    LONGS_EQUAL(7, exec.stats(0).overruns);
    LONGS_EQUAL(0, exec.stats(1).overruns);
    LONGS_EQUAL(501, exec.stats(0).max_us);
    LONGS_EQUAL(501, exec.stats(0).min_us);
    LONGS_EQUAL(499, exec.stats(1).meanUs());
}

TEST(Executive, FrameSlipIsCountedAndSkippedFramesKeepWallClockRate) {
    // GIVEN a task that usually costs 1 ms but once costs 2.5 frames
    static constexpr fw::TaskRow kRows[] = {{"task", 0, 1, 0, 8000}};
    CostTask t(clock, 1000);
    fw::Runnable* runnables[] = {&t};
    fw::Executive exec(clock, kRows, 1, runnables, kPeriod, 1);
    exec.start();
    exec.runFrame();
    exec.runFrame();
    t.m_cost_us = 25000;
    exec.runFrame();  // frame 2 starts at +20 ms and ends at +45 ms
    t.m_cost_us = 1000;
    exec.runFrame();
    // THEN one slip, frames 3 and 4 skipped, and the next run starts on the grid at +50 ms
    LONGS_EQUAL(1, exec.frameSlips());
    LONGS_EQUAL(2, exec.framesSkipped());
    LONGS_EQUAL(4, exec.framesRun());
    LONGS_EQUAL(5, t.m_frames[3]);
    LONGS_EQUAL(1000 + 5 * kPeriod, t.m_lastStart_us);
}

TEST(Executive, FrameEndingExactlyOnNextDeadlineIsNotASlip) {
    static constexpr fw::TaskRow kRows[] = {{"task", 0, 1, 0, 10000}};
    CostTask t(clock, kPeriod);
    fw::Runnable* runnables[] = {&t};
    fw::Executive exec(clock, kRows, 1, runnables, kPeriod, 1);
    exec.start();
    for (int i = 0; i < 5; ++i) exec.runFrame();
    LONGS_EQUAL(0, exec.frameSlips());
    LONGS_EQUAL(5, t.m_runs);
}

TEST(Executive, StartJitterReflectsTheTasksAheadInTheFrame) {
    // GIVEN three tasks costing 100, 300 and 50 us in table order
    static constexpr fw::TaskRow kRows[] = {
        {"a", 0, 1, 0, 1000}, {"b", 1, 1, 0, 1000}, {"c", 2, 2, 0, 1000}};
    CostTask a(clock, 100), b(clock, 300), c(clock, 50);
    fw::Runnable* runnables[] = {&a, &b, &c};
    fw::Executive exec(clock, kRows, 3, runnables, kPeriod, 2);
    exec.start();
    for (int i = 0; i < 100; ++i) exec.runFrame();
    // THEN a starts on time, b 100 us late and c 400 us late, every time
    LONGS_EQUAL(0, exec.stats(0).start_jitter.maxUs());
    LONGS_EQUAL(100, exec.stats(1).start_jitter.maxUs());
    LONGS_EQUAL(400, exec.stats(2).start_jitter.maxUs());
    LONGS_EQUAL(100, exec.stats(1).start_jitter.total());
    LONGS_EQUAL(50, exec.stats(2).start_jitter.total());
    // AND the percentiles never understate and stay within one bin
    const uint64_t p99 = exec.stats(1).start_jitter.percentileUs(99);
    CHECK(p99 >= 100 && p99 < 100 + fw::JitterHistogram::kBinUs);
}

TEST(Executive, BindsRunnablesBySlotNotByRowOrder) {
    static constexpr fw::TaskRow kRows[] = {{"second", 1, 1, 0, 100}, {"first", 0, 2, 0, 100}};
    static_assert(fw::slotsValid(kRows), "two distinct slots");
    CostTask zero(clock, 1), one(clock, 1);
    fw::Runnable* runnables[] = {&zero, &one};
    fw::Executive exec(clock, kRows, 2, runnables, kPeriod, 2);
    exec.start();
    for (int i = 0; i < 4; ++i) exec.runFrame();
    LONGS_EQUAL(4, one.m_runs);
    LONGS_EQUAL(2, zero.m_runs);
}

TEST_GROUP(TaskTableChecks){};

TEST(TaskTableChecks, CompileTimeChecksRejectBadTables) {
    static constexpr fw::TaskRow kBadOffset[] = {{"x", 0, 4, 4, 100}};
    static constexpr fw::TaskRow kZeroDivisor[] = {{"x", 0, 0, 0, 100}};
    static constexpr fw::TaskRow kDupSlot[] = {{"x", 0, 1, 0, 1}, {"y", 0, 1, 0, 1}};
    // Two tasks of 4 ms on divisor 2 with the same offset collide in one 10 ms frame: 8 ms fits
    // 80 % exactly; moving one to the other offset spreads them.
    static constexpr fw::TaskRow kTight[] = {{"x", 0, 2, 0, 4000}, {"y", 1, 2, 0, 4001}};
    static constexpr fw::TaskRow kSpread[] = {{"x", 0, 2, 0, 4000}, {"y", 1, 2, 1, 4001}};
    static_assert(!fw::offsetsValid(kBadOffset), "offset must be below divisor");
    static_assert(!fw::offsetsValid(kZeroDivisor), "divisor must be positive");
    static_assert(!fw::slotsValid(kDupSlot), "slots must be distinct");
    static_assert(!fw::budgetsFit(kTight, 10000, 80), "8001 us > 80 % of 10 ms");
    static_assert(fw::budgetsFit(kSpread, 10000, 80), "4001 us per frame fits");
    LONGS_EQUAL(8001, fw::worstFrameBudgetUs(kTight));
    LONGS_EQUAL(4001, fw::worstFrameBudgetUs(kSpread));
}
