// SPDX-License-Identifier: MIT
#include "mavlink_gen/Encoder.hpp"

#include "mavlink_gen/Crc.hpp"

namespace mavlink_gen {

size_t trimmedLength(const uint8_t* payload, size_t len) noexcept {
    while (len > 1 && payload[len - 1] == 0) --len;
    return len;
}

size_t encodeFrameV2(common::ByteSpan out, const FrameHeader& header, uint32_t msgid, uint8_t crc_extra,
                     const uint8_t* payload, size_t payload_len, Signer* signer) noexcept {
    if (payload_len > kMaxPayloadLen || msgid > 0xFFFFFFu) return 0;
    const size_t len = trimmedLength(payload, payload_len);
    const size_t total = kHeaderLenV2 + len + kChecksumLen + (signer != nullptr ? kSignatureLen : 0u);
    if (out.size() < total) return 0;
    uint8_t* f = out.data();
    f[0] = kStxV2;
    f[1] = static_cast<uint8_t>(len);
    f[2] = signer != nullptr ? kIncompatSigned : 0u;
    f[3] = 0;
    f[4] = header.seq;
    f[5] = header.sysid;
    f[6] = header.compid;
    f[7] = static_cast<uint8_t>(msgid);
    f[8] = static_cast<uint8_t>(msgid >> 8);
    f[9] = static_cast<uint8_t>(msgid >> 16);
    for (size_t i = 0; i < len; ++i) f[kHeaderLenV2 + i] = payload[i];
    uint16_t crc = crcAccumulate(f + 1, kHeaderLenV2 - 1 + len, kCrcInit);
    crc = crcAccumulate(crc_extra, crc);
    f[kHeaderLenV2 + len] = static_cast<uint8_t>(crc);
    f[kHeaderLenV2 + len + 1] = static_cast<uint8_t>(crc >> 8);
    if (signer != nullptr) signer->sign(f, kHeaderLenV2 + len + kChecksumLen);
    return total;
}

size_t encodeFrameV1(common::ByteSpan out, const FrameHeader& header, uint32_t msgid, uint8_t crc_extra,
                     const uint8_t* payload, size_t payload_len) noexcept {
    if (payload_len > kMaxPayloadLen || msgid > 0xFFu) return 0;
    const size_t total = kHeaderLenV1 + payload_len + kChecksumLen;
    if (out.size() < total) return 0;
    uint8_t* f = out.data();
    f[0] = kStxV1;
    f[1] = static_cast<uint8_t>(payload_len);
    f[2] = header.seq;
    f[3] = header.sysid;
    f[4] = header.compid;
    f[5] = static_cast<uint8_t>(msgid);
    for (size_t i = 0; i < payload_len; ++i) f[kHeaderLenV1 + i] = payload[i];
    uint16_t crc = crcAccumulate(f + 1, kHeaderLenV1 - 1 + payload_len, kCrcInit);
    crc = crcAccumulate(crc_extra, crc);
    f[kHeaderLenV1 + payload_len] = static_cast<uint8_t>(crc);
    f[kHeaderLenV1 + payload_len + 1] = static_cast<uint8_t>(crc >> 8);
    return total;
}

}  // namespace mavlink_gen
