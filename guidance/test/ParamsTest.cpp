// SPDX-License-Identifier: MIT
#include <cmath>
#include <cstring>
#include <limits>

#include "guidance/ParamTable.hpp"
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
        {[](Params& p) { p.positioning.confidence_min = 1.2f; }, "conf_min"},
        {[](Params& p) { p.limits.speed_max_mps = std::numeric_limits<float>::quiet_NaN(); },
         "lim_speed_mps"},
        {[](Params& p) { p.limits.alt_ceiling_m = p.limits.alt_floor_m; }, "lim_alt_max_m"},
        {[](Params& p) { p.tracker.confirm_m = 6; }, "trk_confirm_m"},
        {[](Params& p) { p.positioning.class_size[2].height_m = 0.0f; }, "cls2_h_m"},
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

TEST(Params, TableNamesFitMavlinkAndAreUnique) {
    // GIVEN the parameter table the parameter server will expose
    CHECK(paramCount() > 50);
    for (size_t i = 0; i < paramCount(); ++i) {
        const ParamInfo& info = paramInfo(i);
        // THEN every name fits MAVLink's 16-character param_id and finds its own row
        CHECK(std::strlen(info.name) <= 16);
        LONGS_EQUAL(i, paramIndex(info.name));
        // AND every default is inside its own range
        const float v = info.get(Params{});
        CHECK(v >= info.min && v <= info.max);
    }
    LONGS_EQUAL(paramCount(), paramIndex("no_such_param"));
}

TEST(Params, SetIsRangeCheckedAndAtomic) {
    Params p;
    const size_t k1 = paramIndex("k1");
    // GIVEN a value in range WHEN set THEN it lands in the struct
    CHECK(paramSet(p, k1, 2.5f));
    DOUBLES_EQUAL(2.5, p.law.k1, 1e-6);
    // AND an out-of-range or non-integral value is refused, leaving the struct alone
    CHECK_FALSE(paramSet(p, k1, 11.0f));
    CHECK_FALSE(paramSet(p, paramIndex("trk_confirm_n"), 4.5f));
    DOUBLES_EQUAL(2.5, p.law.k1, 1e-6);
    // AND a value that breaks a cross-constraint is refused too (M > N)
    CHECK_FALSE(paramSet(p, paramIndex("trk_confirm_m"), 6.0f));
    LONGS_EQUAL(3, p.tracker.confirm_m);
    // AND the profile and net travel as whole floats
    CHECK(paramSet(p, paramIndex("profile"), 0.0f));
    CHECK(p.profile == Profile::kPaper);
    CHECK(paramSet(p, paramIndex("has_net"), 1.0f));
    CHECK(p.has_net);
}
