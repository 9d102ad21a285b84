// SPDX-License-Identifier: MIT
#include <cstdio>

#include "sim/scenario/Simulation.hpp"

namespace sim::scenario {

std::vector<Verdict> checkExpectations(const Scenario& s, const Metrics& m) {
    std::vector<Verdict> v;
    char text[160];
    const Expectations& e = s.expect;
    if (e.min_separation_m) {
        std::snprintf(text, sizeof text, "min_separation_m %.2f >= %.2f", m.min_separation_m, *e.min_separation_m);
        v.push_back({text, m.min_separation_m >= *e.min_separation_m});
    }
    if (e.collided) {
        std::snprintf(text, sizeof text, "collided %s (want %s)", m.collided ? "true" : "false", *e.collided ? "true" : "false");
        v.push_back({text, m.collided == *e.collided});
    }
    if (e.captured) {
        std::snprintf(text, sizeof text, "captured %s (want %s)", m.captured ? "true" : "false", *e.captured ? "true" : "false");
        v.push_back({text, m.captured == *e.captured});
    }
    if (e.capture_within_s) {
        std::snprintf(text, sizeof text, "time_to_capture_s %.2f <= %.2f", m.time_to_capture_s, *e.capture_within_s);
        v.push_back({text, m.captured && m.time_to_capture_s <= *e.capture_within_s});
    }
    if (e.max_offboard_entries) {
        std::snprintf(text, sizeof text, "offboard_entries %d <= %d", m.offboard_entries, *e.max_offboard_entries);
        v.push_back({text, m.offboard_entries <= *e.max_offboard_entries});
    }
    if (e.return_to_mission_within_s) {
        std::snprintf(text, sizeof text, "return_to_mission_s %.2f <= %.2f", m.return_to_mission_s,
                      *e.return_to_mission_within_s);
        v.push_back({text, m.return_to_mission_s >= 0 && m.return_to_mission_s <= *e.return_to_mission_within_s});
    }
    if (e.no_offboard) {
        std::snprintf(text, sizeof text, "offboard_entries %d (want none)", m.offboard_entries);
        v.push_back({text, *e.no_offboard ? m.offboard_entries == 0 : true});
    }
    // Always: no setpoint may break the speed limit.
    std::snprintf(text, sizeof text, "max_commanded_speed_mps %.2f <= 5.00", m.max_commanded_speed_mps);
    v.push_back({text, m.max_commanded_speed_mps <= 5.0 + 1e-3});
    return v;
}

}  // namespace sim::scenario
