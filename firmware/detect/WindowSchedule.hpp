// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "vision/Preprocess.hpp"

namespace fw {

// Where guidance expects its target in the next frame: the detector looks there at full
// resolution. Written by the guidance task each tick, read by the detect slot before each frame.
struct WindowHint {
    bool enabled = true;      // DET_WINDOWS >= 1; off: every frame is the whole frame
    bool search = false;      // DET_WINDOWS 2: search windows while nothing is tracked
    bool valid = false;       // something to look at: the target, a candidate, or a weak box's lead
    float u = 0.0f;           // its predicted centre, frame fractions (x right, y down)
    float v = 0.0f;
    float side = 0.0f;        // its expected box width, a fraction of the frame width
    uint64_t time_us = 0;     // when guidance predicted it
    // DET_WIN_ZOOM: the scale a window shows the camera's pixels at. 1: its own (a window of the
    // model's input size); under 1, a larger window shrunk to the input (0.85: 528x396 for
    // 448x336), between the whole frame's 0.7 and the camera's own.
    float zoom = 1.0f;
};

// The region of each frame the detector runs on. The model sees 448x336; a 640x480 frame
// shrunk to that takes 0.7 of every target's width, and a drone 20 m away is 6-7 px. A window
// of the model's own size cut from the full-resolution frame shows it 1.43 times as large:
//   - a small (far) target in view: two frames of three on a window centred on it, the third
//     on the whole frame, so the rest of the scene is still watched (three of five scans still
//     see the target: the tracker's confirmation holds);
//   - a large (near) target: every frame whole, at the full rate the close-in laws need;
//   - nothing to look at: every frame whole, or (hint->search) every other frame whole and the
//     rest stepping through overlapping search windows, centre first, so a distant threat
//     anywhere in view is found at the camera's own pixels. Off by default: at full resolution distant
//     birds score as drones often enough to start tracks, and a bird class cost the model its
//     distant drones (docs/detector.md).
// Frames smaller than 1.4 times the model input in either side always run whole.
class WindowSchedule {
public:
    static constexpr uint64_t kHintMaxAgeUs = 300000;
    static constexpr float kLargeSide = 1.0f / 3.0f;  // of the window width: whole frames suffice

    // The frame and model input sizes in pixels; call again when the frame size changes.
    void configure(uint32_t frame_w_px, uint32_t frame_h_px, uint32_t model_w_px, uint32_t model_h_px) noexcept;
    // The region for the next frame (a zero-size Roi is the whole frame); hint may be null.
    vision::Roi next(const WindowHint* hint, uint64_t now_us) noexcept;

    bool lastWindowed() const noexcept { return m_lastWindowed; }
    uint32_t targetWindows() const noexcept { return m_targetWindows; }
    uint32_t searchWindows() const noexcept { return m_searchWindows; }
    uint32_t wholeFrames() const noexcept { return m_wholeFrames; }

private:
    static constexpr uint32_t kGrid = 3;  // search windows per side, overlapping by half
    void sizeWindow(float zoom) noexcept;
    vision::Roi windowAt(float u, float v) const noexcept;
    vision::Roi searchWindow() noexcept;
    vision::Roi whole() noexcept;

    uint32_t m_frameW = 0, m_frameH = 0, m_modelW = 0, m_modelH = 0;
    uint32_t m_winW = 0, m_winH = 0;  // the window for the current zoom
    bool m_usable = false;
    uint32_t m_count = 0;
    uint32_t m_searchNext = 0;
    bool m_lastWindowed = false;
    uint32_t m_targetWindows = 0;
    uint32_t m_searchWindows = 0;
    uint32_t m_wholeFrames = 0;
};

}  // namespace fw
