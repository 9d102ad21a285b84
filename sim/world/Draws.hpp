// SPDX-License-Identifier: MIT
#pragma once
// Uniform random draws in a written-down order, for the generators of data (the dataset dump,
// the ranging dump, the range sweep, the randomised sky and ground of a rendered look).
//
// C++ leaves the order in which a call's arguments are evaluated to the compiler, so
// `quatFromEuler(uni(..), uni(..), uni(..))` takes its three draws in one order under GCC and
// in another under Clang, and one seed would make two datasets. These helpers take one draw per
// statement, the last argument first: the order GCC on x86-64 took when the committed model's
// dataset was made, so that dataset is unchanged (checked byte for byte against it).
#include <random>

#include <Eigen/Geometry>

#include "sim/world/Frames.hpp"

namespace sim::world {

class Draws {
public:
    explicit Draws(std::mt19937& rng) : m_rng(rng) {}

    float unit() { return m_u01(m_rng); }
    float uniform(float lo, float hi) { return lo + (hi - lo) * unit(); }

    // An attitude with roll, pitch and yaw each uniform in its range (degrees); yaw drawn first.
    Eigen::Quaternionf attitudeDeg(float roll_lo, float roll_hi, float pitch_lo, float pitch_hi, float yaw_lo,
                                   float yaw_hi) {
        const float yaw = uniform(yaw_lo, yaw_hi);
        const float pitch = uniform(pitch_lo, pitch_hi);
        const float roll = uniform(roll_lo, roll_hi);
        constexpr float kRadPerDeg = kPi / 180.0f;  // times, not degToRad's divide: the same bits
        return quatFromEuler(roll * kRadPerDeg, pitch * kRadPerDeg, yaw * kRadPerDeg);
    }

    // Each component uniform between its own bounds; z drawn first.
    Eigen::Vector3f within(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
        const float z = uniform(lo.z(), hi.z());
        const float y = uniform(lo.y(), hi.y());
        const float x = uniform(lo.x(), hi.x());
        return Eigen::Vector3f(x, y, z);
    }

    // Each component uniform in [-half, half] of its own half-width; z drawn first.
    Eigen::Vector3f centred(const Eigen::Vector3f& half) { return within(-half, half); }

private:
    std::mt19937& m_rng;
    std::uniform_real_distribution<float> m_u01{0.0f, 1.0f};
};

}  // namespace sim::world
