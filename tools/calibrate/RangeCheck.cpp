// SPDX-License-Identifier: MIT
// kestrel-range-check: ranges labelled (box, true range) pairs through guidance's own
// positioning (both profiles) with the parameters a .params file gives, and prints the error
// by range band. The pairs are the CSV tools/calibrate/calibrate.py reads.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "firmware/params/GuidanceParamTable.hpp"
#include "guidance/CameraModel.hpp"
#include "guidance/TargetPositioning.hpp"
#include "guidance/Tracker.hpp"
#include "hal/params/ParamFile.hpp"
#include "mavlink_gen/services/ParamServer.hpp"
#include "tools/calibrate/RangePairs.hpp"

namespace {

using calibrate::Pair;
using calibrate::boxOf;
using calibrate::positionPair;
using calibrate::readPairs;

const char kUsage[] =
    "usage: kestrel-range-check PAIRS.csv [--params FILE] [--tracks SEQUENCES.csv]\n"
    "  PAIRS.csv      image_w_px,image_h_px,x0_px,y0_px,x1_px,y1_px,class,range_m[,...] with a header\n"
    "  --params FILE  the firmware's parameters (.params), e.g. what tools/calibrate wrote\n"
    "  --tracks FILE  approach sequences (kestrel-sim --dump-ranging's *_tracks.csv): the tracker's\n"
    "                 filtered range against the single-frame one on the same frames\n";

struct Stats {
    std::vector<double> v;
    void add(double x) { v.push_back(x); }
    double pct(double q) {
        if (v.empty()) return NAN;
        std::sort(v.begin(), v.end());
        return v[static_cast<size_t>(std::lround(q / 100.0 * static_cast<double>(v.size() - 1)))];
    }
};

// Relative error of the corrected profile per band; `scale` multiplies the class table (the
// enemy smaller or larger than its class says).
void corrected(const std::vector<Pair>& pairs, guidance::Params prm, float scale, const char* what) {
    for (auto& c : prm.positioning.class_size) c = {c.width_m * scale, c.height_m * scale};
    const float bands[][2] = {{2, 20}, {2, 5}, {5, 10}, {10, 20}, {20, 40}};
    std::printf("corrected, %s:\n", what);
    for (const auto& band : bands) {
        Stats s;
        size_t clipped = 0;
        for (const Pair& p : pairs) {
            if (p.range < band[0] || p.range > band[1]) continue;
            const guidance::CameraMeasurement m = positionPair(p, prm);
            if (!m.range_valid) {
                ++clipped;
                continue;
            }
            s.add(100.0 * std::fabs(m.range_m - p.range) / p.range);
        }
        std::printf("  %4.0f-%-4.0f m  %6zu unclipped (%zu clipped)  range error median %5.1f %%  p95 %5.1f %%\n", band[0],
                    band[1], s.v.size(), clipped, s.pct(50), s.pct(95));
    }
}

// Each approach through the tracker, frame by frame: single-frame and filtered range error on
// the same unclipped frames, by band.
void tracks(const std::vector<Pair>& rows, const guidance::Params& prm) {
    const float bands[][2] = {{2, 20}, {2, 10}, {10, 20}, {20, 40}};
    Stats single[4], filtered[4];
    const guidance::CameraModel cam(prm.camera);
    for (size_t i = 0; i < rows.size();) {
        guidance::Tracker trk(prm.tracker, prm.camera, prm.t_r_s);
        const int seq = rows[i].seq;
        for (; i < rows.size() && rows[i].seq == seq; ++i) {
            const Pair& p = rows[i];
            guidance::VehicleState veh;
            veh.time_us = static_cast<uint64_t>(p.t_s * 1e6f);
            veh.p_ned_m = guidance::Vec3f(p.n_m, p.e_m, p.d_m);
            const guidance::CameraMeasurement m = guidance::positionCorrected(boxOf(p), cam, prm.positioning);
            trk.step(veh, common::Span<const guidance::CameraMeasurement>(&m, m.valid ? 1u : 0u));
            const guidance::TargetState t = trk.primary(veh);
            if (!m.range_valid || !t.valid) continue;
            for (size_t b = 0; b < 4; ++b) {
                if (p.range < bands[b][0] || p.range > bands[b][1]) continue;
                single[b].add(100.0 * std::fabs(m.range_m - p.range) / p.range);
                filtered[b].add(100.0 * std::fabs(t.range_m - p.range) / p.range);
            }
        }
    }
    std::printf("approach sequences through the tracker (frames with a confirmed track, unclipped):\n");
    for (size_t b = 0; b < 4; ++b) {
        std::printf("  %4.0f-%-4.0f m  %6zu frames  single frame median %5.1f %% p95 %5.1f %%   filtered median %5.1f %% p95 "
                    "%5.1f %%\n", bands[b][0], bands[b][1], single[b].v.size(), single[b].pct(50), single[b].pct(95),
                    filtered[b].pct(50), filtered[b].pct(95));
    }
}

void paper(const std::vector<Pair>& pairs, const guidance::Params& prm) {
    const float within[] = {2.5f, 5.0f, 20.0f};
    std::printf("paper (Algorithm 1), absolute error of unclipped boxes:\n");
    for (float r : within) {
        Stats s;
        for (const Pair& p : pairs) {
            if (p.range > r || p.range < 1.0f) continue;
            guidance::CameraParams cp = prm.camera;
            cp.width_px = p.w, cp.height_px = p.h;
            if (guidance::positionCorrected(boxOf(p), guidance::CameraModel(cp), prm.positioning).clipped) continue;
            const guidance::CameraMeasurement m = guidance::positionPaper(boxOf(p), cp, prm.positioning);
            if (m.valid) s.add(std::fabs(m.range_m - p.range));
        }
        std::printf("  1-%-4.1f m  %6zu boxes  error median %5.2f m  p95 %5.2f m\n", r, s.v.size(), s.pct(50), s.pct(95));
    }
}

}  // namespace

int main(int argc, char** argv) {
    std::string csv, params_path, tracks_path;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--params" && i + 1 < argc) params_path = argv[++i];
        else if (a == "--tracks" && i + 1 < argc) tracks_path = argv[++i];
        else if (a == "--help" || a == "-h") return std::fputs(kUsage, stdout), 0;
        else if (csv.empty() && a[0] != '-') csv = a;
        else return std::fprintf(stderr, "kestrel-range-check: unknown option '%s'\n%s", a.c_str(), kUsage), 2;
    }
    if (csv.empty()) return std::fputs(kUsage, stderr), 2;
    guidance::Params prm;
    fw::GuidanceParamTable table;
    mavlink_gen::services::ParamServer server(1, 191, table.bind(prm), fw::GuidanceParamTable::accept, &prm);
    if (server.init() != common::Status::kOk) return std::fputs("kestrel-range-check: bad parameter table\n", stderr), 3;
    if (!params_path.empty()) {
        const hal::params::ParamLoadResult r = hal::params::loadParamFile(params_path, server);
        for (const auto& e : r.errors) std::fprintf(stderr, "kestrel-range-check: %s\n", hal::params::describe(e, params_path).c_str());
        if (!r.opened) return 2;
    }
    std::vector<Pair> pairs;
    std::string error;
    if (!readPairs(csv, pairs, error)) return std::fprintf(stderr, "kestrel-range-check: %s\n", error.c_str()), 2;
    std::printf("%zu pairs from %s, parameters %s\n", pairs.size(), csv.c_str(),
                params_path.empty() ? "default" : params_path.c_str());
    corrected(pairs, prm, 1.0f, "the table holds the enemy's size");
    corrected(pairs, prm, 1.25f, "the enemy 20 % smaller than its class (table x 1.25)");
    corrected(pairs, prm, 0.8f, "the enemy 25 % larger than its class (table x 0.8)");
    paper(pairs, prm);
    if (!tracks_path.empty()) {
        std::vector<Pair> rows;
        if (!readPairs(tracks_path, rows, error)) return std::fprintf(stderr, "kestrel-range-check: %s\n", error.c_str()), 2;
        tracks(rows, prm);
    }
    return 0;
}
