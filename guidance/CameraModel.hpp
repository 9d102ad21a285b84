// SPDX-License-Identifier: MIT
#pragma once
#include "guidance/Frames.hpp"
#include "guidance/Params.hpp"

namespace guidance {

// Pinhole camera with Brown radial distortion (k1, k2). Focal lengths come from the field of
// view and the resolution: f = (size / 2) / tan(fov / 2). Normalised coordinates (a, b) are the
// undistorted ray x/z, y/z in the optical frame.
class CameraModel {
public:
    explicit CameraModel(const CameraParams& p) noexcept;

    float fx() const noexcept { return m_fx; }
    float fy() const noexcept { return m_fy; }
    float cx() const noexcept { return m_cx; }
    float cy() const noexcept { return m_cy; }
    float width() const noexcept { return m_width; }
    float height() const noexcept { return m_height; }

    // Pixel (u right, v down) -> undistorted normalised coordinates.
    Vec2f normalise(float u_px, float v_px) const noexcept;
    // Optical-frame point (z > 0) -> pixel, with distortion (what a real lens shows).
    Vec2f project(const Vec3f& p_cam_m) const noexcept;

private:
    float m_fx;
    float m_fy;
    float m_cx;
    float m_cy;
    float m_width;
    float m_height;
    float m_k1;
    float m_k2;
};

}  // namespace guidance
