// SPDX-License-Identifier: MIT
#include "firmware/link/FrameQueue.hpp"

#include <cstring>

namespace fw {

bool FrameQueue::write(common::ConstByteSpan frame) noexcept {
    if (frame.empty() || frame.size() > kCapacityBytes - m_len) {
        ++m_dropped;
        return false;
    }
    std::memcpy(m_buf + m_len, frame.data(), frame.size());
    m_len += frame.size();
    if (m_len > m_highWater) m_highWater = m_len;
    ++m_queued;
    return true;
}

common::Status FrameQueue::drain(hal::SerialPort& port) noexcept {
    if (m_len == 0) return common::Status::kOk;
    size_t n = 0;
    const common::Status s = port.write(common::ConstByteSpan(m_buf, m_len), n);
    if (s != common::Status::kOk && s != common::Status::kWouldBlock) {
        ++m_writeErrors;
        return s;
    }
    if (n > m_len) n = m_len;
    std::memmove(m_buf, m_buf + n, m_len - n);
    m_len -= n;
    m_written += n;
    return common::Status::kOk;
}

}  // namespace fw
