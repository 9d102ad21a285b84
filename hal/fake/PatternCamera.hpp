// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/Camera.hpp"
#include "hal/Clock.hpp"

namespace hal::fake {

// A deterministic camera: a new grey frame every period_us of the injected clock, each frame a
// moving gradient with a bright square, so consumers see real pixels change from frame to frame.
// Synthesises on demand instead of storing a ring: the fake has no capture thread to decouple.
class PatternCamera final : public Camera {
public:
    PatternCamera(Clock& clock, uint32_t width_px, uint32_t height_px, uint32_t period_us) noexcept
        : m_clock(clock), m_width_px(width_px), m_height_px(height_px), m_period_us(period_us) {}

    common::Status latest(FrameBuffer& dst) noexcept override;

    // Fault injection: a camera that has gone away reports kNotOpen until restored.
    void setConnected(bool connected) noexcept { m_connected = connected; }
    uint32_t framesDelivered() const noexcept { return m_delivered; }

private:
    Clock& m_clock;
    uint32_t m_width_px;
    uint32_t m_height_px;
    uint32_t m_period_us;
    bool m_connected = true;
    bool m_anyDelivered = false;
    uint64_t m_lastIndex = 0;
    uint32_t m_delivered = 0;
};

}  // namespace hal::fake
