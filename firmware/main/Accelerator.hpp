// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/InferenceDevice.hpp"

namespace kestrel_main {

// The NCS2 where the build has it (OpenCV DNN, MYRIAD, FP16 on the model's ONNX); nullptr with
// the reason in `error` otherwise — kestrel then runs the int8 CPU engine and says so. Which file
// provides it is the build's choice. in_h, in_w, in_c: the flown model's input (its ONNX twin
// takes the same), which an int8 submit must fill exactly.
hal::InferenceDevice* openNcs2(const char* onnx_path, uint16_t in_h, uint16_t in_w, uint16_t in_c, char* error,
                               size_t error_len);

}  // namespace kestrel_main
