// SPDX-License-Identifier: MIT
// The Camera contract run against the pattern fake, the image-sequence camera and the V4L2
// camera on a fake driver.
#include "hal/fake/PatternCamera.hpp"
#include "hal/fake/SteppedClock.hpp"
#include "hal/linux/V4l2Camera.hpp"
#include "hal/linux/test/FakeV4l2Device.hpp"
#include "hal/sim/ImageSequenceCamera.hpp"
#include "hal/test/CameraContract.hpp"

#include "CppUTest/TestHarness.h"

namespace {

constexpr uint32_t kPeriodUs = 33333;

class PatternRig final : public hal::test::CameraRig {
public:
    bool open() override { return true; }
    hal::Camera& camera() override { return m_camera; }
    void produceFrame() override { m_clock.advanceUs(kPeriodUs); }
    void disconnect() override { m_camera.setConnected(false); }
    size_t frameBytes() const override { return 32 * 24; }

private:
    hal::fake::SteppedClock m_clock;
    hal::fake::PatternCamera m_camera{m_clock, 32, 24, kPeriodUs};
};

class ImageSequenceRig final : public hal::test::CameraRig {
public:
    bool open() override {
        for (uint32_t i = 0; i < 2; ++i) {
            for (uint32_t p = 0; p < sizeof m_px[i]; ++p) m_px[i][p] = static_cast<uint8_t>(i * 40 + p);
            const hal::sim::Image img{m_px[i], 8, 4, 24, hal::PixelFormat::kRgb24};
            if (m_camera.add(img) != common::Status::kOk) return false;
        }
        return true;
    }
    hal::Camera& camera() override { return m_camera; }
    void produceFrame() override { m_clock.advanceUs(kPeriodUs); }
    void disconnect() override { m_camera.setConnected(false); }
    size_t frameBytes() const override { return 24 * 4; }

private:
    hal::fake::SteppedClock m_clock{500};
    uint8_t m_px[2][24 * 4] = {};
    hal::sim::ImageSequenceCamera m_camera{m_clock, kPeriodUs};
};

class V4l2Rig final : public hal::test::CameraRig {
public:
    bool open() override {
        hal::linux::V4l2Config config;
        config.width_px = 40;
        config.height_px = 30;
        return m_camera.open("/dev/video0", config) == common::Status::kOk;
    }
    hal::Camera& camera() override { return m_camera; }
    void produceFrame() override { (void)m_dev.produceFrame(m_fill++); }
    void disconnect() override { m_dev.unplug(); }
    size_t frameBytes() const override { return 40 * 2 * 30; }

private:
    hal::linux::test::FakeV4l2Device m_dev;
    hal::fake::SteppedClock m_clock;
    hal::linux::V4l2Camera m_camera{m_dev, m_clock};
    uint8_t m_fill = 0;
};

}  // namespace

TEST_GROUP(CameraContract_Pattern) {
    PatternRig rig;
};
KESTREL_CAMERA_CONTRACT(CameraContract_Pattern)

TEST_GROUP(CameraContract_ImageSequence) {
    ImageSequenceRig rig;
};
KESTREL_CAMERA_CONTRACT(CameraContract_ImageSequence)

TEST_GROUP(CameraContract_V4l2OnFakeDriver) {
    V4l2Rig rig;
};
KESTREL_CAMERA_CONTRACT(CameraContract_V4l2OnFakeDriver)
