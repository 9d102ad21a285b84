// SPDX-License-Identifier: MIT
#include "sim/vehicle/Px4Modes.hpp"

namespace sim {

const char* navStateName(NavState s) {
    switch (s) {
        case NavState::kPosctl: return "POSCTL";
        case NavState::kAutoTakeoff: return "AUTO.TAKEOFF";
        case NavState::kAutoLoiter: return "AUTO.LOITER";
        case NavState::kAutoMission: return "AUTO.MISSION";
        case NavState::kAutoRtl: return "AUTO.RTL";
        case NavState::kAutoLand: return "AUTO.LAND";
        case NavState::kOffboard: return "OFFBOARD";
    }
    return "?";
}

bool navStateFromCommand(uint8_t base_mode, uint8_t main_mode, uint8_t sub_mode, NavState& out) {
    if ((base_mode & 1u) == 0) {
        // Legacy base-mode path: AUTO flag means mission; the manual variants all land on
        // Position mode here because this vehicle has no stick input to fly them with.
        out = (base_mode & 4u) != 0 ? NavState::kAutoMission : NavState::kPosctl;
        return true;
    }
    switch (main_mode) {
        case kMainPosctl: out = NavState::kPosctl; return true;
        case kMainOffboard: out = NavState::kOffboard; return true;
        case kMainAuto:
            switch (sub_mode) {
                case 0:
                case kSubAutoMission: out = NavState::kAutoMission; return true;
                case kSubAutoLoiter: out = NavState::kAutoLoiter; return true;
                case kSubAutoRtl: out = NavState::kAutoRtl; return true;
                case kSubAutoTakeoff: out = NavState::kAutoTakeoff; return true;
                case kSubAutoLand: out = NavState::kAutoLand; return true;
                default: return false;  // READY, VTOL_TAKEOFF, …: "Unsupported auto mode"
            }
        default: return false;
    }
}

}  // namespace sim
