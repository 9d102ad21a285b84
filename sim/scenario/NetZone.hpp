// SPDX-License-Identifier: MIT
#pragma once
#include <cmath>

#include <Eigen/Core>

namespace sim::scenario {

// How a run judges a capture, in process or against an external autopilot alike: the enemy
// inside the net zone (up to 1.5 m ahead, 2 m wide, 1 m tall, in the ally's body frame) for
// kCaptureHoldS without a break.
constexpr double kCaptureHoldS = 0.2;

inline bool inNetZone(const Eigen::Vector3d& rel_body) {
    return rel_body.x() >= 0.0 && rel_body.x() <= 1.5 && std::abs(rel_body.y()) <= 1.0 &&
           std::abs(rel_body.z()) <= 0.5;
}

}  // namespace sim::scenario
