// SPDX-License-Identifier: MIT
#pragma once
#include "firmware/Log.hpp"

namespace kestrel_main {

// The onboard log: every line to stderr and, with --log DIR, appended to DIR/kestrel.log.
bool openLog(const char* dir);
void closeLog();
void logToStderrAndFile(fw::Severity severity, const char* line, void* context);

}  // namespace kestrel_main
