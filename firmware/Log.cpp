// SPDX-License-Identifier: MIT
#include "firmware/Log.hpp"

#include <cstdarg>
#include <cstdio>

namespace fw {
namespace {
LogSink g_sink = nullptr;
void* g_context = nullptr;
constexpr unsigned kLineBytes = 256;
}  // namespace

void setLogSink(LogSink sink, void* context) noexcept {
    g_sink = sink;
    g_context = context;
}

void logLine(Severity severity, const char* format, ...) noexcept {
    if (g_sink == nullptr) return;
    char line[kLineBytes];
    va_list args;
    va_start(args, format);
    std::vsnprintf(line, sizeof line, format, args);
    va_end(args);
    g_sink(severity, line, g_context);
}

const char* severityName(Severity severity) noexcept {
    static constexpr const char* kNames[] = {"EMERGENCY", "ALERT", "CRITICAL", "ERROR",
                                             "WARNING", "NOTICE", "INFO", "DEBUG"};
    const auto i = static_cast<unsigned>(severity);
    return i < 8 ? kNames[i] : "?";
}

}  // namespace fw
