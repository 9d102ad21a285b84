// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

// Self-contained SHA-256 (FIPS 180-4) for MAVLink 2 signing: streaming, no heap, no platform
// headers, so it builds into the core for every target.
namespace mavlink_gen {

class Sha256 {
public:
    static constexpr size_t kDigestLen = 32;

    Sha256() noexcept { reset(); }
    void reset() noexcept;
    void update(const uint8_t* data, size_t len) noexcept;
    // Writes the 32-byte digest; the object must be reset() before reuse.
    void finish(uint8_t out[kDigestLen]) noexcept;

private:
    void compress(const uint8_t block[64]) noexcept;

    uint32_t m_state[8] = {};
    uint8_t m_block[64] = {};
    size_t m_blockLen = 0;
    uint64_t m_totalLen = 0;  // bytes
};

}  // namespace mavlink_gen
