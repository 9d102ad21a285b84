// SPDX-License-Identifier: MIT
#include "sim/scenario/Metrics.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace sim::scenario {
namespace {
std::string num(double v) {
    if (!std::isfinite(v)) return "null";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", v);
    return buf;
}
std::string str(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}
}  // namespace

std::string Metrics::toJson() const {
    std::ostringstream j;
    j << "{\n";
    j << "  \"scenario\": " << str(scenario) << ",\n";
    j << "  \"profile\": " << str(profile) << ",\n";
    j << "  \"detector\": " << str(detector) << ",\n";
    j << "  \"params_file\": " << (params_file.empty() ? "null" : str(params_file)) << ",\n";
    j << "  \"params_applied\": " << params_applied << ",\n";
    j << "  \"params_refused\": " << params_refused << ",\n";
    j << "  \"seed\": " << seed << ",\n";
    j << "  \"has_net\": " << (has_net ? "true" : "false") << ",\n";
    j << "  \"duration_s\": " << num(duration_s) << ",\n";
    j << "  \"min_separation_m\": " << (min_separation_m < 1e8 ? num(min_separation_m) : "null") << ",\n";
    j << "  \"min_separation_t_s\": " << (min_separation_m < 1e8 ? num(min_separation_t_s) : "null") << ",\n";
    j << "  \"min_range_any_m\": " << (min_range_any_m < 1e8 ? num(min_range_any_m) : "null") << ",\n";
    j << "  \"collided\": " << (collided ? "true" : "false") << ",\n";
    j << "  \"collision_radius_m\": " << num(collision_radius_m) << ",\n";
    j << "  \"captured\": " << (captured ? "true" : "false") << ",\n";
    j << "  \"time_to_capture_s\": " << (time_to_capture_s < 0 ? "null" : num(time_to_capture_s)) << ",\n";
    j << "  \"time_in_offboard_s\": " << num(time_in_offboard_s) << ",\n";
    j << "  \"offboard_entries\": " << offboard_entries << ",\n";
    j << "  \"offboard_rejections\": " << offboard_rejections << ",\n";
    j << "  \"offboard_failsafes\": " << offboard_failsafes << ",\n";
    j << "  \"return_to_mission_s\": " << (return_to_mission_s < 0 ? "null" : num(return_to_mission_s)) << ",\n";
    j << "  \"last_detection_s\": " << (last_detection_s < 0 ? "null" : num(last_detection_s)) << ",\n";
    j << "  \"max_commanded_speed_mps\": " << num(max_commanded_speed_mps) << ",\n";
    j << "  \"setpoints\": " << setpoints << ",\n";
    j << "  \"setpoint_rate_hz\": " << num(setpoint_rate_hz) << ",\n";
    j << "  \"setpoint_max_gap_s\": " << num(setpoint_max_gap_s) << ",\n";
    j << "  \"range_error_median_m\": " << (range_samples ? num(range_error_median_m) : "null") << ",\n";
    j << "  \"range_error_p95_m\": " << (range_samples ? num(range_error_p95_m) : "null") << ",\n";
    j << "  \"range_error_median_pct\": " << (range_samples ? num(range_error_median_pct) : "null") << ",\n";
    j << "  \"range_samples\": " << range_samples << ",\n";
    if (tracks_reseeded >= 0) j << "  \"tracks_reseeded\": " << tracks_reseeded << ",\n";
    j << "  \"detection_recall\": " << (detection_recall < 0 ? "null" : num(detection_recall)) << ",\n";
    j << "  \"detection_precision\": " << (detection_precision < 0 ? "null" : num(detection_precision)) << ",\n";
    // Only in process does the simulator see the App's camera and detector.
    if (detector == "vision" && vision.camera_frames > 0) {
        const VisionStats& v = vision;
        j << "  \"vision\": {\"frames\": " << v.frames << ", \"frames_with_truth\": " << v.frames_with_truth
          << ", \"frames_matched\": " << v.frames_matched << ", \"frames_false_alarm\": " << v.frames_false_alarm
          << ", \"boxes\": " << v.boxes << ", \"boxes_matched\": " << v.boxes_matched
          << ", \"mean_matched_iou\": " << (v.mean_matched_iou < 0 ? "null" : num(v.mean_matched_iou))
          << ", \"unmatched_frames\": " << v.unmatched_frames << ", \"camera_frames\": " << v.camera_frames
          << ", \"camera_errors\": " << v.camera_errors << ", \"guidance_frames\": " << v.guidance_frames
          << ", \"external_detections\": " << v.external_detections << "},\n";
    }
    if (vehicle != "sim") j << "  \"vehicle\": " << str(vehicle) << ",\n";
    j << "  \"mode_timeline\": [";
    for (size_t i = 0; i < timeline.size(); ++i) {
        j << (i ? ",\n    " : "\n    ") << "{\"t_s\": " << num(timeline[i].t_s) << ", \"px4\": " << str(timeline[i].px4_mode)
          << ", \"gnc\": " << str(timeline[i].gnc_state) << "}";
    }
    j << "\n  ]\n}\n";
    return j.str();
}

}  // namespace sim::scenario
