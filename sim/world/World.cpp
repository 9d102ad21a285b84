// SPDX-License-Identifier: MIT
#include "sim/world/World.hpp"

#include <cmath>
#include <random>

#include "sim/world/Frames.hpp"

namespace sim::world {

void World::addBirds(uint32_t seed, int count, const Eigen::Vector3f& centre_ned, float radius_m) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int i = 0; i < count; ++i) {
        Bird::Spec spec;
        const float ang = 2.0f * kPi * unit(rng);
        const float r = radius_m * std::sqrt(unit(rng));
        spec.p0_ned = centre_ned + Eigen::Vector3f(r * std::cos(ang), r * std::sin(ang), 0.0f);
        spec.p0_ned.z() = -(5.0f + 55.0f * unit(rng));
        const float heading = 2.0f * kPi * unit(rng);
        const float speed = 4.0f + 8.0f * unit(rng);
        spec.v_mean_ned = Eigen::Vector3f(speed * std::cos(heading), speed * std::sin(heading), 0.0f);
        spec.wingspan_m = 0.4f + 0.8f * unit(rng);
        spec.flap_hz = 3.0f + 4.0f * unit(rng);
        spec.seed = static_cast<uint32_t>(rng());
        birds.emplace_back(spec);
    }
}

}  // namespace sim::world

namespace sim::world {

void activeWorld(const World& world, const std::vector<bool>& active, World& out) {
    out.enemies.clear();
    for (size_t i = 0; i < world.enemies.size(); ++i) {
        if (i < active.size() && active[i]) out.enemies.push_back(world.enemies[i]);
    }
    out.birds = world.birds;
}

}  // namespace sim::world
