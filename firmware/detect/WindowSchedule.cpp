// SPDX-License-Identifier: MIT
#include "firmware/detect/WindowSchedule.hpp"

namespace fw {
namespace {

// Search windows by distance from the frame centre: the centre, the edge midpoints, the
// corners (grid indices column + 3 * row). A forward camera meets most threats near the middle.
constexpr uint8_t kSearchOrder[] = {4, 3, 5, 1, 7, 0, 2, 6, 8};

uint32_t clampOrigin(float centre_px, uint32_t window_px, uint32_t frame_px) noexcept {
    const float origin = centre_px - 0.5f * static_cast<float>(window_px);
    const float max_origin = static_cast<float>(frame_px - window_px);
    const float o = origin < 0.0f ? 0.0f : (origin > max_origin ? max_origin : origin);
    return static_cast<uint32_t>(o + 0.5f);
}

}  // namespace

void WindowSchedule::configure(uint32_t frame_w_px, uint32_t frame_h_px, uint32_t model_w_px,
                               uint32_t model_h_px) noexcept {
    m_frameW = frame_w_px;
    m_frameH = frame_h_px;
    m_modelW = model_w_px;
    m_modelH = model_h_px;
    m_winW = model_w_px;
    m_winH = model_h_px;
    // 1.4 times: the default 448x336 model on the 640x480 camera (1.43) still zooms in.
    m_usable = model_w_px > 0 && model_h_px > 0 && 5u * frame_w_px >= 7u * model_w_px &&
               5u * frame_h_px >= 7u * model_h_px;
}

vision::Roi WindowSchedule::whole() noexcept {
    m_lastWindowed = false;
    ++m_wholeFrames;
    return vision::Roi{};
}

void WindowSchedule::sizeWindow(float zoom) noexcept {
    // Out of (0, 1] (NaN too) means the camera's own pixels; never larger than the frame, and
    // an even width, as the origin, keeps a YUYV window on whole macropixels.
    const float z = zoom > 0.0f && zoom < 1.0f ? zoom : 1.0f;
    const float w = static_cast<float>(m_modelW) / z, h = static_cast<float>(m_modelH) / z;
    m_winW = static_cast<uint32_t>(w + 0.5f) & ~1u;
    m_winH = static_cast<uint32_t>(h + 0.5f);
    if (m_winW > m_frameW) m_winW = m_frameW & ~1u;
    if (m_winH > m_frameH) m_winH = m_frameH;
}

vision::Roi WindowSchedule::windowAt(float u, float v) const noexcept {
    vision::Roi r;
    r.width_px = m_winW;
    r.height_px = m_winH;
    // An even origin keeps a YUYV window on whole macropixels (one U and V per pixel pair).
    r.x_px = clampOrigin(u * static_cast<float>(m_frameW), m_winW, m_frameW) & ~1u;
    r.y_px = clampOrigin(v * static_cast<float>(m_frameH), m_winH, m_frameH);
    return r;
}

vision::Roi WindowSchedule::searchWindow() noexcept {
    const uint8_t cell = kSearchOrder[m_searchNext];
    m_searchNext = (m_searchNext + 1u) % static_cast<uint32_t>(sizeof kSearchOrder);
    const float col = static_cast<float>(cell % kGrid), row = static_cast<float>(cell / kGrid);
    // Window centres spread evenly from the frame's first window to its last.
    const float fw = static_cast<float>(m_frameW), fh = static_cast<float>(m_frameH);
    const float half_w = 0.5f * static_cast<float>(m_winW), half_h = 0.5f * static_cast<float>(m_winH);
    const float u = (half_w + col * (fw - 2.0f * half_w) / static_cast<float>(kGrid - 1u)) / fw;
    const float v = (half_h + row * (fh - 2.0f * half_h) / static_cast<float>(kGrid - 1u)) / fh;
    ++m_searchWindows;
    m_lastWindowed = true;
    return windowAt(u, v);
}

vision::Roi WindowSchedule::next(const WindowHint* hint, uint64_t now_us) noexcept {
    const uint32_t k = m_count++;
    if (!m_usable || hint == nullptr || !hint->enabled) return whole();
    sizeWindow(hint->zoom);
    const bool fresh = hint->valid && now_us >= hint->time_us && now_us - hint->time_us <= kHintMaxAgeUs;
    if (fresh) {
        const float side_px = hint->side * static_cast<float>(m_frameW);
        if (side_px > kLargeSide * static_cast<float>(m_winW)) return whole();
        if (k % 3u == 0u) return whole();
        ++m_targetWindows;
        m_lastWindowed = true;
        return windowAt(hint->u, hint->v);
    }
    if (!hint->search || k % 2u == 0u) return whole();
    return searchWindow();
}

}  // namespace fw
