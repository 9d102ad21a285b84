// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

namespace vision {

// CRC-32/IEEE 802.3 (reflected, polynomial 0xEDB88320, init and xorout 0xFFFFFFFF), the one
// zlib and Python's zlib.crc32 compute, so the model generator and the loader agree.
uint32_t crc32(const uint8_t* data, size_t size) noexcept;

// Continues a running CRC: crc32Update(crc32Update(0, a), b) == crc32(a ++ b).
uint32_t crc32Update(uint32_t crc, const uint8_t* data, size_t size) noexcept;

}  // namespace vision
