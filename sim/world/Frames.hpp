// SPDX-License-Identifier: MIT
#pragma once
// Frame conventions of the simulated world (see sim/world/README.md):
//   world   local NED: x north, y east, z down, metres; the ground is the plane z = 0, so a
//           vehicle flying at 20 m altitude has z = -20.
//   body    FRD: x forward, y right, z down; attitude is q_body_to_ned (v_ned = q * v_body).
//   camera  x right, y down, z forward along the optical axis. Mounted on the body with a pitch
//           angle, positive = optical axis tilted up from the body's x axis.
#include <cmath>

#include <Eigen/Geometry>

namespace sim::world {

constexpr float kGravity_mps2 = 9.80665f;
constexpr float kPi = 3.14159265358979f;

inline float degToRad(float deg) { return deg * kPi / 180.0f; }

// Rotation taking camera-frame vectors to body FRD for a camera pitched up by mount_pitch_rad.
inline Eigen::Matrix3f cameraToBody(float mount_pitch_rad) {
    const float s = std::sin(mount_pitch_rad);
    const float c = std::cos(mount_pitch_rad);
    Eigen::Matrix3f r;
    // columns: camera x (right) = body y; camera y (down) = body z tilted; camera z = optical axis
    r << 0.0f, s, c,
         1.0f, 0.0f, 0.0f,
         0.0f, c, -s;
    return r;
}

// Attitude from yaw, pitch, roll (aerospace ZYX order), body FRD to NED.
inline Eigen::Quaternionf quatFromEuler(float roll_rad, float pitch_rad, float yaw_rad) {
    return Eigen::Quaternionf(Eigen::AngleAxisf(yaw_rad, Eigen::Vector3f::UnitZ()) *
                              Eigen::AngleAxisf(pitch_rad, Eigen::Vector3f::UnitY()) *
                              Eigen::AngleAxisf(roll_rad, Eigen::Vector3f::UnitX()));
}

// Pose of a camera in the world: where it is and how it is turned.
struct CameraPose {
    Eigen::Vector3f p_ned = Eigen::Vector3f::Zero();
    Eigen::Matrix3f r_cam_to_ned = Eigen::Matrix3f::Identity();
    // Angular rate of the camera expressed in the camera frame, rad/s (drives motion blur).
    Eigen::Vector3f w_cam_radps = Eigen::Vector3f::Zero();
};

// The camera pose of a vehicle at p_ned with attitude q_body_to_ned, body rates w_body_radps
// (FRD), carrying a camera pitched up by mount_pitch_rad at the body origin.
inline CameraPose cameraPoseFromVehicle(const Eigen::Vector3f& p_ned,
                                        const Eigen::Quaternionf& q_body_to_ned,
                                        float mount_pitch_rad,
                                        const Eigen::Vector3f& w_body_radps = Eigen::Vector3f::Zero()) {
    const Eigen::Matrix3f cam_to_body = cameraToBody(mount_pitch_rad);
    CameraPose pose;
    pose.p_ned = p_ned;
    pose.r_cam_to_ned = q_body_to_ned.toRotationMatrix() * cam_to_body;
    pose.w_cam_radps = cam_to_body.transpose() * w_body_radps;
    return pose;
}

}  // namespace sim::world
