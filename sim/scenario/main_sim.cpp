// SPDX-License-Identifier: MIT
// kestrel-sim: flies scenarios in lockstep with the firmware and writes what happened.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>

#include "sim/scenario/DatasetDump.hpp"
#include "sim/scenario/Folders.hpp"
#include "sim/scenario/FrameRecipe.hpp"
#include "sim/scenario/RangingDump.hpp"
#include "sim/scenario/Simulation.hpp"

namespace {

const char kUsage[] =
    "usage: kestrel-sim --scenario FILE --out DIR [options]\n"
    "       kestrel-sim --suite DIR --out DIR [options]\n"
    "       kestrel-sim --dump-dataset N --out DIR [--seed N] [--ground-looks M]\n"
    "                                            synthetic training images + YOLO labels (drone 0, bird 1),\n"
    "                                            then M close looks at the ground (default 0)\n"
    "       kestrel-sim --render-frames LIST --out DIR   renders the frame recipes of LIST (a vision run's\n"
    "                                            false_alarms.txt or missed.txt, or many joined) as images\n"
    "                                            + YOLO labels, cut to the region the detector ran on\n"
    "       kestrel-sim --dump-ranging N --out DIR [--seed N]   DIR/ranging.csv: N (box, true range) pairs for\n"
    "                                                           tools/calibrate\n"
    "  --ranging-jitter PX      --dump-ranging: sigma of each box edge (default 1, the oracle's; 0: exact\n"
    "                           ground-truth boxes)\n"
    "  --ranging-any-heading    --dump-ranging: enemies at any heading to the line of sight (default:\n"
    "                           face-on or side-on within 10 degrees, where the box shows the span)\n"
    "  --seed N                 override the scenario's seed\n"
    "  --detector oracle        detections from ground truth with the scenario's noise (default)\n"
    "  --detector vision        render every camera frame (640x480, 30 Hz) into the firmware's own\n"
    "                           camera and int8 detector; guidance flies on what it detects\n"
    "  --model FILE             vision: the firmware's model from a .kmodel (default: the embedded one)\n"
    "  --camera-ring PATH       vision in real time: the shared frame ring kestrel reads with\n"
    "                           --camera sim:PATH (default /dev/shm/kestrel-camera)\n"
    "  --profile paper|corrected  the guidance profile the firmware runs (default corrected)\n"
    "  --params FILE            the in-process firmware loads this .params file (QGroundControl format,\n"
    "                           e.g. make calibrate's build/calibrate/kestrel.params) as kestrel --params\n"
    "                           does; --suite: every scenario. Real time: give it to kestrel instead\n"
    "  --no-video               skip the annotated video (faster)\n"
    "  --realtime               fly against a kestrel process over UDP in real time: start\n"
    "                           kestrel --mavlink udpin:14540 --detections udpin:14600 first;\n"
    "                           the vehicle also sends to 14550 for QGroundControl\n"
    "  --pty                    real time with the vehicle on a pseudo-terminal: kestrel opens it as\n"
    "                           its serial port (the path is printed; the run starts at its first byte)\n"
    "  --vehicle sim|external   external: a real PX4 (SITL) flies the ally; kestrel-sim listens to its\n"
    "                           telemetry, moves the enemies and renders the camera from its pose,\n"
    "                           feeding kestrel (connected to PX4 itself) KDET1 on 14600 or frames\n"
    "  --external udpin:PORT    where the autopilot's MAVLink telemetry arrives (default udpin:14550)\n"
    "  --video-fps F            video frame rate (default 15)\n"
    "  --verbose                show the firmware's log\n"
    "  --budget                 print the firmware's static pools and their high-water marks\n"
    "  --help\n";

int usage(const char* why, const char* what) {
    std::fprintf(stderr, "kestrel-sim: %s '%s'\n%s", why, what, kUsage);
    return 2;
}

void printRow(const sim::scenario::RunResult& r) {
    const auto& m = r.metrics;
    char sep[16];
    if (m.min_separation_m < 1e8) std::snprintf(sep, sizeof sep, "%8.2f", m.min_separation_m);
    else std::snprintf(sep, sizeof sep, "%8s", "-");
    std::printf("%-28s %-5s %s %-8s %-8s %6.1f %4d %7.2f %6.1f  %s\n", m.scenario.c_str(), r.passed() ? "PASS" : "FAIL",
                sep, m.collided ? "yes" : "no", m.has_net ? (m.captured ? "yes" : "no") : "-",
                m.time_in_offboard_s, m.offboard_entries, m.max_commanded_speed_mps, m.wall_s,
                m.return_to_mission_s >= 0 ? std::to_string(m.return_to_mission_s).substr(0, 5).c_str() : "-");
    for (const auto& v : r.verdicts) {
        if (!v.pass) std::printf("      expectation failed: %s\n", v.what.c_str());
    }
}

void printHeader() {
    std::printf("%-28s %-5s %8s %-8s %-8s %6s %4s %7s %6s  %s\n", "scenario", "", "min_sep", "collided", "captured",
                "offb_s", "entr", "max_v", "wall_s", "return_s");
}


// A whole number from min to 10^7 (image, look and pair counts); false for anything else.
bool parseCount(const char* v, long min, long& out) {
    if (v == nullptr) return false;
    char* end = nullptr;
    out = std::strtol(v, &end, 10);
    return *end == '\0' && out >= min && out <= 10000000;
}

}  // namespace

int main(int argc, char** argv) {
    std::string scenario_file, suite_dir;
    long dataset_count = 0;
    long ground_count = 0;
    std::string frames_list;  // --render-frames
    long ranging_count = 0;
    float ranging_jitter_px = 1.0f;
    bool ranging_any_heading = false;
    sim::scenario::RunOptions opt;
    opt.quiet = true;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&](const char* name) -> const char* {
            if (i + 1 >= argc) return nullptr;
            (void)name;
            return argv[++i];
        };
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (a == "--dump-dataset") {
            const char* v = value(a.c_str());
            if (!parseCount(v, 1, dataset_count)) return usage("bad image count", v ? v : "");
        } else if (a == "--ground-looks") {
            const char* v = value(a.c_str());
            if (!parseCount(v, 0, ground_count)) return usage("bad ground look count", v ? v : "");
        } else if (a == "--render-frames") {
            const char* v = value(a.c_str());
            if (v == nullptr || *v == '\0') return usage("option needs a value:", a.c_str());
            frames_list = v;
        } else if (a == "--dump-ranging") {
            const char* v = value(a.c_str());
            if (!parseCount(v, 1, ranging_count)) return usage("bad pair count", v ? v : "");
        } else if (a == "--ranging-any-heading") {
            ranging_any_heading = true;
        } else if (a == "--ranging-jitter") {
            const char* v = value(a.c_str());
            char* end = nullptr;
            ranging_jitter_px = v == nullptr ? -1.0f : std::strtof(v, &end);
            if (v == nullptr || *end != '\0' || !(ranging_jitter_px >= 0.0f && ranging_jitter_px <= 20.0f))
                return usage("bad edge jitter (0 ... 20 px)", v ? v : "");
        } else if (a == "--scenario" || a == "--suite" || a == "--out" || a == "--seed" || a == "--detector" ||
                   a == "--profile" || a == "--video-fps" || a == "--model" || a == "--camera-ring" ||
                   a == "--vehicle" || a == "--external" || a == "--params") {
            const char* v = value(a.c_str());
            if (v == nullptr) return usage("option needs a value:", a.c_str());
            if (a == "--scenario") scenario_file = v;
            else if (a == "--suite") suite_dir = v;
            else if (a == "--out") opt.out_dir = v;
            else if (a == "--seed") {
                char* end = nullptr;
                const unsigned long s = std::strtoul(v, &end, 10);
                if (*end != '\0' || *v == '-') return usage("bad seed", v);
                opt.seed = static_cast<uint32_t>(s);
                opt.seed_given = true;
            } else if (a == "--detector") {
                if (std::strcmp(v, "oracle") == 0 || std::strcmp(v, "vision") == 0) opt.detector = v;
                else return usage("unknown detector", v);
            } else if (a == "--vehicle") {
                if (std::strcmp(v, "sim") != 0 && std::strcmp(v, "external") != 0) return usage("unknown vehicle", v);
                opt.vehicle_external = std::strcmp(v, "external") == 0;
            } else if (a == "--external") {
                if (std::strncmp(v, "udpin:", 6) != 0 || std::atoi(v + 6) <= 0 || std::atoi(v + 6) > 65535) {
                    return usage("bad telemetry endpoint (udpin:PORT)", v);
                }
                opt.external = v;
            } else if (a == "--model") {
                opt.model_file = v;
            } else if (a == "--params") {
                if (*v == '\0') return usage("option needs a value:", a.c_str());
                opt.params_file = v;
            } else if (a == "--camera-ring") {
                opt.camera_ring = v;
            } else if (a == "--profile") {
                if (std::strcmp(v, "paper") != 0 && std::strcmp(v, "corrected") != 0) return usage("unknown profile", v);
                opt.profile = v;
            } else {
                opt.video_fps = std::atof(v);
                if (!(opt.video_fps > 0.5 && opt.video_fps <= 60)) return usage("bad video fps", v);
            }
        } else if (a == "--budget") {
            opt.print_budget = true;
        } else if (a == "--no-video") {
            opt.video = false;
        } else if (a == "--verbose") {
            opt.quiet = false;
        } else if (a == "--realtime") {
            opt.realtime = true;
        } else if (a == "--pty") {
            opt.realtime = true;
            opt.pty = true;
        } else {
            return usage("unknown option", a.c_str());
        }
    }
    if (opt.out_dir.empty()) return usage("--out DIR is required", "");
    if (!opt.params_file.empty()) {
        // A separate kestrel (real time, external vehicle) loads its own: kestrel --params FILE.
        if (opt.realtime || opt.vehicle_external) {
            return usage("--params is for the in-process firmware; give it to kestrel (kestrel --params FILE):",
                         opt.params_file.c_str());
        }
        if (ranging_count > 0 || dataset_count > 0 || !frames_list.empty()) {
            return usage("--params flies scenarios; not used by", "--dump-* / --render-frames");
        }
        const std::string why = sim::scenario::checkParamFile(opt.params_file);
        if (!why.empty()) {
            std::fprintf(stderr, "kestrel-sim: %s\n%s", why.c_str(), kUsage);
            return 2;
        }
    }
    if (ranging_count > 0) {
        sim::scenario::RangingDumpOptions d;
        d.path = opt.out_dir + "/ranging.csv";
        d.count = static_cast<uint32_t>(ranging_count);
        d.seed = opt.seed_given ? opt.seed : 1;
        d.jitter_px = ranging_jitter_px;
        d.any_heading = ranging_any_heading;
        std::string error;
        if (!sim::scenario::makeFolders(opt.out_dir)) {
            std::fprintf(stderr, "kestrel-sim: cannot create %s\n", opt.out_dir.c_str());
            return 2;
        }
        if (!sim::scenario::dumpRanging(d, &error)) {
            std::fprintf(stderr, "kestrel-sim: %s\n", error.c_str());
            return 2;
        }
        std::printf("ranging: %u pairs in %s\n", d.count, d.path.c_str());
        return 0;
    }
    if (dataset_count > 0) {
        sim::scenario::DatasetOptions d;
        d.out_dir = opt.out_dir;
        d.count = static_cast<uint32_t>(dataset_count);
        d.ground_count = static_cast<uint32_t>(ground_count);
        d.seed = opt.seed_given ? opt.seed : 1;
        const auto sum = sim::scenario::dumpDataset(d);
        if (!sum.ok) {
            std::fprintf(stderr, "kestrel-sim: %s\n", sum.error.c_str());
            return 2;
        }
        std::printf("dataset: %u images in %s (%u with an enemy, %u drone boxes, %u with birds, %u bird boxes, %u with no drone, "
                    "%u ground looks)\n",
                    sum.images, d.out_dir.c_str(), sum.with_enemy, sum.boxes, sum.with_birds, sum.bird_boxes, sum.empty,
                    sum.ground_looks);
        return 0;
    }
    if (!frames_list.empty()) {
        const auto sum = sim::scenario::renderFrames(frames_list, opt.out_dir);
        if (!sum.ok) {
            std::fprintf(stderr, "kestrel-sim: %s\n", sum.error.c_str());
            return 2;
        }
        std::printf("frames: %u images in %s (%u drone boxes, %u bird boxes)\n", sum.images, opt.out_dir.c_str(),
                    sum.drone_boxes, sum.bird_boxes);
        return 0;
    }
    if (scenario_file.empty() == suite_dir.empty()) return usage("give exactly one of --scenario, --suite or --dump-dataset", "");

    std::vector<std::string> files = suite_dir.empty() ? std::vector<std::string>{scenario_file}
                                                       : sim::scenario::listScenarioFiles(suite_dir);
    if (files.empty()) {
        std::fprintf(stderr, "kestrel-sim: no *.yaml scenarios in %s\n", suite_dir.c_str());
        return 2;
    }
    const std::string out_root = opt.out_dir;
    if (!suite_dir.empty() && !sim::scenario::makeFolders(out_root)) {
        std::fprintf(stderr, "kestrel-sim: cannot create %s\n", out_root.c_str());
        return 2;
    }
    int failed = 0, errors = 0;
    std::set<std::string> reported;  // --suite: one file for every scenario, its report once
    printHeader();
    for (const auto& f : files) {
        sim::scenario::Scenario sc;
        std::string error;
        if (!sim::scenario::loadScenario(f, sc, error)) {
            std::fprintf(stderr, "kestrel-sim: %s\n", error.c_str());
            ++errors;
            continue;
        }
        sim::scenario::RunOptions o = opt;
        o.scenario_file = f;
        if (!suite_dir.empty()) o.out_dir = out_root + "/" + sc.name;
        const auto r = sim::scenario::runScenario(sc, o);
        for (const auto& line : r.params_report.lines) {
            if (reported.insert(line).second) std::fprintf(stderr, "kestrel-sim: %s\n", line.c_str());
        }
        printRow(r);
        if (!r.passed()) ++failed;
        if (suite_dir.empty()) {
            for (const auto& out : r.files) std::printf("  wrote %s\n", out.c_str());
        }
    }
    std::printf("scenarios: %zu passed, %d failed%s\n", files.size() - static_cast<size_t>(failed + errors), failed + errors,
                errors ? " (some files did not load)" : "");
    return failed + errors == 0 ? 0 : 1;
}
