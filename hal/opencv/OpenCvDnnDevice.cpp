// SPDX-License-Identifier: MIT
#include "hal/opencv/OpenCvDnnDevice.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>

namespace hal::opencv {

namespace {
enum class State : uint8_t { kIdle, kQueued, kDone, kFailed };
const std::vector<cv::String> kOutputNames = {"boxes", "scores"};

bool myriadAvailable() {
    const auto targets = cv::dnn::getAvailableTargets(cv::dnn::DNN_BACKEND_INFERENCE_ENGINE);
    return std::find(targets.begin(), targets.end(), cv::dnn::DNN_TARGET_MYRIAD) != targets.end();
}
}  // namespace

struct OpenCvDnnDevice::Impl {
    cv::dnn::Net net;
    cv::Mat input;  // 1 x C x H x W float
    std::vector<float> boxes, scores;
    std::string error;
    std::mutex mutex;
    std::condition_variable wake;
    State state = State::kIdle;
    bool stop = false;
    int fail_after = -1;
    int forwards = 0;
    std::thread worker;

    // Runs on the worker, or once on the caller's thread in open() before the worker starts.
    void forward() {
        net.setInput(input);
        std::vector<cv::Mat> outs;
        net.forward(outs, kOutputNames);
        boxes.assign(outs[0].ptr<float>(), outs[0].ptr<float>() + outs[0].total());
        scores.assign(outs[1].ptr<float>(), outs[1].ptr<float>() + outs[1].total());
    }

    void loop() {
        std::unique_lock<std::mutex> lock(mutex);
        for (;;) {
            wake.wait(lock, [this] { return stop || state == State::kQueued; });
            if (stop) return;
            lock.unlock();
            std::string failure;
            try {
                if (fail_after >= 0 && forwards++ >= fail_after) throw std::runtime_error("injected device fault");
                forward();
            } catch (const std::exception& e) {
                failure = e.what();
            }
            lock.lock();
            state = failure.empty() ? State::kDone : State::kFailed;
            if (!failure.empty()) error = "OpenCV DNN forward failed: " + failure;
        }
    }
};

OpenCvDnnDevice::OpenCvDnnDevice() noexcept : m_impl(std::make_unique<Impl>()) {}

OpenCvDnnDevice::~OpenCvDnnDevice() {
    if (m_impl->worker.joinable()) {
        {
            std::lock_guard<std::mutex> lock(m_impl->mutex);
            m_impl->stop = true;
        }
        m_impl->wake.notify_all();
        m_impl->worker.join();
    }
}

common::Status OpenCvDnnDevice::open(const char* onnx_path, const DnnConfig& config) noexcept {
    if (m_open) return common::Status::kOk;
    Impl& d = *m_impl;
    m_config = config;
    try {
        d.net = cv::dnn::readNetFromONNX(onnx_path);
    } catch (const std::exception& e) {
        d.error = std::string("cannot load ONNX model ") + onnx_path + ": " + e.what();
        return common::Status::kNotOpen;
    }
    if (config.target == DnnTarget::kMyriadFp16) {
        if (!myriadAvailable()) {
            d.error = "MYRIAD (NCS2) not available: this OpenCV has no Inference Engine backend "
                      "with a MYRIAD target (needs OpenVINO 2022.3) or no stick is attached";
            return common::Status::kUnsupported;
        }
        d.net.setPreferableBackend(cv::dnn::DNN_BACKEND_INFERENCE_ENGINE);
        d.net.setPreferableTarget(cv::dnn::DNN_TARGET_MYRIAD);
    } else {
        if (config.threads > 0) cv::setNumThreads(config.threads);
        d.net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
        d.net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
    }
    const int dims[4] = {1, config.in_c, config.in_h, config.in_w};
    d.input = cv::Mat(4, dims, CV_32F, cv::Scalar(0.0f));
    try {
        d.forward();  // compiles the network for the target; a target that cannot run fails here
    } catch (const std::exception& e) {
        d.error = std::string("OpenCV DNN cannot run the model on ") + dnnTargetName(config.target) +
                  ": " + e.what();
        return common::Status::kUnsupported;
    }
    if (d.boxes.size() % 4 != 0 || d.boxes.empty() || d.scores.size() % (d.boxes.size() / 4) != 0) {
        d.error = "the ONNX model's boxes/scores outputs do not match an SSD head";
        return common::Status::kInvalid;
    }
    d.fail_after = config.fail_after_forwards;
    m_anchors = d.boxes.size() / 4;
    m_classes = d.scores.size() / m_anchors;
    d.worker = std::thread([&d] { d.loop(); });
    m_open = true;
    return common::Status::kOk;
}

common::Status OpenCvDnnDevice::submit(const TensorView& input) noexcept {
    if (!m_open) return common::Status::kNotOpen;
    Impl& d = *m_impl;
    std::lock_guard<std::mutex> lock(d.mutex);
    if (d.state == State::kQueued) return common::Status::kFull;
    const size_t plane = static_cast<size_t>(m_config.in_h) * m_config.in_w;
    const size_t elements = plane * m_config.in_c;
    float* dst = d.input.ptr<float>();
    if (input.data == nullptr) return common::Status::kInvalid;
    if (input.type == TensorType::kFloat32) {
        if (input.bytes != elements * sizeof(float)) return common::Status::kInvalid;
        std::memcpy(dst, input.data, input.bytes);
    } else {
        if (input.bytes != elements) return common::Status::kInvalid;
        float table[256];
        for (int q = -128; q < 128; ++q)
            table[q + 128] = input.scale * static_cast<float>(q - input.zero_point);
        const int8_t* src = static_cast<const int8_t*>(input.data);
        const size_t channels = m_config.in_c;
        for (size_t i = 0; i < plane; ++i)  // HWC -> CHW
            for (size_t c = 0; c < channels; ++c) dst[c * plane + i] = table[src[i * channels + c] + 128];
    }
    d.state = State::kQueued;
    d.wake.notify_one();
    return common::Status::kOk;
}

PollResult OpenCvDnnDevice::poll(OutputSet& out) noexcept {
    if (!m_open) return PollResult::kIdle;
    Impl& d = *m_impl;
    std::lock_guard<std::mutex> lock(d.mutex);
    switch (d.state) {
        case State::kIdle: return PollResult::kIdle;
        case State::kQueued: return PollResult::kPending;
        case State::kFailed: d.state = State::kIdle; return PollResult::kError;
        case State::kDone: break;
    }
    d.state = State::kIdle;
    out = OutputSet{};
    out.tensors[0] = TensorView{d.boxes.data(), d.boxes.size() * sizeof(float), TensorType::kFloat32, 1.0f, 0};
    out.tensors[1] = TensorView{d.scores.data(), d.scores.size() * sizeof(float), TensorType::kFloat32, 1.0f, 0};
    out.count = 2;
    return PollResult::kReady;
}

const char* OpenCvDnnDevice::lastError() const noexcept { return m_impl->error.c_str(); }

void quantise(const float* src, size_t n, float scale, int32_t zero_point, int8_t* dst) noexcept {
    for (size_t i = 0; i < n; ++i) {
        const float q = std::nearbyint(src[i] / scale) + static_cast<float>(zero_point);
        dst[i] = static_cast<int8_t>(std::clamp(q, -128.0f, 127.0f));
    }
}

const char* dnnTargetName(DnnTarget target) noexcept {
    return target == DnnTarget::kMyriadFp16 ? "MYRIAD (NCS2, FP16)" : "CPU (FP32)";
}

}  // namespace hal::opencv
