// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Status.hpp"

namespace common {

// Fixed-capacity FIFO. A full ring refuses the new item (kFull, counted) so no data already
// queued is silently lost; callers that want "latest wins" pop first. Single-threaded by design:
// the executive runs every task on one thread.
template <typename T, size_t N>
class Ring final {
    static_assert(N > 0, "capacity must be positive");

public:
    size_t size() const noexcept { return m_count; }
    static constexpr size_t capacity() noexcept { return N; }
    bool empty() const noexcept { return m_count == 0; }
    bool full() const noexcept { return m_count == N; }
    size_t highWater() const noexcept { return m_highWater; }
    uint32_t rejected() const noexcept { return m_rejected; }

    [[nodiscard]] Status push(const T& item) noexcept {
        if (m_count == N) {
            ++m_rejected;
            return Status::kFull;
        }
        m_items[(m_head + m_count) % N] = item;
        ++m_count;
        if (m_count > m_highWater) m_highWater = m_count;
        return Status::kOk;
    }
    [[nodiscard]] Status pop(T& out) noexcept {
        if (m_count == 0) return Status::kEmpty;
        out = m_items[m_head];
        m_head = (m_head + 1) % N;
        --m_count;
        return Status::kOk;
    }
    // Oldest-first access without removing; i < size().
    const T& peek(size_t i) const noexcept { return m_items[(m_head + i) % N]; }
    void clear() noexcept {
        m_head = 0;
        m_count = 0;
    }

private:
    T m_items[N]{};
    size_t m_head = 0;
    size_t m_count = 0;
    size_t m_highWater = 0;
    uint32_t m_rejected = 0;
};

}  // namespace common
