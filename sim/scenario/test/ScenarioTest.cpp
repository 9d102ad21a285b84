// SPDX-License-Identifier: MIT
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "firmware/detect/DetectionDatagram.hpp"
#include "sim/scenario/DatasetDump.hpp"
#include "sim/scenario/FirmwareSide.hpp"
#include "sim/scenario/Scenario.hpp"
#include "sim/scenario/Simulation.hpp"
#include "sim/scenario/test/TestFiles.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

using namespace sim::scenario;

namespace {
using test::slurp;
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
    o.ground_count = 5;
    o.seed = 5;
    o.width_px = 320;
    o.height_px = 240;
    o.out_dir = "build/host/test-out/ds_a";
    const auto a = sim::scenario::dumpDataset(o);
    CHECK_TEXT(a.ok, a.error.c_str());
    LONGS_EQUAL(30, a.images);
    LONGS_EQUAL(5, a.ground_looks);
    CHECK(a.with_enemy > 10);
    CHECK(a.empty >= 1);
    CHECK(a.bird_boxes >= 1);
    // Every label line is "class cx cy w h", class 0 (drone) or 1 (bird), with normalised values
    // inside the image; both classes occur.
    uint32_t lines_of[2] = {0, 0};
    for (int i = 0; i < 30; ++i) {
        char path[96];
        std::snprintf(path, sizeof path, "build/host/test-out/ds_a/labels/%06d.txt", i);
        std::ifstream f(path);
        CHECK_TEXT(f.good(), path);
        int cls = -1;
        float cx = 0, cy = 0, w = 0, h = 0;
        while (f >> cls >> cx >> cy >> w >> h) {
            CHECK(cls == 0 || cls == 1);
            ++lines_of[cls == 1 ? 1 : 0];
            CHECK(cx >= 0 && cx <= 1 && cy >= 0 && cy <= 1 && w > 0 && w <= 1 && h > 0 && h <= 1);
        }
    }
    LONGS_EQUAL(a.boxes, lines_of[0]);
    LONGS_EQUAL(a.bird_boxes, lines_of[1]);
    // 64 / 16 / 20 of the 25, the 5 ground looks interleaved on after them (slots 0-4: train)
    auto lines = [](const char* p) {
        std::ifstream f(p);
        int n = 0;
        std::string l;
        while (std::getline(f, l)) ++n;
        return n;
    };
    LONGS_EQUAL(21, lines("build/host/test-out/ds_a/train.txt"));
    LONGS_EQUAL(4, lines("build/host/test-out/ds_a/val.txt"));
    LONGS_EQUAL(5, lines("build/host/test-out/ds_a/test.txt"));
    // The same seed without the ground looks draws the same first images.
    o.out_dir = "build/host/test-out/ds_b";
    o.ground_count = 0;
    const auto b = sim::scenario::dumpDataset(o);
    CHECK(b.ok);
    LONGS_EQUAL(25, b.images);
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

TEST(Suite, OvertakingPassesTheSlowerEnemyOnOneEntryAndHandsBack) {
    // GIVEN the ally at 5 m/s behind a 2 m/s enemy on its track, with the seeds that trailed it
    // (3: 39 s in Offboard, never handed back; 17: handed back after 35 s and engaged again)
    for (const uint32_t seed : {3u, 17u}) {
        Scenario s;
        std::string error;
        CHECK_TEXT(loadScenario("sim/scenarios/overtaking.yaml", s, error), error.c_str());
        RunOptions o;
        o.video = false;
        o.seed_given = true;
        o.seed = seed;
        const RunResult r = runScenario(s, o);
        // THEN it takes one Offboard entry and is back in its mission before the run ends
        LONGS_EQUAL(1, r.metrics.offboard_entries);
        CHECK(r.metrics.return_to_mission_s >= 0.0);
        CHECK(r.metrics.min_separation_m >= 3.0);
    }
}

// kestrel-sim --params: the in-process firmware loads a .params file through the firmware's own
// loader, over the simulator's class size table.
TEST_GROUP(Params) {
    const std::string dir = "build/host/test-out/params";
    void setup() override { std::system(("mkdir -p " + dir).c_str()); }
    // A QGroundControl .params file with the given data rows under its header.
    std::string write(const std::string& name, const std::string& rows) {
        const std::string path = dir + "/" + name;
        std::ofstream(path) << "# Onboard parameters for Vehicle 1\n# Vehicle-Id Component-Id Name Value Type\n" << rows;
        return path;
    }
    RunResult fly(const std::string& out, const std::string& params_file, uint32_t seed = 0) {
        Scenario s;
        std::string error;
        CHECK_TEXT(loadScenario("sim/scenarios/headon_08mps.yaml", s, error), error.c_str());
        RunOptions o;
        o.video = false;
        o.out_dir = dir + "/" + out;
        o.params_file = params_file;
        o.seed_given = seed != 0;  // 0: the scenario's own seed
        o.seed = seed;
        return runScenario(s, o);
    }
    // metrics.json without the lines that name the params file and count its lines
    // (params_file, params_applied, params_refused): what the run measured.
    std::string measured(const std::string& out) {
        std::string j = slurp(dir + "/" + out + "/metrics.json");
        CHECK(j.find("  \"params_file\": ") != std::string::npos);
        for (size_t at; (at = j.find("  \"params_")) != std::string::npos;) j.erase(at, j.find('\n', at) + 1 - at);
        return j;
    }
    // The medium class (every enemy of headon_08mps) as `scale` times the simulator's quad.
    std::string mediumScaled(const std::string& name, double scale) {
        char rows[160];
        std::snprintf(rows, sizeof rows, "1\t191\tCLS1_W_M\t%.6f\t9\n1\t191\tCLS1_H_M\t%.6f\t9\n", 0.35 * scale,
                      0.28 * 0.35 * scale);
        return write(name, rows);
    }
};

TEST(Params, AnEmptyFileFliesExactlyTheSimulatorsTableAndIsRecorded) {
    // GIVEN a file with only the header
    const std::string empty = write("empty.params", "");
    // WHEN the same scenario flies without and with it
    const RunResult a = fly("none", "");
    const RunResult b = fly("empty", empty);
    // THEN every measured byte and every telemetry frame is the same; metrics.json names the file
    CHECK(a.passed() && b.passed());
    CHECK(measured("none") == measured("empty"));
    CHECK(slurp(dir + "/none/telemetry.tlog") == slurp(dir + "/empty/telemetry.tlog"));
    STRCMP_CONTAINS("\"params_file\": null,", slurp(dir + "/none/metrics.json").c_str());
    // AND in process the tracker's reseeds are seen and written
    CHECK(a.metrics.tracks_reseeded >= 0);
    STRCMP_CONTAINS("\"tracks_reseeded\": ", slurp(dir + "/none/metrics.json").c_str());
    STRCMP_CONTAINS(("\"params_file\": \"" + empty + "\",").c_str(), slurp(dir + "/empty/metrics.json").c_str());
    CHECK(a.params_report.lines.empty());
    STRCMP_CONTAINS("0 values from", b.params_report.lines.back().c_str());
}

TEST(Params, ALargerMediumClassMakesTheFirmwarePlaceTheSameBoxFarther) {
    // GIVEN the in-process firmware with the simulator's table and with the medium class 1.5
    // times the simulated quad, each shown the same medium box (20 px wide, mid frame) at 20 Hz
    auto rangeOf = [&](const std::string& params_file) {
        Scenario s;
        std::string error;
        CHECK(loadScenario("sim/scenarios/headon_08mps.yaml", s, error));
        FirmwareOptions fo;
        fo.params_file = params_file;
        std::unique_ptr<FirmwareSide> f = makeInProcessFirmware(s, fo, error);
        CHECK_TEXT(f != nullptr, error.c_str());
        fw::DetectionFrame frame;
        frame.count = 1;
        frame.boxes[0].class_id = 1;
        frame.boxes[0].confidence = 0.9f;
        frame.boxes[0].x_min = 310.0f / 640, frame.boxes[0].x_max = 330.0f / 640;
        frame.boxes[0].y_min = 237.0f / 480, frame.boxes[0].y_max = 242.6f / 480;
        std::vector<uint8_t> out;
        for (uint32_t minor = 0; minor < 100; ++minor) {
            if (minor % 5 == 0) {
                char text[256];
                frame.sequence = minor / 5 + 1;
                f->detections(text, fw::formatDetectionDatagram(frame, 640, 480, text, sizeof text));
            }
            f->runUntil(minor * 10000ull, out);
        }
        CHECK(f->view().target_valid);
        return f->view().target_range_m;
    };
    const double base_m = rangeOf("");
    const double larger_m = rangeOf(mediumScaled("larger.params", 1.5));
    // THEN its range estimate is 1.5 times as far (the pinhole range goes as the size)
    DOUBLES_EQUAL(9.3, base_m, 1.0);
    DOUBLES_EQUAL(1.5, larger_m / base_m, 0.03);
}

TEST(Params, TheMediumClassSizeMovesTheRangeErrorAndTheManoeuvreOfAScenario) {
    // GIVEN headon_08mps (a medium enemy) with the medium class 1.5 times and 1/1.5 times the quad
    const RunResult base = fly("base", "");
    const RunResult larger = fly("larger", mediumScaled("larger.params", 1.5));
    const RunResult smaller = fly("smaller", mediumScaled("smaller.params", 1.0 / 1.5));
    STRCMP_CONTAINS("2 values from", larger.params_report.lines.back().c_str());
    // THEN where the simulator's table ranges it within a few per cent, the firmware's range is
    // off by tens of per cent (each box 1.5 times as far; the filter, which knows the vehicle's
    // own motion, settles between that and the truth: 20-50 % by phase of the encounter)
    CHECK(base.metrics.range_samples > 20 && larger.metrics.range_samples > 20 && smaller.metrics.range_samples > 20);
    CHECK(base.metrics.range_error_median_pct < 10.0);
    CHECK(larger.metrics.range_error_median_pct > 15.0);
    CHECK(larger.metrics.range_error_median_pct > 2.5 * base.metrics.range_error_median_pct);
    CHECK(smaller.metrics.range_error_median_pct > 25.0);
    // AND an enemy thought farther is dodged later and closer, one thought nearer sooner and
    // wider: by metres over seeds 1-3 (one seed alone can differ by less than half a metre)
    double base_m = 0, larger_m = 0, smaller_m = 0;
    for (uint32_t seed = 1; seed <= 3; ++seed) {
        base_m += fly("base-seed", "", seed).metrics.min_separation_m;
        larger_m += fly("larger-seed", mediumScaled("larger.params", 1.5), seed).metrics.min_separation_m;
        smaller_m += fly("smaller-seed", mediumScaled("smaller.params", 1.0 / 1.5), seed).metrics.min_separation_m;
    }
    CHECK(larger_m < base_m - 3.0);
    CHECK(smaller_m > base_m + 3.0);
}

TEST(Params, ABadLineIsReportedByNumberAndItsParameterKeepsTheSimulatorsValue) {
    // GIVEN a file whose line 3 is out of range, line 4 unknown and line 5 good (the value the
    // simulator uses, so a run that took only line 5 measures what the default run measures)
    const std::string path = write("bad.params", "1\t191\tCLS1_W_M\t99\t9\n1\t191\tNO_SUCH_PARAM\t1\t9\n"
                                                 "1\t191\tTRK_GATE_CHI2\t11.34\t9\n");
    // WHEN a scenario flies with it
    const RunResult r = fly("bad", path);
    (void)fly("default", "");
    // THEN both bad lines are reported by number, the good one is applied, and the run flies
    // the simulator's medium class as before
    LONGS_EQUAL(3, r.params_report.lines.size());
    STRCMP_CONTAINS((path + ":3: CLS1_W_M refused").c_str(), r.params_report.lines[0].c_str());
    STRCMP_CONTAINS((path + ":4: unknown parameter 'NO_SUCH_PARAM'").c_str(), r.params_report.lines[1].c_str());
    STRCMP_CONTAINS("1 values from", r.params_report.lines[2].c_str());
    STRCMP_CONTAINS("(2 lines refused)", r.params_report.lines[2].c_str());
    // AND metrics.json counts them, so a study over many runs can refuse a file it did not fly
    STRCMP_CONTAINS("\"params_applied\": 1,\n  \"params_refused\": 2,", slurp(dir + "/bad/metrics.json").c_str());
    STRCMP_CONTAINS("\"params_applied\": 0,\n  \"params_refused\": 0,", slurp(dir + "/default/metrics.json").c_str());
    CHECK(r.passed());
    CHECK(measured("default") == measured("bad"));
}

TEST(Params, AMissingOrUnreadableFileIsRefusedByName) {
    // GIVEN a path that does not exist and a folder
    const std::string missing = dir + "/no_such.params";
    // THEN the check names each file and why
    STRCMP_CONTAINS(("'" + missing + "': No such file or directory").c_str(), checkParamFile(missing).c_str());
    STRCMP_CONTAINS(("'" + dir + "': Is a directory").c_str(), checkParamFile(dir).c_str());
    STRCMP_EQUAL("", checkParamFile(write("ok.params", "")).c_str());
    // AND a run given the missing file does not fly: the firmware does not start, nothing is written
    std::system(("rm -rf " + dir + "/missing").c_str());
    const RunResult r = fly("missing", missing);
    CHECK_FALSE(r.passed());
    LONGS_EQUAL(1, r.verdicts.size());
    STRCMP_CONTAINS(("firmware start: cannot read the parameter file '" + missing + "'").c_str(), r.verdicts[0].what.c_str());
    CHECK(slurp(dir + "/missing/metrics.json").empty());
}

TEST(Params, RealTimeLeavesTheParamsToKestrel) {
    // GIVEN real time, where the firmware is a separate kestrel process
    Scenario s;
    std::string error;
    CHECK(loadScenario("sim/scenarios/headon_08mps.yaml", s, error));
    RunOptions o;
    o.realtime = true;
    o.params_file = write("rt.params", "");
    // THEN the run refuses to start rather than fly without the file
    const RunResult r = runScenario(s, o);
    CHECK_FALSE(r.passed());
    STRCMP_CONTAINS("give kestrel --params", r.verdicts.at(0).what.c_str());
}
