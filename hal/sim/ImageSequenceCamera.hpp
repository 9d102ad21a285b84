// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/FixedVector.hpp"
#include "common/Status.hpp"
#include "hal/Camera.hpp"
#include "hal/Clock.hpp"
#include "hal/sim/Image.hpp"

namespace hal::sim {

// Replays a fixed list of caller-owned images as a camera: frame k becomes available at
// start + k * period_us on the injected clock (start is the clock's time at construction), so a
// SteppedClock makes every run identical. sequence is the frame index, so a slow reader sees
// gaps exactly as with a real camera. At the end the sequence loops, or holds the last image
// (no new frames) when loop is off. No heap: the list is a fixed table of views.
class ImageSequenceCamera final : public Camera {
public:
    static constexpr size_t kMaxImages = 256;

    ImageSequenceCamera(Clock& clock, uint32_t period_us, bool loop = true) noexcept
        : m_clock(clock), m_period_us(period_us > 0 ? period_us : 1), m_loop(loop), m_start_us(clock.nowUs()) {}

    // kInvalid for an image without pixels or with a pitch shorter than a row; kFull past capacity.
    [[nodiscard]] common::Status add(const Image& image) noexcept;

    // kNotOpen while disconnected or with no images; otherwise the Camera contract.
    common::Status latest(FrameBuffer& dst) noexcept override;

    // Fault injection: a camera that has gone away reports kNotOpen until restored.
    void setConnected(bool connected) noexcept { m_connected = connected; }
    size_t size() const noexcept { return m_images.size(); }
    uint32_t framesDelivered() const noexcept { return m_delivered; }

private:
    Clock& m_clock;
    uint32_t m_period_us;
    bool m_loop;
    uint64_t m_start_us;
    common::FixedVector<Image, kMaxImages> m_images;
    bool m_connected = true;
    bool m_anyDelivered = false;
    uint64_t m_lastIndex = 0;
    uint32_t m_delivered = 0;
};

}  // namespace hal::sim
