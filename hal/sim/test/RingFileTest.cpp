// SPDX-License-Identifier: MIT
// The frame ring between processes: a publisher and a reader on a shared file, in one process.
#include <unistd.h>

#include <cstdio>
#include <cstring>

#include "hal/fake/SteppedClock.hpp"
#include "hal/sim/RingFile.hpp"

#include "CppUTest/TestHarness.h"

using common::Status;
using hal::sim::Image;
using hal::sim::RingFilePublisher;
using hal::sim::RingFileSource;
using hal::sim::SimCamera;

namespace {
constexpr uint32_t kW = 640, kH = 480, kBytes = kW * kH * 2;
uint8_t g_px[kBytes];
uint8_t g_out[kBytes];
}  // namespace

TEST_GROUP(RingFile) {
    char path[96];
    hal::fake::SteppedClock clock{0};
    hal::FrameBuffer fb;
    void setup() override {
        std::snprintf(path, sizeof path, "/tmp/kestrel-ring-test-%d", static_cast<int>(::getpid()));
        ::unlink(path);
        fb.data = g_out;
        fb.capacity = sizeof g_out;
    }
    void teardown() override { ::unlink(path); }
    Image frame(uint8_t value) {
        std::memset(g_px, value, sizeof g_px);
        g_px[kBytes - 1] = static_cast<uint8_t>(value + 1);
        return Image{g_px, kW, kH, kW * 2, hal::PixelFormat::kYuyv};
    }
};

TEST(RingFile, AFullVgaYuyvFrameCrossesTheSharedFile) {
    // GIVEN a publisher on a file and a camera reading it
    RingFilePublisher pub;
    CHECK_TEXT(pub.open(path, 3, kBytes) == Status::kOk, pub.lastError());
    RingFileSource source(path);
    SimCamera cam(clock, source);
    // WHEN frames are published THEN the camera reads each, bit for bit, with its header
    for (uint8_t k = 1; k <= 4; ++k) {
        CHECK(pub.publish(frame(static_cast<uint8_t>(10 * k)), 1000u * k) == Status::kOk);
        clock.advanceUs(33333);
        CHECK(cam.latest(fb) == Status::kOk);
        LONGS_EQUAL(k, fb.sequence);
        CHECK(fb.timestamp_us == 1000u * k);
        LONGS_EQUAL(kW, fb.width_px);
        LONGS_EQUAL(kH, fb.height_px);
        CHECK(fb.format == hal::PixelFormat::kYuyv);
        LONGS_EQUAL(10 * k, g_out[0]);
        LONGS_EQUAL(10 * k + 1, g_out[kBytes - 1]);
        CHECK(cam.latest(fb) == Status::kWouldBlock);
    }
}

TEST(RingFile, MissingPublisherIsNotOpenThenFoundWhenItStarts) {
    // GIVEN a camera and no publisher THEN it reports not open, counted, and does not crash
    RingFileSource source(path);
    SimCamera cam(clock, source, 1000000, 100000);
    CHECK(cam.latest(fb) == Status::kNotOpen);
    clock.advanceUs(200000);
    CHECK(cam.latest(fb) == Status::kNotOpen);
    LONGS_EQUAL(2, cam.missing());
    // WHEN the publisher starts and publishes THEN the next look after the retry has the frame
    RingFilePublisher pub;
    CHECK_TEXT(pub.open(path, 3, kBytes) == Status::kOk, pub.lastError());
    CHECK(pub.publish(frame(7), 5) == Status::kOk);
    clock.advanceUs(200000);
    CHECK(cam.latest(fb) == Status::kOk);
    LONGS_EQUAL(7, g_out[0]);
}

TEST(RingFile, StaleThenRestartedPublisherIsFoundAgain) {
    // GIVEN a camera reading a publisher that then goes silent
    RingFileSource source(path);
    SimCamera cam(clock, source, 500000, 100000);
    {
        RingFilePublisher first;
        CHECK(first.open(path, 3, kBytes) == Status::kOk);
        for (uint8_t k = 1; k <= 9; ++k) CHECK(first.publish(frame(k), k) == Status::kOk);
        CHECK(cam.latest(fb) == Status::kOk);
        LONGS_EQUAL(9, fb.sequence);
        // WHEN nothing new comes for longer than the stale window THEN every look is an error
        clock.advanceUs(600000);
        CHECK(cam.latest(fb) == Status::kIoError);
        clock.advanceUs(33333);
        CHECK(cam.latest(fb) == Status::kIoError);
        CHECK(cam.stale());
        // (the silent publisher was killed without closing: its file stays behind)
        ::unlink(path);
    }
    // WHEN a new publisher starts at frame 1 THEN the camera finds it and reads frame 1
    RingFilePublisher second;
    CHECK(second.open(path, 3, kBytes) == Status::kOk);
    CHECK(second.publish(frame(42), 99) == Status::kOk);
    clock.advanceUs(200000);
    Status s = cam.latest(fb);
    if (s != Status::kOk) {  // it may need one more re-open after letting go of the old file
        clock.advanceUs(200000);
        s = cam.latest(fb);
    }
    CHECK(s == Status::kOk);
    LONGS_EQUAL(1, fb.sequence);
    LONGS_EQUAL(42, g_out[0]);
}

TEST(RingFile, ClosingThePublisherRemovesTheFileAndTheCameraSaysNotOpen) {
    // GIVEN a camera reading a live publisher
    RingFileSource source(path);
    SimCamera cam(clock, source, 500000, 0);
    RingFilePublisher pub;
    CHECK(pub.open(path, 3, kBytes) == Status::kOk);
    CHECK(pub.publish(frame(1), 1) == Status::kOk);
    CHECK(cam.latest(fb) == Status::kOk);
    // WHEN it closes THEN the file is gone and the camera reports not open, again and again
    pub.close();
    CHECK(::access(path, F_OK) != 0);
    for (int i = 0; i < 5; ++i) {
        clock.advanceUs(33333);
        CHECK(cam.latest(fb) == Status::kNotOpen);
    }
    // AND a frame handed to the closed publisher is refused, not written into the unmapped ring
    CHECK(pub.publish(frame(2), 2) == Status::kNotOpen);
    RingFilePublisher never_opened;
    CHECK(never_opened.publish(frame(3), 3) == Status::kNotOpen);
}
