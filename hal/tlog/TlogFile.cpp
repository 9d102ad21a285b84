// SPDX-License-Identifier: MIT
#include "hal/tlog/TlogFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include "mavlink_gen/Frame.hpp"

namespace hal::tlog {
namespace {
constexpr size_t kStampLen = 8;

// Frame length from its first bytes; 0 when they are no frame.
size_t frameLength(const uint8_t* p, size_t avail) {
    if (avail < 3) return 0;
    if (p[0] == mavlink_gen::kStxV2) {
        const bool is_signed = (p[2] & mavlink_gen::kIncompatSigned) != 0;
        return mavlink_gen::kHeaderLenV2 + p[1] + mavlink_gen::kChecksumLen + (is_signed ? mavlink_gen::kSignatureLen : 0);
    }
    if (p[0] == mavlink_gen::kStxV1) return mavlink_gen::kHeaderLenV1 + p[1] + mavlink_gen::kChecksumLen;
    return 0;
}
}  // namespace

bool TlogWriter::open(const std::string& path, std::string* error) {
    close();
    m_fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (m_fd < 0) {
        if (error != nullptr) *error = "cannot open " + path + ": " + std::strerror(errno);
        return false;
    }
    m_buf.assign(m_capacity < kStampLen + mavlink_gen::kMaxFrameLen ? kStampLen + mavlink_gen::kMaxFrameLen
                                                                    : m_capacity, 0);
    m_fill = 0;
    m_bufferedFrames = 0;
    return true;
}

void TlogWriter::write(uint64_t unix_us, common::ConstByteSpan frame) noexcept {
    ++m_stats.frames;
    if (m_fd < 0 || frame.size() > mavlink_gen::kMaxFrameLen) {
        ++m_stats.frames_dropped;
        return;
    }
    if (m_fill + kStampLen + frame.size() > m_buf.size()) (void)flush();
    uint8_t* p = m_buf.data() + m_fill;
    for (size_t i = 0; i < kStampLen; ++i) p[i] = static_cast<uint8_t>(unix_us >> (8u * (kStampLen - 1 - i)));
    std::memcpy(p + kStampLen, frame.data(), frame.size());
    m_fill += kStampLen + frame.size();
    ++m_bufferedFrames;
}

bool TlogWriter::flush() noexcept {
    if (m_fd < 0 || m_fill == 0) return m_fd >= 0;
    size_t done = 0;
    while (done < m_fill) {
        const ssize_t n = ::write(m_fd, m_buf.data() + done, m_fill - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            // Disk full or I/O error: give up this buffer rather than stall the caller. A partly
            // written record would corrupt every one after it, so cut the file back to the last
            // whole buffer.
            ++m_stats.write_errors;
            m_stats.last_errno = n < 0 ? errno : ENOSPC;
            m_stats.frames_dropped += m_bufferedFrames;
            if (done != 0 && ::ftruncate(m_fd, static_cast<off_t>(m_stats.bytes_written)) == 0) {
                (void)::lseek(m_fd, static_cast<off_t>(m_stats.bytes_written), SEEK_SET);
            }
            m_fill = 0;
            m_bufferedFrames = 0;
            return false;
        }
        done += static_cast<size_t>(n);
    }
    m_stats.bytes_written += m_fill;
    m_stats.frames_written += m_bufferedFrames;
    m_fill = 0;
    m_bufferedFrames = 0;
    return true;
}

void TlogWriter::close() noexcept {
    if (m_fd < 0) return;
    (void)flush();
    ::close(m_fd);
    m_fd = -1;
}

void TlogTap::onLinkFrame(size_t, const mavlink_gen::FrameView& f, uint64_t now_us, bool duplicate) noexcept {
    if (duplicate) return;
    m_writer.write(static_cast<uint64_t>(static_cast<int64_t>(now_us) + m_offsetUs), f.raw);
}

bool readTlog(const std::string& path, std::vector<TlogRecord>& out, std::string* error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        if (error != nullptr) *error = "cannot open " + path + ": " + std::strerror(errno);
        return false;
    }
    const std::vector<uint8_t> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    size_t at = 0;
    while (at < data.size()) {
        const size_t len = at + kStampLen <= data.size() ? frameLength(&data[at + kStampLen], data.size() - at - kStampLen) : 0;
        if (len == 0 || at + kStampLen + len > data.size()) {
            if (error != nullptr) *error = "bad or truncated record at byte " + std::to_string(at);
            return false;
        }
        TlogRecord r;
        for (size_t i = 0; i < kStampLen; ++i) r.unix_us = (r.unix_us << 8) | data[at + i];
        r.frame.assign(data.begin() + static_cast<std::ptrdiff_t>(at + kStampLen),
                       data.begin() + static_cast<std::ptrdiff_t>(at + kStampLen + len));
        out.push_back(std::move(r));
        at += kStampLen + len;
    }
    return true;
}

}  // namespace hal::tlog
