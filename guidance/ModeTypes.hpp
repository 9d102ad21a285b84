// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "guidance/Frames.hpp"

namespace guidance {

// The paper's GNC switch, as states.
enum class GncState : uint8_t {
    kMission = 0,  // PX4 flies its mission (or holds); kestrel watches
    kPreroll,      // target confirmed: streaming hold setpoints before asking for OFFBOARD
    kAvoid,        // OFFBOARD, no net: streaming the avoidance law
    kTrack,        // OFFBOARD, net on board: streaming the tracking law
    kReturn,       // target lost for t_R: asking PX4 for AUTO.MISSION (else HOLD)
    kFailsafe,     // link lost, disarmed or landed: commanding nothing
};
constexpr size_t kGncStateCount = 6;

// PX4 custom modes (px4_custom_mode.h): custom_mode = (main << 16) | (sub << 24).
namespace px4 {
constexpr uint8_t kMainAuto = 4;
constexpr uint8_t kMainOffboard = 6;
constexpr uint8_t kSubLoiter = 3;  // AUTO.LOITER, MAVSDK "Hold"
constexpr uint8_t kSubMission = 4;
}  // namespace px4

// What the autopilot shows this step (from HEARTBEAT, EXTENDED_SYS_STATE and local position).
struct AutopilotState {
    bool link_ok = false;
    bool armed = false;
    bool landed = true;
    uint8_t main_mode = 0;
    uint8_t sub_mode = 0;
    Vec3f p_ned_m = Vec3f::Zero();
    Vec3f v_ned_mps = Vec3f::Zero();
    float heading_rad = 0.0f;
};

// COMMAND_ACK of the outstanding DO_SET_MODE, as it arrived this step (kNone: none arrived).
enum class CommandResult : uint8_t {
    kNone = 0,
    kAccepted,
    kTemporarilyRejected,
    kDenied,
    kTimeout
};

enum class ModeRequest : uint8_t { kNone = 0, kOffboard, kMission, kHold };

struct Px4Mode {
    uint8_t main_mode;
    uint8_t sub_mode;
};
constexpr Px4Mode px4ModeOf(ModeRequest r) noexcept {
    return r == ModeRequest::kOffboard  ? Px4Mode{px4::kMainOffboard, 0}
           : r == ModeRequest::kMission ? Px4Mode{px4::kMainAuto, px4::kSubMission}
           : r == ModeRequest::kHold    ? Px4Mode{px4::kMainAuto, px4::kSubLoiter}
                                        : Px4Mode{0, 0};
}

// MAV_SEVERITY values, so STATUSTEXT can carry them unchanged.
enum class Severity : uint8_t { kCritical = 2, kError = 3, kWarning = 4, kNotice = 5, kInfo = 6 };

enum class EventKind : uint8_t {
    kTransition = 0,
    kOffboardRefused,
    kCommandTimeout,
    kExternalModeChange,
    kMissionRefused,
    kHoldRefused,
    kLimitClamp,
    kNetReleased,
};

struct Event {
    EventKind kind = EventKind::kTransition;
    Severity severity = Severity::kInfo;
    GncState from = GncState::kMission;
    GncState to = GncState::kMission;
    uint32_t value = 0;  // retry count, backoff ms, limit flags: per kind
};

const char* stateName(GncState s) noexcept;
// STATUSTEXT text (at most 50 characters with the terminator); returns the length written.
size_t formatEvent(const Event& e, char* buf, size_t buf_len) noexcept;

}  // namespace guidance
