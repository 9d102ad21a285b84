// SPDX-License-Identifier: MIT
#include "firmware/link/MavRxTask.hpp"

#include "firmware/Log.hpp"

namespace fw {

void MavRxTask::readLink(size_t i) noexcept {
    size_t n = 0;
    const common::Status s = m_links.port(i).read(common::ByteSpan(m_chunk), n);
    if (s != common::Status::kOk && s != common::Status::kWouldBlock) {
        ++m_readErrors;
        if (!m_inOutage[i]) logLine(Severity::kError, "mavlink rx (link %u): %s", static_cast<unsigned>(i), common::statusName(s));
        m_inOutage[i] = true;
        return;
    }
    if (s != common::Status::kOk) return;
    if (m_inOutage[i]) logLine(Severity::kNotice, "mavlink rx (link %u): readable again", static_cast<unsigned>(i));
    m_inOutage[i] = false;
    m_bytesIn += n;
    m_links.router().input(m_links.routerLink(i), common::ConstByteSpan(m_chunk, n), m_now_us);
}

void MavRxTask::run(const Tick&) noexcept {
    m_now_us = m_clock.nowUs();
    if (m_verifier != nullptr) {
        const int64_t unix_us = static_cast<int64_t>(m_now_us) + m_unixOffset_us;
        m_verifier->setTime(mavlink_gen::signingTimestampFromUnixUs(unix_us > 0 ? static_cast<uint64_t>(unix_us) : 0));
    }
    for (size_t i = 0; i < m_links.byteLinks(); ++i) readLink(i);
    m_services.autopilot.update(m_now_us);
}

void MavRxTask::onFrame(const mavlink_gen::FrameView& f) noexcept {
    if (m_verifier != nullptr) {
        const mavlink_gen::Verdict v = m_verifier->check(f);
        if (v != mavlink_gen::Verdict::kAcceptedSigned && v != mavlink_gen::Verdict::kAcceptedUnsigned) {
            ++m_refused;
            return;
        }
    }
    bool used = m_services.autopilot.onFrame(f, m_now_us);
    used = m_services.vehicle.onFrame(f, m_now_us) || used;
    used = m_services.commands.onFrame(f, m_now_us) || used;
    used = m_services.params.onFrame(f, m_now_us, m_services.param_tx) || used;
    if (used) ++m_handled;
}

}  // namespace fw
