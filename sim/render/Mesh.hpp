// SPDX-License-Identifier: MIT
#pragma once
#include <vector>

#include <Eigen/Geometry>

namespace sim::render {

// One flat convex polygon of a mesh, in the object's body frame (FRD).
struct Face {
    std::vector<Eigen::Vector3f> v;
    Eigen::Vector3f n_body = Eigen::Vector3f::UnitZ();  // outward normal
    Eigen::Vector3f rgb = Eigen::Vector3f::Constant(0.5f);
    float alpha = 1.0f;       // < 1: translucent (spinning rotor discs)
    bool two_sided = false;   // never back-face culled (thin panels: discs, wings, tail)
};

// A small polygon mesh made of convex parts. Parts are closed (boxes, prisms) so back faces
// can be culled, or two-sided panels.
struct Mesh {
    std::vector<Face> faces;

    void addBox(const Eigen::Vector3f& centre, const Eigen::Vector3f& half, const Eigen::Vector3f& rgb,
                const Eigen::Matrix3f& rot = Eigen::Matrix3f::Identity());
    // Box along body x from x0 to x1 whose half width / half height go from back_yz (at x0) to
    // front_yz (at x1): a tapered body.
    void addTaperedBox(const Eigen::Vector3f& centre, float x0, float x1, const Eigen::Vector2f& back_yz,
                       const Eigen::Vector2f& front_yz, const Eigen::Vector3f& rgb);
    // Prism about the body z axis (a motor, a hub) with `sides` facets.
    void addCylinder(const Eigen::Vector3f& centre, float radius, float half_height, int sides,
                     const Eigen::Vector3f& rgb);
    // Horizontal disc (normal along z), two-sided, optionally translucent.
    void addDisc(const Eigen::Vector3f& centre, float radius, int sides, const Eigen::Vector3f& rgb, float alpha);
    // Two-sided flat polygon through the given points (in order).
    void addPanel(const std::vector<Eigen::Vector3f>& pts, const Eigen::Vector3f& rgb);
};

// A quadcopter in X configuration whose rotor-tip-to-rotor-tip span (along body y, and along
// body x) is span_m: centre body with a battery on top and a camera at the nose, four arms,
// motors, translucent rotor discs and landing legs with skids.
Mesh makeQuadcopterMesh(float span_m, const Eigen::Vector3f& body_rgb);

// A bird with wingspan wingspan_m: body, head, tail and two-panel wings raised by
// wing_angle_rad (positive = tips up; the outer panel bends further).
Mesh makeBirdMesh(float wingspan_m, float wing_angle_rad, const Eigen::Vector3f& body_rgb);

}  // namespace sim::render
