// SPDX-License-Identifier: MIT
#pragma once
#include "sim/scenario/Scenario.hpp"
#include "sim/world/World.hpp"

namespace sim::scenario {

// The scripted world a scenario describes: its enemies' trajectories (a collision course is
// solved against the ally's initial velocity along its first mission leg) and its birds.
world::World buildWorld(const Scenario& s);

}  // namespace sim::scenario
