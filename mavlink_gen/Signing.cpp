// SPDX-License-Identifier: MIT
#include "mavlink_gen/Signing.hpp"

#include "mavlink_gen/Sha256.hpp"

namespace mavlink_gen {
namespace {

void putTimestamp(uint8_t* out, uint64_t ts) noexcept {
    for (size_t i = 0; i < 6; ++i) out[i] = static_cast<uint8_t>(ts >> (8u * i));
}

// Compares without early exit so timing does not reveal how many bytes matched.
bool equal6(const uint8_t* a, const uint8_t* b) noexcept {
    uint8_t diff = 0;
    for (size_t i = 0; i < 6; ++i) diff = static_cast<uint8_t>(diff | (a[i] ^ b[i]));
    return diff == 0;
}

}  // namespace

void computeSignature(const SigningKey& key, const uint8_t* frame, size_t frame_len, uint8_t link_id,
                      uint64_t timestamp, uint8_t out[6]) noexcept {
    uint8_t tail[7];
    tail[0] = link_id;
    putTimestamp(tail + 1, timestamp);
    Sha256 sha;
    sha.update(key.bytes, sizeof(key.bytes));
    sha.update(frame, frame_len);
    sha.update(tail, sizeof(tail));
    uint8_t digest[Sha256::kDigestLen];
    sha.finish(digest);
    for (size_t i = 0; i < 6; ++i) out[i] = digest[i];
}

void Signer::sign(uint8_t* frame, size_t frame_len) noexcept {
    uint64_t ts = m_last + 1u;
    if (m_now > ts) ts = m_now;
    m_last = ts;
    uint8_t* block = frame + frame_len;
    block[0] = m_linkId;
    putTimestamp(block + 1, ts);
    computeSignature(m_key, frame, frame_len, m_linkId, ts, block + 7);
}

const char* verdictName(Verdict v) noexcept {
    switch (v) {
        case Verdict::kAcceptedSigned: return "accepted-signed";
        case Verdict::kAcceptedUnsigned: return "accepted-unsigned";
        case Verdict::kBadSignature: return "bad-signature";
        case Verdict::kReplay: return "replay";
        case Verdict::kStaleStream: return "stale-stream";
        case Verdict::kUnsignedRejected: return "unsigned-rejected";
        case Verdict::kStreamTableFull: return "stream-table-full";
    }
    return "?";
}

Verifier::Stream* Verifier::findStream(uint8_t link_id, uint8_t sysid, uint8_t compid) noexcept {
    for (size_t i = 0; i < m_streamCount; ++i) {
        Stream& s = m_streams[i];
        if (s.link_id == link_id && s.sysid == sysid && s.compid == compid) return &s;
    }
    return nullptr;
}

Verdict Verifier::check(const FrameView& frame) noexcept {
    if (!frame.is_signed) {
        if (m_policy == SignPolicy::kRequireSigned) {
            ++m_stats.unsigned_rejected;
            return Verdict::kUnsignedRejected;
        }
        ++m_stats.accepted_unsigned;
        return Verdict::kAcceptedUnsigned;
    }
    return checkSigned(frame);
}

Verdict Verifier::checkSigned(const FrameView& frame) noexcept {
    const size_t signedLen = frame.raw.size() - kSignatureLen;
    const uint8_t link = frame.linkId();
    const uint64_t ts = frame.signatureTimestamp();
    uint8_t expected[6];
    computeSignature(m_key, frame.raw.data(), signedLen, link, ts, expected);
    if (!equal6(expected, frame.raw.data() + signedLen + 7)) {
        ++m_stats.bad_signature;
        return Verdict::kBadSignature;
    }
    Stream* stream = findStream(link, frame.sysid, frame.compid);
    if (stream == nullptr) {
        if (ts + kSigningTimestampLimit < m_now) {
            ++m_stats.stale_stream;
            return Verdict::kStaleStream;
        }
        if (m_streamCount == kMaxSigningStreams) {
            ++m_stats.stream_table_full;
            return Verdict::kStreamTableFull;
        }
        stream = &m_streams[m_streamCount++];
        *stream = Stream{link, frame.sysid, frame.compid, ts};
    } else {
        if (ts <= stream->last_timestamp) {
            ++m_stats.replay;
            return Verdict::kReplay;
        }
        stream->last_timestamp = ts;
    }
    if (ts > m_now) m_now = ts;
    ++m_stats.accepted_signed;
    return Verdict::kAcceptedSigned;
}

}  // namespace mavlink_gen
