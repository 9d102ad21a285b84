// SPDX-License-Identifier: MIT
#include "mavlink_gen/services/AutopilotTracker.hpp"

#include "mavlink/Messages.hpp"

namespace mavlink_gen::services {

bool AutopilotTracker::onFrame(const FrameView& f, uint64_t now_us) noexcept {
    if (f.msgid != Heartbeat::kMsgId || !f.crc_checked || f.sysid != m_sysid || f.compid != m_compid) return false;
    Heartbeat hb;
    unpack(f.payload.data(), f.payload.size(), hb);
    if (!m_status.link_ok && m_status.ever_seen) ++m_regains;
    if (m_status.ever_seen && hb.custom_mode != m_status.custom_mode) ++m_modeChanges;
    m_status.link_ok = true;
    m_status.ever_seen = true;
    m_status.base_mode = hb.base_mode;
    m_status.armed = (hb.base_mode & 128u) != 0;
    m_status.custom_mode = hb.custom_mode;
    m_status.main_mode = static_cast<uint8_t>((hb.custom_mode >> 16) & 0xFFu);
    m_status.sub_mode = static_cast<uint8_t>((hb.custom_mode >> 24) & 0xFFu);
    m_status.system_status = hb.system_status;
    m_status.autopilot = hb.autopilot;
    m_status.last_heartbeat_us = now_us;
    return true;
}

void AutopilotTracker::update(uint64_t now_us) noexcept {
    if (m_status.link_ok && now_us - m_status.last_heartbeat_us > kLinkTimeoutUs) {
        m_status.link_ok = false;
        ++m_losses;
    }
}

}  // namespace mavlink_gen::services
