// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Span.hpp"
#include "common/Status.hpp"
#include "vision/ErrorText.hpp"
#include "vision/Model.hpp"
#include "vision/kernels/KernelTypes.hpp"

namespace vision {

// Time for sliced execution, injected so vision/ needs no HAL: now_us(context) is monotonic µs.
struct TimeSource {
    uint64_t (*nowUs)(void* context) = nullptr;
    void* context = nullptr;
    uint64_t now() const noexcept { return nowUs(context); }
};

enum class StepResult : uint8_t { kPending, kDone, kIdle };

// The int8 graph executor. All activations live in the caller's arena, placed at init from
// tensor lifetimes; weights are used in place from the model blob. An inference runs either
// to the end at once or as a resumable job: step(budget) runs row tiles of layers until its
// slice is spent, so it overruns the budget by at most one tile (a tile holds about tileMacs
// multiply-accumulates). No heap, no exceptions; every check is done in init().
class Engine {
public:
    static constexpr uint32_t kDefaultTileMacs = 1u << 20;

    // Plans activations, then places the kernel set's repacked weights (if it packs any) after
    // them in the same arena and packs them. Refuses (kFull) an arena that does not fit,
    // naming the bytes needed and available.
    [[nodiscard]] common::Status init(const Model& model, common::ByteSpan arena,
                                      const kernels::KernelSet& kernels, ErrorText& error,
                                      uint32_t tileMacs = kDefaultTileMacs) noexcept;

    // The input tensor, to fill (e.g. by Preprocess) before begin(); not touched while idle.
    common::Span<int8_t> input() noexcept;
    const TensorInfo& inputInfo() const noexcept { return m_model->tensors[m_model->inputTensor]; }

    void begin() noexcept;  // starts an inference on the current input
    [[nodiscard]] StepResult step(uint32_t budget_us, const TimeSource& time) noexcept;
    void runToEnd() noexcept;  // begin() and run every remaining tile
    bool busy() const noexcept { return m_busy; }

    // A tensor's bytes in the arena (the outputs are valid once a run is done).
    const int8_t* tensorData(uint16_t tensor) const noexcept;
    const Model& model() const noexcept { return *m_model; }
    uint64_t arenaBytesNeeded() const noexcept { return m_arenaNeeded; }
    uint32_t packedWeightBytes() const noexcept { return m_packedBytes; }
    uint32_t tileCount() const noexcept { return m_tileCount; }
    uint64_t largestTileMacs() const noexcept { return m_largestTileMacs; }
    uint32_t tilesLastStep() const noexcept { return m_tilesLastStep; }
    // MACs of the tiles run so far in this inference (progress, and a work clock for tests).
    uint64_t macsDone() const noexcept { return m_macsDone; }

private:
    void runNextTile() noexcept;
    void runTile(const LayerInfo& layer, uint32_t rowBegin, uint32_t rowEnd) noexcept;
    void runConv(const LayerInfo& layer, uint32_t rowBegin, uint32_t rowEnd) noexcept;
    void runAdd(const LayerInfo& layer, uint32_t rowBegin, uint32_t rowEnd) noexcept;
    void runUpsample(const LayerInfo& layer, uint32_t rowBegin, uint32_t rowEnd) noexcept;
    void runConcat(const LayerInfo& layer) noexcept;
    void planTiles(uint32_t tileMacs) noexcept;
    uint64_t planPacking(uint64_t activationBytes) noexcept;
    kernels::ConvArgs convArgs(const LayerInfo& layer) const noexcept;
    int8_t* data(uint16_t tensor) const noexcept { return m_arena + m_offsets[tensor]; }

    const Model* m_model = nullptr;
    const kernels::KernelSet* m_kernels = nullptr;
    int8_t* m_arena = nullptr;
    uint64_t m_arenaNeeded = 0;
    uint32_t m_packedBytes = 0;
    uint32_t m_offsets[kMaxTensors] = {};
    static constexpr uint32_t kNotPacked = UINT32_MAX;
    uint32_t m_packed[kMaxLayers] = {};  // arena offset of a layer's packed weights
    uint16_t m_rowsPerTile[kMaxLayers] = {};
    uint32_t m_tileCount = 0;
    uint64_t m_largestTileMacs = 0;
    uint32_t m_tilesLastStep = 0;
    uint64_t m_macsDone = 0;
    uint16_t m_layer = 0;
    uint16_t m_row = 0;
    bool m_busy = false;
};

}  // namespace vision
