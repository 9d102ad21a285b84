// SPDX-License-Identifier: MIT
#include <cstdio>

#include "firmware/main/Accelerator.hpp"
#include "hal/opencv/OpenCvDnnDevice.hpp"

namespace kestrel_main {

hal::InferenceDevice* openNcs2(const char* onnx_path, char* error, size_t error_len) {
    static hal::opencv::OpenCvDnnDevice device;
    hal::opencv::DnnConfig config;
    config.target = hal::opencv::DnnTarget::kMyriadFp16;
    if (device.open(onnx_path, config) == common::Status::kOk) return &device;
    std::snprintf(error, error_len, "%s", device.lastError());
    return nullptr;
}

}  // namespace kestrel_main
