// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "vision/Model.hpp"

namespace vision::bench {

struct Latency {
    double median_ms = 0.0;
    double p90_ms = 0.0;
};

// OpenCV DNN FP32 on the CPU (its own backend) running the ONNX twin, on the engine's int8
// input dequantised to NCHW float: --warmup untimed then `runs` timed forward passes, with
// cv::setNumThreads(threads) when threads > 0. False (and a message on stderr) if the ONNX
// cannot be loaded or run.
bool timeOpenCvDnn(const char* onnx_path, const int8_t* input, const TensorInfo& info, int threads,
                   int runs, int warmup, Latency& out);

}  // namespace vision::bench
