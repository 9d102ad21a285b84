// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Status.hpp"

namespace common {

// Fixed-capacity vector (the ETL shape: capacity in the type, an interface base that erases it).
// Elements live in an in-object array, so T must be default-constructible and copyable: the
// module's element types are plain records (detections, tracks, pool rows). Full is a returned
// status plus a counter, never UB.
template <typename T>
class IFixedVector {
public:
    size_t size() const noexcept { return m_size; }
    size_t capacity() const noexcept { return m_capacity; }
    bool empty() const noexcept { return m_size == 0; }
    bool full() const noexcept { return m_size == m_capacity; }
    size_t highWater() const noexcept { return m_highWater; }
    uint32_t rejected() const noexcept { return m_rejected; }

    [[nodiscard]] Status push(const T& item) noexcept {
        if (m_size == m_capacity) {
            ++m_rejected;
            return Status::kFull;
        }
        m_items[m_size++] = item;
        if (m_size > m_highWater) m_highWater = m_size;
        return Status::kOk;
    }
    [[nodiscard]] Status popBack(T& out) noexcept {
        if (m_size == 0) return Status::kEmpty;
        out = m_items[--m_size];
        return Status::kOk;
    }
    // Removes element i by moving the last one into its place (order not kept: O(1)).
    [[nodiscard]] Status swapErase(size_t i) noexcept {
        if (i >= m_size) return Status::kInvalid;
        m_items[i] = m_items[m_size - 1];
        --m_size;
        return Status::kOk;
    }
    void clear() noexcept { m_size = 0; }

    T& operator[](size_t i) noexcept { return m_items[i]; }
    const T& operator[](size_t i) const noexcept { return m_items[i]; }
    T* begin() noexcept { return m_items; }
    T* end() noexcept { return m_items + m_size; }
    const T* begin() const noexcept { return m_items; }
    const T* end() const noexcept { return m_items + m_size; }

protected:
    IFixedVector(T* items, size_t capacity) noexcept : m_items(items), m_capacity(capacity) {}
    ~IFixedVector() = default;
    IFixedVector(const IFixedVector&) = delete;
    IFixedVector& operator=(const IFixedVector&) = delete;

private:
    T* m_items;
    size_t m_capacity;
    size_t m_size = 0;
    size_t m_highWater = 0;
    uint32_t m_rejected = 0;
};

template <typename T, size_t N>
class FixedVector final : public IFixedVector<T> {
    static_assert(N > 0, "capacity must be positive");

public:
    FixedVector() noexcept : IFixedVector<T>(m_storage, N) {}

private:
    T m_storage[N]{};
};

}  // namespace common
