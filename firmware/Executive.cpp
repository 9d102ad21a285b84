// SPDX-License-Identifier: MIT
#include "firmware/Executive.hpp"

#include "firmware/Log.hpp"

namespace fw {

Executive::Executive(hal::Clock& clock, const TaskRow* rows, size_t count,
                     Runnable* const* runnables, uint32_t period_us, uint32_t major_frame) noexcept
    : m_clock(clock),
      m_rows(rows),
      m_count(count <= cfg::kMaxTasks ? count : cfg::kMaxTasks),
      m_runnables(runnables),
      m_period_us(period_us),
      m_major(major_frame == 0 ? 1 : major_frame) {}

void Executive::start() noexcept {
    m_start_us = m_clock.nowUs();
    m_deadline_us = m_start_us;
}

uint64_t Executive::elapsedUs() const noexcept {
    return m_deadline_us > m_start_us ? m_deadline_us - m_start_us : 0;
}

void Executive::runFrame() noexcept {
    m_clock.sleepUntilUs(m_deadline_us);
    const Tick tick{m_frameIndex, static_cast<uint32_t>(m_frameIndex % m_major), m_deadline_us};
    const uint64_t frame_begin_us = m_clock.nowUs();
    for (size_t i = 0; i < m_count; ++i) {
        const TaskRow& r = m_rows[i];
        if (tick.minor % r.divisor == r.offset) runTask(i, tick);
    }
    const uint64_t end_us = m_clock.nowUs();
    m_busy_us += end_us - frame_begin_us;
    ++m_framesRun;
    endFrame(end_us);
}

void Executive::runTask(size_t i, const Tick& tick) noexcept {
    TaskStats& s = m_stats[i];
    const uint64_t t0 = m_clock.nowUs();
    s.start_jitter.record(t0 > tick.frame_start_us ? t0 - tick.frame_start_us : 0);
    m_runnables[m_rows[i].slot]->run(tick);
    const uint64_t t1 = m_clock.nowUs();
    const uint64_t dt64 = t1 - t0;
    const uint32_t dt = dt64 > UINT32_MAX ? UINT32_MAX : static_cast<uint32_t>(dt64);
    ++s.runs;
    s.total_us += dt;
    s.last_us = dt;
    if (dt < s.min_us) s.min_us = dt;
    if (dt > s.max_us) s.max_us = dt;
    if (dt > m_rows[i].budget_us) ++s.overruns;
}

void Executive::endFrame(uint64_t end_us) noexcept {
    m_deadline_us += m_period_us;
    ++m_frameIndex;
    if (end_us <= m_deadline_us) return;

    // Slip: the next frame's deadline has already passed. Skip to the first deadline still
    // ahead so that every task keeps its wall-clock rate, and account for what was lost.
    const uint64_t late_us = end_us - m_deadline_us;
    const uint64_t lost = (late_us - 1) / m_period_us + 1;  // late_us >= 1 here
    m_deadline_us += lost * m_period_us;
    m_frameIndex += lost;
    m_skipped += lost;
    ++m_slips;
    ++m_slipsSinceLog;
    if (!m_slipLogged || end_us - m_lastSlipLog_us >= cfg::kSlipLogIntervalUs) {
        logLine(Severity::kWarning, "executive: frame slip (%llu frames skipped, %llu slips since last report)",
                static_cast<unsigned long long>(lost), static_cast<unsigned long long>(m_slipsSinceLog));
        m_slipLogged = true;
        m_lastSlipLog_us = end_us;
        m_slipsSinceLog = 0;
    }
}

}  // namespace fw
