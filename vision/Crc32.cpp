// SPDX-License-Identifier: MIT
#include "vision/Crc32.hpp"

namespace vision {
namespace {

struct Crc32Table {
    uint32_t entry[256];
};

constexpr Crc32Table makeTable() noexcept {
    Crc32Table t{};
    for (uint32_t i = 0; i < 256; ++i) {
        uint32_t c = i;
        for (int k = 0; k < 8; ++k) c = (c & 1u) ? (0xEDB88320u ^ (c >> 1)) : (c >> 1);
        t.entry[i] = c;
    }
    return t;
}

constexpr Crc32Table kTable = makeTable();

}  // namespace

uint32_t crc32Update(uint32_t crc, const uint8_t* data, size_t size) noexcept {
    uint32_t c = crc ^ 0xFFFFFFFFu;
    for (size_t i = 0; i < size; ++i) c = kTable.entry[(c ^ data[i]) & 0xFFu] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}

uint32_t crc32(const uint8_t* data, size_t size) noexcept { return crc32Update(0, data, size); }

}  // namespace vision
