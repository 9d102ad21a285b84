// SPDX-License-Identifier: MIT
// Px4Vehicle: what PX4's mavlink receiver and commander do with each incoming message.
#include <cmath>
#include <cstring>

#include "mavlink/Messages.hpp"
#include "sim/vehicle/Px4Vehicle.hpp"

namespace sim {
namespace {
constexpr uint8_t kAccepted = 0, kTemporarilyRejected = 1, kDenied = 2, kUnsupported = 3;
constexpr uint16_t kCmdTakeoff = 22, kCmdDoSetMode = 176, kCmdMissionStart = 300, kCmdArmDisarm = 400;
constexpr uint16_t kCmdNavWaypoint = 16, kCmdNavLand = 21, kCmdNavRtl = 20;
constexpr uint8_t kFrameLocalNed = 1, kFrameBodyNed = 8;
constexpr uint16_t kIgnoreX = 1, kIgnoreY = 2, kIgnoreZ = 4, kIgnoreVx = 8, kIgnoreVy = 16, kIgnoreVz = 32,
                   kIgnoreAx = 64, kIgnoreAy = 128, kIgnoreAz = 256, kForceSet = 512, kIgnoreYaw = 1024,
                   kIgnoreYawRate = 2048;
constexpr uint8_t kSeverityCritical = 2, kSeverityInfo = 6;
constexpr uint16_t kForceDisarmMagic = 21196;

template <typename M>
M decode(const mavlink_gen::FrameView& f) {
    M m;
    unpack(f.payload.data(), f.payload.size(), m);
    return m;
}
}  // namespace

void Px4Vehicle::onFrame(const mavlink_gen::FrameView& f) noexcept {
    if (!f.crc_checked) return;  // unknown message: nothing to act on
    switch (f.msgid) {
        case mavlink_gen::CommandLong::kMsgId: handleCommandLong(f); break;
        case mavlink_gen::SetMode::kMsgId: handleSetMode(f); break;
        case mavlink_gen::SetPositionTargetLocalNed::kMsgId: handleSetpoint(f); break;
        case mavlink_gen::MissionCount::kMsgId: handleMissionCount(f); break;
        case mavlink_gen::MissionItemInt::kMsgId: handleMissionItem(f); break;
        case mavlink_gen::Timesync::kMsgId: handleTimesync(f); break;
        default: break;
    }
}

void Px4Vehicle::sendAck(uint16_t command, uint8_t result, uint8_t target_sys, uint8_t target_comp) {
    mavlink_gen::CommandAck ack;
    ack.command = command;
    ack.result = result;
    ack.target_system = target_sys;
    ack.target_component = target_comp;
    send(ack);
}

uint8_t Px4Vehicle::requestMode(uint8_t base_mode, uint8_t main_mode, uint8_t sub_mode) {
    NavState want;
    if (!navStateFromCommand(base_mode, main_mode, sub_mode, want)) {
        statusText(kSeverityCritical, "Unsupported auto mode");
        return kTemporarilyRejected;
    }
    if (want == NavState::kOffboard) {
        // The proof of life must already be flowing: a setpoint younger than COM_OF_LOSS_T, as
        // the last health check saw it (a stream younger than the check period may be refused).
        if (!m_offboardSignal) {
            ++m_offboardRejections;
            statusText(kSeverityCritical, "Switching to Offboard is currently not possible");
            return kTemporarilyRejected;
        }
    }
    if (want == NavState::kAutoMission && m_mission.empty()) {
        statusText(kSeverityCritical, "Mode switch rejected: no valid mission");
        return kTemporarilyRejected;
    }
    m_failsafe = false;
    setNav(want, "commanded");
    return kAccepted;
}

uint8_t Px4Vehicle::commandArm(float param1, float param2) {
    const bool arm = param1 > 0.5f;
    if (arm) {
        if (!m_armed) statusText(kSeverityInfo, "Armed by external command");
        m_armed = true;
        m_events.push_back({m_now_us, "armed"});
        return kAccepted;
    }
    const bool forced = static_cast<int>(param2) == kForceDisarmMagic;
    if (!m_body.onGround() && !forced) {
        statusText(kSeverityCritical, "Disarming denied: not landed");
        return kDenied;
    }
    m_armed = false;
    m_events.push_back({m_now_us, "disarmed"});
    return kAccepted;
}

uint8_t Px4Vehicle::commandTakeoff(float param7) {
    if (!m_armed) {
        statusText(kSeverityCritical, "Takeoff denied: disarmed");
        return kDenied;
    }
    if (std::isfinite(param7)) {
        const double rel = static_cast<double>(param7) - m_cfg.home.alt_amsl_m;
        if (rel > 0.5) m_cfg.takeoff_alt_m = rel;
    }
    setNav(NavState::kAutoTakeoff, "takeoff command");
    return kAccepted;
}

void Px4Vehicle::handleCommandLong(const mavlink_gen::FrameView& f) {
    const auto c = decode<mavlink_gen::CommandLong>(f);
    if (c.target_system != 0 && c.target_system != m_cfg.sysid) return;
    if (c.target_component != 0 && c.target_component != m_cfg.compid) return;
    uint8_t result = kUnsupported;
    switch (c.command) {
        case kCmdArmDisarm: result = commandArm(c.param1, c.param2); break;
        case kCmdTakeoff: result = commandTakeoff(c.param7); break;
        case kCmdDoSetMode:
            result = requestMode(static_cast<uint8_t>(c.param1), static_cast<uint8_t>(c.param2),
                                 static_cast<uint8_t>(c.param3));
            break;
        case kCmdMissionStart:
            if (m_mission.empty()) result = kDenied;
            else {
                m_armed = true;
                result = requestMode(1, kMainAuto, kSubAutoMission);
            }
            break;
        default: break;
    }
    sendAck(c.command, result, f.sysid, f.compid);
}

void Px4Vehicle::handleSetMode(const mavlink_gen::FrameView& f) {
    const auto m = decode<mavlink_gen::SetMode>(f);
    if (m.target_system != m_cfg.sysid) return;
    const auto main = static_cast<uint8_t>((m.custom_mode >> 16) & 0xFFu);
    const auto sub = static_cast<uint8_t>((m.custom_mode >> 24) & 0xFFu);
    sendAck(kCmdDoSetMode, requestMode(m.base_mode, main, sub), f.sysid, f.compid);
}

void Px4Vehicle::handleSetpoint(const mavlink_gen::FrameView& f) {
    const auto s = decode<mavlink_gen::SetPositionTargetLocalNed>(f);
    if ((s.target_system != 0 && s.target_system != m_cfg.sysid) ||
        (s.target_component != 0 && s.target_component != m_cfg.compid)) return;
    if (s.coordinate_frame != kFrameLocalNed && s.coordinate_frame != kFrameBodyNed) {
        ++m_setpointsDropped;
        char text[64];
        std::snprintf(text, sizeof text, "SET_POSITION_TARGET frame %u unsupported",
                      static_cast<unsigned>(s.coordinate_frame));
        statusText(kSeverityCritical, text);
        return;
    }
    const uint16_t mask = s.type_mask;
    const bool accel_used = (mask & (kIgnoreAx | kIgnoreAy | kIgnoreAz)) != (kIgnoreAx | kIgnoreAy | kIgnoreAz);
    if ((mask & kForceSet) != 0 && accel_used) {
        ++m_setpointsDropped;
        statusText(kSeverityCritical, "SET_POSITION_TARGET force not supported");
        return;
    }
    const bool pos_used = (mask & (kIgnoreX | kIgnoreY | kIgnoreZ)) != (kIgnoreX | kIgnoreY | kIgnoreZ);
    const bool vel_used = (mask & (kIgnoreVx | kIgnoreVy | kIgnoreVz)) != (kIgnoreVx | kIgnoreVy | kIgnoreVz);
    if (!pos_used && !vel_used && !accel_used) {
        ++m_setpointsDropped;  // "invalid": nothing to follow, and no proof of life
        return;
    }
    const double nan = std::nan("");
    Eigen::Vector3d p(mask & kIgnoreX ? nan : s.x, mask & kIgnoreY ? nan : s.y, mask & kIgnoreZ ? nan : s.z);
    Eigen::Vector3d v(mask & kIgnoreVx ? nan : s.vx, mask & kIgnoreVy ? nan : s.vy, mask & kIgnoreVz ? nan : s.vz);
    if (s.coordinate_frame == kFrameBodyNed) {
        // Velocity by the current heading only; ignored axes count as zero; position unused.
        const double psi = m_body.yaw();
        const double fx = std::isfinite(v.x()) ? v.x() : 0.0, fy = std::isfinite(v.y()) ? v.y() : 0.0;
        const double fz = std::isfinite(v.z()) ? v.z() : 0.0;
        v = vel_used ? Eigen::Vector3d(std::cos(psi) * fx - std::sin(psi) * fy, std::sin(psi) * fx + std::cos(psi) * fy, fz)
                     : Eigen::Vector3d::Constant(nan);
        p = Eigen::Vector3d::Constant(nan);
    }
    if (vel_used) {
        // Saturate what was asked at what the airframe can fly.
        const Eigen::Vector3d filled(std::isfinite(v.x()) ? v.x() : 0.0, std::isfinite(v.y()) ? v.y() : 0.0,
                                     std::isfinite(v.z()) ? v.z() : 0.0);
        const Eigen::Vector3d sat = m_body.saturate(filled);
        for (int i = 0; i < 3; ++i) if (std::isfinite(v[i])) v[i] = sat[i];
    }
    m_sp_p_ned = p;
    m_sp_v_ned = v;
    m_sp_yaw = mask & kIgnoreYaw ? nan : static_cast<double>(s.yaw);
    m_sp_yaw_rate = mask & kIgnoreYawRate ? nan : static_cast<double>(s.yaw_rate);
    m_haveSetpoint = true;
    m_lastSetpoint_us = m_now_us;
    ++m_setpointsAccepted;
}

void Px4Vehicle::handleMissionCount(const mavlink_gen::FrameView& f) {
    const auto c = decode<mavlink_gen::MissionCount>(f);
    if (c.target_system != m_cfg.sysid || c.mission_type != 0) return;
    m_upload.clear();
    m_uploadCount = c.count;
    m_uploadNext = 0;
    m_uploadPeerSys = f.sysid;
    m_uploadPeerComp = f.compid;
    m_uploadRetries = 0;
    mavlink_gen::MissionRequestInt req;
    req.target_system = f.sysid;
    req.target_component = f.compid;
    if (c.count == 0) {
        m_mission.clear();
        mavlink_gen::MissionAck ack;
        ack.target_system = f.sysid;
        ack.target_component = f.compid;
        send(ack);
        return;
    }
    req.seq = 0;
    m_uploadLastRequest_us = m_now_us;
    send(req);
}

void Px4Vehicle::handleMissionItem(const mavlink_gen::FrameView& f) {
    const auto it = decode<mavlink_gen::MissionItemInt>(f);
    if (it.target_system != m_cfg.sysid || m_uploadCount == 0 || it.seq != m_uploadNext) return;
    mavlink_gen::MissionAck ack;
    ack.target_system = f.sysid;
    ack.target_component = f.compid;
    MissionItem item;
    double north = 0, east = 0;
    const bool local = it.frame == kFrameLocalNed;
    if (local) {
        north = it.x * 1e-4;
        east = it.y * 1e-4;
    } else {
        m_cfg.home.toNed(it.x * 1e-7, it.y * 1e-7, north, east);
    }
    const double down = local ? static_cast<double>(it.z) : -static_cast<double>(it.z);  // relative alt up
    item.p_ned_m = Eigen::Vector3d(north, east, down);
    switch (it.command) {
        case kCmdNavWaypoint: item.kind = MissionItem::Kind::kWaypoint; break;
        case kCmdTakeoff: item.kind = MissionItem::Kind::kTakeoff; break;
        case kCmdNavLand: item.kind = MissionItem::Kind::kLand; break;
        case kCmdNavRtl: item.kind = MissionItem::Kind::kRtl; break;
        default:
            ack.type = 3;  // MAV_MISSION_UNSUPPORTED
            send(ack);
            m_uploadCount = 0;
            return;
    }
    m_upload.push_back(item);
    ++m_uploadNext;
    if (m_uploadNext < m_uploadCount) {
        mavlink_gen::MissionRequestInt req;
        req.target_system = f.sysid;
        req.target_component = f.compid;
        req.seq = m_uploadNext;
        m_uploadLastRequest_us = m_now_us;
        send(req);
        return;
    }
    setMission(m_upload);
    m_uploadCount = 0;
    ack.type = 0;  // MAV_MISSION_ACCEPTED
    send(ack);
    m_nextMissionCurrent_us = m_now_us;
}

void Px4Vehicle::handleTimesync(const mavlink_gen::FrameView& f) {
    const auto t = decode<mavlink_gen::Timesync>(f);
    if (t.tc1 != 0) return;  // a reply to someone else's request
    mavlink_gen::Timesync reply;
    reply.tc1 = static_cast<int64_t>(m_now_us) * 1000;
    reply.ts1 = t.ts1;
    send(reply);
}

}  // namespace sim
