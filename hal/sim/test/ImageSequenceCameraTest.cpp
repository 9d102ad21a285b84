// SPDX-License-Identifier: MIT
// ImageSequenceCamera specifics; the shared Camera contract runs on it in hal/test.
#include "hal/fake/SteppedClock.hpp"
#include "hal/sim/ImageSequenceCamera.hpp"

#include "CppUTest/TestHarness.h"

using common::Status;
using hal::sim::Image;
using hal::sim::ImageSequenceCamera;

TEST_GROUP(ImageSequenceCamera) {
    hal::fake::SteppedClock clock{1000};
    uint8_t px[3][4 * 2] = {{1, 1, 1, 1, 1, 1, 1, 1}, {2, 2, 2, 2, 2, 2, 2, 2}, {3, 3, 3, 3, 3, 3, 3, 3}};
    uint8_t out[64] = {};
    hal::FrameBuffer fb;

    void setup() override {
        fb.data = out;
        fb.capacity = sizeof out;
    }
    Image gray(int i) { return Image{px[i], 4, 2, 4, hal::PixelFormat::kGray8}; }
    void addAll(ImageSequenceCamera& cam) {
        for (int i = 0; i < 3; ++i) CHECK(cam.add(gray(i)) == Status::kOk);
    }
};

TEST(ImageSequenceCamera, ServesImagesInOrderAtThePeriodOnTheInjectedClock) {
    // GIVEN three images at 100 ms
    ImageSequenceCamera cam(clock, 100000);
    addAll(cam);
    // WHEN the clock steps one period at a time THEN frame k is image k, stamped start + k*period
    for (uint32_t k = 0; k < 3; ++k) {
        CHECK(cam.latest(fb) == Status::kOk);
        LONGS_EQUAL(k, fb.sequence);
        LONGS_EQUAL(k + 1, out[0]);
        CHECK(fb.timestamp_us == 1000 + k * 100000ull);
        LONGS_EQUAL(4, fb.width_px);
        LONGS_EQUAL(2, fb.height_px);
        CHECK(cam.latest(fb) == Status::kWouldBlock);
        clock.advanceUs(100000);
    }
}

TEST(ImageSequenceCamera, LoopsAtTheEnd) {
    ImageSequenceCamera cam(clock, 10);
    addAll(cam);
    clock.advanceUs(40);  // frame 4 is image 1
    CHECK(cam.latest(fb) == Status::kOk);
    LONGS_EQUAL(4, fb.sequence);
    LONGS_EQUAL(2, out[0]);
}

TEST(ImageSequenceCamera, WithoutLoopTheLastImageIsHeldAndNothingNewComes) {
    ImageSequenceCamera cam(clock, 10, false);
    addAll(cam);
    clock.advanceUs(1000);
    CHECK(cam.latest(fb) == Status::kOk);
    LONGS_EQUAL(2, fb.sequence);
    LONGS_EQUAL(3, out[0]);
    clock.advanceUs(1000);
    CHECK(cam.latest(fb) == Status::kWouldBlock);
}

TEST(ImageSequenceCamera, SlowReaderSeesTheGapInSequence) {
    ImageSequenceCamera cam(clock, 10);
    addAll(cam);
    CHECK(cam.latest(fb) == Status::kOk);
    clock.advanceUs(25);
    CHECK(cam.latest(fb) == Status::kOk);
    LONGS_EQUAL(2, fb.sequence);
}

TEST(ImageSequenceCamera, EmptySequenceIsNotOpen) {
    ImageSequenceCamera cam(clock, 10);
    CHECK(cam.latest(fb) == Status::kNotOpen);
}

TEST(ImageSequenceCamera, BadImagesAreRefusedAndCapacityIsFixed) {
    ImageSequenceCamera cam(clock, 10);
    CHECK(cam.add(Image{nullptr, 4, 2, 4, hal::PixelFormat::kGray8}) == Status::kInvalid);
    CHECK(cam.add(Image{px[0], 4, 2, 3, hal::PixelFormat::kGray8}) == Status::kInvalid);  // pitch < row
    CHECK(cam.add(Image{px[0], 4, 2, 4, hal::PixelFormat::kRgb24}) == Status::kInvalid);
    for (size_t i = 0; i < ImageSequenceCamera::kMaxImages; ++i) CHECK(cam.add(gray(0)) == Status::kOk);
    CHECK(cam.add(gray(0)) == Status::kFull);
    LONGS_EQUAL(ImageSequenceCamera::kMaxImages, cam.size());
}
