// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "mavlink_gen/Frame.hpp"

// MAVLink 2 message signing (px4-mavlink-facts 4.4). Time is injected as a value (10 us ticks since
// 2015-01-01 00:00 UTC), never read from a clock here: the core has no POSIX.
namespace mavlink_gen {

constexpr size_t kSigningKeyLen = 32;
constexpr uint64_t kSigningTicksPerSecond = 100000u;           // 10 us units
constexpr uint64_t kSigningEpochUnixS = 1420070400u;           // 2015-01-01 00:00:00 UTC
constexpr uint64_t kSigningTimestampLimit = 60u * kSigningTicksPerSecond;  // new-stream window
constexpr uint64_t kSigningTimestampMax = (uint64_t{1} << 48) - 1u;
constexpr size_t kMaxSigningStreams = 16;

struct SigningKey {
    uint8_t bytes[kSigningKeyLen] = {};
};

// UNIX time in microseconds to a signing timestamp (0 before 2015).
constexpr uint64_t signingTimestampFromUnixUs(uint64_t unix_us) noexcept {
    constexpr uint64_t kEpochUs = kSigningEpochUnixS * 1000000u;
    return unix_us <= kEpochUs ? 0u : (unix_us - kEpochUs) / 10u;
}

// First 48 bits of SHA-256(key | frame[0..frame_len) | link_id | timestamp LE48); frame_len covers
// header, payload and checksum (everything before the signature block).
void computeSignature(const SigningKey& key, const uint8_t* frame, size_t frame_len, uint8_t link_id,
                      uint64_t timestamp, uint8_t out[6]) noexcept;

// Signs outgoing frames. Timestamps strictly increase: each frame gets max(now, last + 1).
class Signer {
public:
    Signer(const SigningKey& key, uint8_t link_id) noexcept : m_key(key), m_linkId(link_id) {}

    void setTime(uint64_t now_ticks) noexcept { m_now = now_ticks; }
    uint8_t linkId() const noexcept { return m_linkId; }
    uint64_t lastTimestamp() const noexcept { return m_last; }

    // Writes the 13-byte block at frame + frame_len; frame must already carry the SIGNED flag.
    void sign(uint8_t* frame, size_t frame_len) noexcept;

private:
    SigningKey m_key;
    uint8_t m_linkId;
    uint64_t m_now = 0;
    uint64_t m_last = 0;
};

enum class SignPolicy : uint8_t {
    kPermissive,      // unsigned frames pass; signed ones must still verify
    kRequireSigned,   // unsigned frames (and every v1 frame) are rejected
};

enum class Verdict : uint8_t {
    kAcceptedSigned,
    kAcceptedUnsigned,
    kBadSignature,
    kReplay,            // timestamp not newer than the stream's last
    kStaleStream,       // new stream more than 60 s behind local time
    kUnsignedRejected,
    kStreamTableFull,   // new stream but every slot is taken
};

const char* verdictName(Verdict v) noexcept;

struct VerifierStats {
    uint32_t accepted_signed = 0;
    uint32_t accepted_unsigned = 0;
    uint32_t bad_signature = 0;
    uint32_t replay = 0;
    uint32_t stale_stream = 0;
    uint32_t unsigned_rejected = 0;
    uint32_t stream_table_full = 0;
};

// Checks incoming frames against one key and keeps the last timestamp per (link id, sysid, compid).
class Verifier {
public:
    Verifier(const SigningKey& key, SignPolicy policy) noexcept : m_key(key), m_policy(policy) {}

    // Local time; it also advances to the newest accepted timestamp, as the reference library does.
    void setTime(uint64_t now_ticks) noexcept {
        if (now_ticks > m_now) m_now = now_ticks;
    }
    void setPolicy(SignPolicy policy) noexcept { m_policy = policy; }
    [[nodiscard]] Verdict check(const FrameView& frame) noexcept;
    const VerifierStats& stats() const noexcept { return m_stats; }
    size_t streamCount() const noexcept { return m_streamCount; }

private:
    struct Stream {
        uint8_t link_id;
        uint8_t sysid;
        uint8_t compid;
        uint64_t last_timestamp;
    };
    Verdict checkSigned(const FrameView& frame) noexcept;
    Stream* findStream(uint8_t link_id, uint8_t sysid, uint8_t compid) noexcept;

    SigningKey m_key;
    SignPolicy m_policy;
    uint64_t m_now = 0;
    Stream m_streams[kMaxSigningStreams] = {};
    size_t m_streamCount = 0;
    VerifierStats m_stats;
};

}  // namespace mavlink_gen
