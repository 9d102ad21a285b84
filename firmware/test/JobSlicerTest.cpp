// SPDX-License-Identifier: MIT
#include "firmware/JobSlicer.hpp"

#include "CppUTest/TestHarness.h"
#include "firmware/Executive.hpp"
#include "hal/fake/SteppedClock.hpp"

namespace {

// A job of `units` steps whose costs cycle through a small list (uneven layers).
class UnevenJob final : public fw::ResumableJob {
public:
    UnevenJob(hal::fake::SteppedClock& clock) : m_clock(clock) {}
    void begin(uint32_t units) { m_left = units; ++m_started; }
    bool busy() const noexcept override { return m_left > 0; }
    void stepUnit() noexcept override {
        static constexpr uint32_t kCosts_us[] = {300, 1200, 150, 900, 2000, 50};
        m_clock.advanceUs(kCosts_us[m_done % 6]);
        ++m_done;
        --m_left;
    }
    uint32_t m_left = 0;
    uint32_t m_done = 0;
    uint32_t m_started = 0;

private:
    hal::fake::SteppedClock& m_clock;
};

}  // namespace

TEST_GROUP(JobSlicer) {
    hal::fake::SteppedClock clock{0};
};

TEST(JobSlicer, ProgressesAcrossFramesWithoutWaiting) {
    // GIVEN a 60-unit job (about 46 ms of work) given a 2 ms slice every 10 ms frame
    UnevenJob job(clock);
    fw::JobSlicer slicer(clock, job, 2000);
    static constexpr fw::TaskRow kRows[] = {{"infer", 0, 1, 0, 4000}};
    fw::Runnable* runnables[] = {&slicer};
    fw::Executive exec(clock, kRows, 1, runnables, 10000, 1);
    job.begin(60);
    exec.start();
    // WHEN frames run until the job is done
    int frames = 0;
    while (job.busy() && frames < 1000) {
        exec.runFrame();
        ++frames;
    }
    // THEN it finished, in many slices, with no frame slip, each slice at most one unit over
    LONGS_EQUAL(60, job.m_done);
    CHECK(frames > 10);
    LONGS_EQUAL(0, exec.frameSlips());
    CHECK(slicer.maxOvershootUs() <= slicer.maxUnitUs());
    CHECK(exec.stats(0).max_us <= 2000 + slicer.maxUnitUs());
    LONGS_EQUAL(60, slicer.units());
}

TEST(JobSlicer, IdleJobCostsNothing) {
    UnevenJob job(clock);
    fw::JobSlicer slicer(clock, job, 2000);
    fw::Tick tick{0, 0, 0};
    slicer.run(tick);
    LONGS_EQUAL(0, slicer.slices());
    LONGS_EQUAL(0, clock.nowUs());
}

TEST(JobSlicer, AUnitLongerThanTheSliceStillRunsOncePerSlice) {
    // GIVEN a 100 us slice and units of 300 us or more: every slice runs exactly one unit
    UnevenJob job(clock);
    fw::JobSlicer slicer(clock, job, 100);
    job.begin(3);
    fw::Tick tick{0, 0, 0};
    slicer.run(tick);
    LONGS_EQUAL(1, job.m_done);
    slicer.run(tick);
    LONGS_EQUAL(2, job.m_done);
    LONGS_EQUAL(1100, slicer.maxOvershootUs());
}
