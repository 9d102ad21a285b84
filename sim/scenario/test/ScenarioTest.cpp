// SPDX-License-Identifier: MIT
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "sim/scenario/DatasetDump.hpp"
#include "sim/scenario/Scenario.hpp"
#include "sim/scenario/Simulation.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

using namespace sim::scenario;

namespace {
std::string slurp(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}
}  // namespace

TEST_GROUP(ScenarioLoader){};

TEST(ScenarioLoader, EveryShippedScenarioLoads) {
    const auto files = listScenarioFiles("sim/scenarios");
    CHECK(files.size() >= 12);
    for (const auto& f : files) {
        Scenario s;
        std::string error;
        CHECK_TEXT(loadScenario(f, s, error), error.c_str());
    }
}

TEST(ScenarioLoader, UnknownKeyNamesFileLineAndKey) {
    Scenario s;
    std::string error;
    CHECK_FALSE(loadScenario("sim/scenario/test/bad/unknown_key.yaml", s, error));
    STRCMP_CONTAINS("unknown_key.yaml:6:", error.c_str());
    STRCMP_CONTAINS("ally.cruise_sped_mps", error.c_str());
    STRCMP_CONTAINS("unknown key", error.c_str());
}

TEST(ScenarioLoader, OutOfRangeValueIsNamed) {
    Scenario s;
    std::string error;
    CHECK_FALSE(loadScenario("sim/scenario/test/bad/out_of_range.yaml", s, error));
    STRCMP_CONTAINS("out_of_range.yaml:8:", error.c_str());
    STRCMP_CONTAINS("enemies[0].trajectory.closing_speed_mps", error.c_str());
    STRCMP_CONTAINS("out of range", error.c_str());
}

TEST(ScenarioLoader, BadEnumValueIsNamed) {
    Scenario s;
    std::string error;
    CHECK_FALSE(loadScenario("sim/scenario/test/bad/bad_kind.yaml", s, error));
    STRCMP_CONTAINS("enemies[0].size", error.c_str());
}

TEST(ScenarioLoader, MissingFileIsAClearError) {
    Scenario s;
    std::string error;
    CHECK_FALSE(loadScenario("sim/scenario/test/bad/nope.yaml", s, error));
    STRCMP_CONTAINS("cannot read", error.c_str());
}

TEST_GROUP(Lockstep){};

TEST(Lockstep, SameSeedGivesByteIdenticalMetricsAndTlog) {
    Scenario s;
    std::string error;
    CHECK_TEXT(loadScenario("sim/scenarios/headon_08mps.yaml", s, error), error.c_str());
    RunOptions o;
    o.video = false;
    o.out_dir = "build/host/test-out/lockstep_a";
    std::system("mkdir -p build/host/test-out");
    runScenario(s, o);
    o.out_dir = "build/host/test-out/lockstep_b";
    runScenario(s, o);
    const std::string ma = slurp("build/host/test-out/lockstep_a/metrics.json");
    const std::string ta = slurp("build/host/test-out/lockstep_a/telemetry.tlog");
    CHECK(ma.size() > 500);
    CHECK(ta.size() > 10000);
    CHECK(ma == slurp("build/host/test-out/lockstep_b/metrics.json"));
    CHECK(ta == slurp("build/host/test-out/lockstep_b/telemetry.tlog"));
    // A different seed changes the run (the oracle's noise and the gusts)
    o.out_dir = "build/host/test-out/lockstep_c";
    o.seed_given = true;
    o.seed = 999;
    runScenario(s, o);
    CHECK(ta != slurp("build/host/test-out/lockstep_c/telemetry.tlog"));
}

TEST(Lockstep, TlogIsTimestampedFramesAndTheFirmwareReallyFlew) {
    Scenario s;
    std::string error;
    CHECK(loadScenario("sim/scenarios/headon_04mps.yaml", s, error));
    RunOptions o;
    o.video = false;
    o.out_dir = "build/host/test-out/tlog";
    std::system("mkdir -p build/host/test-out");
    const RunResult r = runScenario(s, o);
    const std::string t = slurp("build/host/test-out/tlog/telemetry.tlog");
    // First record: 8-byte big-endian timestamp, then a MAVLink v2 frame
    CHECK(t.size() > 20);
    LONGS_EQUAL(0xFD, static_cast<unsigned char>(t[8]));
    // Second record follows the first frame: header length + payload + crc
    const size_t first_len = 12 + static_cast<unsigned char>(t[9]);
    LONGS_EQUAL(0xFD, static_cast<unsigned char>(t[8 + first_len + 8]));
    // The firmware took over once, streamed at 20 Hz, and handed back to the mission
    CHECK(r.metrics.offboard_entries >= 1);
    DOUBLES_EQUAL(20.0, r.metrics.setpoint_rate_hz, 1.5);
    CHECK(r.metrics.return_to_mission_s > 0);
    CHECK(r.metrics.max_commanded_speed_mps <= 5.0 + 1e-3);
}

TEST_GROUP(DatasetDump){};

TEST(DatasetDump, ImagesLabelsAndSplitsAreWrittenAndRepeatable) {
    std::system("rm -rf build/host/test-out/ds_a build/host/test-out/ds_b && mkdir -p build/host/test-out");
    sim::scenario::DatasetOptions o;
    o.count = 25;
    o.seed = 5;
    o.width_px = 320;
    o.height_px = 240;
    o.out_dir = "build/host/test-out/ds_a";
    const auto a = sim::scenario::dumpDataset(o);
    CHECK_TEXT(a.ok, a.error.c_str());
    LONGS_EQUAL(25, a.images);
    CHECK(a.with_enemy > 10);
    CHECK(a.empty >= 1);
    // Every label line is "0 cx cy w h" with normalised values inside the image.
    for (int i = 0; i < 25; ++i) {
        char path[96];
        std::snprintf(path, sizeof path, "build/host/test-out/ds_a/labels/%06d.txt", i);
        std::ifstream f(path);
        CHECK_TEXT(f.good(), path);
        int cls = -1;
        float cx = 0, cy = 0, w = 0, h = 0;
        while (f >> cls >> cx >> cy >> w >> h) {
            LONGS_EQUAL(0, cls);
            CHECK(cx >= 0 && cx <= 1 && cy >= 0 && cy <= 1 && w > 0 && w <= 1 && h > 0 && h <= 1);
        }
    }
    // 64 / 16 / 20
    auto lines = [](const char* p) {
        std::ifstream f(p);
        int n = 0;
        std::string l;
        while (std::getline(f, l)) ++n;
        return n;
    };
    LONGS_EQUAL(16, lines("build/host/test-out/ds_a/train.txt"));
    LONGS_EQUAL(4, lines("build/host/test-out/ds_a/val.txt"));
    LONGS_EQUAL(5, lines("build/host/test-out/ds_a/test.txt"));
    o.out_dir = "build/host/test-out/ds_b";
    CHECK(sim::scenario::dumpDataset(o).ok);
    CHECK(slurp("build/host/test-out/ds_a/images/000007.jpg") == slurp("build/host/test-out/ds_b/images/000007.jpg"));
    CHECK(slurp("build/host/test-out/ds_a/labels/000007.txt") == slurp("build/host/test-out/ds_b/labels/000007.txt"));
}

TEST_GROUP(Suite){};

TEST(Suite, EveryScenarioMeetsItsExpectationsWithTheOracle) {
    // The scenario suite (sim/scenarios) with the corrected profile and the oracle detector:
    // every expectation a scenario states must hold.
    for (const auto& f : listScenarioFiles("sim/scenarios")) {
        Scenario s;
        std::string error;
        CHECK_TEXT(loadScenario(f, s, error), error.c_str());
        RunOptions o;
        o.video = false;
        const RunResult r = runScenario(s, o);
        for (const auto& v : r.verdicts) CHECK_TEXT(v.pass, (s.name + ": " + v.what).c_str());
    }
}
