// SPDX-License-Identifier: MIT
// Streaming behaviour of the V4L2 camera: buffer queueing, latest-frame ring, drops, errors.
#include <cstring>
#include <vector>

#include "hal/fake/SteppedClock.hpp"
#include "hal/linux/V4l2Camera.hpp"
#include "hal/linux/test/FakeV4l2Device.hpp"

#include "CppUTest/TestHarness.h"

using common::Status;
using hal::linux::V4l2Camera;
using hal::linux::V4l2Config;
using hal::linux::test::FakeV4l2Device;

namespace {
constexpr uint32_t kW = 64;
constexpr uint32_t kH = 48;
constexpr size_t kFrameBytes = kW * 2 * kH;

bool framePatternIs(const uint8_t* p, size_t n, uint8_t fill) {
    for (size_t i = 0; i < n; ++i) {
        if (p[i] != static_cast<uint8_t>(fill + i)) return false;
    }
    return true;
}
}  // namespace

TEST_GROUP(V4l2Camera) {
    FakeV4l2Device dev;
    hal::fake::SteppedClock clock{5000};
    V4l2Camera cam{dev, clock};
    V4l2Config config;
    std::vector<uint8_t> storage = std::vector<uint8_t>(kFrameBytes + 64);
    hal::FrameBuffer fb;

    void setup() override {
        config.width_px = kW;
        config.height_px = kH;
        config.buffer_count = 3;
        fb.data = storage.data();
        fb.capacity = storage.size();
    }
    void openOk() { CHECK(cam.open("/dev/video0", config) == Status::kOk); }
};

TEST(V4l2Camera, OpenMapsAndQueuesEveryBuffer) {
    openOk();
    LONGS_EQUAL(3, cam.bufferCount());
    LONGS_EQUAL(3, dev.mappings());
    LONGS_EQUAL(3, dev.queued());
    CHECK(dev.streaming());
}

TEST(V4l2Camera, NoFrameYetIsWouldBlock) {
    openOk();
    CHECK(cam.latest(fb) == Status::kWouldBlock);
    LONGS_EQUAL(0, cam.counters().delivered);
}

TEST(V4l2Camera, FrameIsCopiedWithGeometryAndDriverTimestamp) {
    // GIVEN one captured frame
    openOk();
    const uint64_t t_us = dev.nextTimestampUs();
    CHECK(dev.produceFrame(7));
    // WHEN latest() is called
    CHECK(cam.latest(fb) == Status::kOk);
    // THEN the caller holds exactly that frame's bytes and description, and the buffer is back
    CHECK(framePatternIs(fb.data, kFrameBytes, 7));
    LONGS_EQUAL(kW, fb.width_px);
    LONGS_EQUAL(kH, fb.height_px);
    LONGS_EQUAL(kW * 2, fb.stride_bytes);
    CHECK(fb.format == hal::PixelFormat::kYuyv);
    LONGS_EQUAL(0, fb.sequence);
    CHECK(fb.timestamp_us == t_us);
    LONGS_EQUAL(3, dev.queued());
    CHECK(cam.latest(fb) == Status::kWouldBlock);
}

TEST(V4l2Camera, NewestOfSeveralFinishedFramesWinsAndOthersAreRequeued) {
    openOk();
    CHECK(dev.produceFrame(1));
    CHECK(dev.produceFrame(2));
    CHECK(dev.produceFrame(3));
    CHECK(cam.latest(fb) == Status::kOk);
    LONGS_EQUAL(2, fb.sequence);
    CHECK(framePatternIs(fb.data, kFrameBytes, 3));
    LONGS_EQUAL(2, cam.counters().superseded);
    LONGS_EQUAL(3, cam.counters().captured);
    LONGS_EQUAL(3, dev.queued());
}

TEST(V4l2Camera, RingWrapsManyTimesWithoutLosingBuffers) {
    // GIVEN a 3-buffer ring WHEN 50 frames are captured and read one by one
    openOk();
    for (uint32_t i = 0; i < 50; ++i) {
        CHECK(dev.produceFrame(static_cast<uint8_t>(i)));
        CHECK(cam.latest(fb) == Status::kOk);
        // THEN each read returns that frame, in order, and every buffer is queued again
        LONGS_EQUAL(i, fb.sequence);
        CHECK(framePatternIs(fb.data, kFrameBytes, static_cast<uint8_t>(i)));
        LONGS_EQUAL(3, dev.queued());
    }
    LONGS_EQUAL(50, cam.counters().delivered);
    LONGS_EQUAL(0, cam.counters().driver_dropped);
}

TEST(V4l2Camera, FramesTheDriverDroppedAreCountedFromSequenceGaps) {
    // GIVEN a slow reader: five frames arrive while only three buffers are queued
    openOk();
    for (uint8_t i = 0; i < 5; ++i) (void)dev.produceFrame(i);
    LONGS_EQUAL(2, dev.dropped());
    CHECK(cam.latest(fb) == Status::kOk);
    LONGS_EQUAL(2, fb.sequence);  // the newest frame that had a buffer
    // WHEN the next frame (sequence 5) arrives THEN the two lost ones show up as driver drops
    CHECK(dev.produceFrame(9));
    CHECK(cam.latest(fb) == Status::kOk);
    LONGS_EQUAL(5, fb.sequence);
    LONGS_EQUAL(2, cam.counters().driver_dropped);
}

TEST(V4l2Camera, TooSmallBufferIsInvalidAndTheFrameStaysForTheNextCall) {
    openOk();
    CHECK(dev.produceFrame(4));
    hal::FrameBuffer small = fb;
    small.capacity = kFrameBytes - 1;
    CHECK(cam.latest(small) == Status::kInvalid);
    CHECK(cam.latest(fb) == Status::kOk);
    LONGS_EQUAL(0, fb.sequence);
    CHECK(framePatternIs(fb.data, kFrameBytes, 4));
}

TEST(V4l2Camera, ErroredAndShortBuffersAreNeverDelivered) {
    openOk();
    CHECK(dev.produceErroredFrame());
    CHECK(dev.produceShortFrame());
    CHECK(cam.latest(fb) == Status::kWouldBlock);
    LONGS_EQUAL(2, cam.counters().corrupt);
    LONGS_EQUAL(3, dev.queued());
}

TEST(V4l2Camera, UnpluggedMidStreamIsNotOpenAndReleasesTheBuffers) {
    // GIVEN a streaming camera
    openOk();
    CHECK(dev.produceFrame(1));
    CHECK(cam.latest(fb) == Status::kOk);
    // WHEN the device disappears
    dev.unplug();
    // THEN latest() says kNotOpen now and later, and nothing stays mapped
    CHECK(cam.latest(fb) == Status::kNotOpen);
    CHECK(cam.latest(fb) == Status::kNotOpen);
    CHECK_FALSE(cam.isOpen());
    LONGS_EQUAL(0, dev.mappings());
    CHECK(std::strstr(cam.lastError(), "No such device") != nullptr);
}

TEST(V4l2Camera, TransientDequeueErrorIsIoErrorAndStreamingGoesOn) {
    openOk();
    dev.failNext(VIDIOC_DQBUF, EIO);
    CHECK(cam.latest(fb) == Status::kIoError);
    LONGS_EQUAL(1, cam.counters().io_errors);
    CHECK(dev.produceFrame(2));
    CHECK(cam.latest(fb) == Status::kOk);
}

TEST(V4l2Camera, FailedRequeueIsRetriedSoTheRingDoesNotShrink) {
    openOk();
    CHECK(dev.produceFrame(1));
    dev.failNext(VIDIOC_QBUF, EIO);
    CHECK(cam.latest(fb) == Status::kOk);  // the frame itself was delivered
    LONGS_EQUAL(2, dev.queued());
    CHECK(cam.latest(fb) == Status::kWouldBlock);  // this pump queued the buffer again
    LONGS_EQUAL(3, dev.queued());
}

TEST(V4l2Camera, WithoutDriverTimestampsTheInjectedClockStampsTheFrame) {
    dev.monotonic_timestamps = false;
    openOk();
    clock.advanceUs(1234);
    CHECK(dev.produceFrame(1));
    CHECK(cam.latest(fb) == Status::kOk);
    CHECK(fb.timestamp_us == 5000 + 1234);
}

TEST(V4l2Camera, MjpegFrameIsHandedOnCompressed) {
    dev.offered = {V4L2_PIX_FMT_MJPEG};
    dev.mjpeg_bytes = 700;
    config.allow_mjpeg = true;
    openOk();
    CHECK(dev.produceFrame(3));
    CHECK(cam.latest(fb) == Status::kOk);
    LONGS_EQUAL(700, cam.lastPayloadBytes());
    LONGS_EQUAL(0, fb.stride_bytes);
    LONGS_EQUAL(kW, fb.width_px);
    CHECK(framePatternIs(fb.data, 700, 3));
}

TEST(V4l2Camera, CloseStopsStreamingAndGivesEverythingBack) {
    openOk();
    cam.close();
    CHECK_FALSE(dev.streaming());
    CHECK_FALSE(dev.isOpen());
    LONGS_EQUAL(0, dev.mappings());
    LONGS_EQUAL(0, dev.buffers());
    CHECK(cam.latest(fb) == Status::kNotOpen);
    openOk();  // and it can be opened again
}
