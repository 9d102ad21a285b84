// SPDX-License-Identifier: MIT
// Renders the documentation pictures: an enemy quadcopter about 12 m ahead, slightly above the
// horizon, and one about 4 m ahead. Usage: kestrel-render-shots OUT_DIR [ZOOM_DIR]
#include <cstdio>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/render/Renderer.hpp"

using Eigen::Vector3f;
namespace sw = sim::world;
namespace sr = sim::render;

namespace {

void shot(const std::string& path, float range_m, float yaw_rad, const std::string& zoom_path) {
    // Ally hovering 25 m up facing north-east, camera pitched up 5 deg.
    const Vector3f ally(0.0f, 0.0f, -25.0f);
    const float heading = 0.8f;
    const auto pose = sw::cameraPoseFromVehicle(ally, sw::quatFromEuler(0.03f, -0.02f, heading), sw::degToRad(5.0f));
    const Vector3f fwd(std::cos(heading), std::sin(heading), 0.0f);
    const Vector3f right(-std::sin(heading), std::cos(heading), 0.0f);
    sw::World world;
    const Vector3f p = ally + fwd * range_m + right * (0.08f * range_m) + Vector3f(0, 0, -0.12f * range_m);
    world.enemies.emplace_back(sw::SizeClass::kMedium, sw::Trajectory::hover(p), heading + yaw_rad);
    world.enemies.back().has_fixed_attitude = true;
    world.enemies.back().fixed_q_body_to_ned = sw::quatFromEuler(0.12f, -0.15f, heading + yaw_rad);
    sr::Appearance look;
    look.sun_azimuth_rad = heading - 0.4f;  // in view, up and to the left
    look.sun_elevation_rad = 0.22f;
    look.cloud_seed = 1;  // a sky whose clouds leave the sun showing
    sr::Renderer renderer(sr::CameraModel::piCameraV2(), look);
    cv::Mat img;
    std::vector<sr::GroundTruth> truth;
    renderer.render(pose, world, 0.0, img, truth);
    cv::imwrite(path, img, {cv::IMWRITE_PNG_COMPRESSION, 9});
    const auto& g = truth.at(0);
    if (!zoom_path.empty()) {
        // An 8x enlargement around the enemy, for checking the mesh by eye.
        const cv::Rect box(static_cast<int>(g.x_px) - 12, static_cast<int>(g.y_px) - 12, static_cast<int>(g.w_px) + 24,
                           static_cast<int>(g.h_px) + 24);
        cv::Mat zoom;
        cv::resize(img(box & cv::Rect(0, 0, img.cols, img.rows)), zoom, cv::Size(), 8.0, 8.0, cv::INTER_NEAREST);
        cv::imwrite(zoom_path, zoom);
    }
    std::printf("%s: box %.1f %.1f %.1f x %.1f px, range %.2f m, visible %d\n", path.c_str(), g.x_px, g.y_px, g.w_px,
                g.h_px, g.range_m, g.visible ? 1 : 0);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2 && argc != 3) {
        std::fprintf(stderr, "usage: %s OUT_DIR [ZOOM_DIR]\n", argv[0]);
        return 2;
    }
    const std::string dir = argv[1];
    const std::string zoom = argc == 3 ? std::string(argv[2]) : std::string();
    shot(dir + "/render_default.png", 12.0f, 2.4f, zoom.empty() ? zoom : zoom + "/zoom_default.png");
    shot(dir + "/render_close.png", 4.0f, 2.6f, zoom.empty() ? zoom : zoom + "/zoom_close.png");
    return 0;
}
