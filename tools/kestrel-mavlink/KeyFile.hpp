// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Status.hpp"

// Loads a 32-byte MAVLink 2 signing key. POSIX, so it lives at the edge (backend archive); the
// firmware's composition root and the kestrel-mavlink tool share it.
namespace kestrel_mavlink {

constexpr size_t kKeyFileLen = 32;

struct KeyFileResult {
    common::Status status = common::Status::kInvalid;
    char message[200] = {};  // why it was refused; empty on success
};

// Refuses (kInvalid, with a message naming the file) a key file that is not a regular file, is not
// exactly 32 bytes, or has any permission bit beyond 0600; kNotOpen / kIoError when it cannot be
// read.
KeyFileResult loadKeyFile(const char* path, uint8_t (&key)[kKeyFileLen]) noexcept;

}  // namespace kestrel_mavlink
