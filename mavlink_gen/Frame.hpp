// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Span.hpp"
#include "mavlink_gen/MessageInfo.hpp"

// MAVLink framing constants (px4-mavlink-facts 4.1) and the decoded-frame view the parser hands on.
namespace mavlink_gen {

constexpr uint8_t kStxV2 = 0xFDu;
constexpr uint8_t kStxV1 = 0xFEu;
constexpr uint8_t kIncompatSigned = 0x01u;   // MAVLINK_IFLAG_SIGNED, the only defined bit
constexpr uint8_t kIncompatKnownMask = 0x01u;
constexpr size_t kHeaderLenV2 = 10;          // STX..msgid
constexpr size_t kHeaderLenV1 = 6;           // STX, len, seq, sysid, compid, msgid
constexpr size_t kChecksumLen = 2;
constexpr size_t kSignatureLen = 13;         // link id, 6-byte timestamp, 6-byte signature
constexpr size_t kMaxPayloadLen = 255;
constexpr size_t kMaxFrameLen = kHeaderLenV2 + kMaxPayloadLen + kChecksumLen + kSignatureLen;  // 280

// Header fields the sender chooses for every frame.
struct FrameHeader {
    uint8_t seq = 0;
    uint8_t sysid = 0;
    uint8_t compid = 0;
};

// One frame as received. Spans point into the parser's buffer: valid only during the callback.
struct FrameView {
    uint8_t version = 2;          // 1 or 2
    uint8_t incompat_flags = 0;
    uint8_t compat_flags = 0;
    uint8_t seq = 0;
    uint8_t sysid = 0;
    uint8_t compid = 0;
    uint32_t msgid = 0;
    bool is_signed = false;
    // True when msgid is in the table, so the CRC was checked with its CRC_EXTRA. An unknown
    // message's CRC cannot be verified: routers may forward it, nothing should act on it.
    bool crc_checked = false;
    const MessageInfo* info = nullptr;  // nullptr for an unknown msgid
    common::ConstByteSpan payload;      // as transmitted (v2: possibly zero-trimmed)
    common::ConstByteSpan raw;          // the whole frame, STX to the last signature byte

    // Signature block fields; only meaningful when is_signed.
    uint8_t linkId() const noexcept { return raw[raw.size() - kSignatureLen]; }
    uint64_t signatureTimestamp() const noexcept {
        uint64_t ts = 0;
        const size_t at = raw.size() - kSignatureLen + 1;
        for (size_t i = 0; i < 6; ++i) ts |= static_cast<uint64_t>(raw[at + i]) << (8u * i);
        return ts;
    }
};

// Looks a message up in the generated table (binary search); nullptr when unknown.
const MessageInfo* findMessage(uint32_t msgid) noexcept;

}  // namespace mavlink_gen
