// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

namespace fw {

// One row of the schedule: a task runs in minor frame m when m % divisor == offset.
// `slot` indexes the runnable array the owner of the table binds at init.
struct TaskRow {
    const char* name;
    uint8_t slot;
    uint16_t divisor;
    uint16_t offset;
    uint32_t budget_us;
};

constexpr uint32_t gcd(uint32_t a, uint32_t b) noexcept { return b == 0 ? a : gcd(b, a % b); }
constexpr uint32_t lcm(uint32_t a, uint32_t b) noexcept { return a / gcd(a, b) * b; }

// The major frame: after this many minor frames every task's pattern repeats.
template <size_t N>
constexpr uint32_t majorFrame(const TaskRow (&rows)[N]) noexcept {
    uint32_t major = 1;
    for (size_t i = 0; i < N; ++i) major = lcm(major, rows[i].divisor);
    return major;
}

template <size_t N>
constexpr bool offsetsValid(const TaskRow (&rows)[N]) noexcept {
    for (size_t i = 0; i < N; ++i) {
        if (rows[i].divisor == 0 || rows[i].offset >= rows[i].divisor) return false;
    }
    return true;
}

// Each slot bound exactly once, so no runnable is silently left out.
template <size_t N>
constexpr bool slotsValid(const TaskRow (&rows)[N]) noexcept {
    for (size_t i = 0; i < N; ++i) {
        if (rows[i].slot >= N) return false;
        for (size_t j = i + 1; j < N; ++j) {
            if (rows[i].slot == rows[j].slot) return false;
        }
    }
    return true;
}

// Sum of the budgets of the tasks due in minor frame m.
template <size_t N>
constexpr uint32_t frameBudgetUs(const TaskRow (&rows)[N], uint32_t m) noexcept {
    uint32_t sum = 0;
    for (size_t i = 0; i < N; ++i) {
        if (m % rows[i].divisor == rows[i].offset) sum += rows[i].budget_us;
    }
    return sum;
}

// The largest budget sum over every minor frame of the major frame.
template <size_t N>
constexpr uint32_t worstFrameBudgetUs(const TaskRow (&rows)[N]) noexcept {
    uint32_t worst = 0;
    const uint32_t major = majorFrame(rows);
    for (uint32_t m = 0; m < major; ++m) {
        const uint32_t b = frameBudgetUs(rows, m);
        if (b > worst) worst = b;
    }
    return worst;
}

template <size_t N>
constexpr bool budgetsFit(const TaskRow (&rows)[N], uint32_t period_us, uint32_t percent) noexcept {
    return static_cast<uint64_t>(worstFrameBudgetUs(rows)) * 100u <=
           static_cast<uint64_t>(period_us) * percent;
}

}  // namespace fw
