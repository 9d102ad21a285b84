// SPDX-License-Identifier: MIT
#include "guidance/ModeTypes.hpp"

#include <cstdio>

namespace guidance {

const char* stateName(GncState s) noexcept {
    switch (s) {
        case GncState::kMission:
            return "MISSION";
        case GncState::kPreroll:
            return "PREROLL";
        case GncState::kAvoid:
            return "AVOID";
        case GncState::kTrack:
            return "TRACK";
        case GncState::kReturn:
            return "RETURN";
        case GncState::kFailsafe:
            return "FAILSAFE";
    }
    return "?";
}

size_t formatEvent(const Event& e, char* buf, size_t buf_len) noexcept {
    if (buf == nullptr || buf_len == 0) return 0;
    int n = 0;
    switch (e.kind) {
        case EventKind::kTransition:
            n = std::snprintf(buf, buf_len, "kestrel: %s -> %s", stateName(e.from),
                              stateName(e.to));
            break;
        case EventKind::kOffboardRefused:
            n = std::snprintf(buf, buf_len, "kestrel: offboard refused, retry in %u ms",
                              static_cast<unsigned>(e.value));
            break;
        case EventKind::kCommandTimeout:
            n = std::snprintf(buf, buf_len, "kestrel: mode command timeout, retry in %u ms",
                              static_cast<unsigned>(e.value));
            break;
        case EventKind::kExternalModeChange:
            n = std::snprintf(buf, buf_len, "kestrel: mode changed externally, standing off");
            break;
        case EventKind::kMissionRefused:
            n = std::snprintf(buf, buf_len, "kestrel: mission refused, requesting hold");
            break;
        case EventKind::kHoldRefused:
            n = std::snprintf(buf, buf_len, "kestrel: hold refused, retry in %u ms",
                              static_cast<unsigned>(e.value));
            break;
        case EventKind::kLimitClamp:
            n = std::snprintf(buf, buf_len, "kestrel: setpoint clamped (limits 0x%02x)",
                              static_cast<unsigned>(e.value));
            break;
        case EventKind::kNetReleased:
            n = std::snprintf(buf, buf_len, "kestrel: net released, avoiding");
            break;
    }
    if (n < 0) return 0;
    const size_t len = static_cast<size_t>(n);
    return len < buf_len ? len : buf_len - 1;
}

}  // namespace guidance
