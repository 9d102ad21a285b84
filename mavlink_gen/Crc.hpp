// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

// CRC-16/MCRF4XX ("X.25" as MAVLink calls it): poly 0x1021 reflected, init 0xFFFF, no final XOR.
namespace mavlink_gen {

constexpr uint16_t kCrcInit = 0xFFFFu;

constexpr uint16_t crcAccumulate(uint8_t byte, uint16_t crc) noexcept {
    uint8_t tmp = static_cast<uint8_t>(byte ^ static_cast<uint8_t>(crc & 0xFFu));
    tmp = static_cast<uint8_t>(tmp ^ static_cast<uint8_t>(tmp << 4));
    return static_cast<uint16_t>((crc >> 8) ^ (static_cast<uint16_t>(tmp) << 8) ^
                                 (static_cast<uint16_t>(tmp) << 3) ^ (tmp >> 4));
}

constexpr uint16_t crcAccumulate(const uint8_t* data, size_t len, uint16_t crc) noexcept {
    for (size_t i = 0; i < len; ++i) crc = crcAccumulate(data[i], crc);
    return crc;
}

}  // namespace mavlink_gen
