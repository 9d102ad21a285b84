// SPDX-License-Identifier: MIT
#include "mavlink_gen/Parser.hpp"

#include <cstring>

#include "mavlink_gen/Crc.hpp"

namespace mavlink_gen {

void Parser::push(uint8_t byte, FrameSink& sink) noexcept {
    m_pending[m_pendingCount++] = byte;
    while (m_pendingPos < m_pendingCount) step(m_pending[m_pendingPos++], sink);
    m_pendingPos = 0;
    m_pendingCount = 0;
}

void Parser::flush(FrameSink& sink) noexcept {
    // Each round drops at least the candidate's STX, so this ends.
    while (m_len > 0) {
        rescanAfterStx();
        while (m_pendingPos < m_pendingCount) step(m_pending[m_pendingPos++], sink);
        m_pendingPos = 0;
        m_pendingCount = 0;
    }
}

void Parser::step(uint8_t byte, FrameSink& sink) noexcept {
    if (m_len == 0) {
        if (byte != kStxV2 && byte != kStxV1) {
            ++m_stats.bytes_skipped;
            return;
        }
        m_need = 0;
        m_info = nullptr;
    }
    m_buf[m_len++] = byte;
    if (m_len == headerLen()) {
        if (!checkHeader()) return;
    }
    if (m_need != 0 && m_len == m_need) finishFrame(sink);
}

bool Parser::checkHeader() noexcept {
    const bool v2 = m_buf[0] == kStxV2;
    const size_t len = m_buf[1];
    bool isSigned = false;
    uint32_t msgid = 0;
    if (v2) {
        if ((m_buf[2] & static_cast<uint8_t>(~kIncompatKnownMask)) != 0) {
            fail(Failure::kIncompat);
            return false;
        }
        isSigned = (m_buf[2] & kIncompatSigned) != 0;
        msgid = static_cast<uint32_t>(m_buf[7]) | (static_cast<uint32_t>(m_buf[8]) << 8) |
                (static_cast<uint32_t>(m_buf[9]) << 16);
    } else {
        msgid = m_buf[5];
    }
    m_info = findMessage(msgid);
    if (m_info != nullptr) {
        // v2 may trim below min_len; v1 never trims and never carries more than the full length.
        const bool tooLong = len > m_info->len;
        const bool tooShort = !v2 && len < m_info->min_len;
        if (tooLong || tooShort) {
            fail(Failure::kLength);
            return false;
        }
    }
    m_need = headerLen() + len + kChecksumLen + (isSigned ? kSignatureLen : 0u);
    return true;
}

void Parser::finishFrame(FrameSink& sink) noexcept {
    const size_t hdr = headerLen();
    const size_t len = m_buf[1];
    const bool v2 = hdr == kHeaderLenV2;
    FrameView f;
    f.version = v2 ? 2u : 1u;
    f.incompat_flags = v2 ? m_buf[2] : 0u;
    f.compat_flags = v2 ? m_buf[3] : 0u;
    f.seq = v2 ? m_buf[4] : m_buf[2];
    f.sysid = sysid();
    f.compid = compid();
    f.msgid = v2 ? (static_cast<uint32_t>(m_buf[7]) | (static_cast<uint32_t>(m_buf[8]) << 8) |
                    (static_cast<uint32_t>(m_buf[9]) << 16))
                 : m_buf[5];
    f.is_signed = v2 && (m_buf[2] & kIncompatSigned) != 0;
    f.info = m_info;
    f.crc_checked = m_info != nullptr;
    f.payload = common::ConstByteSpan(m_buf + hdr, len);
    f.raw = common::ConstByteSpan(m_buf, m_len);
    if (m_info != nullptr) {
        uint16_t crc = crcAccumulate(m_buf + 1, hdr - 1 + len, kCrcInit);
        crc = crcAccumulate(m_info->crc_extra, crc);
        const uint16_t got = static_cast<uint16_t>(m_buf[hdr + len] | (m_buf[hdr + len + 1] << 8));
        if (crc != got) {
            fail(Failure::kCrc);
            return;
        }
        ++m_stats.frames_ok;
        if (!v2) ++m_stats.frames_v1;
    } else {
        ++m_stats.frames_unknown;
    }
    trackSequence(m_info != nullptr);
    sink.onFrame(f);
    if (m_info == nullptr) {
        // Unverifiable: if this "frame" was garbage it may hide real frames, so look inside it.
        rescanAfterStx();
    } else {
        m_len = 0;
    }
}

void Parser::fail(Failure why) noexcept {
    StreamStats* s = nullptr;
    if (m_len >= headerLen()) {
        s = mutableStream(sysid(), compid());
    }
    switch (why) {
        case Failure::kCrc:
            ++m_stats.crc_errors;
            if (s != nullptr) ++s->crc_errors;
            break;
        case Failure::kLength:
            ++m_stats.bad_lengths;
            if (s != nullptr) ++s->bad_lengths;
            break;
        case Failure::kIncompat:
            ++m_stats.bad_incompat;
            if (s != nullptr) ++s->bad_incompat;
            break;
    }
    rescanAfterStx();
}

// Puts m_buf[1..m_len) in front of the bytes still pending. The total never grows: the STX is
// dropped, so the pending buffer (one frame long) always fits.
void Parser::rescanAfterStx() noexcept {
    const size_t back = m_len - 1;
    const size_t rest = m_pendingCount - m_pendingPos;
    std::memmove(m_pending + back, m_pending + m_pendingPos, rest);  // ranges may overlap either way
    std::memcpy(m_pending, m_buf + 1, back);
    m_pendingPos = 0;
    m_pendingCount = back + rest;
    m_len = 0;
    m_need = 0;
}

const StreamStats* Parser::findStream(uint8_t sysid, uint8_t compid) const noexcept {
    for (size_t i = 0; i < m_streamCount; ++i) {
        if (m_streams[i].sysid == sysid && m_streams[i].compid == compid) return &m_streams[i];
    }
    return nullptr;
}

StreamStats* Parser::mutableStream(uint8_t sysid, uint8_t compid) noexcept {
    for (size_t i = 0; i < m_streamCount; ++i) {
        if (m_streams[i].sysid == sysid && m_streams[i].compid == compid) return &m_streams[i];
    }
    return nullptr;
}

void Parser::trackSequence(bool known) noexcept {
    const uint8_t seq = m_buf[0] == kStxV2 ? m_buf[4] : m_buf[2];
    StreamStats* s = mutableStream(sysid(), compid());
    if (s == nullptr) {
        if (!known) return;  // only verified frames open a stream
        if (m_streamCount == kMaxStreams) {
            ++m_stats.stream_overflow;
            return;
        }
        s = &m_streams[m_streamCount++];
        *s = StreamStats{};
        s->sysid = sysid();
        s->compid = compid();
    } else {
        const uint8_t expected = static_cast<uint8_t>(s->last_seq + 1u);
        if (seq != expected) {
            const uint8_t lost = static_cast<uint8_t>(seq - expected);
            ++s->seq_gaps;
            s->frames_lost += lost;
            ++m_stats.seq_gaps;
            m_stats.frames_lost += lost;
        }
    }
    s->last_seq = seq;
    if (known) {
        ++s->frames_ok;
    } else {
        ++s->frames_unknown;
    }
}

}  // namespace mavlink_gen
