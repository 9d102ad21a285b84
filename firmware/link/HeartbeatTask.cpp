// SPDX-License-Identifier: MIT
#include "firmware/link/MavTxTask.hpp"
#include "mavlink_gen/services/Messages.hpp"

namespace fw {

void HeartbeatTask::run(const Tick&) noexcept {
    constexpr uint8_t kStandby = 3, kActive = 4;
    if (m_outbox.post(mavlink_gen::services::companionHeartbeat(m_linkOk ? kActive : kStandby))) ++m_sent;
}

}  // namespace fw
