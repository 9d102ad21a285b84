// SPDX-License-Identifier: MIT
// Per-layer checks of the loader: shapes chain, arrays lie inside the blob, and quantisation
// stays in the ranges QuantMath.hpp needs for exact int32 arithmetic.
#include <cstring>

#include "vision/ModelFormat.hpp"
#include "vision/ModelLoader.hpp"
#include "vision/QuantMath.hpp"

namespace vision {
namespace {

bool bad(ErrorText& e, size_t layer, const char* what) noexcept {
    e.add("layer ").addNumber(layer).add(": ").add(what);
    return false;
}

// `count` elements of `elementBytes` at `offset` lie in the data part of the body.
bool arrayFits(uint32_t offset, uint32_t count, size_t elementBytes, size_t bodyBytes) noexcept {
    if (count == 0) return true;
    if (offset < format::kHeaderBytes || offset % elementBytes != 0) return false;
    return static_cast<uint64_t>(offset) + static_cast<uint64_t>(count) * elementBytes <= bodyBytes;
}

int32_t quantAt(const LayerInfo& l, size_t i) noexcept {
    int32_t v = 0;
    std::memcpy(&v, reinterpret_cast<const uint8_t*>(l.quant) + 4 * i, sizeof v);
    return v;
}

bool multiplierOk(int32_t mult, int32_t shift) noexcept {
    return mult >= 0 && shift >= kMinShift && shift <= kMaxShift;
}

// Only the arithmetic ops carry data: no weights, no bias, exactly quantWords of quantisation.
bool carriesOnly(const LayerInfo& l, uint32_t quantWords) noexcept {
    return l.weightsCount == 0 && l.biasCount == 0 && l.quantCount == quantWords;
}

bool sameQuantisation(const TensorInfo& a, const TensorInfo& b) noexcept {
    return a.zeroPoint == b.zeroPoint && std::memcmp(&a.scale, &b.scale, sizeof a.scale) == 0;
}

bool checkConv(const Model& m, const LayerInfo& l, size_t i, ErrorText& e) noexcept {
    const bool depthwise = l.op == OpType::kDepthwiseConv2d;
    if (l.numInputs != 1) return bad(e, i, "convolution takes one input");
    if (l.kernel == 0 || l.kernel > 7 || l.kernel % 2 == 0 || l.stride < 1 || l.stride > 2)
        return bad(e, i, "kernel must be odd 1..7 and stride 1 or 2");
    const Shape in = m.tensors[l.inputs[0]].shape;
    const Shape out = m.tensors[l.output].shape;
    if (out.h != (in.h + l.stride - 1) / l.stride || out.w != (in.w + l.stride - 1) / l.stride)
        return bad(e, i, "output rows/columns do not follow from input and stride (SAME)");
    if (depthwise && out.c != in.c) return bad(e, i, "depthwise changes the channel count");
    const uint64_t taps = static_cast<uint64_t>(l.kernel) * l.kernel;
    const uint64_t dot = depthwise ? taps : taps * in.c;
    if (dot > kMaxDotLength) return bad(e, i, "dot product longer than 16384");
    if (l.weightsCount != dot * (depthwise ? in.c : out.c))
        return bad(e, i, "weight count does not match the shapes");
    if (l.biasCount != out.c || l.quantCount != 2u * out.c)
        return bad(e, i, "bias or multiplier count differs from output channels");
    return true;
}

bool checkConvValues(const LayerInfo& l, size_t i, ErrorText& e) noexcept {
    for (size_t c = 0; c < l.biasCount; ++c) {
        int32_t b = 0;
        std::memcpy(&b, reinterpret_cast<const uint8_t*>(l.bias) + 4 * c, sizeof b);
        if (b > kMaxAbsBias || b < -kMaxAbsBias) return bad(e, i, "bias beyond +-2^30");
        if (!multiplierOk(quantAt(l, c), quantAt(l, l.biasCount + c)))
            return bad(e, i, "multiplier negative or shift outside [-31, 30]");
    }
    return true;
}

bool checkAdd(const Model& m, const LayerInfo& l, size_t i, ErrorText& e) noexcept {
    if (l.numInputs != 2) return bad(e, i, "add takes two inputs");
    const Shape out = m.tensors[l.output].shape;
    if (!(m.tensors[l.inputs[0]].shape == out) || !(m.tensors[l.inputs[1]].shape == out))
        return bad(e, i, "add inputs and output differ in shape");
    if (!carriesOnly(l, 7)) return bad(e, i, "add needs exactly 7 quantisation words");
    return true;
}

bool checkAddValues(const LayerInfo& l, size_t i, ErrorText& e) noexcept {
    const int32_t leftShift = quantAt(l, 0);
    if (leftShift < 0 || leftShift > kMaxAddLeftShift) return bad(e, i, "add left shift > 22");
    for (size_t k = 1; k < 7; k += 2)
        if (!multiplierOk(quantAt(l, k), quantAt(l, k + 1)) || quantAt(l, k + 1) > 0)
            return bad(e, i, "add multiplier negative or shift outside [-31, 0]");
    return true;
}

bool checkConcat(const Model& m, const LayerInfo& l, size_t i, ErrorText& e) noexcept {
    if (l.numInputs < 1 || l.axis > 2) return bad(e, i, "concat needs inputs and axis 0..2");
    if (!carriesOnly(l, 2u * l.numInputs)) return bad(e, i, "concat needs a multiplier and shift per input");
    const Shape out = m.tensors[l.output].shape;
    uint32_t sum = 0;
    for (size_t k = 0; k < l.numInputs; ++k) {
        const Shape in = m.tensors[l.inputs[k]].shape;
        for (size_t a = 0; a < 3; ++a)
            if (a != l.axis && in.dim(a) != out.dim(a))
                return bad(e, i, "concat inputs differ off the concat axis");
        sum += in.dim(l.axis);
    }
    if (sum != out.dim(l.axis)) return bad(e, i, "concat inputs do not add up to the output");
    return true;
}

bool checkConcatValues(const LayerInfo& l, size_t i, ErrorText& e) noexcept {
    for (size_t k = 0; k < l.numInputs; ++k)
        if (!multiplierOk(quantAt(l, 2 * k), quantAt(l, 2 * k + 1)))
            return bad(e, i, "concat multiplier negative or shift outside [-31, 30]");
    return true;
}

bool checkReshape(const Model& m, const LayerInfo& l, size_t i, ErrorText& e) noexcept {
    if (l.numInputs != 1) return bad(e, i, "reshape takes one input");
    const TensorInfo& in = m.tensors[l.inputs[0]];
    const TensorInfo& out = m.tensors[l.output];
    if (in.shape.elements() != out.shape.elements())
        return bad(e, i, "reshape changes the element count");
    if (!sameQuantisation(in, out)) return bad(e, i, "reshape changes the quantisation");
    if (!carriesOnly(l, 0)) return bad(e, i, "reshape carries no data");
    return true;
}

// An odd map at stride s comes from a map at stride 2s with (n + 1) / 2 rows, so doubling it
// overshoots by one: the output may keep one row (column) fewer than twice the input.
bool doubles(uint32_t in, uint32_t out) noexcept { return in > 0 && (out == 2 * in || out + 1 == 2 * in); }

bool checkUpsample(const Model& m, const LayerInfo& l, size_t i, ErrorText& e) noexcept {
    if (l.numInputs != 1) return bad(e, i, "upsample takes one input");
    const TensorInfo& in = m.tensors[l.inputs[0]];
    const TensorInfo& out = m.tensors[l.output];
    if (out.shape.c != in.shape.c || !doubles(in.shape.h, out.shape.h) || !doubles(in.shape.w, out.shape.w))
        return bad(e, i, "upsample output is not twice the input's rows and columns");
    if (!sameQuantisation(in, out)) return bad(e, i, "upsample changes the quantisation");
    if (!carriesOnly(l, 0)) return bad(e, i, "upsample carries no data");
    return true;
}

bool checkWiring(const Model& m, const LayerInfo& l, size_t i, const bool* produced,
                 ErrorText& e) noexcept {
    if (l.numInputs > kMaxLayerInputs) return bad(e, i, "more than 8 inputs");
    if (l.output >= m.numTensors) return bad(e, i, "output tensor index out of range");
    if (produced[l.output]) return bad(e, i, "output tensor already written (or is the input)");
    for (size_t k = 0; k < l.numInputs; ++k) {
        if (l.inputs[k] >= m.numTensors) return bad(e, i, "input tensor index out of range");
        if (!produced[l.inputs[k]]) return bad(e, i, "input tensor not computed before use");
    }
    if (l.actMin > l.actMax) return bad(e, i, "activation min above max");
    return true;
}

}  // namespace

namespace detail {

bool validateLayer(Model& m, size_t i, const LayerOffsets& o, common::ConstByteSpan body,
                   bool* produced, ErrorText& e) noexcept {
    LayerInfo& l = m.layers[i];
    if (!checkWiring(m, l, i, produced, e)) return false;
    bool shapesOk = false;
    switch (l.op) {
        case OpType::kConv2d:
        case OpType::kDepthwiseConv2d: shapesOk = checkConv(m, l, i, e); break;
        case OpType::kAdd: shapesOk = checkAdd(m, l, i, e); break;
        case OpType::kConcat: shapesOk = checkConcat(m, l, i, e); break;
        case OpType::kReshape: shapesOk = checkReshape(m, l, i, e); break;
        case OpType::kUpsample2x: shapesOk = checkUpsample(m, l, i, e); break;
        default: return bad(e, i, "unknown operator");
    }
    if (!shapesOk) return false;
    if (!arrayFits(o.weights, l.weightsCount, 1, body.size()) ||
        !arrayFits(o.bias, l.biasCount, 4, body.size()) ||
        !arrayFits(o.quant, l.quantCount, 4, body.size()))
        return bad(e, i, "weights, bias or quantisation lie outside the blob or misaligned");
    l.weights = reinterpret_cast<const int8_t*>(body.data() + o.weights);
    l.bias = reinterpret_cast<const int32_t*>(body.data() + o.bias);
    l.quant = reinterpret_cast<const int32_t*>(body.data() + o.quant);
    if (l.op == OpType::kAdd && !checkAddValues(l, i, e)) return false;
    if (l.op == OpType::kConcat && !checkConcatValues(l, i, e)) return false;
    const bool conv = l.op == OpType::kConv2d || l.op == OpType::kDepthwiseConv2d;
    if (conv && !checkConvValues(l, i, e)) return false;
    produced[l.output] = true;
    return true;
}

}  // namespace detail

uint64_t layerMacs(const Model& m, const LayerInfo& l) noexcept {
    const Shape out = m.tensors[l.output].shape;
    const uint64_t taps = static_cast<uint64_t>(l.kernel) * l.kernel;
    if (l.op == OpType::kConv2d) return out.elements() * taps * m.tensors[l.inputs[0]].shape.c;
    if (l.op == OpType::kDepthwiseConv2d) return out.elements() * taps;
    return 0;
}

}  // namespace vision
