// SPDX-License-Identifier: MIT
#include "firmware/tasks/CameraTask.hpp"

#include "firmware/Log.hpp"

namespace fw {

void CameraTask::run(const Tick&) noexcept {
    if (m_consumerBusy) return;
    const common::Status s = m_camera.latest(m_frame);
    if (s == common::Status::kWouldBlock) return;
    if (s != common::Status::kOk) {
        ++m_errors;
        if (!m_inOutage) logLine(Severity::kError, "camera: %s", common::statusName(s));
        m_inOutage = true;
        return;
    }
    if (m_inOutage) logLine(Severity::kNotice, "camera: frames again");
    m_inOutage = false;
    if (m_haveSequence && m_frame.sequence > m_lastSequence + 1) {
        m_dropped += m_frame.sequence - m_lastSequence - 1;
    }
    m_haveSequence = true;
    m_lastSequence = m_frame.sequence;
    ++m_frames;
    m_fresh = true;
}

}  // namespace fw
