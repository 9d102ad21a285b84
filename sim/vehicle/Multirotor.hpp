// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <random>

namespace sim {

struct MultirotorParams {
    double max_speed_mps = 12.0;      // horizontal and total speed limit
    double max_climb_mps = 3.0;       // MPC_Z_VEL_MAX_UP-like
    double max_descent_mps = 1.5;
    double max_accel_mps2 = 5.0;      // horizontal acceleration limit
    double max_tilt_rad = 0.61;       // 35 degrees
    double response_tau_s = 0.3;      // first-order velocity response
    double max_yaw_rate_rps = 1.57;   // 90 deg/s
    double gust_sigma_mps = 0.0;      // gust strength (standard deviation of the gust velocity)
    double gust_tau_s = 2.0;          // gust correlation time
};

// Rigid-body point model of a multirotor under its own velocity controller: the commanded
// ground velocity is tracked with a first-order response, bounded by acceleration, tilt and
// speed limits; attitude follows from the acceleration the thrust must produce. Gusts (an
// Ornstein-Uhlenbeck velocity) push the airframe and the velocity loop fights them.
class Multirotor {
public:
    explicit Multirotor(const MultirotorParams& params = {}, uint32_t seed = 1);

    void reset(const Eigen::Vector3d& p_ned_m, double yaw_rad);
    // Integrates one fixed step towards the commanded velocity and heading.
    void step(double dt_s, const Eigen::Vector3d& v_cmd_ned_mps, double yaw_cmd_rad);

    const Eigen::Vector3d& positionNed() const { return m_p_ned_m; }
    const Eigen::Vector3d& velocityNed() const { return m_v_ned_mps; }
    const Eigen::Vector3d& accelNed() const { return m_a_ned_mps2; }
    // The heading the controller steers: the azimuth the body x axis is tilted from. It is not
    // the Euler yaw of attitude(): tilted in pitch and roll together, the two differ by about
    // pitch x roll (4 deg at 15 deg each).
    double yaw() const { return m_yaw_rad; }
    Eigen::Quaterniond attitude() const;  // q_body_to_ned (FRD body)
    // attitude() as aerospace ZYX Euler angles (roll, pitch, yaw), as PX4 reports it in ATTITUDE.
    Eigen::Vector3d eulerZyx() const;
    Eigen::Vector3d angularRateBody() const { return m_rate_body_rps; }
    bool onGround() const { return m_on_ground; }
    const MultirotorParams& params() const { return m_params; }

    // Saturates a velocity command the way the vehicle can fly it.
    Eigen::Vector3d saturate(const Eigen::Vector3d& v_ned_mps) const;

private:
    MultirotorParams m_params;
    std::mt19937 m_rng;
    std::normal_distribution<double> m_gauss{0.0, 1.0};
    Eigen::Vector3d m_p_ned_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_v_ned_mps = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_a_ned_mps2 = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_gust_ned_mps = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_rate_body_rps = Eigen::Vector3d::Zero();
    Eigen::Quaterniond m_prev_q = Eigen::Quaterniond::Identity();
    double m_yaw_rad = 0.0;
    bool m_on_ground = true;
};

double wrapPi(double a);

}  // namespace sim
