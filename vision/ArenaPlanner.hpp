// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

namespace vision {

// One buffer to place: its size and the first and last step (layer) that touch it.
struct BufferLifetime {
    uint32_t bytes = 0;
    int32_t firstUse = -1;  // -1: never used, gets no space
    int32_t lastUse = -1;
};

// Greedy offline planner after TFLite Micro's GreedyMemoryPlanner: buffers are placed largest
// first, each at the lowest aligned offset that overlaps no already-placed buffer whose lifetime
// overlaps its own. Returns the arena bytes the plan needs (64-bit: a hostile model cannot wrap
// it); offsets[i] receives buffer i's offset (0 for unused ones; meaningful only when the total
// fits 32 bits, which Engine::init demands). O(n^2) with n <= kMaxTensors, run once at init.
constexpr size_t kArenaAlignment = 16;
uint64_t planArena(const BufferLifetime* buffers, size_t count, uint32_t* offsets) noexcept;

inline bool lifetimesOverlap(const BufferLifetime& a, const BufferLifetime& b) noexcept {
    return a.firstUse <= b.lastUse && b.firstUse <= a.lastUse;
}

}  // namespace vision
