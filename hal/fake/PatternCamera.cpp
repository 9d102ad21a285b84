// SPDX-License-Identifier: MIT
#include "hal/fake/PatternCamera.hpp"

namespace hal::fake {

common::Status PatternCamera::latest(FrameBuffer& dst) noexcept {
    if (!m_connected) return common::Status::kNotOpen;
    const uint64_t now_us = m_clock.nowUs();
    const uint64_t index = now_us / m_period_us;
    if (m_anyDelivered && index == m_lastIndex) return common::Status::kWouldBlock;
    const size_t need = static_cast<size_t>(m_width_px) * m_height_px;
    if (dst.data == nullptr || dst.capacity < need) return common::Status::kInvalid;

    const uint32_t shift = static_cast<uint32_t>(index % 256u);
    const uint32_t sq_x = static_cast<uint32_t>((index * 7u) % (m_width_px > 16 ? m_width_px - 16 : 1));
    const uint32_t sq_y = m_height_px / 3;
    for (uint32_t y = 0; y < m_height_px; ++y) {
        uint8_t* row = dst.data + static_cast<size_t>(y) * m_width_px;
        for (uint32_t x = 0; x < m_width_px; ++x) {
            const bool in_square = x >= sq_x && x < sq_x + 16 && y >= sq_y && y < sq_y + 16;
            row[x] = in_square ? uint8_t{250} : static_cast<uint8_t>((x + y + shift) & 0x7Fu);
        }
    }
    dst.width_px = m_width_px;
    dst.height_px = m_height_px;
    dst.stride_bytes = m_width_px;
    dst.format = PixelFormat::kGray8;
    dst.timestamp_us = index * m_period_us;
    dst.sequence = static_cast<uint32_t>(index);
    m_lastIndex = index;
    m_anyDelivered = true;
    ++m_delivered;
    return common::Status::kOk;
}

}  // namespace hal::fake
