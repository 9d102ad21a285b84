// SPDX-License-Identifier: MIT
#include "sim/render/Mesh.hpp"

#include <cmath>

namespace sim::render {
namespace {

using Eigen::Vector3f;
constexpr float kTwoPi = 6.2831853f;

Eigen::Matrix3f yawRot(float yaw) { return Eigen::AngleAxisf(yaw, Vector3f::UnitZ()).toRotationMatrix(); }

}  // namespace

void Mesh::addBox(const Vector3f& centre, const Vector3f& half, const Vector3f& rgb, const Eigen::Matrix3f& rot) {
    // For each axis and sign, the face whose outward normal is that signed axis.
    for (int axis = 0; axis < 3; ++axis) {
        for (int sign = -1; sign <= 1; sign += 2) {
            const int a1 = (axis + 1) % 3;
            const int a2 = (axis + 2) % 3;
            Face f;
            const float s = static_cast<float>(sign);
            const float c1[4] = {-1, 1, 1, -1};
            const float c2[4] = {-1, -1, 1, 1};
            for (int k = 0; k < 4; ++k) {
                Vector3f p;
                p[axis] = s * half[axis];
                p[a1] = c1[k] * half[a1];
                p[a2] = c2[k] * half[a2] * s;  // keeps the winding outward on both sides
                f.v.push_back(centre + rot * p);
            }
            Vector3f n = Vector3f::Zero();
            n[axis] = s;
            f.n_body = rot * n;
            f.rgb = rgb;
            faces.push_back(std::move(f));
        }
    }
}

void Mesh::addTaperedBox(const Vector3f& centre, float x0, float x1, const Eigen::Vector2f& back_yz,
                         const Eigen::Vector2f& front_yz, const Vector3f& rgb) {
    // Corner k: bit 0 = front, bit 1 = right (+y), bit 2 = down (+z).
    Vector3f c[8];
    for (int k = 0; k < 8; ++k) {
        const Eigen::Vector2f& h = (k & 1) ? front_yz : back_yz;
        c[k] = centre + Vector3f((k & 1) ? x1 : x0, (k & 2) ? h.x() : -h.x(), (k & 4) ? h.y() : -h.y());
    }
    const int quads[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
    const Vector3f mid = centre + Vector3f(0.5f * (x0 + x1), 0.0f, 0.0f);
    for (const auto& q : quads) {
        Face f;
        f.v = {c[q[0]], c[q[1]], c[q[2]], c[q[3]]};
        Vector3f n = (f.v[1] - f.v[0]).cross(f.v[2] - f.v[0]).normalized();
        if (n.dot(f.v[0] - mid) < 0.0f) n = -n;  // outward whatever the winding
        f.n_body = n;
        f.rgb = rgb;
        faces.push_back(std::move(f));
    }
}

void Mesh::addCylinder(const Vector3f& centre, float radius, float half_height, int sides, const Vector3f& rgb) {
    Face top, bottom;
    for (int k = 0; k < sides; ++k) {
        const float a0 = kTwoPi * static_cast<float>(k) / static_cast<float>(sides);
        const float a1 = kTwoPi * static_cast<float>(k + 1) / static_cast<float>(sides);
        const Vector3f r0(radius * std::cos(a0), radius * std::sin(a0), 0.0f);
        const Vector3f r1(radius * std::cos(a1), radius * std::sin(a1), 0.0f);
        const Vector3f up(0.0f, 0.0f, -half_height);  // body z is down
        Face side;
        side.v = {centre + r0 + up, centre + r1 + up, centre + r1 - up, centre + r0 - up};
        const float am = 0.5f * (a0 + a1);
        side.n_body = Vector3f(std::cos(am), std::sin(am), 0.0f);
        side.rgb = rgb;
        faces.push_back(std::move(side));
        top.v.push_back(centre + r0 + up);
        bottom.v.push_back(centre + r0 - up);
    }
    top.n_body = -Vector3f::UnitZ();
    bottom.n_body = Vector3f::UnitZ();
    top.rgb = bottom.rgb = rgb;
    faces.push_back(std::move(top));
    faces.push_back(std::move(bottom));
}

void Mesh::addDisc(const Vector3f& centre, float radius, int sides, const Vector3f& rgb, float alpha) {
    Face f;
    for (int k = 0; k < sides; ++k) {
        const float a = kTwoPi * static_cast<float>(k) / static_cast<float>(sides);
        f.v.push_back(centre + Vector3f(radius * std::cos(a), radius * std::sin(a), 0.0f));
    }
    f.n_body = -Vector3f::UnitZ();
    f.rgb = rgb;
    f.alpha = alpha;
    f.two_sided = true;
    faces.push_back(std::move(f));
}

void Mesh::addPanel(const std::vector<Vector3f>& pts, const Vector3f& rgb) {
    Face f;
    f.v = pts;
    f.n_body = (pts[1] - pts[0]).cross(pts[2] - pts[0]).normalized();
    f.rgb = rgb;
    f.two_sided = true;
    faces.push_back(std::move(f));
}

Mesh makeQuadcopterMesh(float span_m, const Vector3f& body_rgb) {
    const float s = span_m;
    const float d = 0.29f * s;       // motor offset along x and y
    const float rotor = 0.21f * s;   // rotor disc radius: 2d + 2 rotor = span
    const Vector3f motor_rgb(0.33f, 0.33f, 0.35f);
    const Vector3f dark(0.07f, 0.07f, 0.08f);
    const Vector3f battery_rgb = (body_rgb * 0.6f + Vector3f(0.25f, 0.27f, 0.32f)).cwiseMin(1.0f);
    Mesh m;
    m.addBox(Vector3f(0, 0, 0), Vector3f(0.16f, 0.09f, 0.05f) * s, body_rgb);
    m.addBox(Vector3f(0.01f * s, 0, -0.08f * s), Vector3f(0.11f, 0.06f, 0.03f) * s, battery_rgb);
    m.addBox(Vector3f(0.17f * s, 0, 0.01f * s), Vector3f(0.02f, 0.03f, 0.025f) * s, dark);
    for (int k = 0; k < 4; ++k) {
        const float sx = (k & 1) ? -1.0f : 1.0f;
        const float sy = (k & 2) ? -1.0f : 1.0f;
        const float yaw = std::atan2(sy, sx);
        const float arm_half = 0.5f * d * std::sqrt(2.0f);
        m.addBox(Vector3f(sx * d * 0.5f, sy * d * 0.5f, 0.0f), Vector3f(arm_half, 0.02f * s, 0.015f * s), body_rgb,
                 yawRot(yaw));
        const Vector3f motor(sx * d, sy * d, -0.03f * s);
        m.addCylinder(motor, 0.045f * s, 0.035f * s, 10, motor_rgb);
        m.addCylinder(motor + Vector3f(0, 0, -0.045f * s), 0.015f * s, 0.01f * s, 6, dark);
        m.addDisc(motor + Vector3f(0, 0, -0.06f * s), rotor, 20, Vector3f(0.15f, 0.15f, 0.16f), 0.4f);
        m.addBox(Vector3f(sx * 0.1f * s, sy * 0.07f * s, 0.1f * s), Vector3f(0.012f, 0.012f, 0.06f) * s, dark);
    }
    for (int side = -1; side <= 1; side += 2) {
        m.addBox(Vector3f(0, static_cast<float>(side) * 0.07f * s, 0.165f * s), Vector3f(0.14f, 0.012f, 0.008f) * s, dark);
    }
    return m;
}

Mesh makeBirdMesh(float wingspan_m, float wing_angle_rad, const Vector3f& body_rgb) {
    const float w = wingspan_m;
    Mesh m;
    // Chest tapering to the neck, belly tapering to the tail, a small head.
    m.addTaperedBox(Vector3f::Zero(), -0.02f * w, 0.13f * w, Eigen::Vector2f(0.05f, 0.05f) * w,
                    Eigen::Vector2f(0.03f, 0.03f) * w, body_rgb);
    m.addTaperedBox(Vector3f::Zero(), -0.16f * w, -0.02f * w, Eigen::Vector2f(0.025f, 0.015f) * w,
                    Eigen::Vector2f(0.05f, 0.05f) * w, body_rgb);
    m.addBox(Vector3f(0.16f * w, 0, -0.015f * w), Vector3f(0.035f, 0.025f, 0.025f) * w, body_rgb * 0.8f);
    m.addPanel({Vector3f(-0.14f * w, -0.03f * w, 0), Vector3f(-0.3f * w, -0.08f * w, 0),
                Vector3f(-0.3f * w, 0.08f * w, 0), Vector3f(-0.14f * w, 0.03f * w, 0)}, body_rgb * 0.9f);
    const float inner = wing_angle_rad;
    const float outer = 1.4f * wing_angle_rad;
    for (int side = -1; side <= 1; side += 2) {
        const float sy = static_cast<float>(side);
        // Wing root at the body side; the panel rises (negative z) by the dihedral angle.
        const Vector3f root(0.0f, sy * 0.04f * w, -0.02f * w);
        const Vector3f elbow = root + Vector3f(0.0f, sy * 0.21f * w * std::cos(inner), -0.21f * w * std::sin(inner));
        const Vector3f tip = elbow + Vector3f(-0.06f * w, sy * 0.25f * w * std::cos(outer), -0.25f * w * std::sin(outer));
        m.addPanel({root + Vector3f(0.09f * w, 0, 0), elbow + Vector3f(0.08f * w, 0, 0),
                    elbow + Vector3f(-0.08f * w, 0, 0), root + Vector3f(-0.08f * w, 0, 0)}, body_rgb);
        m.addPanel({elbow + Vector3f(0.08f * w, 0, 0), tip + Vector3f(0.03f * w, 0, 0),
                    tip + Vector3f(-0.04f * w, 0, 0), elbow + Vector3f(-0.08f * w, 0, 0)}, body_rgb * 0.85f);
    }
    return m;
}

}  // namespace sim::render
