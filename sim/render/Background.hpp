// SPDX-License-Identifier: MIT
#pragma once
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "sim/render/Appearance.hpp"
#include "sim/render/CameraModel.hpp"
#include "sim/render/Texture.hpp"
#include "sim/world/Frames.hpp"

namespace sim::render {

// Sky (gradient, sun, cloud layer) and textured flat ground, traced per pixel from the camera
// pose, at 1/downscale of the image resolution and upscaled: the background has no detail that
// needs full resolution, and this keeps a 640x480 frame within a few milliseconds.
class Background {
public:
    Background(const CameraModel& camera, const Appearance& look, int downscale = 2);

    // Draws the background of the view from pose into bgr (resized to the camera's size,
    // CV_8UC3). Returns the mean brightness in [0, 1] (used by auto exposure).
    float render(const world::CameraPose& pose, cv::Mat& bgr);

    // Sun direction in NED (unit, pointing at the sun).
    const Eigen::Vector3f& sunNed() const { return m_sun_ned; }

    // Colour seen along a world ray (unit dir_ned) from p_ned; exposed for tests.
    Eigen::Vector3f shade(const Eigen::Vector3f& p_ned, const Eigen::Vector3f& dir_ned) const;

private:
    struct Ctx;
    Eigen::Vector3f sky(const Ctx& ctx, const Eigen::Vector3f& d) const;
    Eigen::Vector3f ground(const Ctx& ctx, const Eigen::Vector3f& d) const;

    CameraModel m_camera;
    Appearance m_look;
    int m_downscale;
    int m_low_w, m_low_h;
    float m_pixel_angle_rad;
    std::vector<Eigen::Vector3f> m_rays_cam;  // unit rays of the low-resolution pixels
    Eigen::Vector3f m_sun_ned;
    Texture m_fields, m_detail, m_clouds;
    float m_field_texel_m = 1.0f, m_detail_texel_m = 0.1f, m_cloud_texel_m = 8.0f;
    float m_log2_field_texel = 0.0f, m_log2_detail_texel = 0.0f;
    float m_log2_cloud_texel = 0.0f;
    cv::Mat m_low;
};

}  // namespace sim::render
