// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/JitterHistogram.hpp"
#include "firmware/Runnable.hpp"
#include "firmware/TaskTable.hpp"
#include "firmware/config/ExecutiveCfg.hpp"
#include "hal/Clock.hpp"

namespace fw {

struct TaskStats {
    uint64_t runs = 0;
    uint64_t total_us = 0;
    uint32_t min_us = UINT32_MAX;
    uint32_t max_us = 0;
    uint32_t last_us = 0;
    uint64_t overruns = 0;  // runs longer than the row's budget
    JitterHistogram start_jitter;  // task start minus the frame's nominal start
    uint32_t meanUs() const noexcept {
        return runs == 0 ? 0 : static_cast<uint32_t>(total_us / runs);
    }
};

// Runs a task table on minor frames of period_us, sleeping to absolute deadlines. A frame that
// ends after the next deadline is a slip: it is counted, the frames it swallowed are counted as
// skipped, the schedule re-phases to the next deadline in the future (so rates stay true to wall
// time), and a throttled log line says so. Nothing is silently absorbed.
class Executive {
public:
    Executive(hal::Clock& clock, const TaskRow* rows, size_t count, Runnable* const* runnables,
              uint32_t period_us, uint32_t major_frame) noexcept;

    // Sets the first deadline to now. Call once before runFrame().
    void start() noexcept;
    // Sleeps until the next deadline, then runs every task due in that minor frame.
    void runFrame() noexcept;

    size_t taskCount() const noexcept { return m_count; }
    const TaskRow& row(size_t i) const noexcept { return m_rows[i]; }
    const TaskStats& stats(size_t i) const noexcept { return m_stats[i]; }
    uint64_t framesRun() const noexcept { return m_framesRun; }
    uint64_t frameSlips() const noexcept { return m_slips; }
    uint64_t framesSkipped() const noexcept { return m_skipped; }
    uint32_t periodUs() const noexcept { return m_period_us; }
    uint32_t majorFrameLength() const noexcept { return m_major; }
    uint64_t busyUs() const noexcept { return m_busy_us; }
    uint64_t elapsedUs() const noexcept;

private:
    void runTask(size_t i, const Tick& tick) noexcept;
    void endFrame(uint64_t end_us) noexcept;

    hal::Clock& m_clock;
    const TaskRow* m_rows;
    size_t m_count;
    Runnable* const* m_runnables;
    uint32_t m_period_us;
    uint32_t m_major;
    TaskStats m_stats[cfg::kMaxTasks];
    uint64_t m_start_us = 0;
    uint64_t m_deadline_us = 0;
    uint64_t m_frameIndex = 0;
    uint64_t m_framesRun = 0;
    uint64_t m_slips = 0;
    uint64_t m_skipped = 0;
    uint64_t m_busy_us = 0;
    uint64_t m_lastSlipLog_us = 0;
    uint64_t m_slipsSinceLog = 0;
    bool m_slipLogged = false;
};

}  // namespace fw
