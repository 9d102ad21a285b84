// SPDX-License-Identifier: MIT
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "sim/scenario/CameraFeed.hpp"
#include "sim/scenario/Folders.hpp"
#include "sim/scenario/FrameRecipe.hpp"
#include "sim/scenario/Scenario.hpp"
#include "sim/scenario/WorldBuilder.hpp"
#include "sim/scenario/test/TestFiles.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

using namespace sim::scenario;

namespace {

const char kScenario[] = "sim/scenarios/headon_04mps.yaml";  // one enemy
constexpr uint64_t kT_us = 3000000;

// The camera 10 m south of the enemy at kT_us, looking north: the enemy at the image centre.
FrameRecipe recipeFacingTheEnemy() {
    Scenario sc;
    std::string error;
    CHECK_TRUE_TEXT(loadScenario(kScenario, sc, error), error.c_str());
    const sim::world::World w = buildWorld(sc);
    const Eigen::Vector3f p_enemy = w.enemies.at(0).state(static_cast<double>(kT_us) * 1e-6).p_ned;
    FrameRecipe r;
    r.scenario_file = kScenario;
    r.seed = 7;
    r.t_us = kT_us;
    r.pose = sim::world::cameraPoseFromVehicle(p_enemy - Eigen::Vector3f(10, 0, 0), Eigen::Quaternionf::Identity(), 0.0f,
                                               Eigen::Vector3f(0.01f, -0.02f, 0.03f));
    r.active = {true};
    r.view_x0_px = 200, r.view_y0_px = 100, r.view_x1_px = 520, r.view_y1_px = 340;  // a 320x240 window
    return r;
}

// The fields of a line: scenario, seed, t, p (3), R (9), w (3), then the mask and the view (4).
constexpr size_t kMaskToken = 18;
std::string withToken(const std::string& line, size_t index, const std::string& value) {
    std::istringstream in(line);
    std::vector<std::string> t;
    for (std::string s; in >> s;) t.push_back(s);
    t.at(index) = value;
    std::string out;
    for (const auto& s : t) out += (out.empty() ? "" : " ") + s;
    return out;
}

}  // namespace

TEST_GROUP(FrameRecipe) {
    std::unique_ptr<test::TempFolder> tmp;
    std::string root;
    void setup() override {
        tmp = std::make_unique<test::TempFolder>("kestrel-recipe");
        root = tmp->path();
        CHECK_FALSE(root.empty());
    }
    void teardown() override { tmp.reset(); }
    void writeList(const std::vector<std::string>& lines) { CHECK_TRUE(writeLines(root + "/list.txt", lines)); }
};

TEST(FrameRecipe, ALineGivesBackTheSameFloatsMaskAndView) {
    FrameRecipe r = recipeFacingTheEnemy();
    r.pose.p_ned = Eigen::Vector3f(1.0f / 3.0f, -123.456789f, -20.000001f);
    r.active = {true, false, true};
    r.view_y1_px = 239.999985f;
    FrameRecipe back;
    std::string error;
    CHECK_TRUE_TEXT(parseRecipe(formatRecipe(r), back, error), error.c_str());
    STRCMP_EQUAL(r.scenario_file.c_str(), back.scenario_file.c_str());
    CHECK_EQUAL(r.seed, back.seed);
    CHECK_EQUAL(r.t_us, back.t_us);
    CHECK_TRUE(r.pose.p_ned == back.pose.p_ned);  // bit for bit, not approximately
    CHECK_TRUE(r.pose.r_cam_to_ned == back.pose.r_cam_to_ned);
    CHECK_TRUE(r.pose.w_cam_radps == back.pose.w_cam_radps);
    CHECK_TRUE(r.active == back.active);
    CHECK_TRUE(r.view_y1_px == back.view_y1_px);
    r.active.clear();  // a scenario without enemies
    CHECK_TRUE(parseRecipe(formatRecipe(r), back, error));
    CHECK_TRUE(back.active.empty());
}

TEST(FrameRecipe, MalformedLinesAreRefusedWithTheReason) {
    const std::string good = formatRecipe(recipeFacingTheEnemy());
    FrameRecipe out;
    std::string error;
    CHECK_TRUE(parseRecipe(good, out, error));
    const auto refused = [&](const std::string& line, const char* why) {
        error.clear();
        CHECK_FALSE_TEXT(parseRecipe(line, out, error), line.c_str());
        STRCMP_CONTAINS(why, error.c_str());
    };
    refused(good + " 7", "unexpected");
    refused(good.substr(0, good.size() - 4), "bad view");          // cut short
    refused(kScenario + std::string(" -3 0"), "bad seed");
    refused(kScenario + std::string(" 1 1.5"), "bad time");
    FrameRecipe r = recipeFacingTheEnemy();
    r.pose.r_cam_to_ned *= 2.0f;
    refused(formatRecipe(r), "not a rotation");
    r = recipeFacingTheEnemy();
    r.view_x1_px = 700;
    refused(formatRecipe(r), "view outside");
    refused(withToken(good, kMaskToken, "2"), "enemy mask");
    refused(withToken(good, kMaskToken + 2, "1e99"), "bad view");
}

TEST(FrameRecipe, RendersThePixelsTheRunSawCutToTheDetectorsView) {
    const FrameRecipe r = recipeFacingTheEnemy();
    writeList({"# a comment", formatRecipe(r), ""});
    const RenderFramesSummary sum = renderFrames(root + "/list.txt", root + "/out");
    CHECK_TRUE_TEXT(sum.ok, sum.error.c_str());
    CHECK_EQUAL(1u, sum.images);
    CHECK_EQUAL(1u, sum.drone_boxes);
    STRCMP_EQUAL("images/000000.jpg\n", test::slurp(root + "/out/train.txt").c_str());

    // What the run's camera feed drew for the firmware, cut to the window and encoded alike.
    Scenario sc;
    std::string error;
    CHECK_TRUE(loadScenario(kScenario, sc, error));
    const sim::world::World world = buildWorld(sc);
    sim::world::World seen;
    sim::world::activeWorld(world, r.active, seen);
    CameraFeed feed(640, 480, r.seed);
    feed.render(r.pose, seen, static_cast<double>(r.t_us) * 1e-6);
    std::vector<uchar> jpeg;
    CHECK_TRUE(cv::imencode(".jpg", feed.lastBgr()(cv::Rect(200, 100, 320, 240)), jpeg, {cv::IMWRITE_JPEG_QUALITY, 92}));
    const std::string written = test::slurp(root + "/out/images/000000.jpg");
    CHECK_EQUAL(jpeg.size(), written.size());
    CHECK_TRUE(std::string(jpeg.begin(), jpeg.end()) == written);

    // The drone's label is its box in the whole frame, moved and scaled into the window.
    const sim::render::GroundTruth& g = feed.lastTruth().at(0);
    CHECK_TRUE(g.visible && g.x_px > 200 && g.x_px + g.w_px < 520 && g.y_px > 100 && g.y_px + g.h_px < 340);
    int cls = -1;
    float cx = 0, cy = 0, w = 0, h = 0;
    CHECK_EQUAL(5, std::sscanf(test::slurp(root + "/out/labels/000000.txt").c_str(), "%d %f %f %f %f", &cls, &cx, &cy, &w, &h));
    CHECK_EQUAL(0, cls);
    DOUBLES_EQUAL((g.x_px + 0.5 * g.w_px - 200) / 320, cx, 1e-6);
    DOUBLES_EQUAL((g.y_px + 0.5 * g.h_px - 100) / 240, cy, 1e-6);
    DOUBLES_EQUAL(g.w_px / 320, w, 1e-6);
    DOUBLES_EQUAL(g.h_px / 240, h, 1e-6);
    CHECK_TRUE(w > 0.02f && w < 0.5f);  // a medium quad at 10 m: tens of window pixels
}

TEST(FrameRecipe, AnEnemyOffInTheMaskIsNeitherDrawnNorLabelled) {
    FrameRecipe r = recipeFacingTheEnemy();
    r.active = {false};
    writeList({formatRecipe(r)});
    const RenderFramesSummary sum = renderFrames(root + "/list.txt", root + "/out");
    CHECK_TRUE_TEXT(sum.ok, sum.error.c_str());
    CHECK_EQUAL(0u, sum.drone_boxes);
    STRCMP_EQUAL("", test::slurp(root + "/out/labels/000000.txt").c_str());
}

TEST(FrameRecipe, ABadListNamesItsLine) {
    FrameRecipe r = recipeFacingTheEnemy();
    r.active = {true, true};  // the scenario has one enemy
    writeList({"# header", formatRecipe(r)});
    RenderFramesSummary sum = renderFrames(root + "/list.txt", root + "/out");
    CHECK_FALSE(sum.ok);
    STRCMP_CONTAINS("list.txt:2: the enemy mask has 2 entries", sum.error.c_str());
    r = recipeFacingTheEnemy();
    r.scenario_file = "sim/scenarios/no_such.yaml";
    writeList({formatRecipe(r)});
    sum = renderFrames(root + "/list.txt", root + "/out");
    CHECK_FALSE(sum.ok);
    STRCMP_CONTAINS("list.txt:1: ", sum.error.c_str());
    STRCMP_CONTAINS("no_such.yaml", sum.error.c_str());
    sum = renderFrames(root + "/none.txt", root + "/out");
    STRCMP_CONTAINS("cannot read", sum.error.c_str());
}

TEST(FrameRecipe, MiningKeepsTheFrameTheResultRanOnAtMostTwiceASecond) {
    constexpr MinedFrames::Kind kFa = MinedFrames::Kind::kFalseAlarm;
    MinedFrames f;
    for (uint32_t seq = 1; seq <= 40; ++seq) {
        FrameRecipe r;
        r.scenario_file = kScenario;
        r.t_us = seq * 33333ull;
        f.onCameraFrame(seq, r);
    }
    f.onMined(kFa, 38, 10, 20, 330, 260);  // a result names a frame older than the newest
    f.onMined(kFa, 39, 0, 0, 640, 480);    // 33 ms later: the same false alarm
    f.onMined(kFa, 3, 0, 0, 640, 480);     // no longer remembered
    CHECK_EQUAL(1u, f.frames(kFa).size());
    CHECK_EQUAL(38u * 33333ull, f.frames(kFa)[0].t_us);
    CHECK_TRUE(f.frames(kFa)[0].view_x0_px == 10.0f && f.frames(kFa)[0].view_y1_px == 260.0f);
    for (uint32_t seq = 41; seq <= 60; ++seq) {
        FrameRecipe r;
        r.t_us = seq * 33333ull;
        f.onCameraFrame(seq, r);
    }
    f.onMined(kFa, 53, 0, 0, 640, 480);  // 499,995 us after frame 38: still too soon
    CHECK_EQUAL(1u, f.frames(kFa).size());
    f.onMined(kFa, 54, 0, 0, 640, 480);  // over 0.5 s after it
    CHECK_EQUAL(2u, f.frames(kFa).size());
    CHECK_EQUAL(54u * 33333ull, f.frames(kFa)[1].t_us);
    // A miss keeps its own list and its own spacing: the frame of a false alarm can be one too.
    f.onMined(MinedFrames::Kind::kMissed, 54, 0, 0, 640, 480);
    f.onMined(MinedFrames::Kind::kMissed, 55, 0, 0, 640, 480);
    CHECK_EQUAL(1u, f.frames(MinedFrames::Kind::kMissed).size());
    CHECK_EQUAL(54u * 33333ull, f.frames(MinedFrames::Kind::kMissed)[0].t_us);
    CHECK_EQUAL(2u, f.frames(kFa).size());
}
