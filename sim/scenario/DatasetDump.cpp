// SPDX-License-Identifier: MIT
#include "sim/scenario/DatasetDump.hpp"

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "sim/render/Renderer.hpp"
#include "sim/render/YoloLabel.hpp"
#include "sim/scenario/Folders.hpp"
#include "sim/world/Draws.hpp"
#include "sim/world/Frames.hpp"
#include "sim/world/World.hpp"

namespace sim::scenario {
namespace {

constexpr float kDeg = 3.14159265358979f / 180.0f;
constexpr float kRenderTime_s = 1.0f;  // every scene is rendered at this time

world::SizeClass sizeClassOf(int i) {
    return i == 0 ? world::SizeClass::kSmall : (i == 1 ? world::SizeClass::kMedium : world::SizeClass::kLarge);
}

}  // namespace

world::CameraPose randomCameraPose(std::mt19937& rng) {
    world::Draws d(rng);
    const float down_m = d.uniform(5.0f, 60.0f);
    const float east_m = d.uniform(-200, 200);
    const Eigen::Vector3f p(d.uniform(-200, 200), east_m, -down_m);
    const Eigen::Quaternionf q = d.attitudeDeg(-15, 15, -12, 12, -180, 180);
    const Eigen::Vector3f w_radps = d.centred(Eigen::Vector3f(0.4f, 0.4f, 0.6f));
    return world::cameraPoseFromVehicle(p, q, d.uniform(-10, 15) * kDeg, w_radps);
}

Eigen::Vector3f encounterLook(std::mt19937& rng, float range_m, world::CameraPose& pose) {
    world::Draws d(rng);
    const float yaw_deg = d.uniform(-180, 180);
    const Eigen::Vector3f p_ned(d.uniform(-200, 200), d.uniform(-200, 200), -d.uniform(10, 40));
    const Eigen::Quaternionf q = d.attitudeDeg(-6, 6, -8, 2, yaw_deg, yaw_deg);  // cruise: nose down a little
    pose = world::cameraPoseFromVehicle(p_ned, q, 0.0f, d.centred(Eigen::Vector3f(0.1f, 0.1f, 0.1f)));
    const float bearing = (yaw_deg + d.uniform(-25, 25)) * kDeg;
    const float elevation = d.uniform(-5, 5) * kDeg;
    return p_ned + range_m * Eigen::Vector3f(std::cos(bearing) * std::cos(elevation),
                                             std::sin(bearing) * std::cos(elevation), -std::sin(elevation));
}

namespace {

// One random scene: the camera's pose and what is in front of it.
struct Scene {
    world::CameraPose pose;
    world::World world;
    bool has_birds = false;
};

// A hovering enemy of a random size class, attitude and grey, range_m from the camera where it
// images at (u_px, v_px), never below the ground.
void addEnemyAt(Scene& s, std::mt19937& rng, const render::CameraModel& cam, float u_px, float v_px, float range_m) {
    Eigen::Vector3f at_ned = cam.pointAt(s.pose, u_px, v_px, range_m);
    if (at_ned.z() > -0.3f) at_ned.z() = -0.3f;
    world::Draws d(rng);
    world::EnemyUav e(sizeClassOf(static_cast<int>(d.unit() * 3.0f) % 3), world::Trajectory::hover(at_ned));
    e.has_fixed_attitude = true;
    e.fixed_q_body_to_ned = d.attitudeDeg(-30, 30, -30, 30, -180, 180);
    const float grey = d.uniform(0.05f, 0.6f);
    const float blue = grey * d.uniform(0.9f, 1.15f);
    e.body_rgb = Eigen::Vector3f(grey, grey * d.uniform(0.9f, 1.1f), blue).cwiseMin(1.0f);
    s.world.enemies.push_back(e);
}

Scene drawScene(std::mt19937& rng, const render::CameraModel& cam) {
    world::Draws d(rng);
    Scene s;
    s.pose = randomCameraPose(rng);
    const float r = d.unit();
    const int enemies = r < 0.10f ? 0 : (r < 0.88f ? 1 : 2);
    for (int k = 0; k < enemies; ++k) {
        // Range log-uniform over 1-40 m; any pixel of the frame (a margin lets boxes clip).
        const float range = std::exp(d.uniform(std::log(1.0f), std::log(40.0f)));
        const float u = d.uniform(-0.05f, 1.05f) * static_cast<float>(cam.width_px);
        const float v = d.uniform(-0.05f, 1.05f) * static_cast<float>(cam.height_px);
        addEnemyAt(s, rng, cam, u, v, range);
    }
    if (d.unit() < 0.3f) {
        s.has_birds = true;
        const float range_m = d.uniform(8, 60);
        const float v_px = d.uniform(0.2f, 0.8f) * static_cast<float>(cam.height_px);
        const Eigen::Vector3f ahead = cam.pointAt(s.pose, d.uniform(0.2f, 0.8f) * static_cast<float>(cam.width_px), v_px, range_m);
        const int birds = 1 + static_cast<int>(d.unit() * 3.0f);
        s.world.addBirds(static_cast<uint32_t>(rng()), birds, ahead, 15.0f);
    }
    return s;
}

// A close look at the ground: the camera 1.5-20 m up, pitched 10-55 deg down. The main draw
// sees the ground from 5-60 m at a shallow angle, where its patches are small; close up, the
// corner of a dark patch fills a drone-sized box and scored as a drone in flight. A drone is in
// a third of these frames, so the view itself does not say "no drone".
Scene drawGroundScene(std::mt19937& rng, const render::CameraModel& cam) {
    world::Draws d(rng);
    Scene s;
    const float up_m = std::exp(d.uniform(std::log(1.5f), std::log(20.0f)));
    const float east_m = d.uniform(-200, 200);
    const Eigen::Vector3f p(d.uniform(-200, 200), east_m, -up_m);
    const Eigen::Quaternionf q = d.attitudeDeg(-20, 20, -45, -10, -180, 180);
    const Eigen::Vector3f w_radps = d.centred(Eigen::Vector3f(0.4f, 0.4f, 0.6f));
    s.pose = world::cameraPoseFromVehicle(p, q, d.uniform(-10, 10) * kDeg, w_radps);
    if (d.unit() < 0.33f) {
        const float range = std::exp(d.uniform(std::log(1.0f), std::log(20.0f)));
        const float u = d.uniform(0.0f, 1.0f) * static_cast<float>(cam.width_px);
        const float v = d.uniform(0.0f, 1.0f) * static_cast<float>(cam.height_px);
        addEnemyAt(s, rng, cam, u, v, range);
    }
    return s;
}

}  // namespace

DatasetSummary dumpDataset(const DatasetOptions& o) {
    DatasetSummary sum;
    if (!makeFolders(o.out_dir + "/images") || !makeFolders(o.out_dir + "/labels")) {
        sum.error = "cannot create " + o.out_dir + "/images and /labels";
        return sum;
    }
    const render::CameraModel cam = render::CameraModel::piCameraV2(o.width_px, o.height_px);
    std::mt19937 rng(o.seed);
    std::unique_ptr<render::Renderer> renderer;
    std::vector<std::string> train, val, test;
    std::vector<render::GroundTruth> truth;
    cv::Mat bgr;
    const std::vector<int> jpeg = {cv::IMWRITE_JPEG_QUALITY, o.jpeg_quality};
    // The ground looks draw from their own generator, after the main draw, so the first count
    // images are the same whatever ground_count is.
    std::mt19937 ground_rng(o.seed * 2654435761u + 17u);
    const uint32_t total = o.count + o.ground_count;
    for (uint32_t i = 0; i < total; ++i) {
        if (i % o.frames_per_look == 0) {
            renderer = std::make_unique<render::Renderer>(cam, render::Appearance::randomised(o.seed * 7919u + i));
        }
        Scene s = i < o.count ? drawScene(rng, cam) : drawGroundScene(ground_rng, cam);
        renderer->render(s.pose, s.world, kRenderTime_s, bgr, truth);
        char name[32];
        std::snprintf(name, sizeof name, "%06u", static_cast<unsigned>(i));
        const std::string image = o.out_dir + "/images/" + name + ".jpg";
        if (!cv::imwrite(image, bgr, jpeg)) {
            sum.error = "cannot write " + image;
            return sum;
        }
        std::vector<std::string> labels;
        uint32_t drones = 0;
        for (const auto& g : truth) {
            const int cls = render::yoloClass(g);
            const bool bird = cls == render::kYoloBirdClass;
            const std::string line = render::yoloLine(g, cam, cls);
            if (line.empty()) continue;
            labels.push_back(line);
            ++(bird ? sum.bird_boxes : drones);
        }
        if (!writeLines(o.out_dir + "/labels/" + name + ".txt", labels)) {
            sum.error = std::string("cannot write the label of ") + name;
            return sum;
        }
        ++sum.images;
        sum.boxes += drones;
        if (drones > 0) ++sum.with_enemy;
        else ++sum.empty;
        if (s.has_birds) ++sum.with_birds;
        if (i >= o.count) ++sum.ground_looks;
        // 64 / 16 / 20, interleaved so every split sees every look.
        const uint32_t slot = i % 25;
        (slot < 16 ? train : (slot < 20 ? val : test)).push_back("images/" + std::string(name) + ".jpg");
        if ((i + 1) % 500 == 0 || i + 1 == total) {
            std::fprintf(stderr, "\rdataset: %u/%u images", i + 1, total);
            std::fflush(stderr);
        }
    }
    std::fprintf(stderr, "\n");
    const bool lists = writeLines(o.out_dir + "/train.txt", train) && writeLines(o.out_dir + "/val.txt", val) &&
                       writeLines(o.out_dir + "/test.txt", test) &&
                       writeLines(o.out_dir + "/dataset.yaml",
                                  {"# kestrel synthetic drone dataset (kestrel-sim --dump-dataset)", "path: .",
                                   "train: train.txt", "val: val.txt", "test: test.txt", "names:", "  0: drone", "  1: bird"});
    if (!lists) {
        sum.error = "cannot write the split lists in " + o.out_dir;
        return sum;
    }
    sum.ok = true;
    return sum;
}

}  // namespace sim::scenario
