// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <string>

namespace sim::scenario {

struct RangingDumpOptions {
    std::string path;          // the CSV to write
    uint32_t count = 5000;     // rows
    uint32_t seed = 1;
    int width_px = 640;
    int height_px = 480;
    float jitter_px = 1.0f;    // sigma of each box edge: the oracle detector's default
    float min_range_m = 1.5f;
    float max_range_m = 40.0f;
};

// Labelled (box, true range) pairs from the simulator's ground truth for tools/calibrate: each
// row is one enemy of a random size class at a log-uniform range, anywhere in the frame (some
// boxes cross its edge), face-on or side-on within 10 degrees (the aspects of head-on and
// crossing encounters, where the box width is the class span), tilted up to 20 degrees as it
// flies, seen by the Pi Camera V2 model; its box is the truth box (the mesh's extent, clamped to
// the frame) with the oracle's edge jitter. Columns (header row first):
//   image_w_px,image_h_px,x0_px,y0_px,x1_px,y1_px,class,range_m,truth_clipped,aspect_deg
// Returns false with *error set when the file cannot be written.
bool dumpRanging(const RangingDumpOptions& options, std::string* error);

}  // namespace sim::scenario
