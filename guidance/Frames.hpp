// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Dense>

namespace guidance {

using Vec2f = Eigen::Vector2f;
using Vec3f = Eigen::Vector3f;
using Mat3f = Eigen::Matrix3f;
using Quatf = Eigen::Quaternionf;

constexpr float kPi = 3.14159265358979f;
constexpr float degToRad(float deg) noexcept { return deg * (kPi / 180.0f); }
constexpr float radToDeg(float rad) noexcept { return rad * (180.0f / kPi); }

// Frames used in guidance/:
//   camera (optical): x right, y down, z along the optical axis (out of the lens)
//   body (FRD):       x forward, y right, z down (PX4's body frame)
//   local NED:        north, east, down from PX4's local origin

// Heading-only body -> NED rotation: n = cos(psi) f - sin(psi) r, e = sin(psi) f + cos(psi) r,
// d = d. This is how PX4 reads MAV_FRAME_BODY_NED velocities (heading only, no tilt).
Mat3f rotationBodyToNedByHeading(float heading_rad) noexcept;

// Full attitude (ZYX Euler, PX4 convention) body -> NED.
Mat3f rotationBodyToNed(float roll_rad, float pitch_rad, float yaw_rad) noexcept;

// Camera (optical) -> body FRD for a forward camera tilted up by mount_pitch_rad.
Mat3f rotationCameraToBody(float mount_pitch_rad) noexcept;

// Heading (yaw) of a body -> NED rotation, in (-pi, pi].
float headingOf(const Quatf& q_body_to_ned) noexcept;

// Azimuth of a NED vector's horizontal part, in (-pi, pi]; 0 for a vertical vector.
float azimuthOf(const Vec3f& v_ned) noexcept;

}  // namespace guidance
