// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "firmware/Executive.hpp"

namespace fw {

// Text reports of the executive's measurements, written line by line to a sink so the same
// code serves the console table (make run), the markdown report (make timing-report) and tests.
using LineSink = void (*)(const char* line, void* context);

// Worst-case response time of row i: over every minor frame where it is due, the sum of the
// costs of the due rows up to and including it (tasks run to completion in table order).
// cost_of(j) is the budget or a measured maximum.
uint64_t responseTimeUs(const Executive& e, size_t i, bool use_measured) noexcept;
// Share of the minor frame the table demands on average: sum of cost / (divisor * period).
double utilisation(const Executive& e, bool use_measured) noexcept;

void writeTimingTable(const Executive& e, LineSink sink, void* context) noexcept;
void writeTimingMarkdown(const Executive& e, const char* run_label, LineSink sink, void* context) noexcept;
// CSV of each task's start-jitter histogram: "task,bin_start_us,count" (overflow bin last).
void writeJitterCsv(const Executive& e, LineSink sink, void* context) noexcept;

}  // namespace fw
