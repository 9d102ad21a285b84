// SPDX-License-Identifier: MIT
// The detect slot with an accelerator: its float heads give the same boxes as the int8 engine,
// and when it fails in flight the frame and every later one run on the int8 engine; either way
// a frame carries its image's capture time.
#include <cstring>
#include <memory>

#include "firmware/tasks/Int8DetectTask.hpp"
#include "hal/fake/PatternCamera.hpp"
#include "hal/fake/SteppedClock.hpp"
#include "vision/DefaultModel.hpp"
#include "vision/ModelLoader.hpp"
#include "vision/kernels/Reference.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

namespace {

constexpr size_t kArena = size_t{4} << 20;

// An "accelerator" that runs a second int8 engine and hands back its heads dequantised to
// float, as the OpenCV DNN device hands back FP16/FP32 results.
class EngineAccelerator final : public hal::InferenceDevice {
public:
    explicit EngineAccelerator(bool fail) : m_fail(fail) {
        vision::ErrorText e;
        CHECK(vision::loadModel(vision::defaultModelBlob(), m_model, e) == common::Status::kOk);
        CHECK(m_engine.init(m_model, common::ByteSpan(m_arena.get(), kArena), vision::kernels::bestKernels(), e) ==
              common::Status::kOk);
        m_boxes.reset(new float[static_cast<size_t>(m_model.numAnchors) * 4u]);
        m_scores.reset(new float[static_cast<size_t>(m_model.numAnchors) * m_model.numClasses]);
    }
    common::Status submit(const hal::TensorView& in) noexcept override {
        std::memcpy(m_engine.input().data(), in.data, in.bytes);
        m_pending = true;
        ++submits;
        return common::Status::kOk;
    }
    hal::PollResult poll(hal::OutputSet& out) noexcept override {
        if (!m_pending) return hal::PollResult::kIdle;
        m_pending = false;
        if (m_fail) return hal::PollResult::kError;
        m_engine.runToEnd();
        dequantise(m_model.boxTensor, m_boxes.get(), m_model.numAnchors * 4u);
        dequantise(m_model.scoreTensor, m_scores.get(), m_model.numAnchors * m_model.numClasses);
        out.count = 2;
        out.tensors[0] = {m_boxes.get(), m_model.numAnchors * 4u * sizeof(float), hal::TensorType::kFloat32, 1.0f, 0};
        out.tensors[1] = {m_scores.get(), m_model.numAnchors * m_model.numClasses * sizeof(float),
                          hal::TensorType::kFloat32, 1.0f, 0};
        return hal::PollResult::kReady;
    }
    int submits = 0;

private:
    void dequantise(uint16_t tensor, float* dst, size_t n) {
        const vision::TensorInfo& t = m_model.tensors[tensor];
        const int8_t* q = m_engine.tensorData(tensor);
        for (size_t i = 0; i < n; ++i) dst[i] = t.scale * static_cast<float>(q[i] - t.zeroPoint);
    }
    bool m_fail;
    bool m_pending = false;
    std::unique_ptr<uint8_t[]> m_arena{new uint8_t[kArena]};
    std::unique_ptr<float[]> m_boxes;  // sized for the model's heads once it is loaded
    std::unique_ptr<float[]> m_scores;
    vision::Model m_model;
    vision::Engine m_engine;
};

struct Slot {
    hal::fake::SteppedClock clock{0};
    hal::fake::PatternCamera camera{clock, 640, 480, 100000};
    std::unique_ptr<uint8_t[]> frame_bytes{new uint8_t[640 * 480 * 2]};
    std::unique_ptr<uint8_t[]> arena{new uint8_t[kArena]};
    hal::FrameBuffer frame;
    std::unique_ptr<fw::CameraTask> cam;
    fw::DetectionBuffer out;
    std::unique_ptr<fw::Int8DetectTask> detect;
    Slot() {
        frame.data = frame_bytes.get();
        frame.capacity = 640 * 480 * 2;
        cam = std::make_unique<fw::CameraTask>(camera, frame);
        detect = std::make_unique<fw::Int8DetectTask>(clock, *cam, frame, out, 2000);
        vision::ErrorText e;
        CHECK(detect->init(vision::defaultModelBlob(), common::ByteSpan(arena.get(), kArena), e) == common::Status::kOk);
        // The trained model sees no drone in the test pattern; a low floor still gives boxes
        // to compare.
        CHECK(detect->setScoreThreshold(0.02f) == common::Status::kOk);
    }
    // Runs minor frames until one inference has been published.
    fw::DetectionFrame oneFrame() {
        fw::Tick t{0, 0, 0};
        fw::DetectionFrame f;
        for (int i = 0; i < 100; ++i) {
            clock.advanceUs(10000);
            cam->run(t);
            detect->run(t);
            if (out.take(f)) return f;
        }
        FAIL("no detection frame published");
        return f;
    }
};

}  // namespace

TEST_GROUP(DetectAccelerator){};

TEST(DetectAccelerator, AcceleratorHeadsGiveTheSameBoxesAsTheInt8Engine) {
    auto cpu = std::make_unique<Slot>();
    auto acc = std::make_unique<Slot>();
    EngineAccelerator device(false);
    acc->detect->setAccelerator(&device);
    const fw::DetectionFrame a = cpu->oneFrame();
    const fw::DetectionFrame b = acc->oneFrame();
    CHECK(device.submits >= 1);
    CHECK(acc->detect->accelerated());
    CHECK(a.count > 0);  // boxes above the low floor, so the comparison has content
    LONGS_EQUAL(a.count, b.count);
    for (size_t i = 0; i < a.count; ++i) {
        DOUBLES_EQUAL(a.boxes[i].x_min, b.boxes[i].x_min, 1e-6);
        DOUBLES_EQUAL(a.boxes[i].confidence, b.boxes[i].confidence, 1e-6);
    }
}

TEST(DetectAccelerator, FailureInFlightFallsBackToTheInt8Engine) {
    auto slot = std::make_unique<Slot>();
    EngineAccelerator device(true);
    slot->detect->setAccelerator(&device);
    slot->oneFrame();  // the accelerator failed on this frame; the engine finished it
    CHECK_FALSE(slot->detect->accelerated());
    LONGS_EQUAL(1, slot->detect->acceleratorFailures());
    LONGS_EQUAL(1, slot->detect->inferences());
    slot->oneFrame();
    LONGS_EQUAL(1, device.submits);  // later frames never go to it again
    LONGS_EQUAL(2, slot->detect->inferences());
}

TEST_GROUP(DetectTiming){};

TEST(DetectTiming, APublishedFrameCarriesItsImagesCaptureTime) {
    // GIVEN the detect slot on a camera whose frames are stamped every 100 ms
    auto slot = std::make_unique<Slot>();
    // WHEN two frames have been processed (inference takes minor frames after the capture)
    const fw::DetectionFrame first = slot->oneFrame();
    const fw::DetectionFrame second = slot->oneFrame();
    // THEN each carries its own image's camera timestamp, not the time it was published, so
    // guidance can place the boxes with the vehicle's state at that instant
    CHECK(second.capture_us > first.capture_us);
    CHECK_EQUAL(0u, second.capture_us % 100000u);
    CHECK(first.rx_us > first.capture_us);
    CHECK(second.rx_us > second.capture_us);
}

TEST(DetectTiming, AHintedTargetIsLookedAtThroughAFullResolutionWindow) {
    // GIVEN guidance expecting a small target right of centre in the 640x480 frames
    auto slot = std::make_unique<Slot>();
    fw::WindowHint hint;
    hint.valid = true;
    hint.u = 0.8f;
    hint.v = 0.5f;
    hint.side = 0.01f;
    slot->detect->setWindowHint(&hint);
    // WHEN three frames are processed
    fw::DetectionFrame f[3];
    for (fw::DetectionFrame& x : f) {
        hint.time_us = slot->clock.nowUs();
        x = slot->oneFrame();
    }
    // THEN the first is the whole frame and the next two the model-sized window around the
    // target, clamped to the frame: its right edge, the rows around the centre
    const vision::Model& model = slot->detect->model();
    const vision::Shape& in = model.tensors[model.inputTensor].shape;
    const float x0_px = 640.0f - in.w, y0_px = 240.0f - in.h / 2.0f, y1_px = 240.0f + in.h / 2.0f;
    CHECK(f[0].view.whole());
    for (int i = 1; i < 3; ++i) {
        DOUBLES_EQUAL(x0_px / 640.0f, f[i].view.u0, 1e-6);
        DOUBLES_EQUAL(1.0, f[i].view.u1, 1e-6);
        DOUBLES_EQUAL(y0_px / 480.0f, f[i].view.v0, 1e-6);
        DOUBLES_EQUAL(y1_px / 480.0f, f[i].view.v1, 1e-6);
        // and every box it kept lies inside the window, clear of its edges inside the frame
        // (a box the window cut is dropped: its size is not the target's)
        CHECK(f[i].count > 0);
        for (size_t b = 0; b < f[i].count; ++b) {
            CHECK(f[i].boxes[b].x_min * 640.0f > x0_px + 2.0f);
            CHECK(f[i].boxes[b].y_min * 480.0f > y0_px + 2.0f && f[i].boxes[b].y_max * 480.0f < y1_px - 2.0f);
        }
    }
    CHECK(slot->detect->windowEdgeDrops() > 0);
    LONGS_EQUAL(2, slot->detect->windows().targetWindows());
    LONGS_EQUAL(1, slot->detect->windows().wholeFrames());
}
