// SPDX-License-Identifier: MIT
// Renders 200 frames of a 640x480 Pi Camera V2 view (sky, clouds, ground, one enemy, three
// birds, every camera effect on) on one thread and prints the median and worst frame time, as
// wall time and as the thread's CPU time.
// Usage: kestrel-render-bench [BACKGROUND_DOWNSCALE [plain]]
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/render/Renderer.hpp"

using Eigen::Vector3f;
namespace sw = sim::world;
namespace sr = sim::render;

namespace {

// CPU time of this thread: on a shared machine it shows the work, where wall time also shows the wait.
double threadCpu_ms() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

}  // namespace

int main(int argc, char** argv) {
    cv::setNumThreads(1);
    constexpr int kFrames = 200;
    sw::World world;
    sw::CollisionCourseSpec spec;
    spec.ally_p0_ned = Vector3f(0, 0, -20);
    spec.ally_v_ned = Vector3f(3, 0, 0);
    spec.miss_distance_m = 1.5f;
    spec.time_to_impact_s = 8.0f;
    world.enemies.emplace_back(sw::SizeClass::kMedium, sw::Trajectory::collisionCourse(spec));
    world.addBirds(3, 3, Vector3f(40, 0, 0), 60.0f);
    // Optional: background downscale (default 2) and "plain" for no camera effects at all.
    const int downscale = argc > 1 ? std::max(1, std::atoi(argv[1])) : 2;
    const bool plain = argc > 2 && std::strcmp(argv[2], "plain") == 0;
    sr::Appearance look;
    if (plain) {
        look.motion_blur = false;
        look.vignetting = 0.0f;
        look.noise_sigma = 0.0f;
        look.jpeg_quality = 0;
    }
    sr::Renderer renderer(sr::CameraModel::piCameraV2(), look, downscale);
    cv::Mat img;
    std::vector<sr::GroundTruth> truth;
    std::vector<double> ms, cpu_ms;
    for (int i = 0; i < kFrames; ++i) {
        const double t = i / 30.0;
        const Vector3f p = spec.ally_p0_ned + spec.ally_v_ned * static_cast<float>(t);
        const auto q = sw::quatFromEuler(0.1f * std::sin(static_cast<float>(t)), -0.1f, 0.02f * static_cast<float>(t));
        const auto pose = sw::cameraPoseFromVehicle(p, q, sw::degToRad(5.0f), Vector3f(0.3f, 0.2f, 0.1f));
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = threadCpu_ms();
        renderer.render(pose, world, t, img, truth);
        cpu_ms.push_back(threadCpu_ms() - c0);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    std::sort(cpu_ms.begin(), cpu_ms.end());
    std::printf("render 640x480 (background 1/%d%s): median %.2f ms, p90 %.2f ms, max %.2f ms over %d frames (wall)\n",
                downscale, plain ? ", no effects" : "", ms[kFrames / 2], ms[kFrames * 9 / 10], ms.back(), kFrames);
    std::printf("render 640x480: median %.2f ms, p90 %.2f ms (thread CPU time)\n", cpu_ms[kFrames / 2],
                cpu_ms[kFrames * 9 / 10]);
    return 0;
}
