// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/FixedVector.hpp"
#include "firmware/Runnable.hpp"
#include "firmware/detect/Detections.hpp"
#include "firmware/detect/WindowSchedule.hpp"
#include "firmware/tasks/CameraTask.hpp"
#include "hal/Clock.hpp"
#include "hal/InferenceDevice.hpp"
#include "vision/Engine.hpp"
#include "vision/ErrorText.hpp"
#include "vision/Model.hpp"
#include "vision/Preprocess.hpp"
#include "vision/SsdDecoder.hpp"

namespace fw {

// The detection slot: each new camera frame is preprocessed into the model input (one unit),
// then either handed to an accelerator (the NCS2 through OpenCV DNN: submit, then poll each
// minor frame) or run on the int8 engine one slice per minor frame; when it finishes, the SSD
// heads are decoded and NMS'd, and the boxes are published like any other detector's. An
// accelerator that fails in flight is dropped and the same input runs on the int8 engine, with
// a log line that says so. The camera is held off the frame buffer while preprocessing reads
// it. Never waits, never allocates.
class Int8DetectTask final : public Runnable {
public:
    Int8DetectTask(hal::Clock& clock, CameraTask& camera, const hal::FrameBuffer& frame, DetectionBuffer& out,
                   uint32_t slice_us) noexcept;

    // Loads and checks the model (the embedded default, or a blob the caller owns for the
    // App's lifetime), plans the arena, and sets up preprocessing and decoding. kInvalid with
    // `error` naming the problem, e.g. an arena too small, with the bytes needed and available.
    [[nodiscard]] common::Status init(common::ConstByteSpan model_blob, common::ByteSpan arena,
                                      vision::ErrorText& error) noexcept;
    void run(const Tick& tick) noexcept override;
    // An accelerator that takes the model's int8 input and returns float heads (nullptr: none).
    void setAccelerator(hal::InferenceDevice* device) noexcept { m_accel = device; }
    // The decoder's score floor (default 0.5), after init (before: kNotOpen); out of (0, 1] is
    // refused (kInvalid) and the old floor kept. Guidance applies its own confidence threshold
    // on top.
    common::Status setScoreThreshold(float threshold) noexcept;
    // Guidance's confidence thresholds (CONF_MIN, CONF_GND below the horizon, and CONF_LOOK
    // for the boxes that only lead its windows, as the pipeline applies them), read before
    // each frame: the lowest of them, when under the default floor, lowers the decoder's floor
    // to it (not under kMinScoreFloor), so the boxes the operator asked for reach guidance;
    // above it, the boxes in between still reach logs and metrics. nullptr: that one is not
    // followed.
    void followConfidence(const float* confidence_min, const float* confidence_ground,
                          const float* confidence_look) noexcept {
        m_confidence[0] = confidence_min;
        m_confidence[1] = confidence_ground;
        m_confidence[2] = confidence_look;
    }
    // Guidance's prediction of where its target will be (nullptr: every frame whole).
    void setWindowHint(const WindowHint* hint) noexcept { m_hint = hint; }
    const WindowSchedule& windows() const noexcept { return m_windows; }
    // Boxes a window cut (touching one of its edges inside the frame): their size is not the
    // target's, and the next whole frame or window sees them whole.
    uint32_t windowEdgeDrops() const noexcept { return m_windowEdgeDrops; }
    static constexpr float kDefaultScoreFloor = 0.5f;
    static constexpr float kMinScoreFloor = 0.05f;  // lower only floods NMS with background
    float scoreThreshold() const noexcept { return m_scoreThreshold; }
    bool accelerated() const noexcept { return m_accel != nullptr; }
    uint32_t acceleratorFailures() const noexcept { return m_accelFailures; }

    bool ready() const noexcept { return m_ready; }
    const vision::Engine& engine() const noexcept { return m_engine; }
    const vision::Model& model() const noexcept { return m_model; }
    uint32_t inferences() const noexcept { return m_inferences; }
    uint32_t slices() const noexcept { return m_slices; }
    uint32_t lastDetections() const noexcept { return static_cast<uint32_t>(m_lastPublished.count); }
    // The camera sequence of the frame the last published result ran on (0: none yet). The
    // camera may have taken newer frames while the engine worked on that one.
    uint32_t lastResultSequence() const noexcept { return m_lastPublished.sequence; }
    uint32_t preprocessErrors() const noexcept { return m_preprocessErrors; }
    // The last frame published to guidance (boxes in frame fractions, the region it ran on).
    const DetectionFrame& lastPublished() const noexcept { return m_lastPublished; }

private:
    void begin() noexcept;
    void followGuidanceThreshold() noexcept;
    vision::Roi chooseRegion() noexcept;
    bool cutByWindow(const vision::PixelBox& b) const noexcept;
    void finish() noexcept;
    void publish(const int8_t* boxes, const int8_t* scores) noexcept;
    bool pollAccelerator() noexcept;  // true while the accelerator still has the frame
    void quantiseHead(const hal::TensorView& src, uint16_t tensor, int8_t* dst, size_t count) noexcept;
    static uint64_t clockNow(void* clock) noexcept;

    hal::Clock& m_clock;
    CameraTask& m_camera;
    const hal::FrameBuffer& m_frame;
    DetectionBuffer& m_out;
    uint32_t m_slice_us;
    vision::Model m_model;
    vision::Engine m_engine;
    vision::Preprocess m_pre;
    vision::SsdDecoder m_decoder;
    common::FixedVector<vision::Detection, vision::kMaxDetections> m_dets;
    vision::TimeSource m_time;
    uint32_t m_frameWidth = 0, m_frameHeight = 0, m_sequence = 0;
    uint64_t m_captureUs = 0;
    const float* m_confidence[3] = {};  // followConfidence's, in its order
    const WindowHint* m_hint = nullptr;
    WindowSchedule m_windows;
    uint32_t m_scheduledW = 0, m_scheduledH = 0;
    vision::Roi m_roi;  // the processed frame's region (zero size: the whole frame)
    uint32_t m_windowEdgeDrops = 0;
    DetectionFrame m_lastPublished;
    float m_scoreThreshold = kDefaultScoreFloor;  // the processed frame's capture time: guidance places its boxes then
    hal::InferenceDevice* m_accel = nullptr;
    bool m_onAccel = false;
    uint32_t m_accelFailures = 0;
    // The accelerator's float heads, quantised onto the model's own output scales for the decoder.
    static constexpr size_t kMaxAccelAnchors = 40960;  // the default model has 37668
    int8_t m_boxes[kMaxAccelAnchors * 4]{};
    int8_t m_scores[kMaxAccelAnchors * vision::kMaxClasses]{};
    bool m_ready = false;
    bool m_running = false;
    uint32_t m_inferences = 0;
    uint32_t m_slices = 0;
    uint32_t m_preprocessErrors = 0;
};

}  // namespace fw
