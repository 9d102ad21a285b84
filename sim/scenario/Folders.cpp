// SPDX-License-Identifier: MIT
#include "sim/scenario/Folders.hpp"

#include <sys/stat.h>

#include <cstdio>

namespace sim::scenario {

bool makeFolders(const std::string& path) {
    if (path.empty()) return false;
    // A folder on the way may exist, or be unreadable but present: only the end result counts.
    for (size_t at = path.find('/', 1);; at = path.find('/', at + 1)) {
        mkdir(path.substr(0, at).c_str(), 0755);
        if (at == std::string::npos) break;
    }
    struct stat st {};
    return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool writeLines(const std::string& path, const std::vector<std::string>& lines) {
    FILE* f = std::fopen(path.c_str(), "w");
    if (f == nullptr) return false;
    bool ok = true;
    for (const auto& l : lines) ok = std::fprintf(f, "%s\n", l.c_str()) >= 0 && ok;
    return std::fclose(f) == 0 && ok;
}

}  // namespace sim::scenario
