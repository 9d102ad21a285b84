// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "firmware/Runnable.hpp"
#include "hal/Clock.hpp"

namespace fw {

// Long work (an inference) cut into bounded units — a layer, or a row tile of a large layer.
// begin() is called by whoever has new input; the slicer then advances the job one unit at a
// time. The executive never waits on it: each frame gets a slice and the job resumes next frame.
class ResumableJob {
public:
    virtual bool busy() const noexcept = 0;
    // Advances by exactly one unit; only called while busy().
    virtual void stepUnit() noexcept = 0;

protected:
    ~ResumableJob() = default;
};

// The runnable that gives a ResumableJob its slice. It starts a unit only while the slice has
// time left, so a slice can overrun its budget by at most one unit; the worst overshoot and the
// longest unit are kept so the claim can be checked.
class JobSlicer final : public Runnable {
public:
    JobSlicer(hal::Clock& clock, ResumableJob& job, uint32_t slice_us) noexcept
        : m_clock(clock), m_job(job), m_slice_us(slice_us) {}

    void run(const Tick&) noexcept override {
        if (!m_job.busy()) return;
        const uint64_t start_us = m_clock.nowUs();
        const uint64_t deadline_us = start_us + m_slice_us;
        uint64_t now_us = start_us;
        ++m_slices;
        while (m_job.busy() && now_us < deadline_us) {
            m_job.stepUnit();
            const uint64_t after_us = m_clock.nowUs();
            const uint64_t unit_us = after_us - now_us;
            if (unit_us > m_maxUnit_us) m_maxUnit_us = unit_us;
            ++m_units;
            now_us = after_us;
        }
        if (now_us > deadline_us && now_us - deadline_us > m_maxOvershoot_us) {
            m_maxOvershoot_us = now_us - deadline_us;
        }
    }

    uint64_t slices() const noexcept { return m_slices; }
    uint64_t units() const noexcept { return m_units; }
    uint64_t maxUnitUs() const noexcept { return m_maxUnit_us; }
    uint64_t maxOvershootUs() const noexcept { return m_maxOvershoot_us; }
    uint32_t sliceUs() const noexcept { return m_slice_us; }

private:
    hal::Clock& m_clock;
    ResumableJob& m_job;
    uint32_t m_slice_us;
    uint64_t m_slices = 0;
    uint64_t m_units = 0;
    uint64_t m_maxUnit_us = 0;
    uint64_t m_maxOvershoot_us = 0;
};

}  // namespace fw
