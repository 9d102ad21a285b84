// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "sim/scenario/Metrics.hpp"
#include "sim/scenario/ParamsReport.hpp"
#include "sim/scenario/Scenario.hpp"

namespace sim::scenario {

struct RunOptions {
    std::string out_dir;          // empty: write nothing
    std::string scenario_file;    // the file the scenario came from: vision runs name it in their frame recipes
    bool seed_given = false;      // --seed overrides the scenario's seed
    uint32_t seed = 1;
    std::string profile = "corrected";  // paper | corrected
    std::string detector = "oracle";    // oracle | vision (rendered frames into the firmware's own detector)
    std::string model_file;             // vision: a .kmodel for the firmware (empty: its embedded model)
    std::string camera_ring;            // vision in real time: the shared ring file (empty: the default)
    std::string params_file;            // --params: a .params file the in-process firmware loads (empty: none)
    bool video = true;
    double video_fps = 15.0;
    int video_width_px = 640;
    int video_height_px = 480;
    bool realtime = false;        // a kestrel process over UDP, paced by the wall clock
    bool pty = false;             // ... with the vehicle on a pseudo-terminal instead of UDP
    bool vehicle_external = false;       // a real PX4 (SITL) flies the ally: listen to its telemetry
    std::string external = "udpin:14550";  // where its MAVLink telemetry arrives
    bool print_budget = false;    // print the firmware's static pools after the run
    bool quiet = true;            // no firmware log on stderr (kestrel-sim --verbose shows it)
};

struct RunResult {
    Metrics metrics;
    std::vector<Verdict> verdicts;
    bool passed() const {
        for (const Verdict& v : verdicts) if (!v.pass) return false;
        return true;
    }
    std::vector<std::string> files;  // what was written
    ParamsReport params_report;  // what loading params_file said
};

// Flies one scenario in lockstep: the firmware's App on a stepped clock, the PX4-like vehicle,
// the scripted world and the detector advance together in 10 ms frames, and every byte between
// App and vehicle goes through the MAVLink codec. Same scenario, seed and options: same bytes.
RunResult runScenario(const Scenario& scenario, const RunOptions& options);

// Empty when `path` can be opened and read as a .params file; else the reason, naming the file
// (kestrel-sim refuses such a --params before flying anything).
std::string checkParamFile(const std::string& path);

// The expectations of the scenario against what the run measured.
std::vector<Verdict> checkExpectations(const Scenario& s, const Metrics& m);

}  // namespace sim::scenario
