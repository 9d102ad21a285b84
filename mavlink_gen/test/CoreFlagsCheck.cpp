// SPDX-License-Identifier: MIT
// Compiled with the core's flags (see module.mk): every generated struct, pack, unpack, visitor and
// enum is instantiated here, so a generator change that breaks -Wconversion, -Wshadow or
// -fno-exceptions fails the build, not the first firmware file that uses the message.
#include "mavlink_gen/test/CoreFlagsCheck.hpp"

#include "mavlink/Enums.hpp"
#include "mavlink/Messages.hpp"
#include "mavlink_gen/Encoder.hpp"

namespace mavlink_gen {
namespace test {
namespace {

struct CountFields {
    size_t count = 0;
    template <typename T>
    void operator()(const char*, const T&) noexcept {
        ++count;
    }
};

}  // namespace

CoreFlagsTotals instantiateEverything(common::ByteSpan scratch) noexcept {
    CoreFlagsTotals totals;
    forEachMessageType([&](auto msg) {
        using M = decltype(msg);
        CountFields fields;
        visitFields(static_cast<const M&>(msg), fields);
        totals.fields += fields.count;
        uint8_t payload[M::kLen];
        totals.payload_bytes += pack(msg, payload);
        unpack(payload, sizeof(payload), msg);
        totals.frame_bytes += encodeMessage(scratch, FrameHeader{}, msg);
        ++totals.messages;
    });
    totals.last_enum_value = raw(MavCmd::kRequestAutopilotCapabilities);
    return totals;
}

}  // namespace test
}  // namespace mavlink_gen
