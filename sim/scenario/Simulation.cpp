// SPDX-License-Identifier: MIT
#include "sim/scenario/Simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>

#include "firmware/detect/DetectionDatagram.hpp"
#include "sim/scenario/CameraFeed.hpp"
#include "sim/scenario/ExternalRun.hpp"
#include "sim/scenario/FirmwareSide.hpp"
#include "sim/scenario/Folders.hpp"
#include "sim/scenario/FrameRecipe.hpp"
#include "sim/scenario/GroundTruth.hpp"
#include "sim/scenario/NetZone.hpp"
#include "sim/scenario/Oracle.hpp"
#include "sim/scenario/Recorder.hpp"
#include "sim/scenario/TrajectoryPlot.hpp"
#include "sim/scenario/VideoRecorder.hpp"
#include "sim/scenario/VisionScore.hpp"
#include "sim/scenario/WorldBuilder.hpp"
#include "sim/vehicle/Px4Vehicle.hpp"

namespace sim::scenario {
namespace {

constexpr uint64_t kFrameUs = 10000;        // the firmware's minor frame
constexpr uint64_t kCameraPeriodUs = 33333;  // 30 Hz

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return -1;
    std::sort(v.begin(), v.end());
    const size_t i = std::min(v.size() - 1, static_cast<size_t>(p / 100.0 * static_cast<double>(v.size() - 1) + 0.5));
    return v[i];
}

}  // namespace

std::string checkParamFile(const std::string& path) {
    const std::string what = "cannot read the parameter file '" + path + "': ";
    std::ifstream in(path);
    if (!in.is_open()) return what + std::strerror(errno);
    errno = 0;
    (void)in.peek();  // a folder opens, and fails at its first read (EISDIR)
    if (in.bad()) return what + std::strerror(errno != 0 ? errno : EIO);
    return "";
}

RunResult runScenario(const Scenario& sc, const RunOptions& opt) {
    if (!opt.params_file.empty() && (opt.realtime || opt.vehicle_external)) {
        // The firmware is a separate kestrel there: it loads its own (kestrel --params FILE).
        RunResult r;
        r.verdicts.push_back({"firmware start: --params is for the in-process firmware; give kestrel --params", false});
        return r;
    }
    if (opt.vehicle_external) return runExternalScenario(sc, opt);
    const auto wall0 = std::chrono::steady_clock::now();
    const uint32_t seed = opt.seed_given ? opt.seed : sc.seed;
    RunResult result;
    Metrics& m = result.metrics;
    m.scenario = sc.name;
    m.profile = opt.profile;
    m.detector = opt.detector;
    m.params_file = opt.params_file;
    m.seed = seed;
    m.has_net = sc.has_net;
    m.duration_s = sc.duration_s;

    // The world and the vehicle.
    world::World world = buildWorld(sc);
    std::vector<bool> active(world.enemies.size(), false);
    world::World seen;  // what the camera shows this frame
    std::vector<bool> caught(world.enemies.size(), false);
    Px4VehicleConfig vcfg;
    vcfg.cruise_speed_mps = sc.cruise_speed_mps;
    vcfg.airframe.gust_sigma_mps = sc.gust_sigma_mps;
    vcfg.seed = seed;
    Px4Vehicle vehicle(vcfg);
    std::vector<MissionItem> mission;
    for (const auto& p : sc.mission_ned_m) mission.push_back({MissionItem::Kind::kWaypoint, p});
    vehicle.setMission(mission);
    vehicle.startInMission(sc.ally_start_ned_m, sc.ally_yaw_deg * M_PI / 180.0);

    // The firmware: in process (lockstep) or a kestrel process over UDP (real time).
    FirmwareOptions fo;
    fo.profile = opt.profile;
    fo.quiet = opt.quiet;
    fo.print_budget = opt.print_budget;
    fo.pty = opt.pty;
    const bool vision = opt.detector == "vision";
    fo.vision = vision;
    fo.model_file = opt.model_file;
    fo.camera_ring = opt.camera_ring;
    fo.params_file = opt.params_file;
    std::string fw_error;
    std::unique_ptr<FirmwareSide> firmware = opt.realtime ? makeRealtimeFirmware(fo, fw_error)
                                                          : makeInProcessFirmware(sc, fo, fw_error, &result.params_report);
    if (!firmware) {
        result.verdicts.push_back({"firmware start: " + fw_error, false});
        return result;
    }
    m.params_applied = result.params_report.applied;
    m.params_refused = result.params_report.refused;

    // Outputs.
    if (!opt.out_dir.empty()) makeFolders(opt.out_dir);  // a failure shows as the outputs' own errors
    TlogWriter tlog;
    if (!opt.out_dir.empty()) tlog.open(opt.out_dir + "/telemetry.tlog");
    vehicle.addLink([&](const uint8_t* b, size_t n) {
        firmware->toFirmware(b, n);
        tlog.feed(0, b, n, vehicle.nowUs());
    });
    const render::CameraModel cam = render::CameraModel::piCameraV2(640, 480);
    GroundTruth truth(cam, world);
    OracleDetector oracle(sc.oracle, seed, cam.width_px, cam.height_px);
    // --detector vision: every camera frame is rendered for the firmware's own detector.
    std::unique_ptr<CameraFeed> feed;
    if (vision) feed = std::make_unique<CameraFeed>(cam.width_px, cam.height_px, seed);
    VisionScore vision_score(sc.oracle.max_range_m);
    MinedFrames mined;  // vision: recipes of the frames with a box on nothing or a drone missed
    // vision with outputs: every box the firmware's detector reported, for studies of its
    // behaviour in flight (boxes.csv)
    const bool list_boxes = vision && !opt.out_dir.empty();
    std::vector<std::string> box_lines = {"t_s,frame,view_x0,view_y0,view_x1,view_y1,x0,y0,x1,y1,score,iou_enemy,gnc"};
    std::vector<float> box_iou;
    OnboardDetections onboard;
    std::unique_ptr<VideoRecorder> video;
    if (!opt.out_dir.empty() && opt.video) {
        video = std::make_unique<VideoRecorder>(opt.out_dir + "/run.avi", opt.video_fps, opt.video_width_px,
                                                opt.video_height_px, seed);
    }
    std::vector<TrajectorySample> samples;
    std::vector<uint8_t> from_firmware;
    double max_sp_seen = 0;

    // State for the metrics.
    NavState prev_nav = vehicle.navState();
    std::string prev_gnc;
    double capture_since = -1;
    uint32_t last_setpoints = 0;
    double last_setpoint_t = -1;
    uint32_t sp_in_offboard = 0;
    double first_detection_t = -1;
    bool returned_after_last = false;
    std::vector<double> range_err, range_err_pct;
    uint64_t next_camera_us = 0;
    uint32_t camera_seq = 0;
    std::vector<TruthBox> last_truth;
    bool net_released = false;
    bool net_on = sc.has_net;

    const uint64_t end_us = static_cast<uint64_t>(sc.duration_s * 1e6);
    for (uint64_t t_us = 0; t_us <= end_us; t_us += kFrameUs) {
        const double t = static_cast<double>(t_us) * 1e-6;
        for (size_t i = 0; i < world.enemies.size(); ++i) {
            active[i] = !caught[i] && t >= sc.enemies[i].start_s && t <= sc.enemies[i].end_s;
        }
        vehicle.advanceTo(t_us);
        const Eigen::Vector3d p_ally = vehicle.body().positionNed();
        const Eigen::Quaterniond q_ally = vehicle.body().attitude();
        const world::CameraPose pose = world::cameraPoseFromVehicle(
            p_ally.cast<float>(), q_ally.cast<float>(), static_cast<float>(sc.camera_pitch_deg * M_PI / 180.0),
            vehicle.body().angularRateBody().cast<float>());

        if (t_us >= next_camera_us) {
            next_camera_us += kCameraPeriodUs;
            last_truth = truth.compute(pose, t, active);
            ++camera_seq;
            world::activeWorld(world, active, seen);  // gone and caught enemies are not drawn
            if (vision) {
                // The ring numbers its frames from 1 as camera_seq does: the score pairs them.
                firmware->cameraFrame(feed->render(pose, seen, t), t_us);
                vision_score.onCameraFrame(camera_seq, last_truth);
                FrameRecipe r;
                r.scenario_file = opt.scenario_file, r.seed = seed, r.t_us = t_us, r.pose = pose, r.active = active;
                mined.onCameraFrame(camera_seq, r);
            } else {
                oracle.onFrame(t_us, camera_seq, last_truth);
            }
            if (video && video->due(t)) {
                video->frame(pose, seen, t, last_truth, firmware->view(), vehicle, vision ? &onboard : nullptr);
            }
        }
        fw::DetectionFrame f;
        while (oracle.release(t_us, f)) {
            if (f.count > 0) {
                if (first_detection_t < 0) first_detection_t = t;
                m.last_detection_s = t;
                returned_after_last = false;
            }
            char text[1024];
            const size_t n = fw::formatDetectionDatagram(f, cam.width_px, cam.height_px, text, sizeof text);
            firmware->detections(text, n);
        }
        if (sc.net_release_s && !net_released && t >= *sc.net_release_s) {
            firmware->setNet(false);
            net_released = true;
            net_on = false;
        }
        if (sc.net_attach_s && !net_on && t >= *sc.net_attach_s) {
            firmware->setNet(true);
            net_on = true;
            m.has_net = true;
        }

        from_firmware.clear();
        firmware->runUntil(t_us, from_firmware);
        if (!from_firmware.empty()) {
            vehicle.receive(0, from_firmware.data(), from_firmware.size());
            tlog.feed(1, from_firmware.data(), from_firmware.size(), t_us);
        }
        const FirmwareView fv = firmware->view();
        if (firmware->takeOnboardDetections(onboard)) {
            const VisionScore::Verdict verdict = vision_score.onDetections(onboard, &box_iou);
            const auto& v = onboard.view;
            for (size_t k = 0; list_boxes && k < onboard.boxes.size(); ++k) {
                const OnboardDetections::Box& b = onboard.boxes[k];
                char line[256];
                std::snprintf(line, sizeof line, "%.3f,%u,%.0f,%.0f,%.0f,%.0f,%.2f,%.2f,%.2f,%.2f,%.4f,%.3f,%s", t,
                              static_cast<unsigned>(onboard.frame_sequence), v.x0_px, v.y0_px, v.x1_px, v.y1_px,
                              b.x0_px, b.y0_px, b.x1_px, b.y1_px, b.score, box_iou[k], fv.gnc_state.c_str());
                box_lines.emplace_back(line);
            }
            if (verdict.false_alarm) {
                mined.onMined(MinedFrames::Kind::kFalseAlarm, onboard.frame_sequence, v.x0_px, v.y0_px, v.x1_px, v.y1_px);
            }
            if (verdict.missed) {
                mined.onMined(MinedFrames::Kind::kMissed, onboard.frame_sequence, v.x0_px, v.y0_px, v.x1_px, v.y1_px);
            }
            if (!onboard.boxes.empty()) {
                if (first_detection_t < 0) first_detection_t = t;
                m.last_detection_s = t;
                returned_after_last = false;
            }
        }

        // Metrics.
        const NavState nav = vehicle.navState();
        const std::string& gnc = fv.gnc_state;
        if (nav != prev_nav || gnc != prev_gnc) m.timeline.push_back({t, navStateName(nav), gnc});
        if (nav == NavState::kOffboard && prev_nav != NavState::kOffboard) ++m.offboard_entries;
        if (nav == NavState::kAutoMission && prev_nav != NavState::kAutoMission && m.last_detection_s >= 0 &&
            !returned_after_last && m.offboard_entries > 0) {
            m.return_to_mission_s = t - m.last_detection_s;
            returned_after_last = true;
        }
        prev_nav = nav;
        prev_gnc = gnc;
        if (nav == NavState::kOffboard) {
            m.time_in_offboard_s += static_cast<double>(kFrameUs) * 1e-6;
            if (vehicle.setpointsAccepted() != last_setpoints) {
                if (last_setpoint_t >= 0) m.setpoint_max_gap_s = std::max(m.setpoint_max_gap_s, t - last_setpoint_t);
                sp_in_offboard += vehicle.setpointsAccepted() - last_setpoints;
            } else if (last_setpoint_t >= 0) {
                m.setpoint_max_gap_s = std::max(m.setpoint_max_gap_s, t - last_setpoint_t);
            }
        }
        if (vehicle.setpointsAccepted() != last_setpoints) {
            last_setpoint_t = t;
            max_sp_seen = std::max(max_sp_seen, vehicle.offboardVelocitySetpoint().norm());
        }
        last_setpoints = vehicle.setpointsAccepted();

        double nearest = 1e9;
        int nearest_i = -1;
        bool any_in_net = false;
        for (size_t i = 0; i < world.enemies.size(); ++i) {
            if (!active[i]) continue;
            const Eigen::Vector3d pe = world.enemies[i].state(t).p_ned.cast<double>();
            const double d = (pe - p_ally).norm();
            if (d < nearest) nearest = d, nearest_i = static_cast<int>(i);
            const Eigen::Vector3d rel_body = q_ally.conjugate() * (pe - p_ally);
            if (net_on && inNetZone(rel_body)) {
                any_in_net = true;
                if (capture_since >= 0 && t - capture_since >= kCaptureHoldS) {
                    if (!m.captured) m.time_to_capture_s = capture_since;
                    m.captured = true;
                    caught[i] = true;  // entangled: it flies no more
                }
            }
        }
        if (!any_in_net) capture_since = -1;
        else if (capture_since < 0) capture_since = t;
        // Separation is what avoidance is judged on: while a net is on board, closing in is the
        // point, so those stretches count only towards the closest approach overall.
        if (nearest < m.min_range_any_m) m.min_range_any_m = nearest;
        if (!net_on && nearest < m.min_separation_m) {
            m.min_separation_m = nearest;
            m.min_separation_t_s = t;
        }
        if (fv.target_valid && fv.target_fresh && nearest_i >= 0 && t_us % 50000 == 10000) {
            const double err = std::abs(fv.target_range_m - nearest);
            range_err.push_back(err);
            range_err_pct.push_back(100.0 * err / nearest);
        }
        if (t_us % 100000 == 0) {
            TrajectorySample s{t, p_ally.x(), p_ally.y(), p_ally.z(), NAN, NAN, NAN, nearest_i >= 0 ? nearest : NAN,
                               navStateName(nav), gnc, static_cast<double>(vehicle.offboardVelocitySetpoint().norm())};
            if (nearest_i >= 0) {
                const Eigen::Vector3f pe = world.enemies[static_cast<size_t>(nearest_i)].state(t).p_ned;
                s.enemy_n = pe.x(), s.enemy_e = pe.y(), s.enemy_d = pe.z();
            }
            samples.push_back(s);
        }
    }

    m.collided = m.min_separation_m < m.collision_radius_m;
    m.offboard_rejections = vehicle.offboardRejections();
    m.offboard_failsafes = vehicle.offboardFailsafes();
    const FirmwareView fv_end = firmware->view();
    // In process the firmware says what it asked for; otherwise the vehicle says what it got.
    m.max_commanded_speed_mps = fv_end.max_commanded_speed_mps >= 0 ? fv_end.max_commanded_speed_mps : max_sp_seen;
    m.setpoints = fv_end.max_commanded_speed_mps >= 0 ? fv_end.setpoints_sent : vehicle.setpointsAccepted();
    m.setpoint_rate_hz = m.time_in_offboard_s > 0 ? sp_in_offboard / m.time_in_offboard_s : 0;
    m.range_samples = static_cast<uint32_t>(range_err.size());
    m.tracks_reseeded = fv_end.tracks_reseeded;
    m.range_error_median_m = percentile(range_err, 50);
    m.range_error_p95_m = percentile(range_err, 95);
    m.range_error_median_pct = percentile(range_err_pct, 50);
    if (oracle.reportable() > 0) m.detection_recall = static_cast<double>(oracle.truePositives()) / oracle.reportable();
    if (oracle.truePositives() + oracle.falsePositives() > 0) {
        m.detection_precision = static_cast<double>(oracle.truePositives()) / (oracle.truePositives() + oracle.falsePositives());
    }
    if (vision) {
        m.vision = vision_score.stats();
        m.vision.camera_frames = static_cast<uint32_t>(fv_end.camera_frames);
        m.vision.camera_errors = static_cast<uint32_t>(fv_end.camera_errors);
        m.vision.guidance_frames = fv_end.guidance_frames;
        m.vision.external_detections = fv_end.external_detections;
        const VisionStats& v = m.vision;
        m.detection_recall = v.frames_with_truth > 0 ? static_cast<double>(v.frames_matched) / v.frames_with_truth : -1;
        m.detection_precision = v.boxes > 0 ? static_cast<double>(v.boxes_matched) / v.boxes : -1;
    }
    result.verdicts = checkExpectations(sc, m);
    m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

    if (!opt.out_dir.empty()) {
        tlog.close();
        const std::string metrics_path = opt.out_dir + "/metrics.json";
        if (FILE* f = std::fopen(metrics_path.c_str(), "w")) {
            const std::string j = m.toJson();
            std::fwrite(j.data(), 1, j.size(), f);
            std::fclose(f);
        }
        writeTrajectoryCsv(opt.out_dir + "/trajectory.csv", samples);
        writeTrajectoryPlot(opt.out_dir + "/trajectory.png", samples, sc.name + " (" + opt.profile + ")");
        result.files = {metrics_path, opt.out_dir + "/trajectory.png", opt.out_dir + "/telemetry.tlog",
                        opt.out_dir + "/trajectory.csv"};
        if (video) {
            video->close();
            result.files.push_back(opt.out_dir + "/run.avi");
        }
        // A recipe names its scenario file, so only a run that knows one (kestrel-sim) writes them;
        // the list's fields are space separated.
        if (vision && !opt.scenario_file.empty() && opt.scenario_file.find_first_of(" \t\n") == std::string::npos) {
            const auto write = [&](MinedFrames::Kind kind, const char* name, const char* what) {
                std::vector<std::string> lines = {std::string("# frames ") + what + ": kestrel-sim --render-frames renders them"};
                for (const FrameRecipe& r : mined.frames(kind)) lines.push_back(formatRecipe(r));
                const std::string path = opt.out_dir + "/" + name;
                if (writeLines(path, lines)) result.files.push_back(path);
            };
            write(MinedFrames::Kind::kFalseAlarm, "false_alarms.txt", "with a box on nothing");
            write(MinedFrames::Kind::kMissed, "missed.txt", "with a drone in view and no box on it");
        }
        if (list_boxes) {
            const std::string path = opt.out_dir + "/boxes.csv";
            if (writeLines(path, box_lines)) result.files.push_back(path);
        }
    }
    firmware.reset();  // prints the pool table when asked
    return result;
}

}  // namespace sim::scenario
