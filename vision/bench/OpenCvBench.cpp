// SPDX-License-Identifier: MIT
#include "vision/bench/OpenCvBench.hpp"

#include <chrono>
#include <cstdio>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>

namespace vision::bench {

struct OpenCvDnnRunner::Impl {
    cv::dnn::Net net;
    cv::Mat blob;
    std::vector<cv::Mat> outs;
    const std::vector<cv::String> names = {"boxes", "scores"};
};

OpenCvDnnRunner::OpenCvDnnRunner() : m_impl(std::make_unique<Impl>()) {}
OpenCvDnnRunner::~OpenCvDnnRunner() = default;

bool OpenCvDnnRunner::open(const char* onnx_path, const int8_t* input, const TensorInfo& info, int threads) {
    Impl& d = *m_impl;
    try {
        d.net = cv::dnn::readNetFromONNX(onnx_path);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "kestrel-bench: cannot load %s: %s\n", onnx_path, e.what());
        return false;
    }
    if (threads > 0) cv::setNumThreads(threads);
    d.net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
    d.net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
    const int h = info.shape.h, w = info.shape.w, c = info.shape.c;
    const int dims[4] = {1, c, h, w};
    d.blob = cv::Mat(4, dims, CV_32F);
    float* dst = d.blob.ptr<float>();
    const size_t plane = static_cast<size_t>(h) * static_cast<size_t>(w), channels = static_cast<size_t>(c);
    for (size_t i = 0; i < plane; ++i)  // the engine's HWC int8 -> NCHW real values
        for (size_t ch = 0; ch < channels; ++ch)
            dst[ch * plane + i] = info.scale * static_cast<float>(input[i * channels + ch] - info.zeroPoint);
    return true;
}

double OpenCvDnnRunner::runOnceMs() {
    Impl& d = *m_impl;
    try {
        const auto t0 = std::chrono::steady_clock::now();
        d.net.setInput(d.blob);
        d.net.forward(d.outs, d.names);
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "kestrel-bench: OpenCV DNN forward failed: %s\n", e.what());
        return -1.0;
    }
}

}  // namespace vision::bench
