// SPDX-License-Identifier: MIT
#include "vision/bench/OpenCvBench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>

namespace vision::bench {

bool timeOpenCvDnn(const char* onnx_path, const int8_t* input, const TensorInfo& info, int threads,
                   int runs, int warmup, Latency& out) {
    cv::dnn::Net net;
    try {
        net = cv::dnn::readNetFromONNX(onnx_path);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "kestrel-bench: cannot load %s: %s\n", onnx_path, e.what());
        return false;
    }
    if (threads > 0) cv::setNumThreads(threads);
    net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
    net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
    const int h = info.shape.h, w = info.shape.w, c = info.shape.c;
    const int dims[4] = {1, c, h, w};
    cv::Mat blob(4, dims, CV_32F);
    float* dst = blob.ptr<float>();
    const size_t plane = static_cast<size_t>(h) * static_cast<size_t>(w);
    for (size_t i = 0; i < plane; ++i)  // the engine's HWC int8 -> NCHW real values
        for (size_t ch = 0; ch < static_cast<size_t>(c); ++ch)
            dst[ch * plane + i] = info.scale * static_cast<float>(input[i * static_cast<size_t>(c) + ch] - info.zeroPoint);
    const std::vector<cv::String> names = {"boxes", "scores"};
    std::vector<cv::Mat> outs;
    std::vector<double> ms;
    try {
        for (int i = 0; i < warmup + runs; ++i) {
            const auto t0 = std::chrono::steady_clock::now();
            net.setInput(blob);
            net.forward(outs, names);
            const auto t1 = std::chrono::steady_clock::now();
            if (i >= warmup) ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "kestrel-bench: OpenCV DNN forward failed: %s\n", e.what());
        return false;
    }
    std::sort(ms.begin(), ms.end());
    out.median_ms = ms[ms.size() / 2];
    out.p90_ms = ms[std::min(ms.size() - 1, ms.size() * 9 / 10)];
    return true;
}

}  // namespace vision::bench
