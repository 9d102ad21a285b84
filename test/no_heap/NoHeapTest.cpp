// SPDX-License-Identifier: MIT
// The static-allocation proof: after App::init() the module must not touch the heap, whatever
// the executive does — every task working, overruns, frame slips, a lost link, a lost camera.
#include <Eigen/Core>
#include <cstdlib>

#include "CppUTest/TestHarness.h"
#include "firmware/App.hpp"
#include "firmware/Log.hpp"
#include "hal/fake/BytePipe.hpp"
#include "hal/fake/PatternCamera.hpp"
#include "hal/fake/SteppedClock.hpp"
#include "test/no_heap/FaultyDevices.hpp"
#include "test/no_heap/HeapGuard.hpp"

namespace {

uint32_t g_logLines = 0;
void countingSink(fw::Severity, const char*, void*) { ++g_logLines; }

// The rig is static, like the App on the Pi: nothing of it lives on the heap.
struct Rig {
    hal::fake::SteppedClock clock{0};
    hal::fake::BytePipe<8192> link;
    hal::fake::PatternCamera pattern{clock, 640, 480, 33333};
    no_heap::FlakySerial serial{link.endA(), 997, 40};
    no_heap::StallingCamera camera{pattern, clock, 500, 14000};
    fw::App app{fw::AppHal{clock, serial, camera}};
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
    const uint8_t traffic[] = {0xFD, 9, 0, 0, 1, 1, 1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 0xAB, 0xCD};
    size_t echoed = 0;
    uint8_t sink[512];

    // WHEN the guard is armed and 10,000 minor frames run with the autopilot sending bytes
    heap_guard::arm();
    Eigen::internal::set_is_malloc_allowed(false);
    for (int cycle = 0; cycle < 10000; ++cycle) {
        size_t n = 0;
        (void)g_rig.link.endB().write(common::ConstByteSpan(traffic, sizeof traffic), n);
        (void)g_rig.link.endB().read(common::ByteSpan(sink), echoed);
        g_rig.app.runFrame();
    }
    Eigen::internal::set_is_malloc_allowed(true);
    heap_guard::disarm();

    // THEN nothing was allocated or freed
    LONGS_EQUAL(0, heap_guard::allocations());
    LONGS_EQUAL(0, heap_guard::deallocations());
    // AND every task really worked, and the faults really happened
    const fw::App& app = g_rig.app;
    CHECK(app.executive().framesRun() >= 10000);
    CHECK(app.serialRx().bytesIn() > 10000);
    CHECK(app.serialRx().readErrors() > 0);
    CHECK(app.camera().frames() > 1000);
    CHECK(app.camera().errors() > 0);
    CHECK(app.detect().job().completed() > 1000);
    CHECK(app.health().reports() >= 90);
    CHECK(app.executive().frameSlips() > 0);
    uint64_t overruns = 0;
    for (size_t i = 0; i < app.executive().taskCount(); ++i) overruns += app.executive().stats(i).overruns;
    CHECK(overruns > 0);
    CHECK(g_logLines > 100);
}
