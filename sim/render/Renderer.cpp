// SPDX-License-Identifier: MIT
#include "sim/render/Renderer.hpp"

#include <algorithm>
#include <cmath>

namespace sim::render {
namespace {

Lighting lightingOf(const Appearance& look, const Eigen::Vector3f& sun_ned) {
    Lighting l;
    l.sun_ned = sun_ned;
    l.ambient = look.ambient;
    l.sun_strength = look.sun_strength;
    l.haze_rgb = look.sky_horizon_rgb;
    l.visibility_m = look.visibility_m;
    return l;
}

}  // namespace

Renderer::Renderer(const CameraModel& camera, const Appearance& look, int background_downscale)
    : m_camera(camera),
      m_look(look),
      m_background(camera, look, background_downscale),
      m_painter(camera, lightingOf(look, m_background.sunNed())),
      m_effects(camera, look) {}

GroundTruth Renderer::paintObject(const Mesh& mesh, const world::UavState& s, const world::CameraPose& pose,
                                  cv::Mat& bgr) {
    GroundTruth g;
    const Eigen::Vector3f rel = s.p_ned - pose.p_ned;
    const Eigen::Vector3f c = pose.r_cam_to_ned.transpose() * rel;
    g.range_m = rel.norm();
    g.azimuth_rad = std::atan2(c.x(), c.z());
    g.elevation_rad = std::atan2(-c.y(), std::hypot(c.x(), c.z()));
    const MeshFootprint fp = m_painter.paint(mesh, s.q_body_to_ned.toRotationMatrix(), s.p_ned, pose, &bgr);
    g.in_front = fp.in_front;
    if (!fp.in_front) return g;
    const auto w = static_cast<float>(m_camera.width_px);
    const auto h = static_cast<float>(m_camera.height_px);
    const float x0 = std::clamp(fp.x0, 0.0f, w), x1 = std::clamp(fp.x1, 0.0f, w);
    const float y0 = std::clamp(fp.y0, 0.0f, h), y1 = std::clamp(fp.y1, 0.0f, h);
    g.x_px = x0;
    g.y_px = y0;
    g.w_px = x1 - x0;
    g.h_px = y1 - y0;
    g.clipped = fp.near_clipped || fp.x0 < 0.0f || fp.y0 < 0.0f || fp.x1 > w || fp.y1 > h;
    g.visible = g.w_px > 0.0f && g.h_px > 0.0f;
    return g;
}

void Renderer::render(const world::CameraPose& pose, const world::World& world, double t_s, cv::Mat& bgr_out,
                      std::vector<GroundTruth>& truth) {
    const float scene_mean = m_background.render(pose, bgr_out);
    m_items.clear();
    for (size_t i = 0; i < world.enemies.size(); ++i) {
        const float r = (world.enemies[i].state(t_s).p_ned - pose.p_ned).norm();
        m_items.push_back(Item{GroundTruth::Kind::kEnemy, static_cast<int>(i), r});
    }
    for (size_t i = 0; i < world.birds.size(); ++i) {
        const float r = (world.birds[i].state(t_s).p_ned - pose.p_ned).norm();
        m_items.push_back(Item{GroundTruth::Kind::kBird, static_cast<int>(i), r});
    }
    // Far to near, so nearer objects cover farther ones; ties keep the world's order.
    std::stable_sort(m_items.begin(), m_items.end(), [](const Item& a, const Item& b) { return a.range_m > b.range_m; });
    truth.clear();
    for (const Item& it : m_items) {
        GroundTruth g;
        if (it.kind == GroundTruth::Kind::kEnemy) {
            const world::EnemyUav& e = world.enemies[static_cast<size_t>(it.index)];
            g = paintObject(makeQuadcopterMesh(e.span_m(), e.body_rgb), e.state(t_s), pose, bgr_out);
            g.size_class = e.sizeClass();
        } else {
            const world::Bird& b = world.birds[static_cast<size_t>(it.index)];
            g = paintObject(makeBirdMesh(b.wingspan_m(), b.wingAngle_rad(t_s), b.body_rgb), b.state(t_s), pose, bgr_out);
        }
        g.kind = it.kind;
        g.index = it.index;
        truth.push_back(g);
    }
    // Report in the world's order (enemies, then birds), whatever the drawing order was.
    std::sort(truth.begin(), truth.end(), [](const GroundTruth& a, const GroundTruth& b) {
        return a.kind != b.kind ? a.kind < b.kind : a.index < b.index;
    });
    m_effects.apply(bgr_out, pose.w_cam_radps, scene_mean, t_s);
}

}  // namespace sim::render
