// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vision/Preprocess.hpp"

namespace kdetect {

enum class EngineKind : uint8_t { kInt8, kOpenCv };

// One box in pixels of the input image, with the stadiametric range of guidance (negative when
// there is none: a class that is not a target, or a box clipped by the image edge).
struct Box {
    float x0 = 0.0f, y0 = 0.0f, x1 = 0.0f, y1 = 0.0f;
    float score = 0.0f;
    std::string class_name;
    float range_m = -1.0f;
};

// The firmware's detect pipeline on one RGB image: vision::Preprocess to the model input, the
// int8 engine (runToEnd) or OpenCV DNN FP32 on the model's ONNX twin, vision::SsdDecoder, and
// guidance::positionCorrected on a Pi Camera V2 model (its field of view) at the image's size.
class Detector {
public:
    Detector();
    ~Detector();

    // blob_path: the model (empty: the embedded one); onnx: its twin (only read for kOpenCv).
    // False with `error` filled.
    bool init(const std::string& blob_path, const std::string& onnx, EngineKind engine,
              float threshold, std::string& error);
    bool detect(const vision::ImageView& rgb, std::vector<Box>& out, std::string& error);

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace kdetect
