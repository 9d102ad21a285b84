// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace common {

// One status vocabulary for HAL backends and fixed containers; callers must look.
enum class Status : uint8_t {
    kOk = 0,
    kWouldBlock,    // non-blocking call had nothing to do (no byte, no new frame)
    kFull,          // fixed capacity reached; the item was not stored
    kEmpty,         // nothing to take
    kInvalid,       // bad argument or configuration
    kIoError,       // the device reported an error
    kNotOpen,       // the device is not open (missing camera, closed port)
    kTimeout,
    kUnsupported,
};

constexpr const char* statusName(Status s) noexcept {
    switch (s) {
        case Status::kOk: return "ok";
        case Status::kWouldBlock: return "would-block";
        case Status::kFull: return "full";
        case Status::kEmpty: return "empty";
        case Status::kInvalid: return "invalid";
        case Status::kIoError: return "io-error";
        case Status::kNotOpen: return "not-open";
        case Status::kTimeout: return "timeout";
        case Status::kUnsupported: return "unsupported";
    }
    return "?";
}

}  // namespace common
