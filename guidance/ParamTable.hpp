// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>

#include "guidance/Params.hpp"

namespace guidance {

// Every tunable as a named float (MAVLink parameter protocol: at most 16 characters, REAL32),
// with its range. validate() checks through the same table, so the names it reports are the
// names a ground station sees. Integer, boolean and enum values travel as whole floats.
struct ParamInfo {
    const char* name;
    float min;
    float max;
    bool integral;
    float (*get)(const Params&);
    void (*set)(Params&, float);
};

size_t paramCount() noexcept;
const ParamInfo& paramInfo(size_t index) noexcept;
// Index of a parameter by name, or paramCount() when there is none.
size_t paramIndex(const char* name) noexcept;
// Sets one value if it is in range and the whole set still validates; otherwise leaves
// params unchanged and returns false.
[[nodiscard]] bool paramSet(Params& params, size_t index, float value) noexcept;

}  // namespace guidance
