// SPDX-License-Identifier: MIT
#include "sim/scenario/GroundTruth.hpp"

#include <algorithm>

namespace sim::scenario {

GroundTruth::GroundTruth(const render::CameraModel& camera, const world::World& world)
    : m_camera(camera), m_world(world) {
    for (const auto& e : world.enemies) {
        const render::Mesh mesh = render::makeQuadcopterMesh(e.span_m(), e.body_rgb);
        std::vector<Eigen::Vector3f> v;
        for (const auto& f : mesh.faces) v.insert(v.end(), f.v.begin(), f.v.end());
        m_vertices.push_back(std::move(v));
    }
}

std::vector<TruthBox> GroundTruth::compute(const world::CameraPose& pose, double t_s,
                                           const std::vector<bool>& active) const {
    std::vector<TruthBox> out;
    const Eigen::Matrix3f ned_to_cam = pose.r_cam_to_ned.transpose();
    const float w = static_cast<float>(m_camera.width_px), h = static_cast<float>(m_camera.height_px);
    for (size_t i = 0; i < m_world.enemies.size(); ++i) {
        if (!active[i]) continue;
        const world::UavState s = m_world.enemies[i].state(t_s);
        TruthBox b;
        b.enemy = static_cast<int>(i);
        const world::SizeClass sc = m_world.enemies[i].sizeClass();
        b.size_class = sc == world::SizeClass::kSmall ? 0 : (sc == world::SizeClass::kLarge ? 2 : 1);
        b.range_m = (s.p_ned - pose.p_ned).norm();
        const Eigen::Matrix3f body_to_ned = s.q_body_to_ned.toRotationMatrix();
        float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
        bool behind = false, any = false;
        for (const auto& vb : m_vertices[i]) {
            const Eigen::Vector3f pc = ned_to_cam * (s.p_ned + body_to_ned * vb - pose.p_ned);
            if (pc.z() < 0.05f) {
                behind = true;
                continue;
            }
            any = true;
            const Eigen::Vector2f uv = m_camera.project(pc);
            x0 = std::min(x0, uv.x());
            y0 = std::min(y0, uv.y());
            x1 = std::max(x1, uv.x());
            y1 = std::max(y1, uv.y());
        }
        if (!any) {
            out.push_back(b);
            continue;
        }
        b.clipped = behind || x0 < 0 || y0 < 0 || x1 > w || y1 > h;
        b.x0_px = std::clamp(x0, 0.0f, w);
        b.y0_px = std::clamp(y0, 0.0f, h);
        b.x1_px = std::clamp(x1, 0.0f, w);
        b.y1_px = std::clamp(y1, 0.0f, h);
        b.visible = b.x1_px > b.x0_px && b.y1_px > b.y0_px;
        out.push_back(b);
    }
    return out;
}

}  // namespace sim::scenario
