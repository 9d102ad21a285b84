// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

namespace common {

// Fixed pool of N slots handed out by pointer. acquire() returns nullptr when every slot is in
// use (counted); release() of a pointer that is not ours or not in use is refused, not UB.
template <typename T, size_t N>
class Pool final {
    static_assert(N > 0 && N <= 64, "pool tracks slots in one 64-bit mask");

public:
    T* acquire() noexcept {
        for (size_t i = 0; i < N; ++i) {
            const uint64_t bit = uint64_t{1} << i;
            if ((m_used & bit) == 0) {
                m_used |= bit;
                ++m_inUse;
                if (m_inUse > m_highWater) m_highWater = m_inUse;
                m_slots[i] = T{};
                return &m_slots[i];
            }
        }
        ++m_exhausted;
        return nullptr;
    }
    bool release(const T* item) noexcept {
        if (item < m_slots || item >= m_slots + N) return false;
        const size_t i = static_cast<size_t>(item - m_slots);
        const uint64_t bit = uint64_t{1} << i;
        if ((m_used & bit) == 0) return false;
        m_used &= ~bit;
        --m_inUse;
        return true;
    }
    size_t inUse() const noexcept { return m_inUse; }
    static constexpr size_t capacity() noexcept { return N; }
    size_t highWater() const noexcept { return m_highWater; }
    uint32_t exhausted() const noexcept { return m_exhausted; }

private:
    T m_slots[N]{};
    uint64_t m_used = 0;
    size_t m_inUse = 0;
    size_t m_highWater = 0;
    uint32_t m_exhausted = 0;
};

}  // namespace common
