// SPDX-License-Identifier: MIT
#include "firmware/link/LinkSet.hpp"

namespace fw {

LinkSet::LinkSet(hal::SerialPort& autopilot, hal::SerialPort* ground_station) noexcept {
    m_ports[m_count++] = &autopilot;
    if (ground_station != nullptr) m_ports[m_count++] = ground_station;
}

bool LinkSet::bind(uint8_t sysid, uint8_t compid, mavlink_gen::FrameSink& local) noexcept {
    for (size_t i = 0; i < m_count; ++i) {
        m_routerIndex[i] = m_router.addLink(m_tx[i]);
        if (m_routerIndex[i] == mavlink_gen::services::Router::kNoLink) return false;
    }
    m_local = m_router.addLocal(sysid, compid, local);
    return m_local != mavlink_gen::services::Router::kNoLink;
}

}  // namespace fw
