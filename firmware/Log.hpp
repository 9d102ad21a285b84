// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace fw {

// Severities follow MAV_SEVERITY so log lines can become STATUSTEXT unchanged.
enum class Severity : uint8_t {
    kEmergency = 0, kAlert, kCritical, kError, kWarning, kNotice, kInfo, kDebug
};

// The log sink is a plain function chosen by the composition root (stderr on Linux, a buffer in
// tests). Formatting goes into a fixed stack buffer, so logging never allocates.
using LogSink = void (*)(Severity severity, const char* line, void* context);
void setLogSink(LogSink sink, void* context) noexcept;
void logLine(Severity severity, const char* format, ...) noexcept
    __attribute__((format(printf, 2, 3)));
const char* severityName(Severity severity) noexcept;

}  // namespace fw
