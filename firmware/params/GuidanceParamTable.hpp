// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>

#include "common/Span.hpp"
#include "guidance/Params.hpp"
#include "mavlink_gen/services/ParamServer.hpp"

namespace fw {

// kestrel's tunables as MAVLink parameters: one row per entry of guidance's own table, so the
// parameter server and guidance::validate() agree on names and ranges. Names are the guidance
// names in upper case (QGroundControl shows PX4's parameters that way), at most 16 characters.
class GuidanceParamTable {
public:
    static constexpr size_t kMaxRows = 96;

    // Binds the rows to `params` (which must outlive the table). Returns the rows in use.
    common::Span<const mavlink_gen::services::ParamDesc> bind(guidance::Params& params) noexcept;
    // The server's accept hook: the whole set must still validate.
    static bool accept(void* params, const char** why) noexcept;

private:
    mavlink_gen::services::ParamDesc m_rows[kMaxRows];
    char m_names[kMaxRows][mavlink_gen::services::ParamServer::kIdLen + 1]{};
    size_t m_count = 0;
};

}  // namespace fw
