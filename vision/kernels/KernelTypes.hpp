// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "vision/Model.hpp"

namespace vision::kernels {

// Everything a convolution (full or depthwise) needs; built per tile from a LayerInfo.
// Weights: conv OHWI [outC][k][k][inC]; depthwise HWC [k][k][C]. quant: multiplier then shift
// per output channel. Padding is SAME (padTop/padLeft before, the rest after).
struct ConvArgs {
    const int8_t* input = nullptr;
    Shape inShape;
    int32_t inZeroPoint = 0;
    int8_t* output = nullptr;
    Shape outShape;
    int32_t outZeroPoint = 0;
    const int8_t* weights = nullptr;
    const int32_t* bias = nullptr;
    const int32_t* multiplier = nullptr;
    const int32_t* shift = nullptr;
    uint8_t kernel = 1;
    uint8_t stride = 1;
    uint16_t padTop = 0;
    uint16_t padLeft = 0;
    int32_t actMin = -128;
    int32_t actMax = 127;
    // Weights rearranged by the kernel set's pack() at init (64-byte aligned), or null: the
    // kernel then rearranges per call on its stack. Same bits either way.
    const uint8_t* packed = nullptr;
};

// TFLite int8 add: both inputs scaled to a common 2^leftShift fixed point, summed, requantised.
struct AddArgs {
    const int8_t* input1 = nullptr;
    const int8_t* input2 = nullptr;
    int8_t* output = nullptr;
    int32_t input1ZeroPoint = 0;
    int32_t input2ZeroPoint = 0;
    int32_t outZeroPoint = 0;
    int32_t leftShift = 20;
    int32_t multiplier1 = 0;
    int32_t shift1 = 0;
    int32_t multiplier2 = 0;
    int32_t shift2 = 0;
    int32_t outMultiplier = 0;
    int32_t outShift = 0;
    int32_t actMin = -128;
    int32_t actMax = 127;
};

// Computes output rows [rowBegin, rowEnd) only, so a large layer can run in row tiles.
using ConvFn = void (*)(const ConvArgs& args, uint32_t rowBegin, uint32_t rowEnd);
// Computes elements [begin, end).
using AddFn = void (*)(const AddArgs& args, size_t begin, size_t end);
// Bytes pack() needs for a convolution of these shapes (0: it uses the weights as they are).
using PackSizeFn = size_t (*)(const ConvArgs& args);
using PackFn = void (*)(const ConvArgs& args, uint8_t* destination);

// One implementation of the arithmetic kernels; every set gives the reference set's bits.
struct KernelSet {
    const char* name = "";
    ConvFn conv = nullptr;
    ConvFn depthwise = nullptr;
    AddFn add = nullptr;
    PackSizeFn convPackedBytes = nullptr;  // null: conv never uses packed weights
    PackFn convPack = nullptr;
};

}  // namespace vision::kernels
