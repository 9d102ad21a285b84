// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace fw::cfg {

// Minor frame of the cyclic executive: 100 Hz. MAVLink RX runs every frame so a 921600-baud
// UART (about 92 bytes per ms) never holds more than ~1 KB between reads.
constexpr uint32_t kMinorFramePeriodUs = 10000;
// Budgets that can fall in one minor frame may use at most this share of it.
constexpr uint32_t kFrameBudgetPercent = 80;
// Frame-slip log lines are throttled to one per this interval (the count is never throttled).
constexpr uint64_t kSlipLogIntervalUs = 1000000;
// Start-jitter histogram: bins of this width, up to kJitterBins bins, then one overflow bin.
constexpr uint32_t kJitterBinUs = 10;
constexpr uint32_t kJitterBins = 500;
// Most rows one task table may hold.
constexpr uint32_t kMaxTasks = 16;

}  // namespace fw::cfg
