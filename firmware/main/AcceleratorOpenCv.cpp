// SPDX-License-Identifier: MIT
#include <cstdio>

#include "firmware/main/Accelerator.hpp"
#include "hal/opencv/OpenCvDnnDevice.hpp"

namespace kestrel_main {

hal::InferenceDevice* openNcs2(const char* onnx_path, uint16_t in_h, uint16_t in_w, uint16_t in_c, char* error,
                               size_t error_len) {
    static hal::opencv::OpenCvDnnDevice device;
    hal::opencv::DnnConfig config;
    config.target = hal::opencv::DnnTarget::kMyriadFp16;
    config.in_h = in_h;
    config.in_w = in_w;
    config.in_c = in_c;
    if (device.open(onnx_path, config) == common::Status::kOk) return &device;
    std::snprintf(error, error_len, "%s", device.lastError());
    return nullptr;
}

}  // namespace kestrel_main
