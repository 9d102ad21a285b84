// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

// Shapes of the generated message table (mavlink/MessageTable.hpp). The codec needs only
// (msgid, min_len, len, crc_extra); the per-field rows let tools read and write any message
// generically from its payload bytes.
namespace mavlink_gen {

enum class FieldType : uint8_t {
    kUint8, kInt8, kChar, kUint16, kInt16, kUint32, kInt32, kFloat, kUint64, kInt64, kDouble
};

constexpr size_t fieldTypeSize(FieldType t) noexcept {
    switch (t) {
        case FieldType::kUint8: case FieldType::kInt8: case FieldType::kChar: return 1;
        case FieldType::kUint16: case FieldType::kInt16: return 2;
        case FieldType::kUint32: case FieldType::kInt32: case FieldType::kFloat: return 4;
        case FieldType::kUint64: case FieldType::kInt64: case FieldType::kDouble: return 8;
    }
    return 0;
}

struct FieldInfo {
    const char* name;      // XML name
    FieldType type;        // element type
    uint8_t array_len;     // 0 for a scalar
    uint8_t offset;        // byte offset in the full (untrimmed) payload
    bool extension;        // MAVLink 2 extension field (after min_len)
    const char* units;     // XML units, "" if none
    const char* enum_name; // XML enum, "" if none
};

struct MessageInfo {
    uint32_t msgid;
    const char* name;
    uint8_t min_len;   // payload bytes of the base fields
    uint8_t len;       // payload bytes with extensions
    uint8_t crc_extra;
    const FieldInfo* fields;  // XML order
    uint8_t field_count;
};

}  // namespace mavlink_gen
