// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <string>

#include "hal/UdpSocket.hpp"
#include "mavlink_gen/Parser.hpp"
#include "sim/vehicle/Geodesy.hpp"
#include "sim/vehicle/Px4Modes.hpp"

namespace sim::scenario {

// The ally as a real autopilot (PX4 SITL) reports it: kestrel-sim --vehicle external listens
// to its MAVLink telemetry and keeps the newest pose. ATTITUDE gives the attitude and body
// rates; LOCAL_POSITION_NED the position and velocity; without it, GLOBAL_POSITION_INT is
// taken about its first fix (north/east from the latitude and longitude, down from
// relative_alt). HEARTBEAT gives PX4's mode. Only the autopilot component (1) is listened to.
class ExternalVehicle final : public mavlink_gen::FrameSink {
public:
    explicit ExternalVehicle(hal::UdpSocket& telemetry) : m_link(telemetry) {}

    // Takes every datagram that has arrived. Returns how many MAVLink frames they held.
    uint32_t poll(uint64_t now_us);

    bool hasPose() const { return m_haveAttitude && (m_haveLocal || m_haveGlobal); }
    const Eigen::Vector3d& positionNed() const { return m_p_ned; }
    const Eigen::Vector3d& velocityNed() const { return m_v_ned; }
    const Eigen::Quaterniond& attitude() const { return m_q; }      // body (FRD) to NED
    const Eigen::Vector3d& angularRateBody() const { return m_w_body; }
    bool haveMode() const { return m_haveMode; }
    NavState navState() const { return m_nav; }
    bool armed() const { return m_armed; }
    uint64_t lastPoseUs() const { return m_lastPose_us; }  // when the newest pose arrived (poll's clock)
    uint32_t attitudeMessages() const { return m_attitudes; }
    uint32_t positionMessages() const { return m_positions; }
    uint32_t frames() const { return m_frames; }
    const mavlink_gen::Parser& parser() const { return m_parser; }

    void onFrame(const mavlink_gen::FrameView& frame) noexcept override;

private:
    hal::UdpSocket& m_link;
    mavlink_gen::Parser m_parser;
    uint64_t m_now_us = 0;
    Eigen::Vector3d m_p_ned = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_v_ned = Eigen::Vector3d::Zero();
    Eigen::Quaterniond m_q = Eigen::Quaterniond::Identity();
    Eigen::Vector3d m_w_body = Eigen::Vector3d::Zero();
    bool m_haveAttitude = false, m_haveLocal = false, m_haveGlobal = false, m_haveMode = false;
    GeoOrigin m_origin;  // the first global fix, when only GLOBAL_POSITION_INT comes
    NavState m_nav = NavState::kPosctl;
    bool m_armed = false;
    uint64_t m_lastPose_us = 0;
    uint32_t m_attitudes = 0, m_positions = 0, m_frames = 0;
};

// Quaternion (body FRD to NED) of a roll, pitch and yaw as ATTITUDE carries them (Z-Y-X).
Eigen::Quaterniond quaternionFromEuler(double roll_rad, double pitch_rad, double yaw_rad);

}  // namespace sim::scenario
