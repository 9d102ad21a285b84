// SPDX-License-Identifier: MIT
#pragma once
#include <string>

#include "sim/render/CameraModel.hpp"
#include "sim/render/Renderer.hpp"

namespace sim::render {

// The dataset's classes. Birds are labelled so that evaluation can count the drone boxes they
// draw; whether training learns them as a class or as background is the model's choice
// (tools/train/net.py).
constexpr int kYoloDroneClass = 0;
constexpr int kYoloBirdClass = 1;
inline int yoloClass(const GroundTruth& g) {
    return g.kind == GroundTruth::Kind::kBird ? kYoloBirdClass : kYoloDroneClass;
}

// One YOLO label line for a ground-truth box: "class cx cy w h", each in [0, 1] relative to the
// image, six decimals, no newline. Empty when the object is not visible; the caller picks the
// class of each kind (the dataset labels birds too).
std::string yoloLine(const GroundTruth& g, const CameraModel& camera, int class_id);

}  // namespace sim::render
