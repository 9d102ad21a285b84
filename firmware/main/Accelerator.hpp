// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>

#include "hal/InferenceDevice.hpp"

namespace kestrel_main {

// The NCS2 where the build has it (OpenCV DNN, MYRIAD, FP16 on the model's ONNX); nullptr with
// the reason in `error` otherwise — kestrel then runs the int8 CPU engine and says so. Which file
// provides it is the build's choice.
hal::InferenceDevice* openNcs2(const char* onnx_path, char* error, size_t error_len);

}  // namespace kestrel_main
