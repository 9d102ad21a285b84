// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Span.hpp"

namespace mavlink_gen {
namespace test {

struct CoreFlagsTotals {
    size_t messages = 0;
    size_t fields = 0;
    size_t payload_bytes = 0;
    size_t frame_bytes = 0;
    uint32_t last_enum_value = 0;
};

CoreFlagsTotals instantiateEverything(common::ByteSpan scratch) noexcept;

}  // namespace test
}  // namespace mavlink_gen
