// SPDX-License-Identifier: MIT
#include <cstdio>

#include "firmware/main/Accelerator.hpp"

namespace kestrel_main {

hal::InferenceDevice* openNcs2(const char*, uint16_t, uint16_t, uint16_t, char* error, size_t error_len) {
    std::snprintf(error, error_len, "this build has no NCS2 backend (it needs OpenCV built with OpenVINO 2022.3)");
    return nullptr;
}

}  // namespace kestrel_main
