// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <memory>

#include "vision/Model.hpp"

namespace vision::bench {

// OpenCV DNN FP32 on the CPU (its own backend) running the ONNX twin, on the engine's int8
// input dequantised to NCHW float. The bench alternates it with the int8 engine run by run, so
// a machine shared with other work slows both sides alike and the ratio stays meaningful.
class OpenCvDnnRunner {
public:
    OpenCvDnnRunner();
    ~OpenCvDnnRunner();

    // cv::setNumThreads(threads) when threads > 0. False (and a message on stderr) if the ONNX
    // cannot be loaded.
    bool open(const char* onnx_path, const int8_t* input, const TensorInfo& info, int threads);
    // One forward pass, in milliseconds; negative (and a message on stderr) if it threw.
    double runOnceMs();

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace vision::bench
