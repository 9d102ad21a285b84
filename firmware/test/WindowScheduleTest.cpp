// SPDX-License-Identifier: MIT
// Where the detector looks: search windows that cover the frame centre first, a window on the
// tracked target two frames in three, whole frames for near targets and small cameras.
#include <cmath>
#include <set>
#include <utility>

#include "firmware/detect/WindowSchedule.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

namespace {

bool isWhole(const vision::Roi& r) { return r.width_px == 0 && r.height_px == 0; }

fw::WindowSchedule vgaSchedule() {
    fw::WindowSchedule s;
    s.configure(640, 480, 320, 240);
    return s;
}

// A far target (8 px wide at full resolution) predicted at (u, v), fresh.
fw::WindowHint farTargetAt(float u, float v) {
    fw::WindowHint h;
    h.valid = true;
    h.u = u;
    h.v = v;
    h.side = 8.0f / 640.0f;
    h.time_us = 1000;
    return h;
}

// Nine frames on the hint; every window must be `want` (origin and size). Returns how many.
int windowsOver9Frames(fw::WindowSchedule& s, const fw::WindowHint& h, const vision::Roi& want) {
    int windows = 0;
    for (int k = 0; k < 9; ++k) {
        const vision::Roi r = s.next(&h, 2000);
        if (isWhole(r)) continue;
        ++windows;
        CHECK_EQUAL(want.x_px, r.x_px);
        CHECK_EQUAL(want.y_px, r.y_px);
        CHECK_EQUAL(want.width_px, r.width_px);
        CHECK_EQUAL(want.height_px, r.height_px);
    }
    return windows;
}

}  // namespace

TEST_GROUP(WindowSchedule){};

TEST(WindowSchedule, WithNothingTrackedEveryFrameIsWholeUnlessSearchIsOn) {
    fw::WindowSchedule s = vgaSchedule();
    const fw::WindowHint none;  // the default: target windows only
    for (int k = 0; k < 6; ++k) CHECK(isWhole(s.next(&none, 1000)));
    CHECK_EQUAL(0u, s.searchWindows());
}

TEST(WindowSchedule, WithNothingTrackedEveryOtherFrameSearchesAWindowCentreFirst) {
    fw::WindowSchedule s = vgaSchedule();
    fw::WindowHint none;  // enabled, searching, no target
    none.search = true;
    std::set<std::pair<uint32_t, uint32_t>> origins;
    bool covered[480][640] = {};
    for (int k = 0; k < 18; ++k) {
        const vision::Roi r = s.next(&none, 1000);
        // THEN the whole frame and a search window alternate
        CHECK_EQUAL(k % 2 == 0, isWhole(r));
        if (isWhole(r)) continue;
        if (k == 1) {  // the first search window is the centre one
            CHECK_EQUAL(160u, r.x_px);
            CHECK_EQUAL(120u, r.y_px);
        }
        CHECK_EQUAL(320u, r.width_px);
        CHECK_EQUAL(240u, r.height_px);
        CHECK(r.x_px + r.width_px <= 640u && r.y_px + r.height_px <= 480u);
        CHECK_EQUAL(0u, r.x_px % 2u);
        origins.insert({r.x_px, r.y_px});
        for (uint32_t y = r.y_px; y < r.y_px + r.height_px; ++y)
            for (uint32_t x = r.x_px; x < r.x_px + r.width_px; ++x) covered[y][x] = true;
    }
    // AND nine distinct, overlapping windows cover every pixel of the frame
    CHECK_EQUAL(9u, origins.size());
    int uncovered = 0;
    for (const auto& row : covered)
        for (bool c : row) uncovered += c ? 0 : 1;
    CHECK_EQUAL(0, uncovered);
    CHECK_EQUAL(9u, s.wholeFrames());
    CHECK_EQUAL(9u, s.searchWindows());
}

TEST(WindowSchedule, ASmallTrackedTargetGetsAWindowTwoFramesInThree) {
    fw::WindowSchedule s = vgaSchedule();
    // GIVEN a far target predicted near the right edge, 8 px wide at full resolution
    const fw::WindowHint h = farTargetAt(0.95f, 0.5f);
    // THEN two frames in three are a window that holds it, clamped inside the frame
    CHECK_EQUAL(6, windowsOver9Frames(s, h, vision::Roi{320, 120, 320, 240}));
    CHECK_EQUAL(6u, s.targetWindows());
    // AND a prediction older than 0.3 s is not followed: the search resumes
    const vision::Roi stale = s.next(&h, 1000 + fw::WindowSchedule::kHintMaxAgeUs + 1);
    const vision::Roi stale2 = s.next(&h, 1000 + fw::WindowSchedule::kHintMaxAgeUs + 2);
    CHECK_EQUAL(6u, s.targetWindows());
    CHECK(isWhole(stale) || isWhole(stale2));
}

TEST(WindowSchedule, TheDefaultModelsInputOnTheVgaCameraStillGetsWindows) {
    // GIVEN the default model's 448x336 input on the 640x480 camera (1.43 times: more than 1.4)
    fw::WindowSchedule s;
    s.configure(640, 480, 448, 336);
    // AND a far target predicted near the bottom-left corner, 8 px wide at full resolution
    const fw::WindowHint h = farTargetAt(0.05f, 0.95f);
    // THEN two frames in three are a model-sized window on it, clamped inside the frame
    CHECK_EQUAL(6, windowsOver9Frames(s, h, vision::Roi{0, 144, 448, 336}));
    // AND a camera just under 1.4 times that input gets none
    fw::WindowSchedule under;
    under.configure(626, 470, 448, 336);
    for (int k = 0; k < 6; ++k) CHECK(isWhole(under.next(&h, 2000)));
}

TEST(WindowSchedule, NearTargetsSmallCamerasAndTheSwitchKeepTheWholeFrame) {
    // GIVEN a target 150 px wide (the whole-frame view shows it at 75 px)
    fw::WindowSchedule s = vgaSchedule();
    fw::WindowHint h;
    h.valid = true;
    h.u = h.v = 0.5f;
    h.side = 150.0f / 640.0f;
    for (int k = 0; k < 6; ++k) CHECK(isWhole(s.next(&h, 0)));
    // AND a camera under 1.4 times the model input, and DET_WINDOWS off
    fw::WindowSchedule small;
    small.configure(400, 300, 320, 240);
    fw::WindowHint none;
    fw::WindowHint off;
    off.enabled = false;
    fw::WindowSchedule vga = vgaSchedule();
    for (int k = 0; k < 6; ++k) {
        CHECK(isWhole(small.next(&none, 0)));
        CHECK(isWhole(vga.next(&off, 0)));
        CHECK(isWhole(vga.next(nullptr, 0)));
    }
}

TEST(WindowSchedule, AZoomUnderOneCutsALargerWindowForTheModelToShrink) {
    // GIVEN the default model's 448x336 input on the 640x480 camera and a far target near the
    // bottom-left corner, with DET_WIN_ZOOM 0.85
    fw::WindowSchedule s;
    s.configure(640, 480, 448, 336);
    fw::WindowHint h = farTargetAt(0.05f, 0.95f);
    h.zoom = 0.85f;
    // THEN its windows are 448 / 0.85 by 336 / 0.85 (an even width), clamped inside the frame
    CHECK_EQUAL(6, windowsOver9Frames(s, h, vision::Roi{0, 85, 526, 395}));
    // AND a zoom that would need more than the frame gets the frame's size
    fw::WindowSchedule wide;
    wide.configure(640, 480, 448, 336);
    h.zoom = 0.5f;
    CHECK_EQUAL(6, windowsOver9Frames(wide, h, vision::Roi{0, 0, 640, 480}));
    // AND a zoom out of (0, 1] or not a number shows the camera's own pixels, as the default does
    for (const float bad : {0.0f, -1.0f, 1.5f, std::nanf("")}) {
        fw::WindowSchedule own;
        own.configure(640, 480, 448, 336);
        h.zoom = bad;
        CHECK_EQUAL(6, windowsOver9Frames(own, h, vision::Roi{0, 144, 448, 336}));
    }
}
