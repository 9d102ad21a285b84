// SPDX-License-Identifier: MIT
#include "sim/scenario/ExternalVehicle.hpp"

#include "mavlink/Messages.hpp"

namespace sim::scenario {
namespace {
constexpr uint8_t kAutopilotComp = 1;  // MAV_COMP_ID_AUTOPILOT1
constexpr uint8_t kAutopilotPx4 = 12;
constexpr uint8_t kArmedFlag = 128;

template <typename M>
M decode(const mavlink_gen::FrameView& f) {
    M m;
    unpack(f.payload.data(), f.payload.size(), m);
    return m;
}
}  // namespace

Eigen::Quaterniond quaternionFromEuler(double roll_rad, double pitch_rad, double yaw_rad) {
    return Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX());
}

uint32_t ExternalVehicle::poll(uint64_t now_us) {
    m_now_us = now_us;
    const uint32_t before = m_frames;
    uint8_t buf[2048];
    size_t n = 0;
    while (m_link.receive(common::ByteSpan(buf, sizeof buf), n) == common::Status::kOk && n > 0) {
        m_parser.push(common::ConstByteSpan(buf, n), *this);
    }
    return m_frames - before;
}

void ExternalVehicle::onFrame(const mavlink_gen::FrameView& f) noexcept {
    if (!f.crc_checked || f.compid != kAutopilotComp) return;
    ++m_frames;
    switch (f.msgid) {
        case mavlink_gen::Attitude::kMsgId: {
            const auto a = decode<mavlink_gen::Attitude>(f);
            m_q = quaternionFromEuler(a.roll, a.pitch, a.yaw);
            m_w_body = Eigen::Vector3d(a.rollspeed, a.pitchspeed, a.yawspeed);
            m_haveAttitude = true;
            ++m_attitudes;
            m_lastPose_us = m_now_us;
            break;
        }
        case mavlink_gen::LocalPositionNed::kMsgId: {
            const auto l = decode<mavlink_gen::LocalPositionNed>(f);
            m_p_ned = Eigen::Vector3d(l.x, l.y, l.z);
            m_v_ned = Eigen::Vector3d(l.vx, l.vy, l.vz);
            m_haveLocal = true;
            ++m_positions;
            m_lastPose_us = m_now_us;
            break;
        }
        case mavlink_gen::GlobalPositionInt::kMsgId: {
            if (m_haveLocal) break;  // the local frame is PX4's own; prefer it
            const auto g = decode<mavlink_gen::GlobalPositionInt>(f);
            const double lat = g.lat * 1e-7, lon = g.lon * 1e-7;
            if (!m_haveGlobal) m_origin.lat_deg = lat, m_origin.lon_deg = lon;
            double n = 0, e = 0;
            m_origin.toNed(lat, lon, n, e);
            m_p_ned = Eigen::Vector3d(n, e, -g.relative_alt * 1e-3);
            m_v_ned = Eigen::Vector3d(g.vx * 0.01, g.vy * 0.01, g.vz * 0.01);
            m_haveGlobal = true;
            ++m_positions;
            m_lastPose_us = m_now_us;
            break;
        }
        case mavlink_gen::Heartbeat::kMsgId: {
            const auto h = decode<mavlink_gen::Heartbeat>(f);
            if (h.autopilot != kAutopilotPx4) break;
            NavState s;
            const uint8_t main_mode = static_cast<uint8_t>(h.custom_mode >> 16), sub_mode = static_cast<uint8_t>(h.custom_mode >> 24);
            if (navStateFromCommand(h.base_mode, main_mode, sub_mode, s)) {
                m_nav = s;
                m_haveMode = true;
            }
            m_armed = (h.base_mode & kArmedFlag) != 0;
            break;
        }
        default: break;
    }
}

}  // namespace sim::scenario
