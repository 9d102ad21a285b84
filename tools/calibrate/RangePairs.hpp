// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <vector>

#include "guidance/Params.hpp"
#include "guidance/TargetPositioning.hpp"

namespace calibrate {

// One labelled (box, true range) pair of the CSV tools/calibrate/calibrate.py reads, as
// kestrel-sim --dump-ranging writes it.
struct Pair {
    float w, h, x0, y0, x1, y1, range;
    int cls;
    int seq = -1;  // approach sequences only: which one, its time and the camera's NED position
    float t_s = 0, n_m = 0, e_m = 0, d_m = 0;
};

// The pairs of a CSV with a header (columns by name; the sequence columns are optional).
// False with `error` naming the file and line.
bool readPairs(const std::string& path, std::vector<Pair>& out, std::string& error);

guidance::BoxDetection boxOf(const Pair& p);

// Corrected positioning of a pair, with the camera's intrinsics scaled to the pair's image.
guidance::CameraMeasurement positionPair(const Pair& p, const guidance::Params& prm);

}  // namespace calibrate
