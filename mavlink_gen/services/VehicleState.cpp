// SPDX-License-Identifier: MIT
#include "mavlink_gen/services/VehicleState.hpp"

#include "mavlink/Messages.hpp"

namespace mavlink_gen::services {
namespace {
template <typename M>
M decode(const FrameView& f) noexcept {
    M m;
    unpack(f.payload.data(), f.payload.size(), m);
    return m;
}
template <typename T>
void stamp(Stamped<T>& s, uint64_t now_us) noexcept {
    s.rx_us = now_us;
    s.valid = true;
}
constexpr float kPi = 3.14159265358979f;
}  // namespace

bool VehicleState::onFrame(const FrameView& f, uint64_t now_us) noexcept {
    if (!f.crc_checked || f.sysid != m_sysid) return false;
    switch (f.msgid) {
        case mavlink_gen::Attitude::kMsgId: {
            const auto m = decode<mavlink_gen::Attitude>(f);
            m_attitude.value = {m.roll, m.pitch, m.yaw, m.rollspeed, m.pitchspeed, m.yawspeed};
            stamp(m_attitude, now_us);
            return true;
        }
        case LocalPositionNed::kMsgId: {
            const auto m = decode<LocalPositionNed>(f);
            m_local.value = {m.x, m.y, m.z, m.vx, m.vy, m.vz};
            stamp(m_local, now_us);
            return true;
        }
        case GlobalPositionInt::kMsgId: {
            const auto m = decode<GlobalPositionInt>(f);
            m_global.value.lat_e7 = m.lat;
            m_global.value.lon_e7 = m.lon;
            m_global.value.alt_amsl_m = static_cast<float>(m.alt) * 0.001f;
            m_global.value.relative_alt_m = static_cast<float>(m.relative_alt) * 0.001f;
            m_global.value.heading_rad = static_cast<float>(m.hdg) * (kPi / 18000.0f);
            stamp(m_global, now_us);
            return true;
        }
        case ExtendedSysState::kMsgId: {
            const auto m = decode<ExtendedSysState>(f);
            m_extended.value = {m.landed_state, m.vtol_state};
            stamp(m_extended, now_us);
            return true;
        }
        case PositionTargetLocalNed::kMsgId: {
            const auto m = decode<PositionTargetLocalNed>(f);
            m_target.value = {m.vx, m.vy, m.vz, m.yaw, m.type_mask};
            stamp(m_target, now_us);
            return true;
        }
        default: return false;
    }
}

}  // namespace mavlink_gen::services
