// SPDX-License-Identifier: MIT
#include "firmware/tasks/SerialRxTask.hpp"

#include "firmware/Log.hpp"

namespace fw {

void SerialRxTask::run(const Tick&) noexcept {
    size_t n = 0;
    const common::Status s = m_port.read(common::ByteSpan(m_chunk), n);
    if (s != common::Status::kOk && s != common::Status::kWouldBlock) {
        ++m_readErrors;
        if (!m_inOutage) logLine(Severity::kError, "serial rx: %s", common::statusName(s));
        m_inOutage = true;
        return;
    }
    if (m_inOutage && s == common::Status::kOk) {
        logLine(Severity::kNotice, "serial rx: recovered");
        m_inOutage = false;
    }
    m_bytesIn += n;
    for (size_t i = 0; i < n; ++i) {
        if (m_rx.push(m_chunk[i]) != common::Status::kOk) {
            m_overflow += n - i;
            break;
        }
    }
}

}  // namespace fw
