// SPDX-License-Identifier: MIT
// The static-allocation proof: after App::init() the module must not touch the heap, whatever
// the executive does — every task working, overruns, frame slips, a lost link, a lost camera.
#include <Eigen/Core>
#include <cstdlib>

#include "firmware/App.hpp"
#include "guidance/ParamTable.hpp"
#include "firmware/Log.hpp"
#include "hal/fake/BytePipe.hpp"
#include "hal/fake/DatagramPipe.hpp"
#include "hal/fake/PatternCamera.hpp"
#include "hal/fake/SteppedClock.hpp"
#include "hal/params/ParamSaveStatic.hpp"
#include "test/no_heap/FaultyDevices.hpp"
#include "test/no_heap/HeapGuard.hpp"
#include "test/no_heap/ScriptedAutopilot.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

namespace {

uint32_t g_logLines = 0;
void countingSink(fw::Severity, const char*, void*) { ++g_logLines; }

// The rig is static, like the App on the Pi: nothing of it lives on the heap.
struct Rig {
    hal::fake::SteppedClock clock{0};
    hal::fake::BytePipe<8192> link;
    // One frame a second: each is a full int8 inference (on the stepped clock a slice does not
    // end by time, so an inference completes within a frame or two).
    hal::fake::PatternCamera pattern{clock, 640, 480, 1000000};
    no_heap::FlakySerial serial{link.endA(), 997, 40};
    no_heap::StallingCamera camera{pattern, clock, 500, 14000};
    hal::fake::DatagramPipe<8, 1024> detections;
    no_heap::ScriptedAutopilot px4;
    fw::App app{fw::AppHal{clock, serial, camera, &detections.receiver()}, fw::AppConfig{}};
};
Rig g_rig;

}  // namespace

TEST_GROUP(NoHeap) {
    void teardown() override {
        heap_guard::disarm();
        Eigen::internal::set_is_malloc_allowed(true);
    }
};

TEST(NoHeap, GuardSeesMallocAndNew) {
    // GIVEN an armed guard, WHEN something allocates, THEN it is counted (the proof can fail)
    heap_guard::arm();
    void* volatile p = std::malloc(32);
    int* volatile q = new int(7);
    heap_guard::disarm();
    LONGS_EQUAL(2, heap_guard::allocations());
    delete q;
    std::free(p);
}

TEST(NoHeap, TenThousandCyclesAfterInitAllocateNothing) {
    fw::setLogSink(countingSink, nullptr);
    CHECK(g_rig.app.init() == common::Status::kOk);
    bool saved = false;
    char save_error[256] = "";
    // WHEN the guard is armed and 10,000 minor frames run against a scripted autopilot and
    // detector (telemetry, heartbeats, mode acks, a target that comes and goes)
    heap_guard::arm();
    Eigen::internal::set_is_malloc_allowed(false);
    for (int cycle = 0; cycle < 10000; ++cycle) {
        g_rig.px4.step(g_rig.clock.nowUs(), g_rig.link.endB(), g_rig.detections.sender());
        g_rig.app.runFrame();
        if (cycle == 5000) {  // persisting a ground station's change, as kestrel does in flight
            saved = hal::params::saveParamFileStatic("/tmp/kestrel-no-heap.params", g_rig.app.paramServer(),
                                                     save_error, sizeof save_error);
        }
    }
    Eigen::internal::set_is_malloc_allowed(true);
    heap_guard::disarm();

    // THEN nothing was allocated or freed
    LONGS_EQUAL(0, heap_guard::allocations());
    LONGS_EQUAL(0, heap_guard::deallocations());
    // AND every task really worked, and the faults really happened
    const fw::App& app = g_rig.app;
    CHECK(app.executive().framesRun() >= 10000);
    CHECK(app.mavRx().bytesIn() > 100000);
    CHECK(app.mavRx().readErrors() > 0);
    CHECK(app.mavRx().parser().stats().frames_ok > 10000);
    CHECK(app.detectionsIn().accepted() > 500);
    CHECK(app.heartbeat().sent() >= 90);
    CHECK(app.gnc().setpointsSent() > 100);
    CHECK(app.gnc().modeRequests() >= 2);
    CHECK(g_rig.px4.modeCommands() >= 2);
    CHECK(g_rig.px4.setpoints() > 100);
    CHECK(g_rig.px4.paramValues() > guidance::paramCount());  // the listing and the set's echo
    CHECK(g_rig.app.paramServer().changeCount() >= 1);
    CHECK_TEXT(saved, save_error);
    CHECK(app.camera().frames() > 80);
    CHECK(app.camera().errors() > 0);
    CHECK(app.detect().inferences() > 80);  // full inferences under the guard
    CHECK(app.health().reports() >= 90);
    CHECK(app.executive().frameSlips() > 0);
    uint64_t overruns = 0;
    for (size_t i = 0; i < app.executive().taskCount(); ++i) overruns += app.executive().stats(i).overruns;
    CHECK(overruns > 0);
    CHECK(g_logLines > 100);
}
