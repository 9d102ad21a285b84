// SPDX-License-Identifier: MIT
#include "guidance/CameraModel.hpp"

#include <cmath>

namespace guidance {

CameraModel::CameraModel(const CameraParams& p) noexcept
    : m_fx(0.5f * p.width_px / std::tan(degToRad(0.5f * p.hfov_deg))),
      m_fy(0.5f * p.height_px / std::tan(degToRad(0.5f * p.vfov_deg))),
      m_cx(p.cx_px),
      m_cy(p.cy_px),
      m_width(p.width_px),
      m_height(p.height_px),
      m_k1(p.k1),
      m_k2(p.k2) {}

Vec2f CameraModel::normalise(float u_px, float v_px) const noexcept {
    const Vec2f d((u_px - m_cx) / m_fx, (v_px - m_cy) / m_fy);
    if (m_k1 == 0.0f && m_k2 == 0.0f) return d;
    // Invert r_d = r (1 + k1 r^2 + k2 r^4) by fixed-point iteration: a fixed count keeps the
    // cycle time bounded, and ten rounds converge to well under a pixel for |k| < 0.5.
    Vec2f n = d;
    for (int i = 0; i < 10; ++i) {
        const float r2 = n.squaredNorm();
        const float scale = 1.0f + m_k1 * r2 + m_k2 * r2 * r2;
        n = d / scale;
    }
    return n;
}

Vec2f CameraModel::project(const Vec3f& p_cam_m) const noexcept {
    const Vec2f n(p_cam_m.x() / p_cam_m.z(), p_cam_m.y() / p_cam_m.z());
    const float r2 = n.squaredNorm();
    const float scale = 1.0f + m_k1 * r2 + m_k2 * r2 * r2;
    return Vec2f(m_cx + m_fx * n.x() * scale, m_cy + m_fy * n.y() * scale);
}

}  // namespace guidance
