// SPDX-License-Identifier: MIT
#pragma once
// Output folders for the simulator's programs (scenario runs, suites, dataset, ranging and
// range-sweep dumps): every one is made like `mkdir -p`, so an --out under a folder that a
// fresh clone lacks (build/data/...) works the same for each of them.
#include <string>
#include <vector>

namespace sim::scenario {

// Makes path and every missing folder above it; true when path is a folder afterwards.
bool makeFolders(const std::string& path);

// Writes each line and a newline to path (replacing it); false when it cannot be written whole.
bool writeLines(const std::string& path, const std::vector<std::string>& lines);

}  // namespace sim::scenario
