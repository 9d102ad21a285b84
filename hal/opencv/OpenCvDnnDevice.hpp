// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>

#include "common/Status.hpp"
#include "hal/InferenceDevice.hpp"

namespace hal::opencv {

// Where OpenCV DNN runs the float model: FP32 on this machine's CPU, or FP16 on an NCS2
// (DNN_BACKEND_INFERENCE_ENGINE + DNN_TARGET_MYRIAD; needs an OpenCV built with OpenVINO 2022.3,
// the last release with MYRIAD, and the stick plugged in).
enum class DnnTarget : uint8_t { kCpuFp32, kMyriadFp16 };

struct DnnConfig {
    DnnTarget target = DnnTarget::kCpuFp32;
    int threads = 0;  // cv::setNumThreads for the CPU target (process-wide); 0 leaves it alone
    // The model input; an int8 submit must carry exactly in_h * in_w * in_c bytes. The defaults
    // are the default model's; set them from the blob's input for any other.
    uint16_t in_h = 336;
    uint16_t in_w = 448;
    uint16_t in_c = 3;
    // Fault injection: after this many forward passes on the worker, every further one throws,
    // as when the NCS2 is pulled out in flight (tests of the fallback path); < 0: never.
    int fail_after_forwards = -1;
};

// An InferenceDevice on OpenCV DNN running the ONNX twin of the int8 model
// (tools/model/onnx_export.py). submit() copies the input and hands it to a worker thread;
// poll() reports kPending until the forward pass is done, then kReady once with two float views
// into the device's own buffers (tensors[0] boxes [anchors][4], tensors[1] scores
// [anchors][classes], blob anchor order), valid until the next submit(); then kIdle. A forward
// pass that throws (the NCS2 pulled out in flight) reports kError once, with lastError().
//
// Input: an int8 TensorView in the engine's layout (HWC, real = scale * (q - zero_point)), which
// is dequantised, or a float32 TensorView already in NCHW.
class OpenCvDnnDevice final : public InferenceDevice {
public:
    OpenCvDnnDevice() noexcept;
    ~OpenCvDnnDevice();
    OpenCvDnnDevice(const OpenCvDnnDevice&) = delete;
    OpenCvDnnDevice& operator=(const OpenCvDnnDevice&) = delete;

    // Loads the ONNX file, selects the target and runs one forward pass on zeros, so a missing
    // or unusable target (no NCS2, an OpenCV without OpenVINO) fails here rather than in
    // flight: kNotOpen for an unreadable model, kUnsupported for a target this OpenCV or this
    // machine cannot run; lastError() says which and why. The firmware falls back to the int8
    // engine on anything but kOk.
    [[nodiscard]] common::Status open(const char* onnx_path, const DnnConfig& config) noexcept;

    // kOk; kFull while one is in flight; kNotOpen before a successful open(); kInvalid for an
    // input of the wrong size or type.
    [[nodiscard]] common::Status submit(const TensorView& input) noexcept override;
    [[nodiscard]] PollResult poll(OutputSet& out) noexcept override;

    const char* lastError() const noexcept;
    bool isOpen() const noexcept { return m_open; }
    DnnTarget target() const noexcept { return m_config.target; }
    size_t anchors() const noexcept { return m_anchors; }
    size_t classes() const noexcept { return m_classes; }

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
    DnnConfig m_config;
    bool m_open = false;
    size_t m_anchors = 0;
    size_t m_classes = 0;
};

// Float head values onto an int8 quantisation (round to nearest, saturate), so the float
// outputs can go through vision::SsdDecoder, which reads the engine's int8 heads.
void quantise(const float* src, size_t n, float scale, int32_t zero_point, int8_t* dst) noexcept;

const char* dnnTargetName(DnnTarget target) noexcept;

}  // namespace hal::opencv
