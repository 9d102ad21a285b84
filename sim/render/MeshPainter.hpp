// SPDX-License-Identifier: MIT
#pragma once
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "sim/render/CameraModel.hpp"
#include "sim/render/Mesh.hpp"
#include "sim/world/Frames.hpp"

namespace sim::render {

// Light falling on objects: sky ambient (more on up-facing sides) plus Lambert sun, then haze.
struct Lighting {
    Eigen::Vector3f sun_ned = Eigen::Vector3f(0.0f, 0.0f, -1.0f);  // unit, towards the sun
    float ambient = 0.45f;
    float sun_strength = 0.75f;
    Eigen::Vector3f haze_rgb = Eigen::Vector3f::Constant(0.8f);
    float visibility_m = 0.0f;  // <= 0: no haze
};

// Where a mesh landed in the image (image coordinates, see CameraModel).
struct MeshFootprint {
    bool in_front = false;      // some part lies in front of the near plane
    bool near_clipped = false;  // some part lies behind it
    float x0 = 0.0f, y0 = 0.0f, x1 = 0.0f, y1 = 0.0f;  // box of every projected part, unclipped
    bool drawn = false;         // something was painted into the image
};

// Paints meshes into a frame: faces are moved into the camera frame, clipped against the near
// plane (so a mesh partly behind the camera is still correct), back faces culled, Lambert
// shaded, and painted far to near (painter's algorithm). Painting happens in a patch around
// the object supersampled up to 4x and area-averaged back, which anti-aliases thin parts
// (arms, legs) that would otherwise flicker in and out at a pixel or less.
class MeshPainter {
public:
    static constexpr float kNear_m = 0.05f;

    MeshPainter(const CameraModel& camera, const Lighting& light) : m_camera(camera), m_light(light) {}

    // Projects mesh (body frame, at p_ned with attitude r_body_to_ned) seen from pose; paints it
    // into bgr (CV_8UC3, camera-sized) unless bgr is null.
    MeshFootprint paint(const Mesh& mesh, const Eigen::Matrix3f& r_body_to_ned, const Eigen::Vector3f& p_ned,
                        const world::CameraPose& pose, cv::Mat* bgr);

private:
    struct Poly {
        size_t first;  // index into m_points
        size_t count;
        float depth_m;
        cv::Scalar bgr;
        float alpha;
    };
    cv::Scalar shadeFace(const Face& f, const Eigen::Matrix3f& r_body_to_ned, bool flip, float range_m) const;
    bool drawPatch(cv::Mat& bgr, const MeshFootprint& fp);

    CameraModel m_camera;
    Lighting m_light;
    std::vector<Poly> m_polys;
    std::vector<Eigen::Vector2f> m_points;
    std::vector<Eigen::Vector3f> m_clip_a, m_clip_b;
    std::vector<cv::Point> m_ipts;
    cv::Mat m_patch, m_tmp;
};

}  // namespace sim::render
