// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

namespace guidance {

// Which implementation of the paper's algorithms runs. `paper` follows the text exactly (for
// side-by-side comparison); `corrected` fixes the errors listed in docs/architecture.md.
enum class Profile : uint8_t { kPaper = 0, kCorrected = 1 };

constexpr size_t kClassCount = 3;  // rows of the class size table (small, medium, large UAV)
constexpr size_t kTrackCapacity = 4;
constexpr size_t kMaxMeasurementsPerScan = 8;

// Pi Camera V2 geometry (62.2 deg x 48.8 deg full FOV) at the resolution boxes are measured in.
struct CameraParams {
    float width_px = 640.0f;
    float height_px = 480.0f;
    float hfov_deg = 62.2f;
    float vfov_deg = 48.8f;
    float cx_px = 320.0f;  // principal point (from calibration; the frame centre by default)
    float cy_px = 240.0f;
    float k1 = 0.0f;  // radial distortion, Brown model: r_d = r (1 + k1 r^2 + k2 r^4)
    float k2 = 0.0f;
    float mount_pitch_deg = 0.0f;  // camera tilt above the body x axis (positive up)
    float mount_x_m = 0.0f;        // camera position in the body FRD frame
    float mount_y_m = 0.0f;
    float mount_z_m = 0.0f;
};

// Physical size of each detector class, the stadiametric "look-up table" of the paper.
struct ClassSize {
    float width_m;
    float height_m;
};

// Algorithm 1's three-piece depth law, z_D = a_i * size + b_i on the box area fraction:
// piece 0 for size <= s1, piece 1 for s1 < size <= s2, piece 2 above. The defaults are the
// paper's printed coefficients; tools/calibrate fits them to labelled boxes.
struct PaperDepthLaw {
    float s1 = 0.04f;
    float s2 = 0.4f;
    float a[3] = {-120.0f, -3.42f, -3.25f};
    float b[3] = {7.2f, 2.2f, 0.5f};
};

struct PositioningParams {
    float confidence_min = 0.7f;  // the paper's 70 % boundary
    // Corrected, above the horizon: a track starts, and is confirmed, only on boxes scored over
    // this; once confirmed, boxes over confidence_min keep it. Distant birds took the vehicle
    // over in fewer runs for it, and a drone closing from above, which scores 0.5-0.8 at
    // 30-40 m, kept its separation; 0.8 cut the birds more but confirmed that drone too late
    // (docs/detector.md, "Two thresholds above the horizon"). At or under confidence_min there
    // is one threshold.
    float confidence_confirm = 0.75f;
    // A box scored above this but not above confidence_min starts no track, but with nothing
    // tracked and below the horizon it points the detector's next full-resolution window at
    // itself (Pipeline::lookPoint): a drone against the ground scores low at half resolution
    // and high at full. 1 turns it off.
    float confidence_look = 0.5f;
    // Below the horizon (corrected profile) boxes are tracked over this instead of
    // confidence_min: there a drone stands against the ground and scores lower than against
    // the sky (docs/detector.md: at 8-20 m, one within 15 luma levels of its surround is found
    // in 39 % of frames), and above the horizon the weaker boxes are mostly distant birds,
    // which is what confidence_min is set against. Tracking at 0.6 below it confirmed a drone
    // closing from below sooner, and left the birds alone (docs/detector.md, "The track
    // threshold with this model"). Above confidence_min, the ground is stricter than the sky.
    float confidence_ground = 0.6f;
    // Rotor-tip span and side-on height of small, medium and large multirotors (height 0.28
    // span: a flat airframe; a square box per class read such targets 40 % short).
    ClassSize class_size[kClassCount] = {{0.25f, 0.07f}, {0.35f, 0.098f}, {0.6f, 0.168f}};
    float class_size_rel_sigma = 0.1f;  // spread of real airframes about the table value
    // Tilt the targets fly with (accelerating multirotors: about 15 deg). It adds about
    // W sin(tilt) to a box's height, so it sets how little the range trusts the height of a
    // flat class; 0 weighs width and height by pixel noise alone.
    float height_tilt_deg = 15.0f;
    float pixel_sigma_px = 1.5f;        // box edge noise of the detector
    float clip_margin_px = 2.0f;        // a box edge this close to the frame edge is clipped
    float paper_sigma_m = 1.0f;  // the paper gives no uncertainty; a nominal one for the filter
    PaperDepthLaw paper_law;
};

struct TrackerParams {
    float accel_psd_m2ps3 = 1.0f;  // white-acceleration spectral density of the CV model
    float gate_chi2 = 11.34f;      // chi-square(3) 99 % Mahalanobis gate
    float init_speed_sigma_mps = 8.0f;
    // Capture to processing of a detection (exposure, inference, transport, queueing): each
    // box is placed with the vehicle state of that time, not of its arrival.
    float latency_s = 0.0f;
    // How far that latency may be off for one box (frames wait for the next guidance tick,
    // telemetry is tens of ms old): while the vehicle turns at w rad/s, a box's bearing is
    // then off by about w * time_sigma_s, which the tracker adds to its noise.
    float time_sigma_s = 0.015f;
    uint8_t confirm_m = 3;  // M hits ...
    uint8_t confirm_n = 5;  // ... in the last N scans confirm a track
};

struct LawParams {
    float k1 = 1.5f;     // lateral escape gain (avoid) / paper k1
    float k2 = 1.5f;     // vertical escape gain (avoid) / paper k2
    float k_net = 1.0f;  // approach-speed gain on range, 1/s (track) / paper k_net
    float s_x = 0.4f;    // dead-zone half-width in centre_modified units (40 % of the frame)
    float s_y = 0.4f;
    float avoid_radius_m = 5.0f;         // miss distance the escape aims for
    float avoid_horizon_s = 6.0f;        // threats further in the future than this are ignored
    float avoid_closing_max_mps = 2.0f;  // closing speed on a threat is reduced to this
    float min_time_to_go_s = 0.2f;       // urgency saturates here
    float net_distance_m = 1.0f;         // net capture distance
    // The net's capture zone, half width and half height: the dead zone is also bounded by
    // them, so a target the image calls centred is still steered into the net.
    float net_half_width_m = 1.0f;
    float net_half_height_m = 0.5f;
    float approach_min_mps = 0.8f;
    float approach_max_mps = 4.0f;
};

struct LimitParams {
    float speed_max_mps = 5.0f;
    // Vertical speed, up and down: the vehicle's own (PX4 MPC_Z_VEL_MAX_UP, MPC_Z_VEL_MAX_DN;
    // the simulator's multirotor flies 3 and 1.5). Setpoints keep to them, and the avoid law
    // weighs an escape's vertical part by them: an escape the vehicle climbs at 3 m/s or sinks
    // at 1.5 gains miss distance at 0.6 or 0.3 of the rate one flown level does.
    float climb_max_mps = 3.0f;
    float descent_max_mps = 1.5f;
    float accel_max_mps2 = 5.0f;
    float alt_floor_m = 2.0f;  // altitude above the local origin (-down)
    float alt_ceiling_m = 60.0f;
    float fence_north_min_m = -200.0f;
    float fence_north_max_m = 200.0f;
    float fence_east_min_m = -200.0f;
    float fence_east_max_m = 200.0f;
    float lookahead_s = 1.0f;  // a setpoint may not reach a boundary sooner than this
};

struct ModeParams {
    float stream_rate_hz = 20.0f;
    float preroll_s = 0.3f;
    float t_d_s = 0.2f;  // paper T_D: a manoeuvre is held this long before the next replaces it
    float retry_initial_s = 0.5f;
    float retry_max_s = 4.0f;
    float mode_confirm_s = 1.5f;  // heartbeat may lag an accepted mode change this long
    // Corrected avoid: once the avoid law has called the threat passed (LawOutput::passed) this
    // long, the encounter is over and the vehicle goes back to its mission; 0 waits for t_R
    // without a detection, as the paper does.
    float passed_s = 1.0f;
    // Corrected tracking changes its setpoint's horizontal part no faster than this (the safety
    // limit lim_accel_mps2 still applies to the whole): a multirotor tilts about atan(a / g) to
    // accelerate sideways, and its fixed camera with it; braking at 5 m/s2 near the net pitches
    // it 27 deg, more than the camera's half height, and the target leaves the frame. The
    // vertical part tilts nothing and is left to the safety limit. 0: only the safety limit.
    float track_accel_mps2 = 2.0f;
};

struct Params {
    Profile profile = Profile::kCorrected;
    bool has_net = false;
    // Full-resolution windows for the detector (firmware/detect/WindowSchedule): 0 none, 1 on
    // guidance's target two frames in three, 2 also searching windows while nothing is tracked
    // (finds distant drones sooner, and distant birds: the model cannot tell them apart).
    uint8_t detect_windows = 1;
    // The scale those windows show the camera's pixels at: 1 its own, under 1 a larger window
    // shrunk to the model's input (firmware/detect/WindowHint, docs/detector.md).
    float detect_window_zoom = 1.0f;
    // Paper t_R, one value for both users: the tracker coasts a track this long without an
    // update before deleting it, and the mode manager returns to the mission after this long
    // without a fresh detection of a confirmed target.
    float t_r_s = 2.0f;
    CameraParams camera;
    PositioningParams positioning;
    TrackerParams tracker;
    LawParams law;
    LimitParams limits;
    ModeParams mode;
};

// Result of validate(): ok, or the name of the first value out of range (the parameter
// server refuses the set and reports the name).
struct ParamCheck {
    bool ok;
    const char* bad_name;
};

[[nodiscard]] ParamCheck validate(const Params& p) noexcept;

}  // namespace guidance
