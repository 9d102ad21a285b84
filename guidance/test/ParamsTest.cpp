// SPDX-License-Identifier: MIT
#include <cmath>
#include <cstring>
#include <limits>

#include "guidance/Params.hpp"

// CppUTest last: its operator new macros must not reach the placement new in Eigen.
#include "CppUTest/TestHarness.h"

using namespace guidance;

TEST_GROUP(Params){};

TEST(Params, DefaultsAreValid) {
    const ParamCheck c = validate(Params{});
    CHECK(c.ok);
    CHECK(c.bad_name == nullptr);
}

TEST(Params, EachBadValueIsNamed) {
    // GIVEN one value at a time set out of range
    struct Case {
        void (*spoil)(Params&);
        const char* name;
    };
    const Case cases[] = {
        {[](Params& p) { p.law.k1 = -1.0f; }, "k1"},
        {[](Params& p) { p.law.k_net = 50.0f; }, "k_net"},
        {[](Params& p) { p.law.s_x = 1.5f; }, "s_x"},
        {[](Params& p) { p.mode.t_d_s = -0.1f; }, "t_d_s"},
        {[](Params& p) { p.t_r_s = 0.0f; }, "t_r_s"},
        {[](Params& p) { p.positioning.confidence_min = 1.2f; }, "confidence_min"},
        {[](Params& p) { p.limits.speed_max_mps = std::numeric_limits<float>::quiet_NaN(); },
         "speed_max_mps"},
        {[](Params& p) { p.limits.alt_ceiling_m = p.limits.alt_floor_m; }, "alt_ceiling_m"},
        {[](Params& p) { p.tracker.confirm_m = 6; }, "confirm_m"},
        {[](Params& p) { p.positioning.class_size[2].height_m = 0.0f; }, "cls2_height_m"},
        {[](Params& p) { p.camera.cx_px = 700.0f; }, "cam_cx_px"},
        {[](Params& p) { p.profile = static_cast<Profile>(9); }, "profile"},
    };
    for (const Case& c : cases) {
        Params p;
        c.spoil(p);
        // WHEN validated
        const ParamCheck r = validate(p);
        // THEN it fails and names that value
        CHECK_FALSE(r.ok);
        STRCMP_EQUAL(c.name, r.bad_name);
    }
}
