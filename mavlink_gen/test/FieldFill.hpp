// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <type_traits>

// Deterministic, distinct, non-zero field values for round-trip tests: element n of a message gets
// value(n) of its type. Multi-byte patterns catch byte-order and offset mistakes; signed types get
// negative values to catch sign mistakes.
namespace mavlink_gen {
namespace test {

template <typename T>
T fillValue(uint32_t n) {
    if constexpr (std::is_same_v<T, char>) {
        return static_cast<char>('A' + n % 26u);
    } else if constexpr (std::is_same_v<T, float>) {
        return static_cast<float>(n) + 0.25f;
    } else if constexpr (std::is_same_v<T, double>) {
        return static_cast<double>(n) * 1.0e9 + 0.125;
    } else if constexpr (sizeof(T) == 1) {
        return static_cast<T>(std::is_signed_v<T> ? -static_cast<int>(n % 100u + 1u) : static_cast<int>(n % 250u + 1u));
    } else {
        using U = std::make_unsigned_t<T>;
        U pattern = 0;
        for (size_t i = 0; i < sizeof(T); ++i) pattern = static_cast<U>(pattern | (static_cast<U>(0x11u * (i + 1)) << (8 * i)));
        const U v = static_cast<U>(pattern + n);
        return std::is_signed_v<T> ? static_cast<T>(-static_cast<T>(v & (~U{0} >> 2))) : static_cast<T>(v);
    }
}

// Sets every field (every array element) to fillValue of a running counter.
struct Filler {
    uint32_t n = 1;
    template <typename T>
    void operator()(const char*, T& v) {
        if constexpr (std::is_array_v<T>) {
            for (auto& e : v) e = fillValue<std::remove_reference_t<decltype(e)>>(n++);
        } else {
            v = fillValue<T>(n++);
        }
    }
};

// Counts fields whose value differs from what Filler wrote; names the first one.
struct FillChecker {
    uint32_t n = 1;
    int mismatches = 0;
    const char* first_bad = nullptr;
    template <typename T>
    void operator()(const char* name, const T& v) {
        if constexpr (std::is_array_v<T>) {
            for (const auto& e : v) check(name, e == fillValue<std::remove_const_t<std::remove_reference_t<decltype(e)>>>(n++));
        } else {
            check(name, v == fillValue<T>(n++));
        }
    }
    void check(const char* name, bool ok) {
        if (ok) return;
        if (mismatches++ == 0) first_bad = name;
    }
};

}  // namespace test
}  // namespace mavlink_gen
