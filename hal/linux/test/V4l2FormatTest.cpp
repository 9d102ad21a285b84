// SPDX-License-Identifier: MIT
// Format negotiation of the V4L2 camera against drivers with different offers.
#include <cstring>

#include "hal/fake/SteppedClock.hpp"
#include "hal/linux/V4l2Camera.hpp"
#include "hal/linux/test/FakeV4l2Device.hpp"

#include "CppUTest/TestHarness.h"

using common::Status;
using hal::linux::V4l2Camera;
using hal::linux::V4l2Config;
using hal::linux::test::FakeV4l2Device;

TEST_GROUP(V4l2Format) {
    FakeV4l2Device dev;
    hal::fake::SteppedClock clock;
    V4l2Config config;
};

TEST(V4l2Format, PrefersYuyvWhenBothAreOffered) {
    // GIVEN a camera offering MJPEG first, then YUYV
    dev.offered = {V4L2_PIX_FMT_MJPEG, V4L2_PIX_FMT_YUYV};
    config.allow_mjpeg = true;
    V4l2Camera cam(dev, clock);
    // WHEN it opens
    CHECK(cam.open("/dev/video0", config) == Status::kOk);
    // THEN it streams uncompressed YUYV at the asked size with the packed pitch
    LONGS_EQUAL(V4L2_PIX_FMT_YUYV, cam.format().fourcc);
    CHECK_FALSE(cam.format().compressed);
    LONGS_EQUAL(640, cam.format().width_px);
    LONGS_EQUAL(480, cam.format().height_px);
    LONGS_EQUAL(1280, cam.format().stride_bytes);
    CHECK(dev.streaming());
}

TEST(V4l2Format, MjpegOnlyCameraIsRefusedUnlessAllowed) {
    // GIVEN a camera that offers only MJPEG and a config that does not allow it
    dev.offered = {V4L2_PIX_FMT_MJPEG};
    V4l2Camera cam(dev, clock);
    // WHEN it opens THEN it is refused with a reason naming MJPEG and nothing stays open
    CHECK(cam.open("/dev/video0", config) == Status::kUnsupported);
    CHECK(std::strstr(cam.lastError(), "MJPEG") != nullptr);
    CHECK_FALSE(cam.isOpen());
    CHECK_FALSE(dev.isOpen());
}

TEST(V4l2Format, MjpegOnlyCameraStreamsCompressedWhenAllowed) {
    dev.offered = {V4L2_PIX_FMT_MJPEG};
    config.allow_mjpeg = true;
    V4l2Camera cam(dev, clock);
    CHECK(cam.open("/dev/video0", config) == Status::kOk);
    LONGS_EQUAL(V4L2_PIX_FMT_MJPEG, cam.format().fourcc);
    CHECK(cam.format().compressed);
    LONGS_EQUAL(0, cam.format().stride_bytes);
}

TEST(V4l2Format, CameraWithNeitherFormatIsRefused) {
    dev.offered = {V4L2_PIX_FMT_GREY, V4L2_PIX_FMT_RGB24};
    V4l2Camera cam(dev, clock);
    CHECK(cam.open("/dev/video0", config) == Status::kUnsupported);
    CHECK(std::strstr(cam.lastError(), "neither") != nullptr);
}

TEST(V4l2Format, SizeAdjustedByTheDriverIsAdopted) {
    // GIVEN a driver whose largest mode is 320x240 and a request for 1920x1080
    dev.max_width_px = 320;
    dev.max_height_px = 240;
    config.width_px = 1920;
    config.height_px = 1080;
    V4l2Camera cam(dev, clock);
    // WHEN it opens THEN the camera reports the size the driver set
    CHECK(cam.open("/dev/video0", config) == Status::kOk);
    LONGS_EQUAL(320, cam.format().width_px);
    LONGS_EQUAL(240, cam.format().height_px);
    LONGS_EQUAL(640, cam.format().stride_bytes);
    LONGS_EQUAL(640 * 240, cam.format().image_bytes);
}

TEST(V4l2Format, DriverLinePaddingIsKept) {
    dev.line_padding_bytes = 64;
    V4l2Camera cam(dev, clock);
    CHECK(cam.open("/dev/video0", config) == Status::kOk);
    LONGS_EQUAL(1280 + 64, cam.format().stride_bytes);
}

TEST(V4l2Format, ZeroPitchFromTheDriverBecomesThePackedPitch) {
    dev.report_zero_bytesperline = true;
    V4l2Camera cam(dev, clock);
    CHECK(cam.open("/dev/video0", config) == Status::kOk);
    LONGS_EQUAL(1280, cam.format().stride_bytes);
}

TEST(V4l2Format, DriverThatSwitchesFormatIsRefused) {
    dev.replace_fourcc = V4L2_PIX_FMT_UYVY;
    V4l2Camera cam(dev, clock);
    CHECK(cam.open("/dev/video0", config) == Status::kUnsupported);
    CHECK(std::strstr(cam.lastError(), "pixel format") != nullptr);
}

TEST(V4l2Format, NodeWithoutCaptureOrStreamingIsRefused) {
    dev.capabilities = V4L2_CAP_VIDEO_OUTPUT | V4L2_CAP_STREAMING;
    V4l2Camera cam(dev, clock);
    CHECK(cam.open("/dev/video0", config) == Status::kUnsupported);
    dev.capabilities = V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_READWRITE;
    CHECK(cam.open("/dev/video0", config) == Status::kUnsupported);
    CHECK(std::strstr(cam.lastError(), "streaming") != nullptr);
}

TEST(V4l2Format, MissingDeviceIsNotOpenWithTheReason) {
    // GIVEN no /dev/video0
    dev.open_error = ENOENT;
    V4l2Camera cam(dev, clock);
    // WHEN it opens THEN kNotOpen, the reason is the errno text, and latest() stays kNotOpen
    CHECK(cam.open("/dev/video0", config) == Status::kNotOpen);
    CHECK(std::strstr(cam.lastError(), "/dev/video0") != nullptr);
    CHECK(std::strstr(cam.lastError(), "No such file") != nullptr);
    uint8_t px[16];
    hal::FrameBuffer fb;
    fb.data = px;
    fb.capacity = sizeof px;
    CHECK(cam.latest(fb) == Status::kNotOpen);
}

TEST(V4l2Format, BadBufferCountIsInvalid) {
    V4l2Camera cam(dev, clock);
    config.buffer_count = 1;
    CHECK(cam.open("/dev/video0", config) == Status::kInvalid);
    config.buffer_count = hal::linux::kMaxV4l2Buffers + 1;
    CHECK(cam.open("/dev/video0", config) == Status::kInvalid);
    CHECK_FALSE(dev.isOpen());
}

TEST(V4l2Format, DriverGrantingOneBufferIsRefusedAndMoreThanTheTableIsCapped) {
    dev.grant_buffers = 1;
    V4l2Camera cam(dev, clock);
    CHECK(cam.open("/dev/video0", config) == Status::kUnsupported);
    LONGS_EQUAL(0, dev.mappings());
    dev.grant_buffers = 12;
    CHECK(cam.open("/dev/video0", config) == Status::kOk);
    LONGS_EQUAL(hal::linux::kMaxV4l2Buffers, cam.bufferCount());
    LONGS_EQUAL(hal::linux::kMaxV4l2Buffers, dev.queued());
}
