// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "vision/Model.hpp"

namespace fw {

// What guidance makes of a model class. Guidance ranges each box by the size class it carries
// (CLSn_W_M / CLSn_H_M); the model's classes are what it was trained to tell apart.
constexpr uint8_t kNotATarget = 0xFF;

// The guidance size class of model class model_class: background, a class the model does not
// have and "bird" are not targets (a model with a bird class tells birds from drones, and their
// boxes stop here); every drone class ranges as the medium (0.35 m) airframe, size class 1,
// until the model carries a size per class.
uint8_t guidanceClassOf(const vision::Model& model, uint16_t model_class) noexcept;

}  // namespace fw
