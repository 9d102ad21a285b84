// SPDX-License-Identifier: MIT
#include <cmath>
#include <limits>
#include <random>

#include "guidance/SafetyLimits.hpp"

// CppUTest last: its operator new macros must not reach the placement new in Eigen.
#include "CppUTest/TestHarness.h"

using namespace guidance;

TEST_GROUP(SafetyLimits){};

TEST(SafetyLimits, RandomInputsNeverBreakSpeedOrAcceleration) {
    // GIVEN random setpoints, positions (inside and outside the fence), periods and the odd NaN
    const LimitParams lp;
    SafetyLimits lim(lp);
    std::mt19937 rng(20240601);
    std::uniform_real_distribution<float> vel(-30.0f, 30.0f);
    std::uniform_real_distribution<float> pos(-300.0f, 300.0f);
    std::uniform_real_distribution<float> alt(-80.0f, 5.0f);
    std::uniform_real_distribution<float> per(0.01f, 0.2f);
    std::uniform_int_distribution<int> dice(0, 49);
    Vec3f prev = Vec3f::Zero();
    lim.reset(prev);
    int fence_checked = 0;
    for (int i = 0; i < 20000; ++i) {
        Setpoint in;
        in.v_ned_mps = Vec3f(vel(rng), vel(rng), vel(rng));
        // half the time a small change, so the rate limit does not always saturate
        if (dice(rng) < 25) in.v_ned_mps = prev + in.v_ned_mps * 0.01f;
        in.yaw_rad = 0.3f;
        if (dice(rng) == 0) in.v_ned_mps.y() = std::numeric_limits<float>::quiet_NaN();
        const Vec3f p(pos(rng), pos(rng), alt(rng));
        const float dt = per(rng);
        uint8_t flags = 0;
        // WHEN limited
        const Setpoint out = lim.apply(in, p, dt, flags);
        // THEN the output is finite, inside the speed ball and within a_max * dt of the last
        CHECK(out.v_ned_mps.allFinite());
        CHECK(out.v_ned_mps.norm() <= lp.speed_max_mps + 1e-4f);
        CHECK(out.v_ned_mps.z() >= -lp.climb_max_mps - 1e-4f);  // NED: up is -z
        CHECK(out.v_ned_mps.z() <= lp.descent_max_mps + 1e-4f);
        CHECK((out.v_ned_mps - prev).norm() <= lp.accel_max_mps2 * dt + 1e-4f);
        // AND unless the rate limit held it back, it respects the fence and the altitude band:
        // within the lookahead bound, or (beyond a boundary, where the speed limit may not
        // allow the bound) heading back inside
        if ((flags & kLimitAccel) == 0 && (flags & kLimitNonFinite) == 0) {
            const float tau = lp.lookahead_s;
            const float v_n = out.v_ned_mps.x();
            const float v_d = out.v_ned_mps.z();
            const float n_hi = (lp.fence_north_max_m - p.x()) / tau;
            const float n_lo = (lp.fence_north_min_m - p.x()) / tau;
            const float d_hi = (-lp.alt_floor_m - p.z()) / tau;
            const float d_lo = (-lp.alt_ceiling_m - p.z()) / tau;
            CHECK(v_n <= n_hi + 1e-3f || (n_hi < 0.0f && v_n < 0.0f));
            CHECK(v_n >= n_lo - 1e-3f || (n_lo > 0.0f && v_n > 0.0f));
            CHECK(v_d <= d_hi + 1e-3f || (d_hi < 0.0f && v_d < 0.0f));
            CHECK(v_d >= d_lo - 1e-3f || (d_lo > 0.0f && v_d > 0.0f));
            ++fence_checked;
        }
        // AND a changed setpoint is always reported
        if ((out.v_ned_mps - in.v_ned_mps).norm() > 1e-4f || !in.v_ned_mps.allFinite()) {
            CHECK(flags != 0);
        }
        prev = out.v_ned_mps;
    }
    CHECK(fence_checked > 100);
    CHECK(lim.count(0) > 0);  // speed clamps were counted
}

TEST(SafetyLimits, FloorStopsDescentAndClimbsBackFromBelow) {
    // GIVEN a fast rate limit so only the altitude band acts
    LimitParams lp;
    lp.accel_max_mps2 = 20.0f;
    SafetyLimits lim(lp);
    lim.reset(Vec3f::Zero());
    Setpoint down;
    down.v_ned_mps = Vec3f(0.0f, 0.0f, 3.0f);
    uint8_t flags = 0;
    // WHEN descending 0.5 m above the 2 m floor
    Setpoint out = lim.apply(down, Vec3f(0.0f, 0.0f, -2.5f), 1.0f, flags);
    // THEN the descent is slowed so the floor is not reached within the lookahead
    DOUBLES_EQUAL(0.5 / lp.lookahead_s, out.v_ned_mps.z(), 1e-4);
    CHECK(flags & kLimitFloor);
    // AND below the floor the setpoint climbs
    out = lim.apply(down, Vec3f(0.0f, 0.0f, -1.0f), 1.0f, flags);
    CHECK(out.v_ned_mps.z() < 0.0f);
}

TEST(SafetyLimits, GeofenceBoxHoldsEachAxis) {
    LimitParams lp;
    lp.accel_max_mps2 = 20.0f;
    SafetyLimits lim(lp);
    lim.reset(Vec3f::Zero());
    Setpoint sp;
    sp.v_ned_mps = Vec3f(4.0f, -4.0f, 0.0f);
    uint8_t flags = 0;
    // GIVEN the vehicle 1 m inside the north fence and 0.5 m inside the west fence
    const Vec3f p(lp.fence_north_max_m - 1.0f, lp.fence_east_min_m + 0.5f, -20.0f);
    const Setpoint out = lim.apply(sp, p, 1.0f, flags);
    // THEN both axes are cut back and the clamp is reported
    DOUBLES_EQUAL(1.0, out.v_ned_mps.x(), 1e-4);
    DOUBLES_EQUAL(-0.5, out.v_ned_mps.y(), 1e-4);
    CHECK(flags & kLimitFence);
}

TEST(SafetyLimits, NonFiniteInputBrakesAndIsReported) {
    // GIVEN a stream flying 4 m/s north
    const LimitParams lp;
    SafetyLimits lim(lp);
    lim.reset(Vec3f(4.0f, 0.0f, 0.0f));
    Setpoint bad;
    bad.v_ned_mps = Vec3f(std::numeric_limits<float>::infinity(), 0.0f, 0.0f);
    uint8_t flags = 0;
    // WHEN the law hands over a non-finite setpoint
    const Setpoint out = lim.apply(bad, Vec3f(0.0f, 0.0f, -20.0f), 0.05f, flags);
    // THEN it brakes toward a hover within the acceleration limit, and says so
    CHECK(flags & kLimitNonFinite);
    DOUBLES_EQUAL(4.0 - lp.accel_max_mps2 * 0.05, out.v_ned_mps.x(), 1e-4);
}

TEST(SafetyLimits, ClimbAndDescentKeepToTheVehiclesOwn) {
    // GIVEN the defaults (speed 5 m/s, climb 3, descent 1.5) and no rate limit to speak of
    LimitParams lp;
    lp.accel_max_mps2 = 20.0f;
    SafetyLimits lim(lp);
    lim.reset(Vec3f::Zero());
    const Vec3f p(0.0f, 0.0f, -20.0f);
    uint8_t flags = 0;
    // WHEN the law asks for 4 m/s straight up THEN it gets the climb, flagged as speed
    Setpoint up;
    up.v_ned_mps = Vec3f(0.0f, 0.0f, -4.0f);
    Setpoint out = lim.apply(up, p, 1.0f, flags);
    DOUBLES_EQUAL(-3.0, out.v_ned_mps.z(), 1e-5);
    CHECK(flags & kLimitSpeed);
    // AND 3 m/s down gets the descent, the horizontal part untouched
    Setpoint down;
    down.v_ned_mps = Vec3f(2.0f, -1.0f, 3.0f);
    out = lim.apply(down, p, 1.0f, flags);
    DOUBLES_EQUAL(1.5, out.v_ned_mps.z(), 1e-5);
    DOUBLES_EQUAL(2.0, out.v_ned_mps.x(), 1e-5);
    DOUBLES_EQUAL(-1.0, out.v_ned_mps.y(), 1e-5);
    CHECK(flags & kLimitSpeed);
    // AND inside the band nothing is flagged
    Setpoint level;
    level.v_ned_mps = Vec3f(3.0f, 0.0f, -1.0f);
    out = lim.apply(level, p, 1.0f, flags);
    CHECK_EQUAL(0, flags);
    // AND a stream that starts from a vehicle sinking at 2.5 m/s starts from the descent limit
    lim.reset(Vec3f(0.0f, 0.0f, 2.5f));
    DOUBLES_EQUAL(1.5, lim.last().z(), 1e-5);
}
