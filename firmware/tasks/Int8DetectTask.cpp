// SPDX-License-Identifier: MIT
#include "firmware/tasks/Int8DetectTask.hpp"

#include "firmware/Log.hpp"
#include "firmware/detect/ModelClasses.hpp"
#include "vision/ModelLoader.hpp"
#include "vision/kernels/Reference.hpp"

namespace fw {
namespace {

vision::PixelLayout layoutOf(hal::PixelFormat f) noexcept {
    switch (f) {
        case hal::PixelFormat::kRgb24: return vision::PixelLayout::kRgb24;
        case hal::PixelFormat::kYuyv: return vision::PixelLayout::kYuyv;
        case hal::PixelFormat::kGray8: return vision::PixelLayout::kGray8;
    }
    return vision::PixelLayout::kGray8;
}

}  // namespace

Int8DetectTask::Int8DetectTask(hal::Clock& clock, CameraTask& camera, const hal::FrameBuffer& frame,
                               DetectionBuffer& out, uint32_t slice_us) noexcept
    : m_clock(clock), m_camera(camera), m_frame(frame), m_out(out), m_slice_us(slice_us) {
    m_time.nowUs = clockNow;
    m_time.context = &m_clock;
}

uint64_t Int8DetectTask::clockNow(void* clock) noexcept { return static_cast<hal::Clock*>(clock)->nowUs(); }

common::Status Int8DetectTask::init(common::ConstByteSpan model_blob, common::ByteSpan arena,
                                    vision::ErrorText& error) noexcept {
    if (vision::loadModel(model_blob, m_model, error) != common::Status::kOk) return common::Status::kInvalid;
    if (m_engine.init(m_model, arena, vision::kernels::bestKernels(), error) != common::Status::kOk) {
        return common::Status::kInvalid;
    }
    if (m_pre.init(m_engine.inputInfo(), m_model.inputMean, m_model.inputStd) != common::Status::kOk) {
        error.clear();
        error.add("preprocessing refused the model's input shape");
        return common::Status::kInvalid;
    }
    if (m_decoder.init(m_model, vision::DecoderConfig{}) != common::Status::kOk) {
        error.clear();
        error.add("the SSD decoder refused the model's heads");
        return common::Status::kInvalid;
    }
    m_ready = true;
    return common::Status::kOk;
}

vision::Roi Int8DetectTask::chooseRegion() noexcept {
    if (m_frame.width_px != m_scheduledW || m_frame.height_px != m_scheduledH) {
        const vision::Shape& in = m_engine.inputInfo().shape;
        m_windows.configure(m_frame.width_px, m_frame.height_px, in.w, in.h);
        m_scheduledW = m_frame.width_px;
        m_scheduledH = m_frame.height_px;
    }
    return m_windows.next(m_hint, m_clock.nowUs());
}

// A box within two pixels of a window edge that is not also the frame's edge.
bool Int8DetectTask::cutByWindow(const vision::PixelBox& b) const noexcept {
    if (m_roi.width_px == 0 || m_roi.height_px == 0) return false;
    constexpr float kMarginPx = 2.0f;
    const float x0 = static_cast<float>(m_roi.x_px), y0 = static_cast<float>(m_roi.y_px);
    const float x1 = x0 + static_cast<float>(m_roi.width_px), y1 = y0 + static_cast<float>(m_roi.height_px);
    return (m_roi.x_px > 0 && b.xmin_px <= x0 + kMarginPx) || (m_roi.y_px > 0 && b.ymin_px <= y0 + kMarginPx) ||
           (m_roi.x_px + m_roi.width_px < m_frameWidth && b.xmax_px >= x1 - kMarginPx) ||
           (m_roi.y_px + m_roi.height_px < m_frameHeight && b.ymax_px >= y1 - kMarginPx);
}

void Int8DetectTask::begin() noexcept {
    followGuidanceThreshold();
    const vision::ImageView view{m_frame.data, m_frame.width_px, m_frame.height_px, m_frame.stride_bytes,
                                 layoutOf(m_frame.format)};
    const vision::Roi roi = chooseRegion();
    m_camera.setConsumerBusy(true);
    const common::Status s = m_pre.run(view, roi, m_engine.input());
    m_camera.setConsumerBusy(false);  // the input tensor holds the frame now
    if (s != common::Status::kOk) {
        if (m_preprocessErrors++ == 0) logLine(Severity::kError, "detect: frame %ux%u refused by preprocessing",
                                               static_cast<unsigned>(m_frame.width_px), static_cast<unsigned>(m_frame.height_px));
        return;
    }
    m_frameWidth = m_frame.width_px;
    m_frameHeight = m_frame.height_px;
    m_sequence = m_frame.sequence;
    m_captureUs = m_frame.timestamp_us;
    m_roi = roi;
    m_running = true;
    if (m_accel != nullptr) {
        const vision::TensorInfo& in = m_engine.inputInfo();
        const common::Span<int8_t> input = m_engine.input();
        const hal::TensorView tensor{input.data(), input.size(), hal::TensorType::kInt8, in.scale, in.zeroPoint};
        if (m_accel->submit(tensor) == common::Status::kOk) {
            m_onAccel = true;
            return;
        }
        logLine(Severity::kWarning, "detect: accelerator refused a frame; this one runs on the int8 engine");
    }
    m_engine.begin();
}

void Int8DetectTask::quantiseHead(const hal::TensorView& src, uint16_t tensor, int8_t* dst, size_t count) noexcept {
    const vision::TensorInfo& t = m_model.tensors[tensor];
    const float* f = static_cast<const float*>(src.data);
    const float inv = 1.0f / t.scale;
    for (size_t i = 0; i < count; ++i) {
        float q = f[i] * inv + static_cast<float>(t.zeroPoint);
        q = q < -128.0f ? -128.0f : (q > 127.0f ? 127.0f : q);
        dst[i] = static_cast<int8_t>(q < 0.0f ? q - 0.5f : q + 0.5f);
    }
}

common::Status Int8DetectTask::setScoreThreshold(float threshold) noexcept {
    if (!m_ready) return common::Status::kNotOpen;
    vision::DecoderConfig c;
    c.scoreThreshold = threshold;
    if (!(threshold > 0.0f && threshold <= 1.0f)) return common::Status::kInvalid;
    const common::Status s = m_decoder.init(m_model, c);
    if (s == common::Status::kOk) m_scoreThreshold = threshold;
    return s;
}

void Int8DetectTask::followGuidanceThreshold() noexcept {
    // Each validated by the parameter table: 0..1.
    bool any = false;
    float want = 1.0f;
    for (const float* c : m_confidence) {
        if (c == nullptr) continue;
        any = true;
        if (*c < want) want = *c;
    }
    if (!any) return;
    float floor = want < kDefaultScoreFloor ? want : kDefaultScoreFloor;
    floor = floor < kMinScoreFloor ? kMinScoreFloor : floor;
    if (floor != m_scoreThreshold) (void)setScoreThreshold(floor);
}

bool Int8DetectTask::pollAccelerator() noexcept {
    hal::OutputSet out;
    const hal::PollResult r = m_accel->poll(out);
    if (r == hal::PollResult::kPending) return true;
    m_onAccel = false;
    const size_t boxes = static_cast<size_t>(m_model.numAnchors) * 4;
    const size_t scores = static_cast<size_t>(m_model.numAnchors) * m_model.numClasses;
    if (r == hal::PollResult::kReady && out.count >= 2 && out.tensors[0].bytes >= boxes * sizeof(float) &&
        out.tensors[1].bytes >= scores * sizeof(float) && boxes <= sizeof m_boxes && scores <= sizeof m_scores) {
        quantiseHead(out.tensors[0], m_model.boxTensor, m_boxes, boxes);
        quantiseHead(out.tensors[1], m_model.scoreTensor, m_scores, scores);
        m_running = false;
        ++m_inferences;
        publish(m_boxes, m_scores);
        return false;
    }
    // Failed in flight (the stick pulled out): from now on the CPU engine, starting with this frame.
    ++m_accelFailures;
    m_accel = nullptr;
    logLine(Severity::kError, "detect: accelerator failed in flight; falling back to the int8 CPU engine");
    m_engine.begin();
    return false;
}

void Int8DetectTask::finish() noexcept {
    m_running = false;
    ++m_inferences;
    publish(m_engine.tensorData(m_model.boxTensor), m_engine.tensorData(m_model.scoreTensor));
}

void Int8DetectTask::publish(const int8_t* boxes, const int8_t* scores) noexcept {
    m_dets.clear();
    m_decoder.decode(boxes, scores, m_dets);
    DetectionFrame f;
    f.sequence = m_sequence;
    f.rx_us = m_clock.nowUs();
    f.capture_us = m_captureUs;
    const float w = static_cast<float>(m_frameWidth), h = static_cast<float>(m_frameHeight);
    if (m_roi.width_px != 0 && m_roi.height_px != 0) {
        f.view.u0 = static_cast<float>(m_roi.x_px) / w;
        f.view.v0 = static_cast<float>(m_roi.y_px) / h;
        f.view.u1 = static_cast<float>(m_roi.x_px + m_roi.width_px) / w;
        f.view.v1 = static_cast<float>(m_roi.y_px + m_roi.height_px) / h;
    }
    for (const vision::Detection& d : m_dets) {
        const uint8_t cls = guidanceClassOf(m_model, d.classId);
        if (cls == kNotATarget || f.count >= kMaxBoxesPerFrame) continue;
        const vision::PixelBox b = m_pre.toFrame(d.box);
        if (cutByWindow(b)) {
            ++m_windowEdgeDrops;
            continue;
        }
        f.boxes[f.count++] = {cls, d.score, b.xmin_px / w, b.ymin_px / h, b.xmax_px / w, b.ymax_px / h};
    }
    m_lastPublished = f;
    m_out.publish(f);
}

void Int8DetectTask::run(const Tick&) noexcept {
    if (!m_ready) return;
    if (!m_running) {
        if (m_camera.takeNewFrame()) begin();
        return;  // preprocessing was this frame's unit of work
    }
    if (m_onAccel && pollAccelerator()) return;
    if (!m_running) return;
    ++m_slices;
    if (m_engine.step(m_slice_us, m_time) == vision::StepResult::kDone) finish();
}

}  // namespace fw
