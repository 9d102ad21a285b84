// SPDX-License-Identifier: MIT
#include "sim/vehicle/Multirotor.hpp"

#include <algorithm>
#include <cmath>

namespace sim {
namespace {
constexpr double kGravity = 9.80665;
}

double wrapPi(double a) {
    while (a > M_PI) a -= 2.0 * M_PI;
    while (a < -M_PI) a += 2.0 * M_PI;
    return a;
}

Multirotor::Multirotor(const MultirotorParams& params, uint32_t seed) : m_params(params), m_rng(seed) {}

void Multirotor::reset(const Eigen::Vector3d& p_ned_m, double yaw_rad) {
    m_p_ned_m = p_ned_m;
    m_v_ned_mps.setZero();
    m_a_ned_mps2.setZero();
    m_gust_ned_mps.setZero();
    m_yaw_rad = wrapPi(yaw_rad);
    m_on_ground = p_ned_m.z() >= 0.0;
    m_prev_q = attitude();
}

Eigen::Vector3d Multirotor::saturate(const Eigen::Vector3d& v) const {
    Eigen::Vector3d out = v;
    const double horiz = std::hypot(out.x(), out.y());
    if (horiz > m_params.max_speed_mps) {
        out.x() *= m_params.max_speed_mps / horiz;
        out.y() *= m_params.max_speed_mps / horiz;
    }
    out.z() = std::clamp(out.z(), -m_params.max_climb_mps, m_params.max_descent_mps);
    return out;
}

void Multirotor::step(double dt, const Eigen::Vector3d& v_cmd_raw, double yaw_cmd) {
    const Eigen::Vector3d v_cmd = saturate(v_cmd_raw);

    // Gusts: an Ornstein-Uhlenbeck velocity, exact discretisation, so the statistics do not
    // depend on the step size.
    if (m_params.gust_sigma_mps > 0.0) {
        const double phi = std::exp(-dt / m_params.gust_tau_s);
        const double k = m_params.gust_sigma_mps * std::sqrt(1.0 - phi * phi);
        for (int i = 0; i < 3; ++i) m_gust_ned_mps[i] = phi * m_gust_ned_mps[i] + k * m_gauss(m_rng);
    }

    // The velocity loop asks for a = (v_cmd - v) / tau; the airframe delivers it within the
    // acceleration and tilt limits. Steady wind is trimmed out by PX4's velocity integrator, so
    // only the gusts push the vehicle off its commanded velocity.
    Eigen::Vector3d a = (v_cmd - m_v_ned_mps) / m_params.response_tau_s;
    const double horiz_limit = std::min(m_params.max_accel_mps2, kGravity * std::tan(m_params.max_tilt_rad));
    const double ah = std::hypot(a.x(), a.y());
    if (ah > horiz_limit) {
        a.x() *= horiz_limit / ah;
        a.y() *= horiz_limit / ah;
    }
    a.z() = std::clamp(a.z(), -m_params.max_accel_mps2, m_params.max_accel_mps2);
    constexpr double kGustCoupling_per_s = 0.5;
    const Eigen::Vector3d disturbance = kGustCoupling_per_s * m_gust_ned_mps;

    if (m_on_ground && v_cmd.z() >= 0.0) {
        // Sitting on the ground: nothing moves until something commands a climb.
        m_v_ned_mps.setZero();
        m_a_ned_mps2.setZero();
    } else {
        m_on_ground = false;
        m_a_ned_mps2 = a + disturbance;
        m_v_ned_mps += m_a_ned_mps2 * dt;
        m_p_ned_m += m_v_ned_mps * dt;
        if (m_p_ned_m.z() >= 0.0) {  // touched down
            m_p_ned_m.z() = 0.0;
            m_v_ned_mps.setZero();
            m_on_ground = true;
        }
    }

    const double yaw_err = wrapPi(yaw_cmd - m_yaw_rad);
    const double max_step = m_params.max_yaw_rate_rps * dt;
    m_yaw_rad = wrapPi(m_yaw_rad + std::clamp(yaw_err, -max_step, max_step));

    const Eigen::Quaterniond q = attitude();
    const Eigen::Quaterniond dq = m_prev_q.conjugate() * q;
    const Eigen::AngleAxisd aa(dq);
    m_rate_body_rps = aa.axis() * (aa.angle() / dt);
    m_prev_q = q;
}

Eigen::Quaterniond Multirotor::attitude() const {
    // Specific thrust is a - g with g = (0, 0, +9.8) in NED; the body z axis (down) points
    // against it, and the heading completes the frame.
    const Eigen::Vector3d thrust_dir =
        Eigen::Vector3d(m_a_ned_mps2.x(), m_a_ned_mps2.y(), m_a_ned_mps2.z() - kGravity).normalized();
    const Eigen::Vector3d z_body = -thrust_dir;
    const Eigen::Vector3d heading(std::cos(m_yaw_rad), std::sin(m_yaw_rad), 0.0);
    const Eigen::Vector3d y_body = z_body.cross(heading).normalized();
    const Eigen::Vector3d x_body = y_body.cross(z_body);
    Eigen::Matrix3d r;
    r.col(0) = x_body;
    r.col(1) = y_body;
    r.col(2) = z_body;
    return Eigen::Quaterniond(r).normalized();
}

Eigen::Vector3d Multirotor::eulerZyx() const {
    const Eigen::Matrix3d r = attitude().toRotationMatrix();
    return Eigen::Vector3d(std::atan2(r(2, 1), r(2, 2)), -std::asin(std::clamp(r(2, 0), -1.0, 1.0)),
                           std::atan2(r(1, 0), r(0, 0)));
}

}  // namespace sim
