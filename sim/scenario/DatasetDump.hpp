// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <random>
#include <string>

#include "sim/world/Frames.hpp"

namespace sim::scenario {

struct DatasetOptions {
    std::string out_dir;
    uint32_t count = 20000;
    uint32_t ground_count = 0;  // close looks at the ground after the count images (hard negatives)
    uint32_t seed = 1;
    int width_px = 640;
    int height_px = 480;
    int jpeg_quality = 92;
    uint32_t frames_per_look = 40;  // a new random sky/ground/light/effects every this many images
};

struct DatasetSummary {
    uint32_t images = 0;
    uint32_t with_enemy = 0;
    uint32_t boxes = 0;  // drones
    uint32_t with_birds = 0;
    uint32_t bird_boxes = 0;
    uint32_t ground_looks = 0;
    uint32_t empty = 0;
    bool ok = false;
    std::string error;
};

// Synthetic training data from the simulator's renderer: DIR/images/NNNNNN.jpg with YOLO
// labels in DIR/labels/NNNNNN.txt (class 0 = drone, 1 = bird), the 64/16/20 train/val/test
// split as DIR/{train,val,test}.txt, and DIR/dataset.yaml. Each of the first count images
// draws a camera pose (altitude 5-60 m, pitch, roll, any heading), zero to two enemies of any
// size class at 1-40 m (log-uniform), any bearing in view and any attitude, birds in some,
// and empty frames; the ground_count after them look down at the ground from 1.5-20 m, a drone
// in a third. Deterministic from the seed.
DatasetSummary dumpDataset(const DatasetOptions& options);

// The dataset's camera pose draw: altitude 5-60 m anywhere over the field, roll within 15 deg,
// pitch within 12 deg, any heading, mount pitch -10..15 deg, the mount offset within +-0.6 m.
world::CameraPose randomCameraPose(std::mt19937& rng);

// The encounter look (kestrel-range-sweep --look encounter): where a collision course first
// shows the drone, which randomCameraPose rarely draws. The camera level (mount pitch 0) on a
// vehicle in cruise 10-40 m up anywhere over the field (roll within 6 deg, pitch -8..2 deg, any
// heading); returns the point range_m from the camera within 25 deg of the heading and 5 deg of
// the camera's height.
Eigen::Vector3f encounterLook(std::mt19937& rng, float range_m, world::CameraPose& pose);

}  // namespace sim::scenario
