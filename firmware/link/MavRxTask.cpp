// SPDX-License-Identifier: MIT
#include "firmware/link/MavRxTask.hpp"

#include "firmware/Log.hpp"

namespace fw {

void MavRxTask::run(const Tick&) noexcept {
    m_now_us = m_clock.nowUs();
    size_t n = 0;
    const common::Status s = m_port.read(common::ByteSpan(m_chunk), n);
    if (s != common::Status::kOk && s != common::Status::kWouldBlock) {
        ++m_readErrors;
        if (!m_inOutage) logLine(Severity::kError, "mavlink rx: %s", common::statusName(s));
        m_inOutage = true;
    } else {
        if (m_inOutage && s == common::Status::kOk) logLine(Severity::kNotice, "mavlink rx: port readable again");
        if (s == common::Status::kOk) m_inOutage = false;
        m_bytesIn += n;
        m_parser.push(common::ConstByteSpan(m_chunk, n), *this);
    }
    m_services.autopilot.update(m_now_us);
}

void MavRxTask::onFrame(const mavlink_gen::FrameView& f) noexcept {
    bool used = m_services.autopilot.onFrame(f, m_now_us);
    used = m_services.vehicle.onFrame(f, m_now_us) || used;
    used = m_services.commands.onFrame(f, m_now_us) || used;
    used = m_services.params.onFrame(f, m_now_us, m_services.param_tx) || used;
    if (used) ++m_handled;
}

}  // namespace fw
