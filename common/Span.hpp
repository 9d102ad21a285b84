// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

namespace common {

// A pointer and a length; C++17 has no std::span and the core must not allocate.
template <typename T>
class Span {
public:
    constexpr Span() noexcept = default;
    constexpr Span(T* data, size_t size) noexcept : m_data(data), m_size(size) {}
    template <size_t N>
    constexpr Span(T (&array)[N]) noexcept : m_data(array), m_size(N) {}

    constexpr T* data() const noexcept { return m_data; }
    constexpr size_t size() const noexcept { return m_size; }
    constexpr bool empty() const noexcept { return m_size == 0; }
    constexpr T& operator[](size_t i) const noexcept { return m_data[i]; }
    constexpr T* begin() const noexcept { return m_data; }
    constexpr T* end() const noexcept { return m_data + m_size; }
    constexpr Span first(size_t n) const noexcept { return Span(m_data, n < m_size ? n : m_size); }
    constexpr Span subspan(size_t offset) const noexcept {
        return offset >= m_size ? Span() : Span(m_data + offset, m_size - offset);
    }

private:
    T* m_data = nullptr;
    size_t m_size = 0;
};

using ByteSpan = Span<uint8_t>;
using ConstByteSpan = Span<const uint8_t>;

}  // namespace common
