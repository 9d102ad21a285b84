// SPDX-License-Identifier: MIT
// kestrel-range-sweep: rendered frames of one 0.35 m quadcopter at known ranges, for the
// detector's detection-probability-against-range picture (make eval). See kUsage.
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "sim/render/Renderer.hpp"
#include "sim/render/YoloLabel.hpp"
#include "sim/scenario/DatasetDump.hpp"
#include "sim/scenario/Folders.hpp"
#include "sim/world/Draws.hpp"
#include "sim/world/World.hpp"

namespace {

const char* kUsage =
    "usage: kestrel-range-sweep --out DIR [--count N] [--min-m 1] [--max-m 40] [--seed S]\n"
    "                           [--look any|encounter]\n"
    "Renders N frames (640x480, Pi Camera V2), each with one medium (0.35 m) quadcopter fully in\n"
    "view at a range stepped evenly from --min-m to --max-m. --look any (default): any attitude,\n"
    "grey, the dataset's random camera poses and looks. --look encounter: as a flown encounter\n"
    "first sees it: the camera level on a vehicle in cruise 10-40 m up, the drone within 5 deg of\n"
    "the camera's height and 25 deg of its heading, near level, in the scenarios' dark grey.\n"
    "Writes DIR/images/NNNNNN.jpg, DIR/labels/NNNNNN.txt (YOLO) and\n"
    "DIR/sweep.csv (file,range_m,x0_px,y0_px,x1_px,y1_px).\n";

struct Options {
    std::string out;
    int count = 1600;
    float min_m = 1.0f, max_m = 40.0f;
    unsigned seed = 7;
    bool encounter = false;
};

bool parse(int argc, char** argv, Options& o) {
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        const char* v = argv[i + 1];
        if (a == "--out") o.out = v;
        else if (a == "--count") o.count = std::atoi(v);
        else if (a == "--min-m") o.min_m = std::strtof(v, nullptr);
        else if (a == "--max-m") o.max_m = std::strtof(v, nullptr);
        else if (a == "--seed") o.seed = static_cast<unsigned>(std::strtoul(v, nullptr, 10));
        else if (a == "--look" && (std::strcmp(v, "any") == 0 || std::strcmp(v, "encounter") == 0))
            o.encounter = std::strcmp(v, "encounter") == 0;
        else return false;
    }
    return !o.out.empty() && o.count > 0 && o.min_m > 0.3f && o.max_m > o.min_m && argc % 2 == 1;
}

// The default look: the dataset's random pose, the drone anywhere in the frame's middle 80 %.
Eigen::Vector3f anyPlace(sim::world::Draws& d, std::mt19937& rng, const sim::render::CameraModel& cam, float range_m,
                         sim::world::CameraPose& pose) {
    pose = sim::scenario::randomCameraPose(rng);
    const float u = d.uniform(0.1f, 0.9f) * static_cast<float>(cam.width_px);
    const float v = d.uniform(0.1f, 0.9f) * static_cast<float>(cam.height_px);
    return cam.pointAt(pose, u, v, range_m);
}

// One try at a frame: false when the drone came out clipped, hidden or below the ground.
bool renderOne(std::mt19937& rng, sim::render::Renderer& r, float range_m, bool encounter, cv::Mat& bgr,
               sim::render::GroundTruth& truth) {
    sim::world::Draws d(rng);
    sim::world::CameraPose pose;
    const Eigen::Vector3f at = encounter ? sim::scenario::encounterLook(rng, range_m, pose) : anyPlace(d, rng, r.camera(), range_m, pose);
    if (at.z() > -0.3f) return false;
    sim::world::EnemyUav e(sim::world::SizeClass::kMedium, sim::world::Trajectory::hover(at));
    e.has_fixed_attitude = true;
    if (encounter) {
        e.fixed_q_body_to_ned = d.attitudeDeg(-15, 15, -15, 15, -180, 180);  // the scenarios' body colour
    } else {
        e.fixed_q_body_to_ned = d.attitudeDeg(-30, 30, -30, 30, -180, 180);
        const float grey = d.uniform(0.05f, 0.6f);
        e.body_rgb = Eigen::Vector3f(grey, grey, grey);
    }
    sim::world::World w;
    w.enemies.push_back(e);
    std::vector<sim::render::GroundTruth> gts;
    r.render(pose, w, 1.0, bgr, gts);
    for (const auto& g : gts)
        if (g.kind == sim::render::GroundTruth::Kind::kEnemy && g.visible && !g.clipped) {
            truth = g;
            return true;
        }
    return false;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    if (!parse(argc, argv, o)) {
        std::fputs(kUsage, stderr);
        return 2;
    }
    if (!sim::scenario::makeFolders(o.out + "/images") || !sim::scenario::makeFolders(o.out + "/labels")) {
        std::fprintf(stderr, "kestrel-range-sweep: cannot create %s/images and /labels\n", o.out.c_str());
        return 3;
    }
    const auto cam = sim::render::CameraModel::piCameraV2(640, 480);
    std::mt19937 rng(o.seed);
    FILE* csv = std::fopen((o.out + "/sweep.csv").c_str(), "w");
    if (csv == nullptr) return 3;
    std::fprintf(csv, "file,range_m,x0_px,y0_px,x1_px,y1_px\n");
    std::unique_ptr<sim::render::Renderer> r;
    cv::Mat bgr;
    const std::vector<int> jpeg = {cv::IMWRITE_JPEG_QUALITY, 92};
    for (int i = 0; i < o.count; ++i) {
        if (i % 20 == 0) r = std::make_unique<sim::render::Renderer>(cam, sim::render::Appearance::randomised(o.seed * 7919u + static_cast<unsigned>(i)));
        const float range_m = o.min_m + (o.max_m - o.min_m) * (static_cast<float>(i) + 0.5f) / static_cast<float>(o.count);
        sim::render::GroundTruth g;
        bool ok = false;
        for (int tries = 0; tries < 20 && !ok; ++tries) ok = renderOne(rng, *r, range_m, o.encounter, bgr, g);
        if (!ok) continue;
        char name[16];
        std::snprintf(name, sizeof name, "%06d", i);
        const std::string image = o.out + "/images/" + name + ".jpg";
        FILE* lab = std::fopen((o.out + "/labels/" + name + ".txt").c_str(), "w");
        if (!cv::imwrite(image, bgr, jpeg) || lab == nullptr) {
            std::fprintf(stderr, "kestrel-range-sweep: cannot write %s\n", image.c_str());
            return 3;
        }
        std::fprintf(lab, "%s\n", sim::render::yoloLine(g, cam, 0).c_str());
        std::fclose(lab);
        std::fprintf(csv, "images/%s.jpg,%.3f,%.2f,%.2f,%.2f,%.2f\n", name, static_cast<double>(g.range_m),
                     static_cast<double>(g.x_px), static_cast<double>(g.y_px), static_cast<double>(g.x_px + g.w_px),
                     static_cast<double>(g.y_px + g.h_px));
    }
    std::fclose(csv);
    std::printf("range sweep: %d frames in %s (%.1f-%.1f m)\n", o.count, o.out.c_str(), static_cast<double>(o.min_m),
                static_cast<double>(o.max_m));
    return 0;
}
