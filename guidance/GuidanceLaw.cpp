// SPDX-License-Identifier: MIT
#include "guidance/GuidanceLaw.hpp"

#include <cmath>

namespace guidance {
namespace {

constexpr float kHeadOnMiss_m = 0.05f;  // below this the escape side is chosen, not measured
// A predicted miss this much smaller than the radius is noise at detection ranges (the range
// rate is the least certain state): the side is then chosen by rule, not by the estimate.
constexpr float kAmbiguousMissFrac = 0.3f;
constexpr float kSideFlip_m = 1.0f;  // the latched side swaps only past this much evidence
constexpr float kHoldMissFactor = 2.0f;  // a held threat is released beyond this x radius
constexpr float kThreatSigma = 2.0f;     // closing speed judged this many sigma faster
constexpr float kResumeMin_mps = 0.5f;  // slower than this, the resumed flight has no direction
constexpr float kHeldOffFrac = 0.1f;  // closing by less than this fraction of the range ...
constexpr uint64_t kHeldOffUs = 3000000;  // ... for this long: the target holds off
constexpr float kHeldOffJumpFrac = 0.25f;  // a range this much beyond the watch's: another target
// The track law's dead zone in metres, as a fraction of the net's half size on each axis.
// Inside it the target's own estimated velocity still drives the vehicle, and vertically that
// is the filter's noisiest state across the LOS: a level target read 0.4-0.95 m/s up or down
// at 5-20 m. With half the half-height (0.25 m) the vehicle walked 0.43 m off a level target
// before the correction came back, past the net's 0.5 m with the last metre blind (the demo
// with the real detector, seed 7). A quarter (0.125 m) brings it back sooner. Dropping the
// vertical velocity inside the dead zone instead lost a target climbing at 0.5 m/s
// (track_climb) in 2 of 20 runs.
constexpr float kDeadZoneSideFrac = 0.5f;
constexpr float kDeadZoneVertFrac = 0.25f;

float clampf(float v, float lo, float hi) noexcept { return v < lo ? lo : (v > hi ? hi : v); }

// How much of an escape's vertical part counts, up or down: the vehicle flies it at its climb
// or descent rate, not at the speed limit, so it gains miss distance that much slower.
float verticalWeight(float vertical_mps, float speed_mps) noexcept {
    if (!(speed_mps > 0.0f) || !(vertical_mps < speed_mps)) return 1.0f;
    return vertical_mps > 0.0f ? vertical_mps / speed_mps : 0.0f;
}

// Escape direction: away from the predicted closest-approach point, across the line of sight,
// its vertical part weighed by the climb or descent the vehicle has. Unweighed, the vertical
// velocity noise of a young head-on track sent the vehicle down at its 1.5 m/s instead of
// sideways at 5 (headon_12mps, docs/detector.md, "The track threshold with this model").
Vec3f escapeDirection(const Vec3f& r_ca, const Vec3f& u_los, float heading_rad,
                      float ambiguous_m, const SpeedBudget& budget) noexcept {
    Vec3f d = -(r_ca - u_los * r_ca.dot(u_los));
    d.z() *= d.z() < 0.0f ? verticalWeight(budget.climb_mps, budget.speed_mps)
                          : verticalWeight(budget.descent_mps, budget.speed_mps);
    if (d.norm() >= ambiguous_m && d.norm() >= kHeadOnMiss_m) return d.normalized();
    // Dead head-on: no side is better, so break right (the rule of the air), across the LOS.
    Vec3f right(-u_los.y(), u_los.x(), 0.0f);
    if (right.norm() < 1e-3f) right = Vec3f(-std::sin(heading_rad), std::cos(heading_rad), 0.0f);
    return right.normalized();
}

// Over the speed budget, shorten the part along the LOS before the part across it, so the
// speed limit does not scale the escape down with everything else.
Vec3f prioritiseEscape(const Vec3f& v, const Vec3f& u_los, float budget) noexcept {
    if (!(v.norm() > budget)) return v;
    const Vec3f along = u_los * v.dot(u_los);
    const Vec3f across = v - along;
    const float across_len = across.norm();
    if (across_len >= budget) return across * (budget / across_len);
    const float along_len = along.norm();
    const float room = std::sqrt(budget * budget - across_len * across_len);
    return across + (along_len > room ? along * (room / along_len) : along);
}

// The encounter as the avoid law judges it: the closing speed taken kThreatSigma standard
// deviations faster than estimated (the range rate is the filter's least certain state at
// detection ranges, where a 12 m/s closure first reads as 1-3 m/s), and the time to go and
// miss that follow. The bearing rate, which the filter knows well, sets the miss.
struct Approach {
    float closing_mps;
    float tca_s;
    float miss_m;
    Vec3f r_ca_m;
};

Approach worstApproach(const TargetState& t, const Vec3f& u) noexcept {
    Approach a{};
    const float closing_est = -u.dot(t.v_rel_ned_mps);
    a.closing_mps = closing_est + kThreatSigma * t.closing_sigma_mps;
    if (!(a.closing_mps > 0.0f)) return a;
    const Vec3f v_across = t.v_rel_ned_mps + u * closing_est;
    a.tca_s = t.range_m / a.closing_mps;
    a.r_ca_m = v_across * a.tca_s;
    a.miss_m = a.r_ca_m.norm();
    return a;
}

// Passed for good (the caller has seen it open at the velocity now, or at least on the estimate
// and no threat at the worst case): behind the way the vehicle resumes, and no threat, even at
// the worst-case closing speed, once it flies that way again (opening, or a closest approach
// beyond the horizon or twice the radius away: a target left abeam). The velocity estimate alone is not enough: early in a track a 35 m stadiametric range
// can read a hovering target as receding faster than the vehicle approaches. Being behind is
// geometry, read from the bearing the filter knows well. A vehicle that resumes hovering has
// no way to be behind: it waits for t_R, as before.
bool passedForGood(const TargetState& t, const Vec3f& u, const Vec3f& v_own_ned_mps,
                   const Vec3f& v_resume_ned_mps, const LawParams& p) noexcept {
    const float resume_mps = v_resume_ned_mps.norm();
    if (!(resume_mps >= kResumeMin_mps) || u.dot(v_resume_ned_mps) > 0.0f) return false;
    TargetState resumed = t;
    resumed.v_rel_ned_mps = t.v_rel_ned_mps + (v_own_ned_mps - v_resume_ned_mps);
    const Approach a = worstApproach(resumed, u);
    if (!(a.closing_mps > 0.0f)) return true;
    return a.tca_s > p.avoid_horizon_s || a.miss_m >= kHoldMissFactor * p.avoid_radius_m;
}

// The escape side for this encounter: chosen once (away from the predicted closest approach,
// or to the right when the estimate cannot tell), kept across the current LOS, and swapped
// only when the closest approach is predicted a metre onto the chosen side.
Vec3f latchedEscape(const TargetState& t, const Vec3f& r_ca, const Vec3f& u, float heading_rad,
                    const LawParams& p, const SpeedBudget& budget, AvoidMemory* memory) noexcept {
    const float ambiguous_m = kAmbiguousMissFrac * p.avoid_radius_m;
    if (memory == nullptr) return escapeDirection(r_ca, u, heading_rad, kHeadOnMiss_m, budget);
    if (memory->engaged) {
        Vec3f d = memory->dir_ned - u * memory->dir_ned.dot(u);
        const float side = r_ca.dot(memory->dir_ned);
        if (d.norm() > 0.1f && side < kSideFlip_m) {
            memory->dir_ned = d.normalized();
            return memory->dir_ned;
        }
    }
    memory->id = t.id;
    memory->engaged = true;
    memory->dir_ned = escapeDirection(r_ca, u, heading_rad, ambiguous_m, budget);
    return memory->dir_ned;
}

// The most the vehicle may fly toward a threat: the closing speed is what is capped, so a
// target that recedes (at the worst case) adds what it recedes at, and an approaching one
// (head-on, crossing) nothing. Capping the own speed instead matches that of a slower target
// flying the same way and trails it for good.
float towardMax(const LawParams& p, float recede_worst_mps) noexcept {
    return p.avoid_closing_max_mps + (recede_worst_mps > 0.0f ? recede_worst_mps : 0.0f);
}

// Cuts v's speed toward the threat (along u) to toward_max; true when it was over.
bool capToward(Vec3f& v, const Vec3f& u, float toward_max) noexcept {
    const float toward = v.dot(u);
    if (!(toward > toward_max)) return false;
    v -= u * (toward - toward_max);
    return true;
}

// Velocity along the escape dir that puts the closest approach avoid_radius onto its far side
// by the time to go (urgency saturating at min_time_to_go); 0 once it is already that far.
// Only the miss along the escape counts: the part across it is mostly the filter's velocity
// noise (1 m/s for 3 s reads as a 3 m miss), not separation gained.
float escapeShortfall(const Approach& a, const Vec3f& dir, const LawParams& p) noexcept {
    const float t_go = a.tca_s > p.min_time_to_go_s ? a.tca_s : p.min_time_to_go_s;
    const float s_away = -a.r_ca_m.dot(dir);
    return s_away < p.avoid_radius_m ? (p.avoid_radius_m - s_away) / t_go : 0.0f;
}

// Forgets the escape (its side and target), not the watch on the range.
void endEscape(AvoidMemory& memory) noexcept {
    memory.id = 0;
    memory.engaged = false;
    memory.dir_ned = Vec3f::Zero();
}

// Whether the target has held off (closed by less than kHeldOffFrac of its range for
// kHeldOffUs), kept in memory; without memory, never. The watch is on the primary target's
// range whichever track holds it: range noise splits one target into two tracks that take
// turns as the primary, and a watch per track restarted at every turn (the overtaking
// scenario, seed 3, ids 2 and 6 for 15 s). A nearer target closes the watch's range, a much
// farther one jumps it, and no target at all (avoidLaw) ends it: each restarts the watch.
bool heldOff(const TargetState& t, AvoidMemory* memory) noexcept {
    if (memory == nullptr) return false;
    if (memory->held_since_us == 0 || t.time_us < memory->held_since_us ||
        t.range_m < memory->held_range_m * (1.0f - kHeldOffFrac) ||
        t.range_m > memory->held_range_m * (1.0f + kHeldOffJumpFrac)) {
        memory->held_range_m = t.range_m;
        memory->held_since_us = t.time_us != 0 ? t.time_us : 1;
        return false;
    }
    return t.time_us - memory->held_since_us >= kHeldOffUs;
}

// Where the encounter allows it, the vehicle flies the way it resumes: the resumed velocity,
// its closing speed capped, plus the least velocity across the LOS that puts the worst-case
// closest approach avoid_radius onto the escape side. Holding the velocity instead, once the
// threat eases, keeps an escape built against an early, uncertain closing speed for good (in
// the overtaking scenario a 2.5 m/s sideways drift for 15 s, until the target left the frame).
Vec3f resumeClear(const TargetState& t, const Vec3f& u, const Vec3f& v_own, const Vec3f& v_resume,
                  float recede_worst_mps, float heading_rad, const LawParams& p,
                  const SpeedBudget& budget, AvoidMemory* memory) noexcept {
    TargetState resumed = t;
    resumed.v_rel_ned_mps = t.v_rel_ned_mps + (v_own - v_resume);
    Approach a = worstApproach(resumed, u);
    if (!(a.closing_mps > 0.0f) || a.tca_s > p.avoid_horizon_s || a.miss_m >= p.avoid_radius_m) {
        return v_resume;
    }
    Vec3f v = v_resume;
    if (capToward(v, u, towardMax(p, recede_worst_mps))) {
        resumed.v_rel_ned_mps = t.v_rel_ned_mps + (v_own - v);
        a = worstApproach(resumed, u);
        if (!(a.closing_mps > 0.0f)) return v;
    }
    const Vec3f dir = latchedEscape(resumed, a.r_ca_m, u, heading_rad, p, budget, memory);
    v += dir * escapeShortfall(a, dir, p);
    return prioritiseEscape(v, u, budget.speed_mps);
}

}  // namespace

LawOutput paperLaw(const CameraMeasurement& m, float heading_deg, bool has_net,
                   const LawParams& p) noexcept {
    LawOutput out;
    if (!m.valid || !m.range_valid) return out;
    const PaperXyz d = paperXyzOf(m);
    // Line 6: body-frame coordinates (x_b, y_b, z_b) = (z_D, x_D, y_D).
    const float x_b = d.z_d;
    const float y_b = d.x_d;
    const float z_b = d.y_d;
    const float phi = heading_deg * kPi / 180.0f;
    const float s_x_min = -p.s_x;
    const float s_x_max = p.s_x;
    const float s_y_min = -p.s_y;
    const float s_y_max = p.s_y;
    const float x_i = m.centre_x;
    const float y_i = m.centre_y;
    float n = 0.0f;  // line 8: set_velocity_ned(0, 0, 0)
    float e = 0.0f;
    float dd = 0.0f;
    if (!has_net) {
        n = p.k1 * std::sin(phi) * x_b;
        e = -p.k1 * std::cos(phi) * y_b;
        dd = p.k2 * z_b;
        out.paper_branches |= kBranchNoNet;
    }
    if (has_net && (x_i < s_x_min || x_i > s_x_max) && (y_i < s_y_min || y_i > s_y_max)) {
        n = -p.k1 * std::sin(phi) * x_b;
        e = p.k1 * std::cos(phi) * y_b;
        dd = p.k_net * z_b;
        out.paper_branches |= kBranchNetOutside;
    }
    if (has_net && (x_i > s_x_min || x_i < s_x_max)) {
        n = 0.0f;
        e = 0.0f;
        dd = p.k_net * z_b;
        out.paper_branches |= kBranchNetX;
    }
    if (has_net && (y_i > s_y_min || y_i < s_y_max)) {
        n = -p.k1 * std::sin(phi) * x_b;
        e = p.k1 * std::cos(phi) * y_b;
        dd = 0.0f;
        out.paper_branches |= kBranchNetY;
    }
    out.valid = true;
    out.mode = has_net ? LawMode::kTrack : LawMode::kAvoid;
    out.sp.v_ned_mps = Vec3f(n, e, dd);
    out.sp.yaw_rad = phi;  // the paper commands velocity only; the heading is held
    return out;
}

LawOutput avoidLaw(const TargetState& t, const Vec3f& v_own_ned_mps, float heading_rad,
                   const LawParams& p, const SpeedBudget& budget, AvoidMemory* memory,
                   const Vec3f* v_resume_ned_mps) noexcept {
    LawOutput out;
    if (!t.valid || !(t.range_m > 1e-3f)) {
        if (memory != nullptr) memory->held_since_us = 0;  // no target: the watch ends
        return out;
    }
    out.valid = true;
    out.mode = LawMode::kAvoid;
    out.sp.yaw_rad = azimuthOf(t.r_ned_m);  // keep the threat in the camera
    const Vec3f u = t.r_ned_m / t.range_m;
    const Approach a = worstApproach(t, u);
    out.threat_nominal =
        t.tca_s > 0.0f && t.tca_s <= p.avoid_horizon_s && t.miss_m < p.avoid_radius_m;
    const bool same = memory != nullptr && memory->engaged && memory->id == t.id;
    if (memory != nullptr && !same) endEscape(*memory);
    const Vec3f& v_resume = v_resume_ned_mps != nullptr ? *v_resume_ned_mps : v_own_ned_mps;
    // The target's own speed away along the LOS: estimated, and at the worst case.
    const float recede_mps = v_own_ned_mps.dot(u) + u.dot(t.v_rel_ned_mps);
    const float recede_worst_mps = v_own_ned_mps.dot(u) - a.closing_mps;
    // A target that flies away ahead (one being overtaken) is no reason to hold an escape:
    // the vehicle flies its resumed way clear of it. Others (head-on, crossing) hold. The
    // range rate alone cannot tell them apart: at 22 m a stadiametric filter has read an
    // 8 m/s head-on target as receding at 1.8 m/s, 1.4 m/s sigma. So the range must also have
    // held off, closing by less than kHeldOffFrac of itself, for kHeldOffUs.
    const bool receding = recede_mps > kResumeMin_mps && heldOff(t, memory);
    if (!(a.closing_mps > 0.0f)) {
        if (memory != nullptr) endEscape(*memory);  // passed: the escape is over
        out.passed = passedForGood(t, u, v_own_ned_mps, v_resume, p);
        // Opening: hold the forward speed, stop any sideways or vertical drift.
        const Vec3f fwd(std::cos(heading_rad), std::sin(heading_rad), 0.0f);
        out.sp.v_ned_mps = fwd * v_own_ned_mps.dot(fwd);
        if (!out.passed && receding) {
            out.sp.v_ned_mps = resumeClear(t, u, v_own_ned_mps, v_resume, recede_worst_mps,
                                           heading_rad, p, budget, memory);
        }
        return out;
    }
    out.threat = (a.tca_s <= p.avoid_horizon_s && a.miss_m < p.avoid_radius_m) ||
                 (same && a.miss_m < kHoldMissFactor * p.avoid_radius_m);
    if (!out.threat || (receding && a.tca_s > p.avoid_horizon_s)) {
        // No threat, or a receding one held only by the hysteresis while its closest approach
        // is beyond the horizon: hold the velocity, or, behind a receding target, fly on.
        if (!out.threat) {
            // Opening on the estimate, closing only within its uncertainty (a stadiametric
            // range rate stays uncertain): passed all the same once it is behind for good.
            const bool opening_est = !(-u.dot(t.v_rel_ned_mps) > 0.0f);
            out.passed = opening_est && passedForGood(t, u, v_own_ned_mps, v_resume, p);
        }
        out.sp.v_ned_mps = receding ? resumeClear(t, u, v_own_ned_mps, v_resume, recede_worst_mps,
                                                  heading_rad, p, budget, memory)
                                    : v_own_ned_mps;
        return out;
    }
    // Closing within the horizon: hold the current velocity (the escape so far is part of
    // it), cap the closing speed, and add what the miss distance still lacks.
    Vec3f v = v_own_ned_mps;
    // Only a target that has held off adds its recession: early in a track the filter has
    // read a 12 m/s head-on target as receding at 10 m/s, 5 m/s sigma, still receding at
    // the worst case.
    (void)capToward(v, u, towardMax(p, receding ? recede_worst_mps : 0.0f));
    const Vec3f dir = latchedEscape(t, a.r_ca_m, u, heading_rad, p, budget, memory);
    // What the escape still lacks; k1 and k2 scale its horizontal and vertical parts (urgency
    // grows as the time to go shrinks).
    const float dv = escapeShortfall(a, dir, p);
    v += Vec3f(p.k1 * dv * dir.x(), p.k1 * dv * dir.y(), p.k2 * dv * dir.z());
    out.sp.v_ned_mps = prioritiseEscape(v, u, budget.speed_mps);
    return out;
}

LawOutput trackLaw(const TargetState& t, float heading_rad, const LawParams& p) noexcept {
    LawOutput out;
    if (!t.valid || !(t.range_m > 1e-3f)) return out;
    out.valid = true;
    out.mode = LawMode::kTrack;
    out.sp.yaw_rad = azimuthOf(t.r_ned_m);  // keep the target centred in the camera
    const Vec3f u = t.r_ned_m / t.range_m;
    // Parallel navigation (PN's ideal): match the target's velocity, which holds the LOS
    // still, and close along the LOS at a speed scheduled on range down to the net distance.
    const float v_app =
        clampf(p.k_net * (t.range_m - p.net_distance_m), p.approach_min_mps, p.approach_max_mps);
    // Closing along the LOS shrinks the sideways and vertical offset only in proportion to
    // the range, so a target 1 m high at 4 m is still 0.4 m high at the net, the edge of a
    // 1 m tall zone. k1 and k2 add an alignment across the heading that closes the offset
    // faster than the range (1.5 /s: 1 m of offset asks for 1.5 m/s).
    const Mat3f r_bn = rotationBodyToNedByHeading(heading_rad).transpose();
    const Vec3f off_body = r_bn * t.r_ned_m;
    Vec3f body = r_bn * (u * v_app);
    body.y() += p.k1 * off_body.y();
    body.z() += p.k2 * off_body.z();
    const CameraMeasurement& m = t.last_meas;
    if (m.valid) {
        // Dead zone: a centred target needs no sideways or vertical correction (paper
        // requirement 3); each axis of the image box releases its own correction. The image
        // box alone is not enough near the net: at 5 m, 40 % of the half-frame is 1.2 m
        // sideways and 0.9 m vertically, outside a 2 m x 1 m net. An axis is only left alone
        // while the target is also within a fraction of the net's half-size on it.
        const bool in_x = std::fabs(m.centre_x) <= p.s_x &&
                          std::fabs(off_body.y()) <= kDeadZoneSideFrac * p.net_half_width_m;
        const bool in_y = std::fabs(m.centre_y) <= p.s_y &&
                          std::fabs(off_body.z()) <= kDeadZoneVertFrac * p.net_half_height_m;
        if (in_x) body.y() = 0.0f;
        if (in_y) body.z() = 0.0f;
        out.dead_zone = in_x && in_y;
    }
    const Vec3f corr = r_bn.transpose() * body;
    out.sp.v_ned_mps = t.v_target_ned_mps + corr;
    return out;
}

LawOutput correctedLaw(const TargetState& t, const Vec3f& v_own_ned_mps, float heading_rad,
                       bool has_net, const LawParams& p, const SpeedBudget& budget,
                       AvoidMemory* memory, const Vec3f* v_resume_ned_mps) noexcept {
    if (has_net && memory != nullptr) memory->held_since_us = 0;  // the watch is the avoid law's
    return has_net ? trackLaw(t, heading_rad, p)
                   : avoidLaw(t, v_own_ned_mps, heading_rad, p, budget, memory,
                              v_resume_ned_mps);
}

}  // namespace guidance
