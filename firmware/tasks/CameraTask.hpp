// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "firmware/Runnable.hpp"
#include "hal/Camera.hpp"

namespace fw {

// Pulls the newest camera frame into the App's frame buffer when the consumer is free for it.
// Counts frames, dropped frames (sequence gaps: the camera ring moved on before we looked) and
// errors; a missing camera is reported once per outage and the task keeps trying.
class CameraTask final : public Runnable {
public:
    CameraTask(hal::Camera& camera, hal::FrameBuffer& frame) noexcept
        : m_camera(camera), m_frame(frame) {}
    void run(const Tick& tick) noexcept override;

    // The consumer sets this while it is still reading m_frame, so the frame is not overwritten.
    void setConsumerBusy(bool busy) noexcept { m_consumerBusy = busy; }
    bool takeNewFrame() noexcept {
        const bool fresh = m_fresh;
        m_fresh = false;
        return fresh;
    }
    uint64_t frames() const noexcept { return m_frames; }
    uint64_t dropped() const noexcept { return m_dropped; }
    uint64_t errors() const noexcept { return m_errors; }

private:
    hal::Camera& m_camera;
    hal::FrameBuffer& m_frame;
    bool m_consumerBusy = false;
    bool m_fresh = false;
    bool m_inOutage = false;
    bool m_haveSequence = false;
    uint32_t m_lastSequence = 0;
    uint64_t m_frames = 0;
    uint64_t m_dropped = 0;
    uint64_t m_errors = 0;
};

}  // namespace fw
