// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <vector>

#include "sim/scenario/Recorder.hpp"

namespace sim::scenario {

// trajectory.png: top view (north up, east right) and side view (altitude over north), the ally
// coloured by who flies it (mission, kestrel's Offboard, hold), the enemy in red, the closest
// approach marked. Drawn with OpenCV so a run needs no plotting stack.
bool writeTrajectoryPlot(const std::string& path, const std::vector<TrajectorySample>& rows, const std::string& title);

}  // namespace sim::scenario
