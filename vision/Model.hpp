// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

namespace vision {

constexpr size_t kMaxTensors = 256;
constexpr size_t kMaxLayers = 256;
constexpr size_t kMaxLayerInputs = 8;
constexpr size_t kMaxClasses = 8;
constexpr size_t kClassNameBytes = 16;
// Per tensor; with kMaxTensors this keeps every size and arena offset sum inside 64-bit and
// every single tensor's byte count inside 32-bit arithmetic.
constexpr uint64_t kMaxTensorElements = uint64_t{1} << 24;

enum class OpType : uint8_t {
    kConv2d = 1,           // KxK, stride 1 or 2, SAME padding, OHWI per-channel weights
    kDepthwiseConv2d = 2,  // KxK depthwise, multiplier 1, HWC per-channel weights
    kAdd = 3,              // elementwise, TFLite int8 add arithmetic (inverted residuals)
    kConcat = 4,           // along axis 0 (rows), 1 (columns) or 2 (channels), requantising
    kReshape = 5,          // same bytes, new shape (the SSD head reshapes)
    kUpsample2x = 6,       // nearest: twice the rows and columns (one fewer where the output is
                           // odd), same quantisation (the top-down path into the stride-4 head)
};

// Tensors are one image: rows x columns x channels (NHWC with N = 1), int8.
struct Shape {
    uint16_t h = 0;
    uint16_t w = 0;
    uint16_t c = 0;
    constexpr uint32_t elements() const noexcept {
        return static_cast<uint32_t>(h) * w * c;
    }
    constexpr uint16_t dim(size_t axis) const noexcept { return axis == 0 ? h : (axis == 1 ? w : c); }
};

constexpr bool operator==(const Shape& a, const Shape& b) noexcept {
    return a.h == b.h && a.w == b.w && a.c == b.c;
}

// Per-tensor asymmetric quantisation: real = scale * (q - zeroPoint).
struct TensorInfo {
    Shape shape;
    float scale = 1.0f;
    int32_t zeroPoint = 0;
};

// One layer as the engine runs it; pointers lead into the (const) model blob.
//   conv/depthwise: weights, bias[outC], quant = multiplier[outC] then shift[outC]
//   add:            quant = leftShift, mult1, shift1, mult2, shift2, multOut, shiftOut
//   concat:         quant = (multiplier, shift) per input
struct LayerInfo {
    OpType op = OpType::kConv2d;
    uint8_t kernel = 0;
    uint8_t stride = 0;
    uint8_t numInputs = 0;
    uint8_t axis = 0;
    int8_t actMin = -128;
    int8_t actMax = 127;
    uint16_t inputs[kMaxLayerInputs] = {};
    uint16_t output = 0;
    const int8_t* weights = nullptr;
    uint32_t weightsCount = 0;
    const int32_t* bias = nullptr;
    uint32_t biasCount = 0;
    const int32_t* quant = nullptr;
    uint32_t quantCount = 0;
};

struct ClassInfo {
    char name[kClassNameBytes] = {};
    float width_m = 0.0f;   // physical size, for stadiametric ranging
    float height_m = 0.0f;
};

// A validated model: what the loader fills in from a blob; the caller owns it (static/member).
struct Model {
    uint16_t version = 0;
    uint16_t numTensors = 0;
    uint16_t numLayers = 0;
    uint16_t inputTensor = 0;
    uint16_t boxTensor = 0;    // [anchors, 1, 4]: ty, tx, th, tw per anchor
    uint16_t scoreTensor = 0;  // [anchors, 1, classes]: logits, class 0 = background
    uint16_t numClasses = 0;
    uint32_t numAnchors = 0;
    const float* anchors = nullptr;  // numAnchors x (cy, cx, h, w), normalised
    float variance[4] = {};
    float inputMean = 0.0f;  // real input = (pixel - inputMean) / inputStd
    float inputStd = 1.0f;
    uint64_t macs = 0;
    TensorInfo tensors[kMaxTensors];
    LayerInfo layers[kMaxLayers];
    ClassInfo classes[kMaxClasses];
};

// SAME padding as TensorFlow: the extra row/column, when odd, goes after (bottom/right).
constexpr uint16_t samePaddingBefore(uint16_t in, uint16_t out, uint8_t kernel,
                                     uint8_t stride) noexcept {
    const int32_t total = (static_cast<int32_t>(out) - 1) * stride + kernel - in;
    return total > 0 ? static_cast<uint16_t>(total / 2) : 0;
}

// Multiply-accumulates one layer costs (0 for data movement and adds).
uint64_t layerMacs(const Model& model, const LayerInfo& layer) noexcept;

}  // namespace vision
