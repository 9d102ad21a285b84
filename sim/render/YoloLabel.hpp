// SPDX-License-Identifier: MIT
#pragma once
#include <string>

#include "sim/render/CameraModel.hpp"
#include "sim/render/Renderer.hpp"

namespace sim::render {

// One YOLO label line for a ground-truth box: "class cx cy w h", each in [0, 1] relative to the
// image, six decimals, no newline. Empty when the object is not visible; the caller picks the
// class of each kind (the dataset labels birds too).
std::string yoloLine(const GroundTruth& g, const CameraModel& camera, int class_id);

}  // namespace sim::render
