// SPDX-License-Identifier: MIT
#include "firmware/main/LogFile.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace kestrel_main {
namespace {
FILE* g_file = nullptr;
}

bool openLog(const char* dir) {
    if (dir == nullptr) return true;
    if (mkdir(dir, 0755) != 0 && errno != EEXIST) {
        std::fprintf(stderr, "kestrel: cannot create log directory %s: %s\n", dir, std::strerror(errno));
        return false;
    }
    char path[512];
    std::snprintf(path, sizeof path, "%s/kestrel.log", dir);
    g_file = std::fopen(path, "a");
    if (g_file == nullptr) {
        std::fprintf(stderr, "kestrel: cannot open %s: %s\n", path, std::strerror(errno));
        return false;
    }
    return true;
}

void closeLog() {
    if (g_file != nullptr) std::fclose(g_file);
    g_file = nullptr;
}

void logToStderrAndFile(fw::Severity severity, const char* line, void*) {
    std::fprintf(stderr, "[%s] %s\n", fw::severityName(severity), line);
    if (g_file != nullptr) {
        std::fprintf(g_file, "[%s] %s\n", fw::severityName(severity), line);
        std::fflush(g_file);
    }
}

}  // namespace kestrel_main
