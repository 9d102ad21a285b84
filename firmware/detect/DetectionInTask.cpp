// SPDX-License-Identifier: MIT
#include "firmware/detect/DetectionInTask.hpp"

#include "firmware/Log.hpp"

namespace fw {

void DetectionInTask::run(const Tick&) noexcept {
    if (m_socket == nullptr) return;
    for (uint32_t i = 0; i < kMaxDatagramsPerRun; ++i) {
        size_t n = 0;
        if (m_socket->receive(common::ByteSpan(m_buf), n) != common::Status::kOk) return;
        DetectionFrame frame;
        const DatagramError e = parseDetectionDatagram(m_buf, n, frame);
        if (e != DatagramError::kNone) {
            ++m_rejected;
            if (!m_lastBad) logLine(Severity::kWarning, "detections: datagram refused: %s", datagramErrorName(e));
            m_lastBad = true;
            continue;
        }
        m_lastBad = false;
        frame.rx_us = m_clock.nowUs();
        m_out.publish(frame);
        ++m_accepted;
    }
}

}  // namespace fw
