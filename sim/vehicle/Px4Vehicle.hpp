// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mavlink_gen/Encoder.hpp"
#include "mavlink_gen/Parser.hpp"
#include "sim/vehicle/Geodesy.hpp"
#include "sim/vehicle/Multirotor.hpp"
#include "sim/vehicle/Px4Modes.hpp"

namespace sim {

struct Px4VehicleConfig {
    uint8_t sysid = 1;
    uint8_t compid = 1;                 // MAV_COMP_ID_AUTOPILOT1
    double com_of_loss_t_s = 1.0;       // COM_OF_LOSS_T
    // Commander's health and arming checks run at 10 Hz ("Run arming checks @ 10Hz"), and a
    // mode request is judged on the last one: the offboard signal counts from the first check
    // that saw a fresh setpoint, and its loss from the first that did not. 0: every physics step.
    double health_check_period_s = 0.1;
    double takeoff_alt_m = 2.5;         // MIS_TAKEOFF_ALT
    double takeoff_speed_mps = 1.5;     // MPC_TKO_SPEED
    double land_speed_mps = 0.7;        // MPC_LAND_SPEED
    double cruise_speed_mps = 5.0;      // MPC_XY_CRUISE
    double acceptance_radius_m = 1.0;   // mission waypoint acceptance
    double rtl_alt_m = 30.0;            // RTL_RETURN_ALT
    double physics_rate_hz = 400.0;
    GeoOrigin home;
    MultirotorParams airframe;
    uint32_t seed = 1;
};

struct MissionItem {
    enum class Kind : uint8_t { kWaypoint, kTakeoff, kLand, kRtl };
    Kind kind = Kind::kWaypoint;
    Eigen::Vector3d p_ned_m = Eigen::Vector3d::Zero();
};

// What the vehicle told the world; kept for tests and the metrics.
struct VehicleEvent {
    uint64_t t_us;
    std::string text;
};

// PX4 as a companion computer sees it over MAVLink: commander behaviour (arming, modes and
// their accept/reject rules, Offboard entry and setpoint-loss failsafe, takeoff, mission,
// land), telemetry at PX4's rates, and the MISSION upload protocol. Every byte in and out goes
// through the real MAVLink codec.
class Px4Vehicle final : public mavlink_gen::FrameSink {
public:
    using ByteSink = std::function<void(const uint8_t*, size_t)>;

    explicit Px4Vehicle(const Px4VehicleConfig& config = {});

    // Links: each gets every telemetry frame; responses go to every link too (PX4 broadcasts).
    int addLink(ByteSink sink);
    void receive(int link, const uint8_t* bytes, size_t n);

    void setMission(const std::vector<MissionItem>& items);
    void placeOnGround(const Eigen::Vector3d& p_ned_m, double yaw_rad);
    // Start airborne, armed, flying the mission from item `current` (scenarios start mid-flight).
    void startInMission(const Eigen::Vector3d& p_ned_m, double yaw_rad, size_t current = 0);

    // Advances physics and commander logic at the physics rate, and telemetry, up to t_us.
    void advanceTo(uint64_t t_us);

    NavState navState() const { return m_nav; }
    bool armed() const { return m_armed; }
    bool failsafe() const { return m_failsafe; }
    const Multirotor& body() const { return m_body; }
    uint64_t nowUs() const { return m_now_us; }
    size_t missionIndex() const { return m_missionIndex; }
    const std::vector<MissionItem>& mission() const { return m_mission; }
    const std::vector<VehicleEvent>& events() const { return m_events; }
    uint32_t offboardRejections() const { return m_offboardRejections; }
    uint32_t offboardFailsafes() const { return m_offboardFailsafes; }
    uint32_t setpointsAccepted() const { return m_setpointsAccepted; }
    uint32_t setpointsDropped() const { return m_setpointsDropped; }
    const Eigen::Vector3d& offboardVelocitySetpoint() const { return m_sp_v_ned; }
    const mavlink_gen::Parser& parser() const { return m_parser; }

    void onFrame(const mavlink_gen::FrameView& frame) noexcept override;

private:
    void physicsStep(double dt_s);
    Eigen::Vector3d holdVelocity(const Eigen::Vector3d& target_ned_m, double max_speed) const;
    Eigen::Vector3d missionCommand(double& yaw_cmd);
    Eigen::Vector3d offboardCommand(double& yaw_cmd) const;
    void setNav(NavState s, const char* why);
    void runHealthChecks();
    void checkOffboardLoss();

    void handleCommandLong(const mavlink_gen::FrameView& f);
    void handleSetMode(const mavlink_gen::FrameView& f);
    void handleSetpoint(const mavlink_gen::FrameView& f);
    void handleMissionCount(const mavlink_gen::FrameView& f);
    void handleMissionItem(const mavlink_gen::FrameView& f);
    void handleTimesync(const mavlink_gen::FrameView& f);
    uint8_t requestMode(uint8_t base_mode, uint8_t main_mode, uint8_t sub_mode);
    uint8_t commandArm(float param1, float param2);
    uint8_t commandTakeoff(float param7);
    void sendAck(uint16_t command, uint8_t result, uint8_t target_sys, uint8_t target_comp);
    void statusText(uint8_t severity, const char* text);
    void reachItem();

    template <typename M>
    void send(const M& msg) {
        uint8_t buf[mavlink_gen::kMaxFrameLen];
        const size_t n = m_framer.write(common::ByteSpan(buf, sizeof buf), msg);
        for (auto& sink : m_links) sink(buf, n);
    }
    void sendTelemetry();

    Px4VehicleConfig m_cfg;
    Multirotor m_body;
    mavlink_gen::Parser m_parser;
    mavlink_gen::Framer m_framer;
    std::vector<ByteSink> m_links;

    uint64_t m_now_us = 0;
    uint64_t m_physics_us = 0;
    NavState m_nav = NavState::kPosctl;
    bool m_armed = false;
    bool m_failsafe = false;
    Eigen::Vector3d m_hold_ned_m = Eigen::Vector3d::Zero();
    double m_hold_yaw = 0.0;
    uint64_t m_landed_since_us = 0;

    // Offboard setpoint as PX4 stores it: NaN marks an ignored component.
    bool m_haveSetpoint = false;
    uint64_t m_lastSetpoint_us = 0;
    // The offboard signal as the last health check saw it, and when the next one runs (its
    // phase against the simulation clock drawn from the seed: commander starts at boot).
    bool m_offboardSignal = false;
    uint64_t m_checkPeriod_us = 0;
    uint64_t m_nextCheck_us = 0;
    Eigen::Vector3d m_sp_p_ned = Eigen::Vector3d::Constant(NAN);
    Eigen::Vector3d m_sp_v_ned = Eigen::Vector3d::Constant(NAN);
    double m_sp_yaw = NAN;
    double m_sp_yaw_rate = NAN;
    uint32_t m_offboardRejections = 0;
    uint32_t m_offboardFailsafes = 0;
    uint32_t m_setpointsAccepted = 0;
    uint32_t m_setpointsDropped = 0;

    std::vector<MissionItem> m_mission;
    size_t m_missionIndex = 0;
    bool m_missionDone = false;
    // Upload in progress.
    std::vector<MissionItem> m_upload;
    uint16_t m_uploadCount = 0;
    uint16_t m_uploadNext = 0;
    uint8_t m_uploadPeerSys = 0;
    uint8_t m_uploadPeerComp = 0;
    uint64_t m_uploadLastRequest_us = 0;
    int m_uploadRetries = 0;

    // Telemetry schedule: next due time per stream.
    uint64_t m_nextHeartbeat_us = 0, m_nextSysStatus_us = 0, m_nextAttitude_us = 0, m_nextLocal_us = 0,
             m_nextGlobal_us = 0, m_nextExtState_us = 0, m_nextTarget_us = 0, m_nextMissionCurrent_us = 0;
    uint16_t m_statusId = 0;
    std::vector<VehicleEvent> m_events;
};

}  // namespace sim
