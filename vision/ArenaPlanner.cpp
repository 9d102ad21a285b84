// SPDX-License-Identifier: MIT
#include "vision/ArenaPlanner.hpp"

#include "vision/Model.hpp"

namespace vision {
namespace {

uint64_t alignUp(uint64_t v) noexcept {
    return (v + kArenaAlignment - 1) & ~uint64_t{kArenaAlignment - 1};
}

// Indices of used buffers, largest first (ties by index so the plan is deterministic).
size_t orderBySize(const BufferLifetime* b, size_t count, uint16_t* order) noexcept {
    size_t n = 0;
    for (size_t i = 0; i < count; ++i) {
        if (b[i].firstUse < 0 || b[i].bytes == 0) continue;
        size_t j = n++;
        while (j > 0 && b[order[j - 1]].bytes < b[i].bytes) {
            order[j] = order[j - 1];
            --j;
        }
        order[j] = static_cast<uint16_t>(i);
    }
    return n;
}

}  // namespace

uint64_t planArena(const BufferLifetime* b, size_t count, uint32_t* offsets) noexcept {
    uint64_t start64[kMaxTensors];
    uint16_t order[kMaxTensors];
    if (count > kMaxTensors) count = kMaxTensors;
    for (size_t i = 0; i < count; ++i) offsets[i] = 0;
    const size_t n = orderBySize(b, count, order);
    uint64_t needed = 0;
    for (size_t k = 0; k < n; ++k) {
        const BufferLifetime& cur = b[order[k]];
        // Conflicting neighbours (already placed, overlapping in time), sorted by offset.
        uint16_t conflicts[kMaxTensors];
        size_t nc = 0;
        for (size_t p = 0; p < k; ++p) {
            const uint16_t other = order[p];
            if (!lifetimesOverlap(cur, b[other])) continue;
            size_t j = nc++;
            while (j > 0 && start64[conflicts[j - 1]] > start64[other]) {
                conflicts[j] = conflicts[j - 1];
                --j;
            }
            conflicts[j] = other;
        }
        // First fit: walk the conflicts in offset order and take the first gap that holds it.
        uint64_t candidate = 0;
        for (size_t j = 0; j < nc; ++j) {
            const uint64_t start = start64[conflicts[j]];
            const uint64_t end = alignUp(start + b[conflicts[j]].bytes);
            if (candidate + cur.bytes <= start) break;
            if (end > candidate) candidate = end;
        }
        start64[order[k]] = candidate;
        offsets[order[k]] = static_cast<uint32_t>(candidate);
        if (candidate + cur.bytes > needed) needed = candidate + cur.bytes;
    }
    return alignUp(needed);
}

}  // namespace vision
