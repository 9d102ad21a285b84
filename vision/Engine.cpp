// SPDX-License-Identifier: MIT
#include "vision/Engine.hpp"

#include <cstring>

#include "vision/ArenaPlanner.hpp"
#include "vision/QuantMath.hpp"

namespace vision {

using common::Status;

namespace {

// Cost of one output row, for tile sizing: MACs, or bytes moved for data-movement layers.
uint64_t rowWork(const Model& m, const LayerInfo& l) noexcept {
    const Shape out = m.tensors[l.output].shape;
    const uint64_t macs = layerMacs(m, l) / out.h;
    const uint64_t bytes = static_cast<uint64_t>(out.w) * out.c;
    return macs > bytes ? macs : bytes;
}

bool rowTiled(OpType op) noexcept {
    return op == OpType::kConv2d || op == OpType::kDepthwiseConv2d || op == OpType::kAdd ||
           op == OpType::kUpsample2x;
}

}  // namespace

Status Engine::init(const Model& model, common::ByteSpan arena, const kernels::KernelSet& kernels,
                    ErrorText& error, uint32_t tileMacs) noexcept {
    error.clear();
    m_model = &model;
    m_kernels = &kernels;
    m_arena = nullptr;
    m_busy = false;
    BufferLifetime life[kMaxTensors];
    life[model.inputTensor].firstUse = 0;
    for (size_t t = 0; t < model.numTensors; ++t) life[t].bytes = model.tensors[t].shape.elements();
    for (size_t i = 0; i < model.numLayers; ++i) {
        const LayerInfo& l = model.layers[i];
        life[l.output].firstUse = static_cast<int32_t>(i);
        life[l.output].lastUse = static_cast<int32_t>(i);
        for (size_t k = 0; k < l.numInputs; ++k) life[l.inputs[k]].lastUse = static_cast<int32_t>(i);
    }
    // The outputs stay readable after the last layer, for decoding; the input stays as the
    // caller wrote it for the whole run (it may be inspected or run again).
    life[model.inputTensor].lastUse = static_cast<int32_t>(model.numLayers);
    life[model.boxTensor].lastUse = static_cast<int32_t>(model.numLayers);
    life[model.scoreTensor].lastUse = static_cast<int32_t>(model.numLayers);
    m_arenaNeeded = planPacking(planArena(life, model.numTensors, m_offsets));

    const uintptr_t base = reinterpret_cast<uintptr_t>(arena.data());
    const size_t skip = (kArenaAlignment - base % kArenaAlignment) % kArenaAlignment;
    const size_t available = arena.size() > skip ? arena.size() - skip : 0;
    // Offsets are 32-bit: a plan beyond 4 GiB is refused like any other that does not fit.
    if (arena.data() == nullptr || m_arenaNeeded > available || m_arenaNeeded > UINT32_MAX) {
        error.add("tensor arena too small: model needs ").addNumber(m_arenaNeeded);
        error.add(" bytes, arena has ").addNumber(available).add(" (16-aligned)");
        m_model = nullptr;
        return Status::kFull;
    }
    m_arena = reinterpret_cast<int8_t*>(arena.data() + skip);
    for (size_t i = 0; i < model.numLayers; ++i)
        if (m_packed[i] != kNotPacked)
            m_kernels->convPack(convArgs(model.layers[i]), reinterpret_cast<uint8_t*>(m_arena + m_packed[i]));
    planTiles(tileMacs);
    return Status::kOk;
}

// Packed weights sit after the activations, 64-aligned within the arena (kernels load them
// unaligned: the arena itself is only 16-aligned); they are constant once packed.
uint64_t Engine::planPacking(uint64_t activationBytes) noexcept {
    uint64_t end = activationBytes;
    m_packedBytes = 0;
    for (size_t i = 0; i < m_model->numLayers; ++i) {
        m_packed[i] = kNotPacked;
        const LayerInfo& l = m_model->layers[i];
        if (l.op != OpType::kConv2d || m_kernels->convPackedBytes == nullptr) continue;
        const size_t bytes = m_kernels->convPackedBytes(convArgs(l));
        if (bytes == 0) continue;
        end = (end + 63u) & ~uint64_t{63};
        m_packed[i] = static_cast<uint32_t>(end);
        end += bytes;
        m_packedBytes += static_cast<uint32_t>(bytes);
    }
    return end;
}

void Engine::planTiles(uint32_t tileMacs) noexcept {
    m_tileCount = 0;
    m_largestTileMacs = 0;
    for (size_t i = 0; i < m_model->numLayers; ++i) {
        const LayerInfo& l = m_model->layers[i];
        const uint16_t rows = m_model->tensors[l.output].shape.h;
        const uint64_t work = rowWork(*m_model, l);
        uint64_t perTile = rows;
        if (rowTiled(l.op) && work > 0) perTile = tileMacs / work;
        if (perTile < 1) perTile = 1;
        if (perTile > rows) perTile = rows;
        m_rowsPerTile[i] = static_cast<uint16_t>(perTile);
        m_tileCount += static_cast<uint32_t>((rows + perTile - 1) / perTile);
        const uint64_t tileMacsHere = layerMacs(*m_model, l) / rows * perTile;
        if (tileMacsHere > m_largestTileMacs) m_largestTileMacs = tileMacsHere;
    }
}

common::Span<int8_t> Engine::input() noexcept {
    return common::Span<int8_t>(data(m_model->inputTensor), inputInfo().shape.elements());
}

const int8_t* Engine::tensorData(uint16_t tensor) const noexcept {
    return tensor < m_model->numTensors ? data(tensor) : nullptr;
}

void Engine::begin() noexcept {
    m_layer = 0;
    m_row = 0;
    m_macsDone = 0;
    m_busy = true;
}

StepResult Engine::step(uint32_t budget_us, const TimeSource& time) noexcept {
    m_tilesLastStep = 0;
    if (!m_busy) return StepResult::kIdle;
    const uint64_t start_us = time.now();
    // At least one tile per slice so the job always progresses; stop as soon as it is spent.
    do {
        runNextTile();
        ++m_tilesLastStep;
        if (!m_busy) return StepResult::kDone;
    } while (time.now() - start_us < budget_us);
    return StepResult::kPending;
}

void Engine::runToEnd() noexcept {
    begin();
    while (m_busy) runNextTile();
}

void Engine::runNextTile() noexcept {
    const LayerInfo& l = m_model->layers[m_layer];
    const uint16_t rows = m_model->tensors[l.output].shape.h;
    const uint32_t wanted = static_cast<uint32_t>(m_row) + m_rowsPerTile[m_layer];
    const uint32_t end = wanted < rows ? wanted : rows;
    runTile(l, m_row, end);
    m_macsDone += layerMacs(*m_model, l) / rows * (end - m_row);
    m_row = static_cast<uint16_t>(end);
    if (m_row >= rows) {
        m_row = 0;
        if (++m_layer >= m_model->numLayers) m_busy = false;
    }
}

void Engine::runTile(const LayerInfo& l, uint32_t rowBegin, uint32_t rowEnd) noexcept {
    switch (l.op) {
        case OpType::kConv2d:
        case OpType::kDepthwiseConv2d: runConv(l, rowBegin, rowEnd); break;
        case OpType::kAdd: runAdd(l, rowBegin, rowEnd); break;
        case OpType::kConcat: runConcat(l); break;
        case OpType::kUpsample2x: runUpsample(l, rowBegin, rowEnd); break;
        case OpType::kReshape:
            std::memcpy(data(l.output), data(l.inputs[0]),
                        m_model->tensors[l.output].shape.elements());
            break;
    }
}

kernels::ConvArgs Engine::convArgs(const LayerInfo& l) const noexcept {
    const TensorInfo& in = m_model->tensors[l.inputs[0]];
    const TensorInfo& out = m_model->tensors[l.output];
    const size_t index = static_cast<size_t>(&l - m_model->layers);
    kernels::ConvArgs a;
    a.input = m_arena == nullptr ? nullptr : data(l.inputs[0]);
    a.inShape = in.shape;
    a.inZeroPoint = in.zeroPoint;
    a.output = m_arena == nullptr ? nullptr : data(l.output);
    a.outShape = out.shape;
    a.outZeroPoint = out.zeroPoint;
    a.weights = l.weights;
    a.bias = l.bias;
    a.multiplier = l.quant;
    a.shift = l.quant + out.shape.c;
    a.kernel = l.kernel;
    a.stride = l.stride;
    a.padTop = samePaddingBefore(in.shape.h, out.shape.h, l.kernel, l.stride);
    a.padLeft = samePaddingBefore(in.shape.w, out.shape.w, l.kernel, l.stride);
    a.actMin = l.actMin;
    a.actMax = l.actMax;
    if (m_arena != nullptr && m_packed[index] != kNotPacked)
        a.packed = reinterpret_cast<const uint8_t*>(m_arena + m_packed[index]);
    return a;
}

void Engine::runConv(const LayerInfo& l, uint32_t rowBegin, uint32_t rowEnd) noexcept {
    const kernels::ConvArgs a = convArgs(l);
    if (l.op == OpType::kConv2d)
        m_kernels->conv(a, rowBegin, rowEnd);
    else
        m_kernels->depthwise(a, rowBegin, rowEnd);
}

void Engine::runAdd(const LayerInfo& l, uint32_t rowBegin, uint32_t rowEnd) noexcept {
    const Shape s = m_model->tensors[l.output].shape;
    kernels::AddArgs a;
    a.input1 = data(l.inputs[0]);
    a.input2 = data(l.inputs[1]);
    a.output = data(l.output);
    a.input1ZeroPoint = m_model->tensors[l.inputs[0]].zeroPoint;
    a.input2ZeroPoint = m_model->tensors[l.inputs[1]].zeroPoint;
    a.outZeroPoint = m_model->tensors[l.output].zeroPoint;
    a.leftShift = l.quant[0];
    a.multiplier1 = l.quant[1];
    a.shift1 = l.quant[2];
    a.multiplier2 = l.quant[3];
    a.shift2 = l.quant[4];
    a.outMultiplier = l.quant[5];
    a.outShift = l.quant[6];
    a.actMin = l.actMin;
    a.actMax = l.actMax;
    const size_t rowElements = static_cast<size_t>(s.w) * s.c;
    m_kernels->add(a, rowBegin * rowElements, rowEnd * rowElements);
}

// Output pixel (y, x) is input pixel (y / 2, x / 2); the quantisation is the input's.
void Engine::runUpsample(const LayerInfo& l, uint32_t rowBegin, uint32_t rowEnd) noexcept {
    const Shape in = m_model->tensors[l.inputs[0]].shape;
    const Shape out = m_model->tensors[l.output].shape;
    const int8_t* src = data(l.inputs[0]);
    int8_t* dst = data(l.output);
    for (uint32_t y = rowBegin; y < rowEnd; ++y) {
        const int8_t* srcRow = src + static_cast<size_t>(y / 2) * in.w * in.c;
        int8_t* dstRow = dst + static_cast<size_t>(y) * out.w * out.c;
        for (uint32_t x = 0; x < out.w; ++x)
            std::memcpy(dstRow + static_cast<size_t>(x) * out.c, srcRow + static_cast<size_t>(x / 2) * in.c, out.c);
    }
}

// Concat as copies of contiguous runs: outer = product of the dims before the axis.
void Engine::runConcat(const LayerInfo& l) noexcept {
    const TensorInfo& out = m_model->tensors[l.output];
    const size_t rows = out.shape.h;
    const size_t outer = l.axis == 0 ? 1 : (l.axis == 1 ? rows : rows * out.shape.w);
    const size_t outRun = out.shape.elements() / outer;
    size_t position = 0;
    for (size_t k = 0; k < l.numInputs; ++k) {
        const TensorInfo& in = m_model->tensors[l.inputs[k]];
        const size_t run = in.shape.elements() / outer;
        const int8_t* src = data(l.inputs[k]);
        int8_t* dst = data(l.output) + position;
        const bool same = in.zeroPoint == out.zeroPoint && in.scale == out.scale &&
                          l.actMin == -128 && l.actMax == 127;
        const int32_t mult = l.quant[2 * k];
        const int32_t shift = l.quant[2 * k + 1];
        for (size_t o = 0; o < outer; ++o, src += run, dst += outRun) {
            if (same) {
                std::memcpy(dst, src, run);
                continue;
            }
            for (size_t j = 0; j < run; ++j)
                dst[j] = requantize(src[j] - in.zeroPoint, mult, shift, out.zeroPoint, l.actMin,
                                    l.actMax);
        }
        position += run;
    }
}

}  // namespace vision
