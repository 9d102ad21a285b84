// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/Span.hpp"
#include "mavlink_gen/services/Router.hpp"

// QGroundControl's telemetry log (.tlog): each raw MAVLink frame preceded by its receive time as
// an 8-byte big-endian count of microseconds since the Unix epoch. No header, no link ids.
namespace hal::tlog {

struct TlogStats {
    uint64_t frames = 0;          // frames handed to write()
    uint64_t frames_written = 0;  // frames that reached the file
    uint64_t frames_dropped = 0;  // lost to a failed write or a closed file
    uint64_t bytes_written = 0;
    uint32_t write_errors = 0;
    int last_errno = 0;
};

// Buffered writer. The buffer is allocated by open(); write() only copies into it and writes the
// whole buffer when it is full, so a failure (disk full, I/O error) costs the buffered frames,
// is counted, and never stops the caller.
class TlogWriter {
public:
    static constexpr size_t kDefaultBufferBytes = 64 * 1024;

    explicit TlogWriter(size_t buffer_bytes = kDefaultBufferBytes) : m_capacity(buffer_bytes) {}
    ~TlogWriter() { close(); }
    TlogWriter(const TlogWriter&) = delete;
    TlogWriter& operator=(const TlogWriter&) = delete;

    // Creates or truncates path (mode 0644). false with *error on failure.
    bool open(const std::string& path, std::string* error);
    bool isOpen() const noexcept { return m_fd >= 0; }
    void write(uint64_t unix_us, common::ConstByteSpan frame) noexcept;
    // Writes what is buffered; false when that failed (the frames are then counted as dropped).
    bool flush() noexcept;
    void close() noexcept;
    const TlogStats& stats() const noexcept { return m_stats; }

private:
    size_t m_capacity;
    std::vector<uint8_t> m_buf;
    size_t m_fill = 0;
    size_t m_bufferedFrames = 0;
    int m_fd = -1;
    TlogStats m_stats;
};

// Records every frame the router receives, once (duplicates from a second link are left out),
// with the router's monotonic time moved to Unix time by a fixed offset the firmware measures
// at start (wall clock minus monotonic clock).
class TlogTap final : public mavlink_gen::services::FrameTap {
public:
    TlogTap(TlogWriter& writer, int64_t unix_minus_monotonic_us) noexcept
        : m_writer(writer), m_offsetUs(unix_minus_monotonic_us) {}
    void onLinkFrame(size_t link, const mavlink_gen::FrameView& f, uint64_t now_us, bool duplicate) noexcept override;

private:
    TlogWriter& m_writer;
    int64_t m_offsetUs;
};

struct TlogRecord {
    uint64_t unix_us = 0;
    std::vector<uint8_t> frame;
};

// Reads a .tlog back (tests, tools). Each frame's length comes from its header; false with
// *error at a truncated or unrecognised record (the records before it are kept).
bool readTlog(const std::string& path, std::vector<TlogRecord>& out, std::string* error);

}  // namespace hal::tlog
