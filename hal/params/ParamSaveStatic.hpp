// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>

#include "mavlink_gen/services/ParamServer.hpp"

namespace hal::params {

// The same file saveParamFile() writes (QGroundControl's .params text, sorted by name; temporary
// file, fsync, rename, fsync of the folder), built in fixed buffers so that a save while flying
// — after a ground station's PARAM_SET — allocates nothing. `path` must be shorter than 480
// characters; on failure the old file is untouched and `error` says what failed.
bool saveParamFileStatic(const char* path, const mavlink_gen::services::ParamServer& server, char* error,
                         size_t error_len) noexcept;

}  // namespace hal::params
