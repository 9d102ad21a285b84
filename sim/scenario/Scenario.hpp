// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sim::scenario {

// One enemy's scripted flight, as the scenario file states it (see docs/scenarios.md).
struct TrajectorySpec {
    enum class Kind { kConstantVelocity, kWaypoints, kOrbit, kHover, kCollision, kWeave };
    Kind kind = Kind::kHover;
    Eigen::Vector3d start_ned_m = Eigen::Vector3d::Zero();     // constant_velocity, weave; hover point; orbit centre
    Eigen::Vector3d velocity_ned_mps = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> points_ned_m;                  // waypoints
    double speed_mps = 5.0;                                     // waypoints, orbit
    bool loop = false;                                          // waypoints
    double radius_m = 20.0;                                     // orbit
    bool clockwise = true;                                      // orbit
    double amplitude_m = 0.0;                                   // weave, hover bob
    double period_s = 4.0;                                      // weave, hover bob
    double vertical_m = 0.0;                                    // weave
    // collision
    double closing_speed_mps = 8.0;
    double miss_distance_m = 0.0;
    double time_to_impact_s = 10.0;
    double azimuth_deg = 0.0;
    double elevation_deg = 0.0;
    double miss_angle_deg = 0.0;
};

struct EnemySpec {
    double span_m = 0.35;  // 0.25 (small), 0.35 (medium), 0.6 (large)
    double start_s = 0.0;  // the enemy exists from this time on
    double end_s = 1e9;    // and until this time
    TrajectorySpec trajectory;
};

struct OracleSpec {
    double box_jitter_px = 1.0;         // sigma of each box edge
    double miss_rate = 0.05;            // probability a visible target is not reported
    double false_positives_per_frame = 0.0;
    double latency_ms = 50.0;           // detections reach the firmware this late
    double max_range_m = 40.0;          // farther targets are never reported
    double score = 0.9;                 // mean reported confidence
};

struct Expectations {
    std::optional<double> min_separation_m;          // separation never below this
    std::optional<bool> collided;                    // must equal
    std::optional<bool> captured;                    // must equal
    std::optional<double> capture_within_s;          // captured no later than this
    std::optional<int> max_offboard_entries;         // at most this many Offboard entries
    std::optional<double> return_to_mission_within_s;  // AUTO.MISSION again within this after the last detection
    std::optional<bool> no_offboard;                 // kestrel must never take over
};

struct Scenario {
    std::string file;
    std::string name;
    std::string description;
    double duration_s = 30.0;
    uint32_t seed = 1;
    bool has_net = false;
    std::optional<double> net_release_s;  // the net is dropped at this time (track turns to avoid)
    std::optional<double> net_attach_s;   // a net is fitted at this time (avoid turns to track)
    // Ally
    Eigen::Vector3d ally_start_ned_m{0.0, 0.0, -20.0};
    double ally_yaw_deg = 0.0;
    double cruise_speed_mps = 5.0;
    double camera_pitch_deg = 0.0;
    std::vector<Eigen::Vector3d> mission_ned_m;
    double gust_sigma_mps = 0.0;
    // World
    std::vector<EnemySpec> enemies;
    int bird_count = 0;
    Eigen::Vector3d bird_centre_ned_m{50.0, 0.0, -20.0};
    double bird_radius_m = 60.0;
    OracleSpec oracle;
    Expectations expect;
};

// Reads and validates a scenario file. Unknown keys, wrong types and out-of-range values are
// errors naming the file, the line and the key; the first error is returned in `error`.
bool loadScenario(const std::string& path, Scenario& out, std::string& error);
// Every *.yaml in dir, sorted by file name.
std::vector<std::string> listScenarioFiles(const std::string& dir);

}  // namespace sim::scenario
