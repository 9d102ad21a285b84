// SPDX-License-Identifier: MIT
#include "guidance/TargetPositioning.hpp"

#include <cmath>

namespace guidance {
namespace {

// Algorithm 1 lines 6-8, shared by both profiles (the dead-zone box uses centre_modified).
void fillCentre(const BoxDetection& box, float w_i, float h_i, CameraMeasurement& m) noexcept {
    const float x_min = box.x_min * w_i;
    const float x_max = box.x_max * w_i;
    const float y_min = box.y_min * h_i;
    const float y_max = box.y_max * h_i;
    const float centre_x = x_min + (x_max - x_min) / 2.0f;
    const float centre_y = y_min + (y_max - y_min) / 2.0f;
    m.centre_x = 2.0f / w_i * (centre_x - w_i / 2.0f);
    m.centre_y = 2.0f / h_i * (h_i / 2.0f - centre_y);
    m.size = (x_max - x_min) * (y_max - y_min) / (w_i * h_i);
    m.class_id = box.class_id;
}

// Range at which a target of size_m subtends the angle between two rays (atan2: stable for
// the small angles a box subtends).
float rangeOfSize(float size_m, const Vec3f& a, const Vec3f& b) noexcept {
    const float angle = std::atan2(a.cross(b).norm(), a.dot(b));
    return 0.5f * size_m / std::tan(0.5f * angle);
}

// Frame-to-frame covariance and total range uncertainty of a stadiametric position z (a, b, 1)
// whose range has relative white noise rel_white.
void fillNoise(const Vec3f& ray, float z, float rel_white, const CameraModel& cam,
               const PositioningParams& p, CameraMeasurement& m) noexcept {
    const float sigma_z_white = rel_white * z;
    const float sigma_ang = p.pixel_sigma_px / (0.5f * (cam.fx() + cam.fy()));
    // The covariance (what the tracker weighs each frame by) holds the frame-to-frame noise
    // only: p = z (a, b, 1), range noise along the ray, centre noise across it. The class-size
    // spread is a fixed scale error of one airframe, not noise that averages out, so it is in
    // sigma_range_m (the honest range uncertainty) but not in the covariance.
    m.cov_cam_m2 = ray * ray.transpose() * (sigma_z_white * sigma_z_white);
    m.cov_cam_m2(0, 0) += z * z * sigma_ang * sigma_ang;
    m.cov_cam_m2(1, 1) += z * z * sigma_ang * sigma_ang;
    const float rel =
        std::sqrt(p.class_size_rel_sigma * p.class_size_rel_sigma + rel_white * rel_white);
    m.sigma_range_m = rel * z * ray.norm();
}

bool boxUsable(const BoxDetection& box, float confidence_min) noexcept {
    return boxWellFormed(box) && box.confidence > confidence_min;
}

}  // namespace

bool boxWellFormed(const BoxDetection& box) noexcept {
    return std::isfinite(box.x_min) && std::isfinite(box.x_max) && std::isfinite(box.y_min) &&
           std::isfinite(box.y_max) && box.x_max > box.x_min && box.y_max > box.y_min;
}

float paperDepthLaw(float size, const PaperDepthLaw& law) noexcept {
    // Lines 10-18 as printed, including the overlap of the last piece with "size < 0.5".
    float z_d = 0.0f;
    if (size <= law.s1) z_d = law.a[0] * size + law.b[0];
    if (law.s1 < size && size <= law.s2) z_d = law.a[1] * size + law.b[1];
    if (size > law.s2) z_d = law.a[2] * size + law.b[2];
    return z_d;
}

CameraMeasurement positionPaper(const BoxDetection& box, const CameraParams& cam,
                                const PositioningParams& p) noexcept {
    CameraMeasurement m;
    if (!boxUsable(box, p.confidence_min)) return m;
    fillCentre(box, cam.width_px, cam.height_px, m);
    if (!(m.size < 0.5f)) return m;  // the paper computes no position for large boxes
    const float z_d = paperDepthLaw(m.size, p.paper_law);
    const float x_d = std::tan(m.centre_x * 31.1f * kPi / 180.0f) * z_d;
    const float y_d = std::tan(m.centre_y * 24.4f * kPi / 180.0f) * z_d;
    m.valid = true;
    m.range_valid = true;
    m.p_cam_m = Vec3f(x_d, -y_d, z_d);
    m.range_m = m.p_cam_m.norm();
    m.sigma_range_m = p.paper_sigma_m;
    m.cov_cam_m2 = Mat3f::Identity() * (p.paper_sigma_m * p.paper_sigma_m);
    m.azimuth_rad = std::atan2(x_d, z_d);
    m.elevation_rad = std::atan2(y_d, z_d);
    return m;
}

CameraMeasurement positionCorrected(const BoxDetection& box, const CameraModel& cam,
                                    const PositioningParams& p) noexcept {
    CameraMeasurement m;
    if (!boxUsable(box, p.confidence_min) || box.class_id >= kClassCount) return m;
    fillCentre(box, cam.width(), cam.height(), m);
    m.confirms = box.confidence > p.confidence_confirm;
    const float u0 = box.x_min * cam.width();
    const float u1 = box.x_max * cam.width();
    const float v0 = box.y_min * cam.height();
    const float v1 = box.y_max * cam.height();
    const float uc = 0.5f * (u0 + u1);
    const float vc = 0.5f * (v0 + v1);
    // Undistort the edge midpoints: a distorted box's edges bow, its midpoints do not move
    // along the edge, so they carry the angular width and height.
    const float a0 = cam.normalise(u0, vc).x();
    const float a1 = cam.normalise(u1, vc).x();
    const float b0 = cam.normalise(uc, v0).y();
    const float b1 = cam.normalise(uc, v1).y();
    const Vec2f c = cam.normalise(uc, vc);
    const Vec3f ray(c.x(), c.y(), 1.0f);
    m.azimuth_rad = std::atan(c.x());
    m.elevation_rad = std::atan(-c.y() / std::sqrt(1.0f + c.x() * c.x()));
    const float margin = p.clip_margin_px;
    m.clipped =
        u0 <= margin || v0 <= margin || u1 >= cam.width() - margin || v1 >= cam.height() - margin;
    m.valid = true;
    if (m.clipped) {
        m.p_cam_m = ray.normalized();
        return m;
    }
    const ClassSize& cls = p.class_size[box.class_id];
    // The angles the box subtends, between the rays through its edge midpoints. A multirotor
    // is about as deep as it is wide, so its extent across the line of sight, not across the
    // optical axis, is its class size wherever it is in the frame: a target of size W at range
    // r subtends 2 atan(W / 2r). The planar form (W over the box width in normalised units,
    // exact only for a flat target facing the optical axis) read an off-axis target short by
    // the cosine of its bearing: -7 % median on the simulator's pairs, -13 % at 2-5 m.
    const float r_w = rangeOfSize(cls.width_m, Vec3f(a0, c.y(), 1.0f), Vec3f(a1, c.y(), 1.0f));
    const float r_h = rangeOfSize(cls.height_m, Vec3f(c.x(), b0, 1.0f), Vec3f(c.x(), b1, 1.0f));
    // Width and height each give a range; the two log-ranges are weighed by inverse variance.
    // Both sides carry sqrt(2) sigma_px of edge noise, so each one's relative error is
    // inversely proportional to the pixels it spans. The height has a second error the width
    // lacks: a multirotor tilts to accelerate (height_tilt_deg, 15 degrees is ordinary), which
    // adds about W sin(tilt) to its apparent height. For the simulated quads (H = 0.28 W, 15
    // degrees) that leaves the height 1 % of the weight; the area form sqrt(W H / (w h)) gave it
    // half the weight and carried its noise and tilt into every range (25-35 % median error in
    // the closed loop).
    // The variances use the expected side lengths (from the width's range), not the measured
    // ones, so a side inflated by noise does not pull the estimate toward itself.
    const float ray_len = ray.norm();
    const float z_w = r_w / ray_len;  // depths: what the pixel noise scales with
    const float s_px = 1.41421356f * p.pixel_sigma_px * z_w;
    const float sw = s_px / (cls.width_m * cam.fx());
    const float sh = s_px / (cls.height_m * cam.fy());
    const float tilt = std::sin(p.height_tilt_deg * kPi / 180.0f) * cls.width_m / cls.height_m;
    const float iw = 1.0f / (sw * sw);
    const float ih = 1.0f / (sh * sh + tilt * tilt);
    const float z = std::exp((iw * std::log(r_w) + ih * std::log(r_h)) / (iw + ih)) / ray_len;
    m.p_cam_m = ray * z;
    m.range_valid = true;
    m.range_m = m.p_cam_m.norm();
    // Relative noise of the combination: it grows with range twice over, z grows and 1 / w
    // grows with it.
    fillNoise(ray, z, 1.0f / std::sqrt(iw + ih), cam, p, m);
    return m;
}

}  // namespace guidance
