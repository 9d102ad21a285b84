// SPDX-License-Identifier: MIT
// Px4Vehicle: the telemetry streams at PX4-like rates (SITL's onboard link), each on its own
// schedule so their phases do not line up.
#include <cmath>

#include "mavlink/Messages.hpp"
#include "sim/vehicle/Px4Vehicle.hpp"

namespace sim {
namespace {
constexpr uint64_t kUs = 1000000;
bool due(uint64_t now, uint64_t& next, uint64_t period_us) {
    if (now < next) return false;
    next = (next == 0 ? now : next) + period_us;
    if (next <= now) next = now + period_us;
    return true;
}
float f(double v) { return static_cast<float>(v); }
}  // namespace

void Px4Vehicle::sendTelemetry() {
    const uint64_t now = m_now_us;
    const uint32_t boot_ms = static_cast<uint32_t>(now / 1000);
    const Eigen::Vector3d p = m_body.positionNed();
    const Eigen::Vector3d v = m_body.velocityNed();

    if (due(now, m_nextHeartbeat_us, kUs)) {
        mavlink_gen::Heartbeat hb;
        hb.type = 2;        // MAV_TYPE_QUADROTOR
        hb.autopilot = 12;  // MAV_AUTOPILOT_PX4
        hb.base_mode = baseMode(m_nav, m_armed);
        hb.custom_mode = customMode(m_nav);
        hb.system_status = systemStatus(m_armed, m_failsafe);
        hb.mavlink_version = 3;
        send(hb);
    }
    if (due(now, m_nextSysStatus_us, kUs)) {
        mavlink_gen::SysStatus s;
        s.onboard_control_sensors_present = 0x0021FC2F;
        s.onboard_control_sensors_enabled = 0x0021FC2F;
        s.onboard_control_sensors_health = 0x0021FC2F;
        s.load = 250;
        s.voltage_battery = 16200;
        s.current_battery = 1200;
        s.battery_remaining = 80;
        send(s);
        // Mission upload: re-request an item the peer has not sent within a second.
        if (m_uploadCount != 0 && now - m_uploadLastRequest_us > kUs) {
            if (++m_uploadRetries > 5) {
                m_uploadCount = 0;
                mavlink_gen::MissionAck ack;
                ack.target_system = m_uploadPeerSys;
                ack.target_component = m_uploadPeerComp;
                ack.type = 15;  // MAV_MISSION_OPERATION_CANCELLED
                send(ack);
            } else {
                mavlink_gen::MissionRequestInt req;
                req.target_system = m_uploadPeerSys;
                req.target_component = m_uploadPeerComp;
                req.seq = m_uploadNext;
                m_uploadLastRequest_us = now;
                send(req);
            }
        }
    }
    if (due(now, m_nextAttitude_us, kUs / 50)) {
        // All three angles from the one rotation: with the controller's heading as the yaw, a
        // receiver rebuilt an attitude 4 deg off in yaw whenever the vehicle pitched and rolled
        // at once (an escape), and placed every box 1 m sideways at 15 m.
        const Eigen::Vector3d rpy = m_body.eulerZyx();
        mavlink_gen::Attitude a;
        a.time_boot_ms = boot_ms;
        a.roll = f(rpy.x());
        a.pitch = f(rpy.y());
        a.yaw = f(rpy.z());
        const Eigen::Vector3d w = m_body.angularRateBody();
        a.rollspeed = f(w.x());
        a.pitchspeed = f(w.y());
        a.yawspeed = f(w.z());
        send(a);
    }
    if (due(now, m_nextLocal_us, kUs / 30)) {
        mavlink_gen::LocalPositionNed l;
        l.time_boot_ms = boot_ms;
        l.x = f(p.x());
        l.y = f(p.y());
        l.z = f(p.z());
        l.vx = f(v.x());
        l.vy = f(v.y());
        l.vz = f(v.z());
        send(l);
    }
    if (due(now, m_nextGlobal_us, kUs / 10)) {
        double lat = 0, lon = 0;
        m_cfg.home.toGeo(p.x(), p.y(), lat, lon);
        mavlink_gen::GlobalPositionInt g;
        g.time_boot_ms = boot_ms;
        g.lat = static_cast<int32_t>(std::lround(lat * 1e7));
        g.lon = static_cast<int32_t>(std::lround(lon * 1e7));
        g.alt = static_cast<int32_t>(std::lround((m_cfg.home.alt_amsl_m - p.z()) * 1000.0));
        g.relative_alt = static_cast<int32_t>(std::lround(-p.z() * 1000.0));
        g.vx = static_cast<int16_t>(std::lround(v.x() * 100.0));
        g.vy = static_cast<int16_t>(std::lround(v.y() * 100.0));
        g.vz = static_cast<int16_t>(std::lround(v.z() * 100.0));
        double hdg_deg = m_body.eulerZyx().z() * 180.0 / M_PI;
        if (hdg_deg < 0) hdg_deg += 360.0;
        g.hdg = static_cast<uint16_t>(std::lround(hdg_deg * 100.0) % 36000);
        send(g);
    }
    if (due(now, m_nextExtState_us, kUs / 2)) {
        mavlink_gen::ExtendedSysState e;
        e.vtol_state = 0;  // MAV_VTOL_STATE_UNDEFINED
        const bool landing = m_nav == NavState::kAutoLand && !m_body.onGround();
        const bool taking_off = m_nav == NavState::kAutoTakeoff && p.z() > -1.0;
        e.landed_state = m_body.onGround() ? 1 : (landing ? 4 : (taking_off ? 3 : 2));
        send(e);
    }
    if (due(now, m_nextMissionCurrent_us, kUs)) {
        mavlink_gen::MissionCurrent mc;
        mc.seq = static_cast<uint16_t>(m_missionIndex);
        mc.total = m_mission.empty() ? UINT16_MAX : static_cast<uint16_t>(m_mission.size());
        // MISSION_STATE: 1 no mission, 2 not started, 3 active, 4 paused, 5 complete
        mc.mission_state = m_mission.empty() ? 1 : (m_missionDone ? 5 : (m_nav == NavState::kAutoMission ? 3 : 4));
        mc.mission_mode = m_nav == NavState::kAutoMission ? 1 : 2;
        send(mc);
    }
    if (m_nav == NavState::kOffboard && due(now, m_nextTarget_us, kUs / 50)) {
        // The controller's current setpoint, frame 1, with a mask bit for each non-finite field.
        mavlink_gen::PositionTargetLocalNed t;
        t.time_boot_ms = boot_ms;
        t.coordinate_frame = 1;
        const double vals[11] = {m_sp_p_ned.x(), m_sp_p_ned.y(), m_sp_p_ned.z(), m_sp_v_ned.x(), m_sp_v_ned.y(),
                                 m_sp_v_ned.z(), NAN, NAN, NAN, m_sp_yaw, m_sp_yaw_rate};
        float* fields[11] = {&t.x, &t.y, &t.z, &t.vx, &t.vy, &t.vz, &t.afx, &t.afy, &t.afz, &t.yaw, &t.yaw_rate};
        static constexpr uint16_t kBits[11] = {1, 2, 4, 8, 16, 32, 64, 128, 256, 1024, 2048};
        uint16_t mask = 0;
        for (int i = 0; i < 11; ++i) {
            *fields[i] = f(vals[i]);
            if (!std::isfinite(vals[i])) mask |= kBits[i];
        }
        t.type_mask = mask;
        send(t);
    }
}

}  // namespace sim
