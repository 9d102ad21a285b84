// SPDX-License-Identifier: MIT
// Px4Vehicle: flight logic (modes, mission, offboard following, failsafe). The MAVLink handlers
// are in Px4VehicleMavlink.cpp, the telemetry streams in Px4Telemetry.cpp.
#include "sim/vehicle/Px4Vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "mavlink/Messages.hpp"

namespace sim {
namespace {
constexpr double kHoldGain_per_s = 1.0;  // position error to velocity in hold modes
constexpr uint8_t kSeverityWarning = 4;
constexpr uint8_t kSeverityInfo = 6;
bool finite3(const Eigen::Vector3d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }
}  // namespace

Px4Vehicle::Px4Vehicle(const Px4VehicleConfig& config)
    : m_cfg(config),
      m_body(config.airframe, config.seed),
      m_framer(config.sysid, config.compid),
      m_checkPeriod_us(static_cast<uint64_t>(config.health_check_period_s * 1e6)) {
    if (m_checkPeriod_us > 0) m_nextCheck_us = (config.seed * 2654435761u) % m_checkPeriod_us;
}

int Px4Vehicle::addLink(ByteSink sink) {
    m_links.push_back(std::move(sink));
    return static_cast<int>(m_links.size()) - 1;
}

void Px4Vehicle::receive(int, const uint8_t* bytes, size_t n) {
    m_parser.push(common::ConstByteSpan(bytes, n), *this);
}

void Px4Vehicle::setMission(const std::vector<MissionItem>& items) {
    m_mission = items;
    m_missionIndex = 0;
    m_missionDone = false;
}

void Px4Vehicle::placeOnGround(const Eigen::Vector3d& p_ned_m, double yaw_rad) {
    m_body.reset(Eigen::Vector3d(p_ned_m.x(), p_ned_m.y(), 0.0), yaw_rad);
    m_armed = false;
    m_nav = NavState::kPosctl;
    m_hold_ned_m = m_body.positionNed();
    m_hold_yaw = yaw_rad;
}

void Px4Vehicle::startInMission(const Eigen::Vector3d& p_ned_m, double yaw_rad, size_t current) {
    m_body.reset(p_ned_m, yaw_rad);
    m_armed = true;
    m_missionIndex = std::min(current, m_mission.size());
    m_missionDone = m_missionIndex >= m_mission.size();
    m_nav = NavState::kAutoMission;
    m_hold_ned_m = p_ned_m;
    m_hold_yaw = yaw_rad;
}

void Px4Vehicle::advanceTo(uint64_t t_us) {
    const uint64_t step_us = static_cast<uint64_t>(1e6 / m_cfg.physics_rate_hz);
    while (m_physics_us + step_us <= t_us) {
        m_physics_us += step_us;
        m_now_us = m_physics_us;
        physicsStep(static_cast<double>(step_us) * 1e-6);
        sendTelemetry();
    }
    m_now_us = std::max(m_now_us, t_us);
}

void Px4Vehicle::setNav(NavState s, const char* why) {
    if (s == m_nav) return;
    char text[96];
    std::snprintf(text, sizeof text, "%s -> %s (%s)", navStateName(m_nav), navStateName(s), why);
    m_events.push_back({m_now_us, text});
    if (s == NavState::kPosctl || s == NavState::kAutoLoiter || s == NavState::kAutoTakeoff) {
        m_hold_ned_m = m_body.positionNed();
        m_hold_yaw = m_body.yaw();
    }
    m_nav = s;
    m_nextHeartbeat_us = m_now_us;  // a mode change shows in the next heartbeat at once
}

Eigen::Vector3d Px4Vehicle::holdVelocity(const Eigen::Vector3d& target, double max_speed) const {
    Eigen::Vector3d v = kHoldGain_per_s * (target - m_body.positionNed());
    const double n = v.norm();
    if (n > max_speed) v *= max_speed / n;
    return v;
}

void Px4Vehicle::runHealthChecks() {
    if (m_now_us < m_nextCheck_us) return;
    const double age_s = static_cast<double>(m_now_us - m_lastSetpoint_us) * 1e-6;
    m_offboardSignal = m_haveSetpoint && age_s <= m_cfg.com_of_loss_t_s;
    m_nextCheck_us = m_checkPeriod_us > 0
                         ? m_nextCheck_us + m_checkPeriod_us * ((m_now_us - m_nextCheck_us) / m_checkPeriod_us + 1u)
                         : m_now_us;
}

void Px4Vehicle::checkOffboardLoss() {
    if (m_nav != NavState::kOffboard || m_offboardSignal) return;
    // COM_OBL_RC_ACT = 0: Position mode, which here holds where the vehicle is.
    ++m_offboardFailsafes;
    m_failsafe = true;
    setNav(NavState::kPosctl, "offboard signal lost");
    statusText(kSeverityWarning, "Failsafe: offboard signal lost, Position mode");
}

Eigen::Vector3d Px4Vehicle::offboardCommand(double& yaw_cmd) const {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    const bool use_pos = finite3(m_sp_p_ned);
    const bool use_vel = std::isfinite(m_sp_v_ned.x()) || std::isfinite(m_sp_v_ned.y()) || std::isfinite(m_sp_v_ned.z());
    if (use_pos) v = holdVelocity(m_sp_p_ned, m_cfg.airframe.max_speed_mps);
    if (use_vel) {
        for (int i = 0; i < 3; ++i) {
            if (std::isfinite(m_sp_v_ned[i])) v[i] = use_pos ? v[i] + m_sp_v_ned[i] : m_sp_v_ned[i];
        }
    }
    if (std::isfinite(m_sp_yaw)) yaw_cmd = m_sp_yaw;
    else if (std::isfinite(m_sp_yaw_rate)) yaw_cmd = m_body.yaw() + m_sp_yaw_rate * 0.25;
    return v;
}

Eigen::Vector3d Px4Vehicle::missionCommand(double& yaw_cmd) {
    if (m_missionDone || m_missionIndex >= m_mission.size()) return holdVelocity(m_hold_ned_m, m_cfg.cruise_speed_mps);
    const MissionItem& item = m_mission[m_missionIndex];
    const Eigen::Vector3d p = m_body.positionNed();
    switch (item.kind) {
        case MissionItem::Kind::kTakeoff: {
            const Eigen::Vector3d up(p.x(), p.y(), item.p_ned_m.z());
            if (std::abs(p.z() - item.p_ned_m.z()) < 0.3) reachItem();
            return holdVelocity(up, m_cfg.takeoff_speed_mps);
        }
        case MissionItem::Kind::kLand:
            if (m_body.onGround()) reachItem();
            return Eigen::Vector3d(0, 0, m_cfg.land_speed_mps) + holdVelocity(Eigen::Vector3d(item.p_ned_m.x(), item.p_ned_m.y(), p.z()), 2.0);
        case MissionItem::Kind::kRtl:
            setNav(NavState::kAutoRtl, "mission RTL item");
            return Eigen::Vector3d::Zero();
        case MissionItem::Kind::kWaypoint: break;
    }
    const Eigen::Vector3d to = item.p_ned_m - p;
    const double dist = to.norm();
    if (dist < m_cfg.acceptance_radius_m) {
        reachItem();
        return holdVelocity(item.p_ned_m, m_cfg.cruise_speed_mps);
    }
    if (std::hypot(to.x(), to.y()) > 1.0) yaw_cmd = std::atan2(to.y(), to.x());  // MPC_YAW_MODE 0
    // Cruise, slowing on approach so the waypoint is not overflown.
    const double speed = std::min(m_cfg.cruise_speed_mps, 0.8 * dist + 0.5);
    return to / dist * speed;
}

void Px4Vehicle::reachItem() {
    mavlink_gen::MissionItemReached reached;
    reached.seq = static_cast<uint16_t>(m_missionIndex);
    send(reached);
    ++m_missionIndex;
    if (m_missionIndex >= m_mission.size()) {
        m_missionDone = true;
        m_hold_ned_m = m_body.positionNed();
        statusText(kSeverityInfo, "Mission finished, loitering");
    }
    m_nextMissionCurrent_us = m_now_us;
}

void Px4Vehicle::physicsStep(double dt) {
    runHealthChecks();
    checkOffboardLoss();
    double yaw_cmd = m_nav == NavState::kOffboard ? m_body.yaw() : m_hold_yaw;
    Eigen::Vector3d v_cmd = Eigen::Vector3d::Zero();
    if (m_armed) {
        switch (m_nav) {
            case NavState::kPosctl:
            case NavState::kAutoLoiter: v_cmd = holdVelocity(m_hold_ned_m, m_cfg.cruise_speed_mps); break;
            case NavState::kAutoTakeoff: {
                const Eigen::Vector3d target(m_hold_ned_m.x(), m_hold_ned_m.y(), -m_cfg.takeoff_alt_m);
                v_cmd = holdVelocity(target, m_cfg.takeoff_speed_mps);
                if (std::abs(m_body.positionNed().z() + m_cfg.takeoff_alt_m) < 0.2) setNav(NavState::kAutoLoiter, "takeoff done");
                break;
            }
            case NavState::kAutoMission: v_cmd = missionCommand(yaw_cmd); break;
            case NavState::kAutoRtl: {
                const Eigen::Vector3d p = m_body.positionNed();
                const Eigen::Vector3d home_up(0, 0, -m_cfg.rtl_alt_m);
                if (p.z() > -m_cfg.rtl_alt_m + 0.5 && std::hypot(p.x(), p.y()) > 1.0) v_cmd = holdVelocity(Eigen::Vector3d(p.x(), p.y(), -m_cfg.rtl_alt_m), 3.0);
                else if (std::hypot(p.x(), p.y()) > 1.0) v_cmd = holdVelocity(home_up, m_cfg.cruise_speed_mps);
                else setNav(NavState::kAutoLand, "home reached");
                break;
            }
            case NavState::kAutoLand:
                v_cmd = Eigen::Vector3d(0, 0, m_cfg.land_speed_mps);
                break;
            case NavState::kOffboard: v_cmd = offboardCommand(yaw_cmd); break;
        }
    }
    m_body.step(dt, v_cmd, yaw_cmd);

    // Landed and in a landing mode: disarm after COM_DISARM_LAND (2 s).
    const bool landing = m_nav == NavState::kAutoLand || (m_nav == NavState::kAutoMission && m_missionDone);
    if (m_armed && m_body.onGround() && landing) {
        if (m_landed_since_us == 0) m_landed_since_us = m_now_us;
        if (m_now_us - m_landed_since_us > 2000000) {
            m_armed = false;
            statusText(kSeverityInfo, "Landing detected, disarmed");
            m_events.push_back({m_now_us, "disarmed after landing"});
        }
    } else {
        m_landed_since_us = 0;
    }
}

void Px4Vehicle::statusText(uint8_t severity, const char* text) {
    mavlink_gen::Statustext st;
    st.severity = severity;
    // Up to 50 chars, NUL-padded, no NUL when all 50 are used (the MAVLink convention).
    const size_t len = std::min(std::strlen(text), sizeof st.text);
    std::memcpy(st.text, text, len);
    send(st);
    m_events.push_back({m_now_us, std::string("STATUSTEXT: ") + text});
}

}  // namespace sim
