// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "guidance/Frames.hpp"
#include "guidance/Params.hpp"
#include "guidance/Tracker.hpp"

namespace guidance {

// A velocity setpoint in local NED with an absolute heading (SET_POSITION_TARGET_LOCAL_NED,
// frame 1, type_mask 0x09C7).
struct Setpoint {
    Vec3f v_ned_mps = Vec3f::Zero();
    float yaw_rad = 0.0f;
};

// Which lines of Algorithm 2 ran (bits), in the order the paper executes them.
enum PaperBranch : uint8_t {
    kBranchNoNet = 1u << 0,       // line 10: avoid
    kBranchNetOutside = 1u << 1,  // line 13: target outside the box on both axes
    kBranchNetX = 1u << 2,        // line 16: "(x_I > S_min OR x_I < S_max)", always true
    kBranchNetY = 1u << 3,        // line 19: "(y_I > S_min OR y_I < S_max)", always true
};

enum class LawMode : uint8_t { kNone = 0, kAvoid, kTrack };

struct LawOutput {
    bool valid = false;
    LawMode mode = LawMode::kNone;
    Setpoint sp;
    uint8_t paper_branches = 0;
    bool threat = false;     // avoid: on a collision course inside the horizon
    // avoid: the same on the estimated closing speed (threat takes it 2 sigma faster, so a new
    // track, whose speed is unknown, is always one).
    bool threat_nominal = false;
    // avoid: opening now (at the worst-case closing speed, or on the estimate while no threat
    // at the worst case), behind the way the vehicle resumes when handed back, and no threat at
    // the worst case once it flies that way again: the encounter is over.
    bool passed = false;
    bool dead_zone = false;  // track: target centred, lateral/vertical corrections suppressed
};

// What the avoid law may fly: the speed limit, and the vehicle's climb and descent
// (LimitParams). An escape's vertical part is weighed by how fast the vehicle can fly it
// against the speed limit (climb_mps / speed_mps up, descent_mps / speed_mps down, at most 1):
// the side an escape takes is where it gains the most miss distance in the time left. Built
// from a speed alone (implicitly, as the law's unit tests do), every direction flies at that
// speed.
struct SpeedBudget {
    float speed_mps;
    float climb_mps;
    float descent_mps;
    // Implicit on purpose: a plain speed is the common case.
    SpeedBudget(float speed) noexcept : speed_mps(speed), climb_mps(speed), descent_mps(speed) {}
    SpeedBudget(float speed, float climb, float descent) noexcept
        : speed_mps(speed), climb_mps(climb), descent_mps(descent) {}
    explicit SpeedBudget(const LimitParams& l) noexcept
        : SpeedBudget(l.speed_max_mps, l.climb_max_mps, l.descent_max_mps) {}
};

// Algorithm 2 exactly as printed, on the raw detection (x_D, y_D, z_D) and the heading in
// degrees; x_I, y_I are centre_modified. Branches overwrite each other in line order.
LawOutput paperLaw(const CameraMeasurement& m, float heading_deg, bool has_net,
                   const LawParams& p) noexcept;

// What the avoid law keeps from one step to the next for the threat it is escaping: the side
// it chose (so a noisy miss vector does not swap sides every step) and that it is a threat.
struct AvoidMemory {
    uint16_t id = 0;
    bool engaged = false;
    Vec3f dir_ned = Vec3f::Zero();
    // The range the primary target last closed to by a tenth, and when: a target that has not
    // closed by that much for a few seconds holds off, whatever its range rate reads. Kept
    // across the escape's own resets (an opening target ends the escape, not the watch).
    float held_range_m = 0.0f;
    uint64_t held_since_us = 0;
};

// Avoid: escape velocity out of the collision cone, away from the predicted closest-approach
// point, scaled by urgency; forward speed held, closing speed capped. The budget's speed is
// spent on the escape first (the closing speed gives way, not the escape); its climb and
// descent weigh which way the escape goes.
// With memory (kept by the caller per encounter), the threat is held while it still closes
// and its predicted miss stays under twice the radius, and the escape keeps its side unless
// the predicted closest approach moves a metre onto that side. v_resume_ned_mps is the velocity
// the vehicle flies again once handed back (its mission's; null: the velocity now): a threat
// the escape alone makes open, or one still ahead on that way, is not passed. Behind a target
// that recedes and has held its range off for a few seconds (one being overtaken), the vehicle
// flies that resumed velocity instead of holding its escape, its closing speed capped and with
// just the escape the worst case still needs, so it passes the target instead of trailing it.
LawOutput avoidLaw(const TargetState& t, const Vec3f& v_own_ned_mps, float heading_rad,
                   const LawParams& p, const SpeedBudget& budget, AvoidMemory* memory = nullptr,
                   const Vec3f* v_resume_ned_mps = nullptr) noexcept;

// Track: parallel navigation toward the target with an approach speed scheduled on range down
// to the net distance; the central S_x x S_y box suppresses lateral/vertical corrections.
LawOutput trackLaw(const TargetState& t, float heading_rad, const LawParams& p) noexcept;

// The corrected profile's dispatcher: has_net -> track, no net -> avoid.
LawOutput correctedLaw(const TargetState& t, const Vec3f& v_own_ned_mps, float heading_rad,
                       bool has_net, const LawParams& p, const SpeedBudget& budget,
                       AvoidMemory* memory = nullptr,
                       const Vec3f* v_resume_ned_mps = nullptr) noexcept;

}  // namespace guidance
