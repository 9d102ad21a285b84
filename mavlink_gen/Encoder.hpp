// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Span.hpp"
#include "mavlink_gen/Frame.hpp"
#include "mavlink_gen/Signing.hpp"

// Frame writers: a message struct (or raw payload) into a caller buffer, nothing allocated.
namespace mavlink_gen {

// Length of a v2 payload after trailing zeros are cut; never below 1 byte (facts 4.3).
size_t trimmedLength(const uint8_t* payload, size_t len) noexcept;

// Writes one v2 frame (header, zero-trimmed payload, CRC with crc_extra, and a signature block
// when signer is given). Returns the frame length, or 0 if payload_len > 255, msgid > 24 bits or
// out is too small.
size_t encodeFrameV2(common::ByteSpan out, const FrameHeader& header, uint32_t msgid, uint8_t crc_extra,
                     const uint8_t* payload, size_t payload_len, Signer* signer) noexcept;

// Writes one v1 frame (never trimmed, never signed). Returns 0 if msgid > 255 or out is too small.
size_t encodeFrameV1(common::ByteSpan out, const FrameHeader& header, uint32_t msgid, uint8_t crc_extra,
                     const uint8_t* payload, size_t payload_len) noexcept;

// Any generated message struct as a v2 frame (pack() is found by argument-dependent lookup).
template <typename M>
size_t encodeMessage(common::ByteSpan out, const FrameHeader& header, const M& msg,
                     Signer* signer = nullptr) noexcept {
    uint8_t payload[M::kLen];
    pack(msg, payload);
    return encodeFrameV2(out, header, M::kMsgId, M::kCrcExtra, payload, M::kLen, signer);
}

// One sender identity: fixed sysid/compid, its own wrapping sequence number, optional signing.
class Framer {
public:
    Framer(uint8_t sysid, uint8_t compid, Signer* signer = nullptr) noexcept
        : m_sysid(sysid), m_compid(compid), m_signer(signer) {}

    template <typename M>
    size_t write(common::ByteSpan out, const M& msg) noexcept {
        const size_t n = encodeMessage(out, FrameHeader{m_seq, m_sysid, m_compid}, msg, m_signer);
        if (n != 0) ++m_seq;  // wraps at 256 by design
        return n;
    }
    void setSigner(Signer* signer) noexcept { m_signer = signer; }
    uint8_t nextSeq() const noexcept { return m_seq; }

private:
    uint8_t m_sysid;
    uint8_t m_compid;
    uint8_t m_seq = 0;
    Signer* m_signer;
};

}  // namespace mavlink_gen
