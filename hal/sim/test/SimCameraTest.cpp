// SPDX-License-Identifier: MIT
// The frame ring and the sim camera over a ring in memory (the lockstep path).
#include <cstring>

#include "hal/fake/SteppedClock.hpp"
#include "hal/sim/FrameRing.hpp"
#include "hal/sim/SimCamera.hpp"

#include "CppUTest/TestHarness.h"

using common::Status;
using hal::sim::FrameRingReader;
using hal::sim::FrameRingWriter;
using hal::sim::Image;
using hal::sim::MemoryRingSource;
using hal::sim::SimCamera;

namespace {
constexpr uint32_t kW = 8, kH = 4;  // YUYV: 16 bytes a row
constexpr uint32_t kPayload = kW * kH * 2;
alignas(64) uint8_t g_ring[hal::sim::ring::bytesFor(3, kPayload)];
}  // namespace

TEST_GROUP(FrameRing) {
    uint8_t px[kPayload] = {};
    uint8_t out[kPayload] = {};
    hal::FrameBuffer fb;
    FrameRingWriter writer;
    void setup() override {
        fb.data = out;
        fb.capacity = sizeof out;
        CHECK(writer.init(common::ByteSpan(g_ring, sizeof g_ring), 3, kPayload, 7) == Status::kOk);
    }
    Image frame(uint8_t value) {
        std::memset(px, value, sizeof px);
        return Image{px, kW, kH, kW * 2, hal::PixelFormat::kYuyv};
    }
};

TEST(FrameRing, TheNewestFrameIsReadWithItsHeaderOnceOnly) {
    // GIVEN a reader on a ring with two frames published
    FrameRingReader reader;
    CHECK(reader.attach(g_ring, sizeof g_ring) == FrameRingReader::Result::kFrame);
    CHECK(reader.readNewest(fb) == FrameRingReader::Result::kNoNewFrame);
    CHECK(writer.publish(frame(11), 1000) == Status::kOk);
    CHECK(writer.publish(frame(22), 34333) == Status::kOk);
    // WHEN it reads THEN it gets the second, with sequence, time, size and format
    CHECK(reader.readNewest(fb) == FrameRingReader::Result::kFrame);
    LONGS_EQUAL(2, fb.sequence);
    CHECK(fb.timestamp_us == 34333u);
    LONGS_EQUAL(kW, fb.width_px);
    LONGS_EQUAL(kH, fb.height_px);
    LONGS_EQUAL(kW * 2, fb.stride_bytes);
    CHECK(fb.format == hal::PixelFormat::kYuyv);
    LONGS_EQUAL(22, out[0]);
    LONGS_EQUAL(22, out[kPayload - 1]);
    // AND not again until a newer one comes
    CHECK(reader.readNewest(fb) == FrameRingReader::Result::kNoNewFrame);
    CHECK(writer.publish(frame(33), 67666) == Status::kOk);
    CHECK(reader.readNewest(fb) == FrameRingReader::Result::kFrame);
    LONGS_EQUAL(3, fb.sequence);
    LONGS_EQUAL(33, out[5]);
}

TEST(FrameRing, AFrameBeingWrittenIsNeverHandedOut) {
    // GIVEN a published frame whose slot the writer is filling again (lock odd)
    FrameRingReader reader;
    CHECK(reader.attach(g_ring, sizeof g_ring) == FrameRingReader::Result::kFrame);
    CHECK(writer.publish(frame(1), 1) == Status::kOk);
    uint8_t* slot = g_ring + hal::sim::ring::kFileHeaderBytes +
                    (1 % 3) * (hal::sim::ring::kSlotHeaderBytes + ((kPayload + 63) & ~63u));
    slot[hal::sim::ring::kOffLock] |= 1u;
    // WHEN the reader looks THEN it reports a race, not a frame
    CHECK(reader.readNewest(fb) == FrameRingReader::Result::kRaced);
    slot[hal::sim::ring::kOffLock] = static_cast<uint8_t>(slot[hal::sim::ring::kOffLock] + 1);
    CHECK(reader.readNewest(fb) == FrameRingReader::Result::kFrame);
}

TEST(FrameRing, OversizeFramesAndForeignRingsAreRefused) {
    // GIVEN an image larger than a slot THEN the writer refuses it
    uint8_t big[kPayload * 2] = {};
    CHECK(writer.publish(Image{big, kW * 2, kH, kW * 4, hal::PixelFormat::kYuyv}, 0) == Status::kInvalid);
    // AND a reader refuses memory without the magic, or smaller than the ring says it is
    uint8_t junk[256] = {};
    FrameRingReader reader;
    CHECK(reader.attach(junk, sizeof junk) == FrameRingReader::Result::kBadRing);
    CHECK(reader.attach(g_ring, 100) == FrameRingReader::Result::kBadRing);
    // AND a buffer too small for the frame is reported as such
    CHECK(reader.attach(g_ring, sizeof g_ring) == FrameRingReader::Result::kFrame);
    CHECK(writer.publish(frame(5), 0) == Status::kOk);
    fb.capacity = kPayload - 1;
    CHECK(reader.readNewest(fb) == FrameRingReader::Result::kTooSmall);
}

TEST_GROUP(SimCamera) {
    hal::fake::SteppedClock clock{0};
    uint8_t px[kPayload] = {};
    uint8_t out[kPayload] = {};
    hal::FrameBuffer fb;
    FrameRingWriter writer;
    void setup() override {
        fb.data = out;
        fb.capacity = sizeof out;
        CHECK(writer.init(common::ByteSpan(g_ring, sizeof g_ring), 3, kPayload) == Status::kOk);
    }
    Image frame(uint8_t value) {
        std::memset(px, value, sizeof px);
        return Image{px, kW, kH, kW * 2, hal::PixelFormat::kYuyv};
    }
};

TEST(SimCamera, DeliversEachPublishedFrameOnceThenWouldBlock) {
    // GIVEN a sim camera on an in-memory ring
    MemoryRingSource source(common::ConstByteSpan(g_ring, sizeof g_ring));
    SimCamera cam(clock, source, 1000000);
    CHECK(cam.latest(fb) == Status::kWouldBlock);
    // WHEN frames are published between looks THEN each look gets the newest one
    for (uint8_t k = 1; k <= 5; ++k) {
        CHECK(writer.publish(frame(k), clock.nowUs()) == Status::kOk);
        clock.advanceUs(33333);
        CHECK(cam.latest(fb) == Status::kOk);
        LONGS_EQUAL(k, fb.sequence);
        LONGS_EQUAL(k, out[3]);
        CHECK(cam.latest(fb) == Status::kWouldBlock);
    }
    LONGS_EQUAL(5, cam.frames());
}

TEST(SimCamera, AStalePublisherIsAnErrorOnEveryLookUntilFramesResume) {
    // GIVEN a camera that got one frame
    MemoryRingSource source(common::ConstByteSpan(g_ring, sizeof g_ring));
    SimCamera cam(clock, source, 500000, 100000);
    CHECK(writer.publish(frame(1), 0) == Status::kOk);
    CHECK(cam.latest(fb) == Status::kOk);
    // WHEN the publisher goes quiet THEN it would block within the window, then errors
    clock.advanceUs(400000);
    CHECK(cam.latest(fb) == Status::kWouldBlock);
    clock.advanceUs(200000);
    CHECK(cam.latest(fb) == Status::kIoError);
    for (int i = 0; i < 20; ++i) {
        clock.advanceUs(33333);
        CHECK(cam.latest(fb) == Status::kIoError);
    }
    CHECK(cam.stale());
    LONGS_EQUAL(1, cam.staleOutages());
    // AND when it publishes again the next look has the frame
    CHECK(writer.publish(frame(2), clock.nowUs()) == Status::kOk);
    clock.advanceUs(150000);  // past a re-open
    CHECK(cam.latest(fb) == Status::kOk);
    LONGS_EQUAL(2, out[0]);
    CHECK_FALSE(cam.stale());
}

TEST(SimCamera, NoRingIsNotOpenAndAClosedRingTooAndNothingCrashes) {
    // GIVEN no ring at all THEN the camera is not open (and keeps saying so)
    MemoryRingSource none(common::ConstByteSpan(nullptr, 0));
    SimCamera missing(clock, none, 500000, 0);
    for (int i = 0; i < 3; ++i) CHECK(missing.latest(fb) == Status::kNotOpen);
    LONGS_EQUAL(3, missing.missing());
    // GIVEN a ring the publisher closed THEN not open either
    MemoryRingSource source(common::ConstByteSpan(g_ring, sizeof g_ring));
    SimCamera cam(clock, source, 500000, 0);
    CHECK(writer.publish(frame(1), 0) == Status::kOk);
    writer.close();
    CHECK(cam.latest(fb) == Status::kNotOpen);
    CHECK(cam.latest(fb) == Status::kNotOpen);
    CHECK(cam.closedSeen() >= 1);
    // GIVEN garbage where the ring should be THEN an I/O error, counted
    static uint8_t junk[512] = {};
    MemoryRingSource bad(common::ConstByteSpan(junk, sizeof junk));
    SimCamera broken(clock, bad, 500000, 0);
    CHECK(broken.latest(fb) == Status::kIoError);
    LONGS_EQUAL(1, broken.badRings());
}
