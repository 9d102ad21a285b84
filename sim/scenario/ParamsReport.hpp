// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace sim::scenario {

// What loading a .params file said. A refused line keeps the simulator's value, so a study
// that flies "with" a file one of whose lines was refused flew without that line: the counts
// go into metrics.json for tools/eval/flight.py to refuse such a study.
struct ParamsReport {
    // "params: PATH:LINE: message" per refused line, then a summary line.
    std::vector<std::string> lines;
    uint32_t applied = 0;
    uint32_t refused = 0;
};

}  // namespace sim::scenario
