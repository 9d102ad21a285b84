// SPDX-License-Identifier: MIT
// --detector vision: rendered frames through the sim camera into the App's own detector.
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include <unistd.h>

#include <memory>

#include "firmware/App.hpp"
#include "firmware/Log.hpp"
#include "hal/fake/BytePipe.hpp"
#include "hal/fake/SteppedClock.hpp"
#include "hal/sim/RingFile.hpp"
#include "hal/sim/SimCamera.hpp"
#include "sim/scenario/CameraFeed.hpp"
#include "sim/scenario/FirmwareSide.hpp"
#include "sim/scenario/Scenario.hpp"
#include "sim/scenario/Simulation.hpp"
#include "sim/scenario/VisionScore.hpp"
#include "sim/scenario/WorldBuilder.hpp"
#include "vision/DefaultModel.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

using namespace sim::scenario;

namespace {

Scenario shortHeadOn(double duration_s) {
    Scenario sc;
    std::string error;
    CHECK_TEXT(loadScenario("sim/scenarios/headon_04mps.yaml", sc, error), error.c_str());
    sc.duration_s = duration_s;
    return sc;
}

RunOptions visionOptions() {
    RunOptions o;
    o.detector = "vision";
    o.video = false;
    return o;
}

bool firmwareStarted(const RunResult& r) {
    for (const Verdict& v : r.verdicts) {
        if (v.what.rfind("firmware start", 0) == 0) return false;
    }
    return true;
}

// The firmware's YUYV -> RGB (BT.601 limited range, vision/Preprocess.cpp).
int clip8(int v) { return v < 0 ? 0 : (v > 255 ? 255 : v); }
void yuvToRgb(int y, int u, int v, int rgb[3]) {
    const int c = 298 * (y - 16), d = u - 128, e = v - 128;
    rgb[0] = clip8((c + 409 * e + 128) >> 8);
    rgb[1] = clip8((c - 100 * d - 208 * e + 128) >> 8);
    rgb[2] = clip8((c + 516 * d + 128) >> 8);
}

// A visible enemy's truth box at range_m, corners in frame pixels.
TruthBox enemyBox(float range_m, float x0_px, float y0_px, float x1_px, float y1_px) {
    TruthBox t;
    t.visible = true;
    t.range_m = range_m;
    t.x0_px = x0_px, t.y0_px = y0_px, t.x1_px = x1_px, t.y1_px = y1_px;
    return t;
}

}  // namespace

TEST_GROUP(CameraFeed){};

TEST(CameraFeed, YuyvComesBackAsTheSameColoursThroughTheFirmwaresConversion) {
    // GIVEN pixel pairs of pure colours (BGR order, as OpenCV renders)
    const int colours[5][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {40, 90, 200}, {128, 128, 128}};
    cv::Mat bgr(1, 10, CV_8UC3);
    for (int i = 0; i < 5; ++i) {
        for (int k = 0; k < 2; ++k) bgr.at<cv::Vec3b>(0, 2 * i + k) = cv::Vec3b(colours[i][0], colours[i][1], colours[i][2]);
    }
    // WHEN converted to YUYV and decoded the way the firmware decodes
    std::vector<uint8_t> yuyv;
    bgrToYuyv(bgr, yuyv);
    LONGS_EQUAL(20, yuyv.size());
    for (int i = 0; i < 5; ++i) {
        int rgb[3];
        yuvToRgb(yuyv[4 * i], yuyv[4 * i + 1], yuyv[4 * i + 3], rgb);
        // THEN each channel is back within the rounding of 8-bit limited range
        for (int c = 0; c < 3; ++c) CHECK_TEXT(std::abs(rgb[c] - colours[i][2 - c]) <= 4, std::to_string(i).c_str());
    }
}

TEST(CameraFeed, RendersAVgaYuyvFrame) {
    // GIVEN a feed at the Pi Camera V2's 640x480 WHEN it renders a level view at 20 m
    CameraFeed feed(640, 480, 3);
    sim::world::World world;
    const auto pose = sim::world::cameraPoseFromVehicle(Eigen::Vector3f(0, 0, -20), Eigen::Quaternionf::Identity(), 0.0f);
    const hal::sim::Image img = feed.render(pose, world, 0.0);
    // THEN the image is 640x480 YUYV with sky above the ground (brighter rows at the top)
    LONGS_EQUAL(640, img.width_px);
    LONGS_EQUAL(480, img.height_px);
    LONGS_EQUAL(1280, img.stride_bytes);
    CHECK(img.format == hal::PixelFormat::kYuyv);
    CHECK(img.data[10 * 1280 + 640] > img.data[470 * 1280 + 640]);
}

TEST_GROUP(VisionScore){};

TEST(VisionScore, OnlyEnemiesInsideTheWindowAreLookedForAndAFarHitIsNoFalseAlarm) {
    // GIVEN a frame with an enemy at 10 m on the left and one at 60 m (past the scored 40 m) on
    // the right
    VisionScore score(40.0);
    score.onCameraFrame(1, {enemyBox(10, 100, 200, 140, 215), enemyBox(60, 500, 238, 504, 240)});
    // WHEN the detector ran on a window over the right half and boxed the far enemy
    OnboardDetections d;
    d.frame_sequence = 1;
    d.view = {320, 120, 640, 360, 0.0f};
    d.boxes = {{500, 238, 504, 240, 0.7f}};
    score.onDetections(d);
    // THEN the near enemy outside the window was not looked for, and the far hit is no false alarm
    const VisionStats& s = score.stats();
    LONGS_EQUAL(1, s.frames);
    LONGS_EQUAL(0, s.frames_with_truth);
    LONGS_EQUAL(0, s.frames_false_alarm);
    LONGS_EQUAL(1, s.boxes_matched);
}

TEST(VisionScore, BoxesAreMatchedToTheTruthOfTheFrameTheyCameFrom) {
    // GIVEN two frames: the first with an enemy at (100,100)-(140,120), the second empty
    VisionScore score(40.0);
    score.onCameraFrame(1, {enemyBox(10, 100, 100, 140, 120)});
    score.onCameraFrame(2, {});
    // WHEN the detector reports a good box on frame 1 and a box on the empty frame 2
    OnboardDetections d1;
    d1.frame_sequence = 1;
    d1.boxes = {{102, 101, 141, 121, 0.9f}, {400, 400, 420, 410, 0.5f}};
    std::vector<float> best_iou;
    score.onDetections(d1, &best_iou);
    // AND each box is told its best IoU with an enemy, in order: the good box over 0.8, the other 0
    LONGS_EQUAL(2, best_iou.size());
    CHECK(best_iou[0] > 0.8f);
    DOUBLES_EQUAL(0.0, best_iou[1], 1e-9);
    OnboardDetections d2;
    d2.frame_sequence = 2;
    d2.boxes = {{102, 101, 141, 121, 0.9f}};
    score.onDetections(d2);
    // THEN frame 1 is matched (one of two boxes); both frames carry a box on nothing
    const VisionStats& s = score.stats();
    LONGS_EQUAL(2, s.frames);
    LONGS_EQUAL(1, s.frames_with_truth);
    LONGS_EQUAL(1, s.frames_matched);
    LONGS_EQUAL(2, s.frames_false_alarm);
    LONGS_EQUAL(3, s.boxes);
    LONGS_EQUAL(1, s.boxes_matched);
    CHECK(s.mean_matched_iou > 0.8);
    // AND a result for a frame never shown is counted apart, its boxes' IoU unknown (-1)
    OnboardDetections d9;
    d9.frame_sequence = 9;
    d9.boxes = {{102, 101, 141, 121, 0.9f}};
    score.onDetections(d9, &best_iou);
    LONGS_EQUAL(1, score.stats().unmatched_frames);
    LONGS_EQUAL(1, best_iou.size());
    DOUBLES_EQUAL(-1.0, best_iou[0], 1e-9);
}

TEST_GROUP(OnboardPairing){};

TEST(OnboardPairing, AResultNamesTheFrameItRanOnNotTheCamerasNewest) {
    // GIVEN the in-process firmware with the vision detector, and two plain VGA YUYV frames
    FirmwareOptions fo;
    fo.vision = true;
    std::string error;
    auto fw_side = makeInProcessFirmware(shortHeadOn(1.0), fo, error);
    CHECK_TEXT(fw_side != nullptr, error.c_str());
    std::vector<uint8_t> grey(640 * 480 * 2, 128);
    const hal::sim::Image frame{grey.data(), 640, 480, 1280, hal::PixelFormat::kYuyv};
    std::vector<uint8_t> out;
    OnboardDetections d;
    // WHEN frame 1 is taken (minor frame 0) and its inference finishes (minor frame 1), but the
    // results are only looked at after the camera has taken frame 2 (minor frame 3)
    fw_side->cameraFrame(frame, 0);
    for (int m = 0; m < 3; ++m) fw_side->runUntil(0, out);
    fw_side->cameraFrame(frame, 33333);
    fw_side->runUntil(0, out);
    LONGS_EQUAL(2, fw_side->view().camera_frames);
    LONGS_EQUAL(1, fw_side->view().onboard_inferences);
    // THEN the result is paired with frame 1, the frame the detector ran on
    CHECK(fw_side->takeOnboardDetections(d));
    LONGS_EQUAL(1, d.frame_sequence);
    // AND the next result, frame 2's, with frame 2
    fw_side->runUntil(0, out);
    CHECK(fw_side->takeOnboardDetections(d));
    LONGS_EQUAL(2, d.frame_sequence);
    CHECK_FALSE(fw_side->takeOnboardDetections(d));
}

TEST_GROUP(VisionInTheLoop){};

TEST(VisionInTheLoop, EveryRenderedFrameReachesTheFirmwaresDetectorAndGuidanceTakesOnlyItsOutput) {
    // GIVEN a 2 s head-on run with the vision detector
    const RunResult r = runScenario(shortHeadOn(2.0), visionOptions());
    CHECK(firmwareStarted(r));
    const Metrics& m = r.metrics;
    STRCMP_EQUAL("vision", m.detector.c_str());
    // THEN the App's camera took about every 30 Hz frame, without an error
    CHECK_TEXT(m.vision.camera_frames >= 55, std::to_string(m.vision.camera_frames).c_str());
    LONGS_EQUAL(0, m.vision.camera_errors);
    // AND its int8 detector ran on each of them, every result paired with the frame's truth
    CHECK(m.vision.frames + 2 >= m.vision.camera_frames);
    LONGS_EQUAL(0, m.vision.unmatched_frames);
    // AND guidance (20 Hz, newest frame wins) took in the detector's frames, and no oracle datagram
    CHECK_TEXT(m.vision.guidance_frames * 2 >= m.vision.frames, std::to_string(m.vision.guidance_frames).c_str());
    CHECK(m.vision.guidance_frames <= m.vision.frames);
    LONGS_EQUAL(0, m.vision.external_detections);
    // AND the metrics are measured as with the oracle
    CHECK(m.min_range_any_m < 1e8);
    CHECK(m.timeline.size() >= 1);
    STRCMP_CONTAINS("\"vision\": {\"frames\": ", m.toJson().c_str());
}

TEST(VisionInTheLoop, EveryBoxTheDetectorReportedIsListedWithItsIouAndTheModeThen) {
    // GIVEN a 2 s head-on vision run that writes its outputs
    RunOptions o = visionOptions();
    o.out_dir = "build/host/test-out/vision_boxes";
    const RunResult r = runScenario(shortHeadOn(2.0), o);
    CHECK(firmwareStarted(r));
    // THEN boxes.csv has one row per box the metrics counted, as many on an enemy as matched
    std::ifstream f(o.out_dir + "/boxes.csv");
    CHECK(f.good());
    std::string line;
    std::getline(f, line);
    STRCMP_EQUAL("t_s,frame,view_x0,view_y0,view_x1,view_y1,x0,y0,x1,y1,score,iou_enemy,gnc", line.c_str());
    int rows = 0, on_enemy = 0;
    while (std::getline(f, line)) {
        ++rows;
        std::vector<std::string> cols;
        std::stringstream ss(line);
        for (std::string c; std::getline(ss, c, ',');) cols.push_back(c);
        LONGS_EQUAL(13, cols.size());
        if (std::stof(cols[11]) >= VisionScore::kMatchIou) ++on_enemy;
        CHECK(std::stof(cols[10]) >= 0.0f && std::stof(cols[10]) <= 1.0f);
    }
    CHECK(rows > 10);
    LONGS_EQUAL(r.metrics.vision.boxes, rows);
    LONGS_EQUAL(r.metrics.vision.boxes_matched, on_enemy);
}

TEST(VisionInTheLoop, SameSeedGivesTheSameMetrics) {
    // GIVEN two identical 1.5 s vision runs THEN their metrics are byte-identical
    const Scenario sc = shortHeadOn(1.5);
    const std::string a = runScenario(sc, visionOptions()).metrics.toJson();
    const std::string b = runScenario(sc, visionOptions()).metrics.toJson();
    STRCMP_EQUAL(a.c_str(), b.c_str());
}

TEST(VisionInTheLoop, AModelFileIsLoadedAndABrokenOneStopsTheRunWithAReason) {
    // GIVEN the embedded model written out as a .kmodel file
    const std::string good = "/tmp/kestrel-vision-test-good.kmodel", bad = "/tmp/kestrel-vision-test-bad.kmodel";
    const common::ConstByteSpan blob = vision::defaultModelBlob();
    std::ofstream(good, std::ios::binary).write(reinterpret_cast<const char*>(blob.data()), static_cast<std::streamsize>(blob.size()));
    std::ofstream(bad, std::ios::binary).write(reinterpret_cast<const char*>(blob.data()), 100);
    RunOptions o = visionOptions();
    // WHEN the run loads it THEN the firmware flies on it
    o.model_file = good;
    const RunResult r = runScenario(shortHeadOn(1.0), o);
    CHECK(firmwareStarted(r));
    CHECK(r.metrics.vision.frames >= 25);
    // WHEN the file is truncated or missing THEN the run stops at the start and says why
    o.model_file = bad;
    const RunResult rb = runScenario(shortHeadOn(1.0), o);
    CHECK_FALSE(firmwareStarted(rb));
    STRCMP_CONTAINS(bad.c_str(), rb.verdicts.front().what.c_str());
    o.model_file = "/tmp/kestrel-vision-test-none.kmodel";
    CHECK_FALSE(firmwareStarted(runScenario(shortHeadOn(1.0), o)));
    std::remove(good.c_str());
    std::remove(bad.c_str());
}

TEST_GROUP(SharedRing){};

TEST(SharedRing, AnAppOnTheSimCameraReadsRenderedFramesFromTheFileAndSurvivesThePublisherGoing) {
    // GIVEN the renderer publishing into a ring file, and an App whose camera reads that file
    // the way kestrel --camera sim:PATH wires it
    char path[96];
    std::snprintf(path, sizeof path, "/tmp/kestrel-shared-ring-test-%d", static_cast<int>(::getpid()));
    auto pub = std::make_unique<hal::sim::RingFilePublisher>();
    CHECK_TEXT(pub->open(path, 3, 640 * 480 * 2) == common::Status::kOk, pub->lastError());
    CameraFeed feed(640, 480, 9);
    const Scenario sc = shortHeadOn(2.0);
    const sim::world::World world = buildWorld(sc);
    const auto pose = sim::world::cameraPoseFromVehicle(Eigen::Vector3f(0, 0, -20), Eigen::Quaternionf::Identity(), 0.0f);
    fw::setLogSink([](fw::Severity, const char*, void*) {}, nullptr);
    hal::fake::SteppedClock clock{0};
    auto link = std::make_unique<hal::fake::BytePipe<4096>>();
    hal::sim::RingFileSource source(path);
    hal::sim::SimCamera camera(clock, source, 500000, 100000);
    auto app = std::make_unique<fw::App>(fw::AppHal{clock, link->endA(), camera}, fw::AppConfig{});
    CHECK(app->init() == common::Status::kOk);
    // WHEN 30 Hz frames are published for 1 s of the App's frames
    for (int frame = 0; frame < 100; ++frame) {
        if (frame % 3 == 0) CHECK(pub->publish(feed.render(pose, world, frame * 0.01), clock.nowUs()) == common::Status::kOk);
        app->runFrame();
    }
    // THEN its camera task took them and its int8 detector ran on them
    CHECK_TEXT(app->camera().frames() >= 30, std::to_string(app->camera().frames()).c_str());
    LONGS_EQUAL(0, app->camera().errors());
    CHECK(app->detect().inferences() >= 25);
    LONGS_EQUAL(0, app->detect().preprocessErrors());
    // WHEN the publisher exits (it closes and removes its ring)
    const uint64_t frames_before = app->camera().frames();
    pub.reset();
    for (int frame = 0; frame < 200; ++frame) app->runFrame();
    // THEN the camera reports errors, counted, the App keeps running, and no frame is invented
    CHECK(app->camera().errors() > 10);
    CHECK(app->camera().frames() == frames_before);
    fw::setLogSink(nullptr, nullptr);
    ::unlink(path);
}

TEST(SharedRing, TheRealTimeSimulatorPublishesEachRenderedFrameForAKestrelProcess) {
    // GIVEN kestrel-sim's real-time firmware side with --detector vision on a ring path
    char path[96];
    std::snprintf(path, sizeof path, "/tmp/kestrel-rt-ring-test-%d", static_cast<int>(::getpid()));
    FirmwareOptions fo;
    fo.vision = true;
    fo.camera_ring = path;
    std::string error;
    auto fw_side = makeRealtimeFirmware(fo, error);
    CHECK_TEXT(fw_side != nullptr, error.c_str());
    // AND a reader on that file, as kestrel --camera sim:PATH has
    hal::fake::SteppedClock clock{0};
    hal::sim::RingFileSource source(path);
    hal::sim::SimCamera camera(clock, source);
    static uint8_t pixels[640 * 480 * 2];
    hal::FrameBuffer fb;
    fb.data = pixels;
    fb.capacity = sizeof pixels;
    // WHEN two rendered frames are handed to it THEN the reader gets the newest, VGA YUYV
    CameraFeed feed(640, 480, 2);
    sim::world::World world;
    const auto pose = sim::world::cameraPoseFromVehicle(Eigen::Vector3f(0, 0, -20), Eigen::Quaternionf::Identity(), 0.0f);
    fw_side->cameraFrame(feed.render(pose, world, 0.0), 0);
    fw_side->cameraFrame(feed.render(pose, world, 0.033), 33333);
    CHECK(camera.latest(fb) == common::Status::kOk);
    LONGS_EQUAL(2, fb.sequence);
    LONGS_EQUAL(640, fb.width_px);
    CHECK(fb.format == hal::PixelFormat::kYuyv);
    // WHEN kestrel-sim ends THEN the ring is gone and the reader says so
    fw_side.reset();
    clock.advanceUs(300000);
    CHECK(camera.latest(fb) == common::Status::kNotOpen);
}
