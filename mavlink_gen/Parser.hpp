// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Span.hpp"
#include "mavlink_gen/Frame.hpp"

// Byte-at-a-time MAVLink v1/v2 parser. Never allocates; every buffer is a member. A frame that
// fails (CRC, length, unknown incompat flag) is dropped and its bytes after the STX are scanned
// again, so a garbage STX cannot swallow real frames behind it.
namespace mavlink_gen {

// Receives each frame; the view is valid only during the call.
class FrameSink {
public:
    virtual void onFrame(const FrameView& frame) noexcept = 0;

protected:
    ~FrameSink() = default;
};

struct ParserStats {
    uint32_t frames_ok = 0;       // known msgid, CRC good (v1 and v2)
    uint32_t frames_v1 = 0;       // of frames_ok, how many were v1
    uint32_t frames_unknown = 0;  // unknown msgid, delivered with crc_checked = false
    uint32_t crc_errors = 0;
    uint32_t bad_lengths = 0;     // payload length outside [min_len, len] (v2: above len)
    uint32_t bad_incompat = 0;    // incompat flag bits we do not understand
    uint32_t seq_gaps = 0;        // times a stream's seq jumped
    uint32_t frames_lost = 0;     // sum of the jumps (missing seq numbers)
    uint32_t bytes_skipped = 0;   // bytes that started no frame
    uint32_t stream_overflow = 0; // good frames from a stream the table had no slot for
};

// Counters of one (sysid, compid) as claimed by frame headers. Only CRC-verified frames open a
// stream, so garbage cannot fill the table.
struct StreamStats {
    uint8_t sysid = 0;
    uint8_t compid = 0;
    uint8_t last_seq = 0;
    uint32_t frames_ok = 0;
    uint32_t frames_unknown = 0;
    uint32_t crc_errors = 0;
    uint32_t bad_lengths = 0;
    uint32_t bad_incompat = 0;
    uint32_t seq_gaps = 0;
    uint32_t frames_lost = 0;
};

class Parser {
public:
    static constexpr size_t kMaxStreams = 16;

    // Feeds one byte; calls sink.onFrame() for every frame it completes (zero or more).
    void push(uint8_t byte, FrameSink& sink) noexcept;
    void push(common::ConstByteSpan bytes, FrameSink& sink) noexcept {
        for (uint8_t b : bytes) push(b, sink);
    }

    // End of input (a file, a closed link): gives up the incomplete candidate frame and scans its
    // bytes again, so frames hidden behind a garbage STX near the end are not lost.
    void flush(FrameSink& sink) noexcept;

    const ParserStats& stats() const noexcept { return m_stats; }
    size_t streamCount() const noexcept { return m_streamCount; }
    const StreamStats& stream(size_t i) const noexcept { return m_streams[i]; }
    // nullptr if that (sysid, compid) has sent no good frame.
    const StreamStats* findStream(uint8_t sysid, uint8_t compid) const noexcept;

private:
    enum class Failure : uint8_t { kCrc, kLength, kIncompat };

    void step(uint8_t byte, FrameSink& sink) noexcept;
    bool checkHeader() noexcept;
    void finishFrame(FrameSink& sink) noexcept;
    void fail(Failure why) noexcept;
    void rescanAfterStx() noexcept;
    void trackSequence(bool known) noexcept;
    StreamStats* mutableStream(uint8_t sysid, uint8_t compid) noexcept;

    size_t headerLen() const noexcept { return m_buf[0] == kStxV2 ? kHeaderLenV2 : kHeaderLenV1; }
    uint8_t sysid() const noexcept { return m_buf[0] == kStxV2 ? m_buf[5] : m_buf[3]; }
    uint8_t compid() const noexcept { return m_buf[0] == kStxV2 ? m_buf[6] : m_buf[4]; }

    uint8_t m_buf[kMaxFrameLen] = {};
    size_t m_len = 0;    // bytes of the current candidate frame in m_buf
    size_t m_need = 0;   // its full length, known once the header is in
    const MessageInfo* m_info = nullptr;
    // Bytes still to scan: the rest of a failed candidate plus whatever followed it.
    uint8_t m_pending[kMaxFrameLen + 1] = {};
    size_t m_pendingPos = 0;
    size_t m_pendingCount = 0;
    StreamStats m_streams[kMaxStreams] = {};
    size_t m_streamCount = 0;
    ParserStats m_stats;
};

}  // namespace mavlink_gen
