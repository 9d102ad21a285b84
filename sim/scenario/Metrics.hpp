// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace sim::scenario {

struct ModeChange {
    double t_s;
    std::string px4_mode;   // the vehicle's nav state
    std::string gnc_state;  // kestrel's mode manager
};

// The firmware's own detector on the rendered frames (--detector vision, in process).
struct VisionStats {
    uint32_t frames = 0;              // camera frames the firmware's detector finished
    uint32_t frames_with_truth = 0;   // ... with an enemy in view within the detector's range
    uint32_t frames_matched = 0;      // ... of those, where one of its boxes matched an enemy (IoU >= 0.3)
    uint32_t frames_false_alarm = 0;  // frames with a box on no enemy
    uint32_t boxes = 0;               // boxes it reported (birds excluded, as the firmware does)
    uint32_t boxes_matched = 0;
    double mean_matched_iou = -1;
    uint32_t unmatched_frames = 0;    // results for frames no longer remembered (should stay 0)
    uint32_t camera_frames = 0;       // frames the App's camera task took from the ring
    uint32_t camera_errors = 0;
    uint32_t guidance_frames = 0;     // detector frames guidance took in (all of them the App's own)
    uint32_t external_detections = 0; // KDET1 datagrams the App accepted (none: the oracle is off)
};

// What one run measured; written to metrics.json and checked against the scenario's expectations.
struct Metrics {
    std::string scenario;
    std::string profile;
    std::string detector;
    std::string params_file;  // the .params file the firmware loaded (kestrel-sim --params); empty: none
    uint32_t params_applied = 0;  // its lines the firmware took
    uint32_t params_refused = 0;  // ... and refused (those parameters kept their values)
    uint32_t seed = 0;
    bool has_net = false;
    double duration_s = 0;
    double min_separation_m = 1e9;     // closest approach while no net is on board (avoidance)
    double min_separation_t_s = 0;
    double min_range_any_m = 1e9;      // closest approach over the whole run, net or not
    bool collided = false;
    double collision_radius_m = 1.0;
    bool captured = false;
    double time_to_capture_s = -1;       // from the start; -1 if never
    double time_in_offboard_s = 0;
    int offboard_entries = 0;
    uint32_t offboard_rejections = 0;
    uint32_t offboard_failsafes = 0;
    double return_to_mission_s = -1;     // last detection to AUTO.MISSION again; -1 if not applicable
    double last_detection_s = -1;
    double max_commanded_speed_mps = 0;
    double setpoint_rate_hz = 0;         // setpoints the vehicle accepted per second in Offboard
    double setpoint_max_gap_s = 0;       // longest silence between setpoints while in Offboard
    uint32_t setpoints = 0;
    // Ranging: the tracker's range against the truth while a track is held.
    double range_error_median_m = -1;
    double range_error_p95_m = -1;
    double range_error_median_pct = -1;
    uint32_t range_samples = 0;
    int64_t tracks_reseeded = -1;      // the tracker's reseeds (in process only; -1: not visible)
    // Detection: of visible enemies within the detector's range, how many were reported.
    double detection_recall = -1;
    double detection_precision = -1;
    std::vector<ModeChange> timeline;
    VisionStats vision;               // written when detector is "vision" and the App is in process
    std::string vehicle = "sim";      // "external": a real PX4 flew the ally (written then only)
    double wall_s = 0;

    std::string toJson() const;
};

// One expectation, checked.
struct Verdict {
    std::string what;
    bool pass;
};

}  // namespace sim::scenario
