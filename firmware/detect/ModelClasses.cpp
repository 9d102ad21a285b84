// SPDX-License-Identifier: MIT
#include "firmware/detect/ModelClasses.hpp"

#include <cstring>

namespace fw {

uint8_t guidanceClassOf(const vision::Model& model, uint16_t model_class) noexcept {
    if (model_class == 0 || model_class >= model.numClasses || model_class >= vision::kMaxClasses) return kNotATarget;
    if (std::strncmp(model.classes[model_class].name, "bird", vision::kClassNameBytes) == 0) return kNotATarget;
    return 1;
}

}  // namespace fw
