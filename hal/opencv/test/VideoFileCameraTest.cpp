// SPDX-License-Identifier: MIT
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <string>

#include "hal/fake/SteppedClock.hpp"
#include "hal/opencv/VideoFileCamera.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

namespace {
// A 10-frame 10 fps MJPEG clip whose frame k is filled with grey level 20 k.
std::string makeClip() {
    const std::string path = "build/host/test-out/clip.avi";
    std::system("mkdir -p build/host/test-out");
    cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, cv::Size(64, 48));
    for (int k = 0; k < 10; ++k) w.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(20 * k, 20 * k, 20 * k)));
    return path;
}
}  // namespace

TEST_GROUP(VideoFileCamera) {
    hal::fake::SteppedClock clock{0};
    uint8_t bytes[64 * 48 * 3];
    hal::FrameBuffer frame;
    void setup() override {
        frame.data = bytes;
        frame.capacity = sizeof bytes;
    }
};

TEST(VideoFileCamera, MissingFileIsAClearError) {
    hal::opencv::VideoFileCamera cam(clock);
    CHECK(cam.open("build/host/test-out/nope.avi") == common::Status::kNotOpen);
    STRCMP_CONTAINS("nope.avi", cam.lastError());
    CHECK(cam.latest(frame) == common::Status::kNotOpen);
}

TEST(VideoFileCamera, FramesFollowTheClockAtTheFilesRate) {
    hal::opencv::VideoFileCamera cam(clock);
    CHECK(cam.open(makeClip().c_str()) == common::Status::kOk);
    DOUBLES_EQUAL(10.0, cam.fps(), 0.01);
    CHECK(cam.latest(frame) == common::Status::kOk);
    LONGS_EQUAL(0, frame.sequence);
    CHECK(frame.format == hal::PixelFormat::kRgb24);
    LONGS_EQUAL(64, frame.width_px);
    CHECK(cam.latest(frame) == common::Status::kWouldBlock);  // nothing new yet
    clock.advanceUs(350000);                                    // 3.5 frames later
    CHECK(cam.latest(frame) == common::Status::kOk);
    LONGS_EQUAL(3, frame.sequence);
    CHECK(bytes[0] > 45 && bytes[0] < 75);  // grey 60, give or take JPEG
    LONGS_EQUAL(2, cam.framesSkipped());
}

TEST(VideoFileCamera, EndOfFileReportsNotOpenUnlessLooping) {
    const std::string clip = makeClip();
    hal::opencv::VideoFileCamera once(clock);
    CHECK(once.open(clip.c_str()) == common::Status::kOk);
    clock.advanceUs(2000000);
    CHECK(once.latest(frame) == common::Status::kNotOpen);
    hal::fake::SteppedClock c2{0};
    hal::opencv::VideoFileCamera looped(c2);
    CHECK(looped.open(clip.c_str(), true) == common::Status::kOk);
    c2.advanceUs(1500000);
    CHECK(looped.latest(frame) == common::Status::kOk);
}

TEST(VideoFileCamera, TooSmallBufferIsInvalid) {
    hal::opencv::VideoFileCamera cam(clock);
    CHECK(cam.open(makeClip().c_str()) == common::Status::kOk);
    hal::FrameBuffer small;
    uint8_t tiny[16];
    small.data = tiny;
    small.capacity = sizeof tiny;
    CHECK(cam.latest(small) == common::Status::kInvalid);
}
