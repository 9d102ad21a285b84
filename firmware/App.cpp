// SPDX-License-Identifier: MIT
#include "firmware/App.hpp"

#include "firmware/Log.hpp"
#include "firmware/Schedule.hpp"

namespace fw {

App::App(const AppHal& hal) noexcept
    : m_hal(hal),
      m_serialRx(hal.autopilot),
      m_camera(hal.camera, m_frame),
      m_detect(hal.clock, m_camera, m_frame, cfg::kDetectSliceUs),
      m_health(*this),
      m_executive(hal.clock, kSchedule, kSlotCount, m_runnables, cfg::kMinorFramePeriodUs, kMajorFrame) {
    m_frame.data = m_frameBytes;
    m_frame.capacity = sizeof m_frameBytes;
}

common::Status App::init() noexcept {
    m_runnables[kSlotSerialRx] = &m_serialRx;
    m_runnables[kSlotCamera] = &m_camera;
    m_runnables[kSlotDetect] = &m_detect;
    m_runnables[kSlotHealth] = &m_health;
    for (Runnable* r : m_runnables) {
        if (r == nullptr) {
            logLine(Severity::kCritical, "app: a schedule slot has no runnable");
            return common::Status::kInvalid;
        }
    }
    m_executive.start();
    m_ready = true;
    logLine(Severity::kInfo, "app: ready, %u tasks, minor frame %u us, major frame %u",
            static_cast<unsigned>(kSlotCount), static_cast<unsigned>(cfg::kMinorFramePeriodUs),
            static_cast<unsigned>(kMajorFrame));
    return common::Status::kOk;
}

void App::runFrame() noexcept {
    if (m_ready) m_executive.runFrame();
}

size_t App::pools(PoolReport (&out)[kPoolCount]) const noexcept {
    const auto& rx = m_serialRx.rx();
    out[0] = {"serial_rx_ring", rx.capacity(), rx.highWater(), m_serialRx.overflowBytes()};
    out[1] = {"frame_buffer", m_frame.capacity, m_frame.bytes(), 0};
    return kPoolCount;
}

void HealthTask::run(const Tick&) noexcept {
    ++m_reports;
    const Executive& e = m_app.executive();
    const uint64_t elapsed = e.elapsedUs();
    const unsigned load_pct = elapsed == 0 ? 0u : static_cast<unsigned>(e.busyUs() * 100u / elapsed);
    const BrightSpot& spot = m_app.detect().job().result();
    logLine(Severity::kInfo,
            "health: t=%llus load=%u%% slips=%llu cam=%llu drop=%llu camerr=%llu rx=%lluB rxerr=%llu "
            "scans=%llu spot=(%u,%u)",
            static_cast<unsigned long long>(elapsed / 1000000u), load_pct,
            static_cast<unsigned long long>(e.frameSlips()),
            static_cast<unsigned long long>(m_app.camera().frames()),
            static_cast<unsigned long long>(m_app.camera().dropped()),
            static_cast<unsigned long long>(m_app.camera().errors()),
            static_cast<unsigned long long>(m_app.serialRx().bytesIn()),
            static_cast<unsigned long long>(m_app.serialRx().readErrors()),
            static_cast<unsigned long long>(m_app.detect().job().completed()),
            static_cast<unsigned>(spot.x_px), static_cast<unsigned>(spot.y_px));
}

}  // namespace fw
