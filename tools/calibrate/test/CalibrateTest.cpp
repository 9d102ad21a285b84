// SPDX-License-Identifier: MIT
// tools/calibrate/calibrate.py end to end: pairs rendered through guidance's camera model with
// known sizes are fitted back, the written .params goes through the firmware's own loading path
// into guidance::Params, a bad CSV is refused with the line that is wrong, and a table fitted to
// the simulator's exact boxes meets the ranging target on an independent draw.
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "firmware/params/GuidanceParamTable.hpp"
#include "guidance/CameraModel.hpp"
#include "guidance/TargetPositioning.hpp"
#include "hal/params/ParamFile.hpp"
#include "mavlink_gen/services/ParamServer.hpp"
#include "sim/scenario/RangingDump.hpp"
#include "tools/calibrate/RangePairs.hpp"
// CppUTest last: its operator new macros must not reach the standard headers.
#include "CppUTest/TestHarness.h"

namespace {

const char kScript[] = "tools/calibrate/calibrate.py";
const char kHeader[] = "image_w_px,image_h_px,x0_px,y0_px,x1_px,y1_px,class,range_m\n";

// Runs a command, returns its exit status and what it printed (stdout and stderr).
int runCommand(const std::string& cmd, std::string& output) {
    output.clear();
    FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
    if (p == nullptr) return -1;
    char buf[512];
    while (std::fgets(buf, sizeof buf, p) != nullptr) output += buf;
    const int st = ::pclose(p);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// A target at p_cam whose extent across the line of sight is w x h, through the firmware's
// camera (as guidance's tests render it), with edge noise, as one CSV row; the range is the
// distance to its centre.
std::string row(const guidance::CameraModel& cam, const guidance::Vec3f& p, float w_m, float h_m, int cls,
                std::mt19937& rng, float noise_px) {
    std::normal_distribution<float> n(0.0f, noise_px);
    const guidance::Vec3f right = guidance::Vec3f::UnitY().cross(p).normalized();
    const guidance::Vec3f down = p.normalized().cross(right);
    const guidance::Vec2f c = cam.project(p);
    const float hu = 0.5f * (cam.project(p + right * (0.5f * w_m)).x() - cam.project(p - right * (0.5f * w_m)).x());
    const float hv = 0.5f * (cam.project(p + down * (0.5f * h_m)).y() - cam.project(p - down * (0.5f * h_m)).y());
    const float u0 = c.x() - hu + n(rng);
    const float u1 = c.x() + hu + n(rng);
    const float v0 = c.y() - hv + n(rng);
    const float v1 = c.y() + hv + n(rng);
    char line[160];
    std::snprintf(line, sizeof line, "640,480,%.3f,%.3f,%.3f,%.3f,%d,%.4f\n", u0, v0, u1, v1, cls, p.norm());
    return line;
}

}  // namespace

TEST_GROUP(Calibrate) {
    std::string dir;
    guidance::Params params;
    fw::GuidanceParamTable table;
    void setup() override {
        char tmpl[] = "/tmp/kestrel-calibrate-XXXXXX";
        dir = ::mkdtemp(tmpl);
        CHECK_TEXT(std::filesystem::exists(kScript), "run the suite from the repository root");
    }
    void teardown() override { std::filesystem::remove_all(dir); }
    void write(const std::string& name, const std::string& text) { std::ofstream(dir + "/" + name) << text; }
    // The written file through hal/params into guidance::Params, as `kestrel --params` loads it.
    void load(const std::string& path) {
        mavlink_gen::services::ParamServer server(1, 191, table.bind(params), fw::GuidanceParamTable::accept, &params);
        CHECK(server.init() == common::Status::kOk);
        const hal::params::ParamLoadResult r = hal::params::loadParamFile(path, server);
        CHECK(r.opened);
        LONGS_EQUAL(0, r.errors.size());
    }
};

TEST(Calibrate, FitOfSyntheticPairsRecoversTheClassSizesAndTheFirmwareLoadsThem) {
    // GIVEN 3 classes of known size (not the defaults) from 2 to 30 m anywhere in the frame,
    // 1 px of edge noise, and boxes cut by the frame edge that would pull the fit down
    const guidance::CameraModel cam{guidance::CameraParams{}};
    const float size[3][2] = {{0.30f, 0.12f}, {0.50f, 0.20f}, {0.90f, 0.30f}};
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::string csv = kHeader;
    int clipped_rows = 0;
    for (int k = 0; k < 1500; ++k) {
        const int c = k % 3;
        const float z = 2.0f + 28.0f * u(rng);
        const guidance::Vec3f p((u(rng) - 0.5f) * 1.3f * z, (u(rng) - 0.5f) * 1.0f * z, z);
        const std::string r = row(cam, p, size[c][0], size[c][1], c, rng, 1.0f);
        float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
        std::sscanf(r.c_str(), "640,480,%f,%f,%f,%f", &x0, &y0, &x1, &y1);
        // Out of the frame, or a sliver of it.
        if (std::fmin(x1, 640.0f) - std::fmax(x0, 0.0f) < 1.0f || std::fmin(y1, 480.0f) - std::fmax(y0, 0.0f) < 1.0f) continue;
        if (x0 < 0.0f || y0 < 0.0f || x1 > 640.0f || y1 > 480.0f) {
            // As a detector reports it: cut at the edge, far too small for its range.
            char line[160];
            std::snprintf(line, sizeof line, "640,480,%.3f,%.3f,%.3f,%.3f,%d,%.4f\n", std::fmax(x0, 0.0f),
                          std::fmax(y0, 0.0f), std::fmin(x1, 640.0f), std::fmin(y1, 480.0f), c, p.norm());
            csv += line;
            ++clipped_rows;
        } else {
            csv += r;
        }
    }
    CHECK(clipped_rows > 50);
    write("pairs.csv", csv);
    // WHEN the tool fits them
    std::string out;
    const int rc = runCommand(std::string("/usr/bin/python3 ") + kScript + " " + dir + "/pairs.csv --out " + dir +
                           "/fit.params --fit sizes", out);
    // THEN it succeeds, and the firmware's parameters loaded from its file hold the sizes to 2 %
    LONGS_EQUAL_TEXT(0, rc, out.c_str());
    load(dir + "/fit.params");
    for (int c = 0; c < 3; ++c) {
        DOUBLES_EQUAL(size[c][0], params.positioning.class_size[c].width_m, 0.02 * size[c][0]);
        DOUBLES_EQUAL(size[c][1], params.positioning.class_size[c].height_m, 0.02 * size[c][1]);
    }
    // AND the paper's law was left alone (--fit sizes)
    DOUBLES_EQUAL(-120.0, params.positioning.paper_law.a[0], 1e-3);
}

TEST(Calibrate, FitOfThePaperLawRecoversItsCoefficientsPerPiece) {
    // GIVEN centred boxes whose depth follows a known three-piece law of the area fraction
    const float a[3] = {-80.0f, -6.0f, -2.0f};
    const float b[3] = {6.0f, 2.5f, 1.2f};
    std::string csv = kHeader;
    for (int k = 0; k < 90; ++k) {
        const int piece = k % 3;
        const float lo[3] = {0.002f, 0.05f, 0.41f};
        const float hi[3] = {0.04f, 0.4f, 0.49f};
        const float s = lo[piece] + (hi[piece] - lo[piece]) * static_cast<float>(k / 3) / 29.0f;
        const float side = std::sqrt(s * 640.0f * 480.0f);  // a square box of that area
        char line[160];
        std::snprintf(line, sizeof line, "640,480,%.4f,%.4f,%.4f,%.4f,1,%.5f\n", 320.0f - side / 2, 240.0f - side / 2,
                      320.0f + side / 2, 240.0f + side / 2, a[piece] * s + b[piece]);
        csv += line;
    }
    write("paper.csv", csv);
    // WHEN the tool fits the paper's form, starting from a file that holds other rows
    write("current.params", "# kestrel\n1\t191\tK1\t2.5\t9\n1\t191\tPROFILE\t0\t9\n");
    std::string out;
    const int rc = runCommand(std::string("/usr/bin/python3 ") + kScript + " " + dir + "/paper.csv --params " + dir +
                           "/current.params --out " + dir + "/fit.params --fit paper", out);
    // THEN every piece's coefficients come back and the other rows are kept
    LONGS_EQUAL_TEXT(0, rc, out.c_str());
    load(dir + "/fit.params");
    for (int k = 0; k < 3; ++k) {
        DOUBLES_EQUAL(a[k], params.positioning.paper_law.a[k], 0.01 * std::fabs(a[k]));
        DOUBLES_EQUAL(b[k], params.positioning.paper_law.b[k], 0.01 * std::fabs(b[k]));
    }
    DOUBLES_EQUAL(2.5, params.law.k1, 1e-6);
    CHECK(params.profile == guidance::Profile::kPaper);
}

TEST(Calibrate, ABadCsvIsRefusedWithTheLineThatIsWrong) {
    // GIVEN a CSV whose fourth line has a word for a coordinate, one with an empty box on line
    // 3, and one without the range column
    const std::string good = "640,480,300,200,340,214,1,9.5\n";
    write("word.csv", std::string(kHeader) + good + good + "640,480,300,abc,340,214,1,9.5\n");
    write("empty.csv", std::string(kHeader) + good + "640,480,340,200,300,214,1,9.5\n");
    write("header.csv", "image_w_px,image_h_px,x0_px,y0_px,x1_px,y1_px,class\n640,480,300,200,340,214,1\n");
    std::string out;
    // WHEN the tool reads each THEN it exits 2, names the file, the line and what is wrong,
    // and writes nothing
    const std::string cmd = std::string("/usr/bin/python3 ") + kScript + " " + dir;
    LONGS_EQUAL(2, runCommand(cmd + "/word.csv --out " + dir + "/x.params", out));
    CHECK_TEXT(out.find("word.csv:4: y0_px is not a number: 'abc'") != std::string::npos, out.c_str());
    LONGS_EQUAL(2, runCommand(cmd + "/empty.csv --out " + dir + "/x.params", out));
    CHECK_TEXT(out.find("empty.csv:3: empty box") != std::string::npos, out.c_str());
    LONGS_EQUAL(2, runCommand(cmd + "/header.csv --out " + dir + "/x.params", out));
    CHECK_TEXT(out.find("header.csv:1: header lacks column range_m") != std::string::npos, out.c_str());
    CHECK_FALSE(std::filesystem::exists(dir + "/x.params"));
}

namespace {

// Relative range errors (|estimate - truth| / truth) of the unclipped 2-20 m rows of a
// --dump-ranging CSV through guidance's corrected positioning with `params`, sorted.
std::vector<float> rangeErrors(const std::string& csv_path, const guidance::Params& params) {
    std::vector<calibrate::Pair> pairs;
    std::string error;
    CHECK_TEXT(calibrate::readPairs(csv_path, pairs, error), error.c_str());
    std::vector<float> errors;
    for (const calibrate::Pair& p : pairs) {
        if (p.range < 2.0f || p.range > 20.0f) continue;
        const guidance::CameraMeasurement m = calibrate::positionPair(p, params);
        if (m.range_valid) errors.push_back(std::fabs(m.range_m - p.range) / p.range);
    }
    std::sort(errors.begin(), errors.end());
    return errors;
}

float quantile(const std::vector<float>& sorted, float q) {
    return sorted.empty() ? 1e9f : sorted[static_cast<size_t>(q * static_cast<float>(sorted.size() - 1))];
}

}  // namespace

TEST(Calibrate, OnTheSimulatorsExactBoxesTheRangeIsWithinFiveAndTenPercent) {
    // GIVEN (box, true range) pairs from the simulator's ground truth, the exact boxes of the
    // rendered mesh (no detector jitter), every class, face-on or side-on, tilted as they fly
    sim::scenario::RangingDumpOptions o;
    o.path = dir + "/ranging.csv";
    o.count = 6000;
    o.seed = 3;
    o.jitter_px = 0.0f;
    o.sequences = 1;
    std::string error;
    CHECK_TEXT(sim::scenario::dumpRanging(o, &error), error.c_str());
    // WHEN the tool fits the class table to them and the firmware loads the result
    std::string out;
    const int rc = runCommand(std::string("/usr/bin/python3 ") + kScript + " " + o.path + " --out " + dir +
                                  "/fit.params --fit sizes", out);
    LONGS_EQUAL_TEXT(0, rc, out.c_str());
    load(dir + "/fit.params");
    // THEN corrected positioning ranges the unclipped 2-20 m boxes of a second, independent
    // draw within 5 % (median) and 10 % (p95), and so does the default table (the simulated
    // airframe's span and height); a table of square classes is far off
    o.seed = 4;
    o.path = dir + "/check.csv";
    CHECK_TEXT(sim::scenario::dumpRanging(o, &error), error.c_str());
    guidance::Params square;
    for (guidance::ClassSize& c : square.positioning.class_size) c.height_m = c.width_m;
    square.positioning.height_tilt_deg = 0.0f;
    const std::vector<float> fitted = rangeErrors(o.path, params);
    const std::vector<float> defaults = rangeErrors(o.path, guidance::Params{});
    const std::vector<float> squares = rangeErrors(o.path, square);
    CHECK(fitted.size() > 2000);
    if (std::getenv("KESTREL_TEST_REPORT") != nullptr) {
        std::printf("\n  exact boxes 2-20 m (%zu): calibrated median %.1f %% p95 %.1f %%, default table %.1f %% / %.1f %%, "
                    "square classes median %.1f %%\n", fitted.size(), 100.0 * quantile(fitted, 0.5f),
                    100.0 * quantile(fitted, 0.95f), 100.0 * quantile(defaults, 0.5f), 100.0 * quantile(defaults, 0.95f),
                    100.0 * quantile(squares, 0.5f));
    }
    CHECK(quantile(fitted, 0.5f) <= 0.05f);
    CHECK(quantile(fitted, 0.95f) <= 0.10f);
    CHECK(quantile(defaults, 0.5f) <= 0.05f);
    CHECK(quantile(defaults, 0.95f) <= 0.10f);
    CHECK(quantile(squares, 0.5f) > 0.2f);
}
