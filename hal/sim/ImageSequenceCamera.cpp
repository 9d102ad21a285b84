// SPDX-License-Identifier: MIT
#include "hal/sim/ImageSequenceCamera.hpp"

#include <cstring>

namespace hal::sim {

using common::Status;

Status ImageSequenceCamera::add(const Image& image) noexcept {
    const uint64_t row_bytes = static_cast<uint64_t>(image.width_px) * bytesPerPixel(image.format);
    if (image.data == nullptr || image.width_px == 0 || image.height_px == 0 || image.stride_bytes < row_bytes) {
        return Status::kInvalid;
    }
    return m_images.push(image);
}

Status ImageSequenceCamera::latest(FrameBuffer& dst) noexcept {
    if (!m_connected || m_images.empty()) return Status::kNotOpen;
    const uint64_t now_us = m_clock.nowUs();
    if (now_us < m_start_us) return Status::kWouldBlock;
    uint64_t index = (now_us - m_start_us) / m_period_us;
    const uint64_t count = m_images.size();
    if (!m_loop && index >= count) index = count - 1;  // the film has ended: hold the last frame
    if (m_anyDelivered && index == m_lastIndex) return Status::kWouldBlock;
    const Image& image = m_images[static_cast<size_t>(index % count)];
    if (dst.data == nullptr || dst.capacity < image.bytes()) return Status::kInvalid;
    std::memcpy(dst.data, image.data, image.bytes());
    dst.width_px = image.width_px;
    dst.height_px = image.height_px;
    dst.stride_bytes = image.stride_bytes;
    dst.format = image.format;
    dst.timestamp_us = m_start_us + index * m_period_us;
    dst.sequence = static_cast<uint32_t>(index);
    m_lastIndex = index;
    m_anyDelivered = true;
    ++m_delivered;
    return Status::kOk;
}

}  // namespace hal::sim
