// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "mavlink_gen/Frame.hpp"

namespace mavlink_gen::services {

// What the autopilot's HEARTBEAT says, decoded for PX4 (px4-mavlink-facts §1.1–1.2).
struct AutopilotStatus {
    bool link_ok = false;          // a heartbeat within kLinkTimeoutUs
    bool ever_seen = false;
    bool armed = false;            // base_mode & MAV_MODE_FLAG_SAFETY_ARMED
    uint8_t base_mode = 0;
    uint32_t custom_mode = 0;
    uint8_t main_mode = 0;         // custom_mode byte 2
    uint8_t sub_mode = 0;          // custom_mode byte 3
    uint8_t system_status = 0;     // MAV_STATE
    uint8_t autopilot = 0;         // MAV_AUTOPILOT (12 = PX4)
    uint64_t last_heartbeat_us = 0;
};

// Follows the autopilot's heartbeat: the link is lost after 3 s of silence and regained on the
// next heartbeat; every loss and regain is counted. Only heartbeats of the configured autopilot
// (sysid, compid 1) count, so a ground station's or camera's heartbeat cannot fake a link.
class AutopilotTracker {
public:
    static constexpr uint64_t kLinkTimeoutUs = 3000000;

    explicit AutopilotTracker(uint8_t autopilot_sysid = 1, uint8_t autopilot_compid = 1) noexcept
        : m_sysid(autopilot_sysid), m_compid(autopilot_compid) {}

    // Returns true when the frame was this autopilot's heartbeat.
    bool onFrame(const FrameView& f, uint64_t now_us) noexcept;
    // Ages the link; call once per cycle.
    void update(uint64_t now_us) noexcept;

    const AutopilotStatus& status() const noexcept { return m_status; }
    uint8_t sysid() const noexcept { return m_sysid; }
    uint8_t compid() const noexcept { return m_compid; }
    uint32_t linkLosses() const noexcept { return m_losses; }
    uint32_t linkRegains() const noexcept { return m_regains; }
    uint32_t modeChanges() const noexcept { return m_modeChanges; }

private:
    uint8_t m_sysid;
    uint8_t m_compid;
    AutopilotStatus m_status;
    uint32_t m_losses = 0;
    uint32_t m_regains = 0;
    uint32_t m_modeChanges = 0;
};

}  // namespace mavlink_gen::services
