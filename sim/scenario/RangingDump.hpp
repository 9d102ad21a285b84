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
    // The enemy at any heading to the line of sight, not face-on or side-on: a quad seen
    // diagonally is wider than its span, which a size table cannot know.
    bool any_heading = false;
    float min_range_m = 1.5f;
    float max_range_m = 40.0f;
    // Approach sequences written beside the pairs (tracks_path): 0 = count / 250, at least 20.
    uint32_t sequences = 0;
};

// Labelled (box, true range) pairs from the simulator's ground truth for tools/calibrate: each
// row is one enemy of a random size class at a log-uniform range, anywhere in the frame (some
// boxes cross its edge), face-on or side-on within 10 degrees (the aspects of head-on and
// crossing encounters, where the box width is the class span), tilted up to 20 degrees as it
// flies (any_heading: at any heading), seen by the Pi Camera V2 model; its box is the truth box (the mesh's extent, clamped to
// the frame) with the oracle's edge jitter. Columns (header row first):
//   image_w_px,image_h_px,x0_px,y0_px,x1_px,y1_px,class,range_m,truth_clipped,aspect_deg
// Beside it, PATH with "_tracks" before ".csv": head-on approach sequences for the tracker, each
// an enemy from 40 m ahead flying its own attitude toward an ally on its mission (closing 3-13
// m/s, a few metres off the line), one row per 30 Hz camera frame, the columns above and then
//   seq,t_s,cam_n_m,cam_e_m,cam_d_m   (the camera level, looking north, at that NED position)
// Returns false with *error set when a file cannot be written.
bool dumpRanging(const RangingDumpOptions& options, std::string* error);
std::string tracksPathOf(const std::string& path);

}  // namespace sim::scenario
