// SPDX-License-Identifier: MIT
// OpenCV allocates its codec registry, thread pool and per-thread buffers on first use and keeps
// them for the life of the process. CppUTest would report those as leaks of whichever test ran
// first, so every OpenCV call the renderer and its tests make is run once before main().
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/render/Renderer.hpp"

namespace {

bool warmUp() {
    namespace sw = sim::world;
    // One thread: the tests share a small machine, and results do not depend on the count.
    cv::setNumThreads(1);
    sim::render::Appearance look;
    look.exposure_s = 0.01f;  // a long blur streak takes filter2D's DFT path
    sim::render::Renderer r(sim::render::CameraModel::piCameraV2(), look);
    sw::World w;
    w.enemies.emplace_back(sw::SizeClass::kMedium, sw::Trajectory::hover(Eigen::Vector3f(3, 0, -20)));
    w.addBirds(1, 1, Eigen::Vector3f(20, 0, 0), 5.0f);
    auto pose = sw::cameraPoseFromVehicle(Eigen::Vector3f(0, 0, -20), Eigen::Quaternionf::Identity(), 0.0f,
                                          Eigen::Vector3f(3, 3, 0));
    cv::Mat img, grey, diff;
    std::vector<sim::render::GroundTruth> truth;
    r.render(pose, w, 0.0, img, truth);
    cv::absdiff(img, img, diff);
    cv::cvtColor(diff, grey, cv::COLOR_BGR2GRAY);
    cv::Scalar m, s;
    cv::meanStdDev(img, m, s);
    std::vector<uint8_t> bytes;
    cv::imencode(".png", img, bytes);
    (void)cv::boundingRect(grey > 20);
    (void)cv::norm(img, img, cv::NORM_L1);
    img.convertTo(img, -1, 1.5);
    return true;
}

const bool kWarm = warmUp();

}  // namespace
