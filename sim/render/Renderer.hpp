// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/render/Appearance.hpp"
#include "sim/render/Background.hpp"
#include "sim/render/CameraModel.hpp"
#include "sim/render/Effects.hpp"
#include "sim/render/MeshPainter.hpp"
#include "sim/world/Frames.hpp"
#include "sim/world/World.hpp"

namespace sim::render {

// What the frame shows of one object, for scoring the detector and labelling datasets.
struct GroundTruth {
    enum class Kind : uint8_t { kEnemy, kBird };
    Kind kind = Kind::kEnemy;
    int index = 0;  // into World::enemies or World::birds
    world::SizeClass size_class = world::SizeClass::kMedium;  // enemies only
    // Box of every projected part, clipped to the image, in image coordinates (the image spans
    // [0, width] x [0, height]; see CameraModel).
    float x_px = 0.0f, y_px = 0.0f, w_px = 0.0f, h_px = 0.0f;
    bool clipped = false;   // the unclipped box crosses the image edge (or the near plane)
    bool in_front = false;  // some part lies in front of the camera
    bool visible = false;   // in front and the clipped box has area
    float range_m = 0.0f;   // camera to object centre
    // Direction of the object centre in the camera frame: azimuth positive right, elevation
    // positive up, radians.
    float azimuth_rad = 0.0f;
    float elevation_rad = 0.0f;
};

// The ally's camera: draws the background, every enemy and bird (far to near) and the camera
// effects, and reports the ground truth of every object. Deterministic: the same pose, world,
// time and appearance give the same bytes.
class Renderer {
public:
    Renderer(const CameraModel& camera, const Appearance& look, int background_downscale = 2);

    const CameraModel& camera() const { return m_camera; }
    const Appearance& appearance() const { return m_look; }

    void render(const world::CameraPose& pose, const world::World& world, double t_s, cv::Mat& bgr_out,
                std::vector<GroundTruth>& truth);

private:
    struct Item {
        GroundTruth::Kind kind;
        int index;
        float range_m;
    };
    GroundTruth paintObject(const Mesh& mesh, const world::UavState& s, const world::CameraPose& pose,
                            cv::Mat& bgr);

    CameraModel m_camera;
    Appearance m_look;
    Background m_background;
    MeshPainter m_painter;
    Effects m_effects;
    std::vector<Item> m_items;
};

}  // namespace sim::render
