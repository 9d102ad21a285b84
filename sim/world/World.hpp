// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "sim/world/Bird.hpp"
#include "sim/world/EnemyUav.hpp"

namespace sim::world {

// Everything that flies besides the ally: enemy quadcopters and birds over flat ground (z = 0).
struct World {
    std::vector<EnemyUav> enemies;
    std::vector<Bird> birds;

    // Adds count birds wandering within radius_m of centre_ned (altitudes 5..60 m), each with
    // its own seed drawn from seed, so the flock is the same for the same seed.
    void addBirds(uint32_t seed, int count, const Eigen::Vector3f& centre_ned, float radius_m);
};

// The world as the camera sees it now: the enemies whose flag in `active` is set (not yet
// arrived, gone or caught ones are left out), every bird. `out` is reused between frames.
void activeWorld(const World& world, const std::vector<bool>& active, World& out);

}  // namespace sim::world
