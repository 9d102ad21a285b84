// SPDX-License-Identifier: MIT
#pragma once
#include <vector>

#include "sim/render/CameraModel.hpp"
#include "sim/render/Mesh.hpp"
#include "sim/world/Frames.hpp"
#include "sim/world/World.hpp"

namespace sim::scenario {

// Where each enemy is in the image, from the same meshes the renderer draws, without drawing:
// the box of every vertex in front of the camera, clipped to the image.
struct TruthBox {
    int enemy = 0;
    int size_class = 1;     // 0 small, 1 medium, 2 large: the detector's class
    float x0_px = 0, y0_px = 0, x1_px = 0, y1_px = 0;
    bool visible = false;   // in front and overlapping the image
    bool clipped = false;   // the unclipped box crosses the image edge
    float range_m = 0;      // camera to the enemy's centre
};

class GroundTruth {
public:
    GroundTruth(const render::CameraModel& camera, const world::World& world);
    // Only enemies present (active[i]) are reported.
    std::vector<TruthBox> compute(const world::CameraPose& pose, double t_s, const std::vector<bool>& active) const;
    const render::CameraModel& camera() const { return m_camera; }

private:
    render::CameraModel m_camera;
    const world::World& m_world;
    std::vector<std::vector<Eigen::Vector3f>> m_vertices;  // per enemy, body frame
};

}  // namespace sim::scenario
