// SPDX-License-Identifier: MIT
// The Camera contract run against the pattern fake, the image-sequence camera, the V4L2
// camera on a fake driver, and the simulator's camera on a frame ring in memory and in a file.
#include <unistd.h>

#include <cstdio>
#include <cstring>

#include "hal/fake/PatternCamera.hpp"
#include "hal/fake/SteppedClock.hpp"
#include "hal/linux/V4l2Camera.hpp"
#include "hal/linux/test/FakeV4l2Device.hpp"
#include "hal/sim/FrameRing.hpp"
#include "hal/sim/ImageSequenceCamera.hpp"
#include "hal/sim/RingFile.hpp"
#include "hal/sim/SimCamera.hpp"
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

// The simulator's frames: small YUYV images, each a new fill so a stale copy would show.
constexpr uint32_t kSimW = 32, kSimH = 24, kSimBytes = kSimW * 2 * kSimH;

class SimFrames {
public:
    hal::sim::Image next() {
        std::memset(m_px, m_fill++, sizeof m_px);
        return hal::sim::Image{m_px, kSimW, kSimH, kSimW * 2, hal::PixelFormat::kYuyv};
    }

private:
    uint8_t m_px[kSimBytes] = {};
    uint8_t m_fill = 1;
};

// Lockstep: kestrel-sim writes the ring in its own memory; the camera goes away when the
// publisher closes the ring.
class SimMemoryRingRig final : public hal::test::CameraRig {
public:
    bool open() override {
        return m_writer.init(common::ByteSpan(m_ring, kRingBytes), 3, kSimBytes) == common::Status::kOk;
    }
    hal::Camera& camera() override { return m_camera; }
    void produceFrame() override {
        m_clock.advanceUs(kPeriodUs);
        (void)m_writer.publish(m_frames.next(), m_clock.nowUs());
    }
    void disconnect() override { m_writer.close(); }
    size_t frameBytes() const override { return kSimBytes; }

private:
    hal::fake::SteppedClock m_clock{1000};
    // 8-byte words: the ring wants 8-byte alignment, and an over-aligned member would take the
    // rig past CppUTest's new/delete accounting.
    static constexpr size_t kRingBytes = hal::sim::ring::bytesFor(3, kSimBytes);
    uint64_t m_ringWords[(kRingBytes + 7) / 8] = {};
    uint8_t* m_ring = reinterpret_cast<uint8_t*>(m_ringWords);
    hal::sim::FrameRingWriter m_writer;
    SimFrames m_frames;
    hal::sim::MemoryRingSource m_source{common::ConstByteSpan(m_ring, kRingBytes)};
    hal::sim::SimCamera m_camera{m_clock, m_source};
};

// Real time: kestrel-sim publishes on a shared file that kestrel --camera sim:PATH maps; the
// camera goes away when the publisher exits (closes the ring and removes the file), and frames
// it is asked for after that must not reach the reader or crash the publisher.
class SimRingFileRig final : public hal::test::CameraRig {
public:
    SimRingFileRig() {
        std::snprintf(m_path, sizeof m_path, "/tmp/kestrel-camera-contract-%d", static_cast<int>(::getpid()));
        ::unlink(m_path);
    }
    ~SimRingFileRig() {
        m_publisher.close();
        ::unlink(m_path);
    }
    bool open() override { return m_publisher.open(m_path, 3, kSimBytes) == common::Status::kOk; }
    hal::Camera& camera() override { return m_camera; }
    void produceFrame() override {
        m_clock.advanceUs(kPeriodUs);
        (void)m_publisher.publish(m_frames.next(), m_clock.nowUs());
    }
    void disconnect() override { m_publisher.close(); }
    size_t frameBytes() const override { return kSimBytes; }

private:
    char m_path[96] = "";
    hal::fake::SteppedClock m_clock{1000};
    hal::sim::RingFilePublisher m_publisher;
    SimFrames m_frames;
    hal::sim::RingFileSource m_source{m_path};
    hal::sim::SimCamera m_camera{m_clock, m_source};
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

TEST_GROUP(CameraContract_SimMemoryRing) {
    SimMemoryRingRig rig;
};
KESTREL_CAMERA_CONTRACT(CameraContract_SimMemoryRing)

TEST_GROUP(CameraContract_SimRingFile) {
    SimRingFileRig rig;
};
KESTREL_CAMERA_CONTRACT(CameraContract_SimRingFile)
