// SPDX-License-Identifier: MIT
#include "guidance/Frames.hpp"

#include <cmath>

namespace guidance {

Mat3f rotationBodyToNedByHeading(float heading_rad) noexcept {
    const float c = std::cos(heading_rad);
    const float s = std::sin(heading_rad);
    Mat3f r;
    r << c, -s, 0.0f,  //
        s, c, 0.0f,    //
        0.0f, 0.0f, 1.0f;
    return r;
}

Mat3f rotationBodyToNed(float roll_rad, float pitch_rad, float yaw_rad) noexcept {
    const Quatf q = Eigen::AngleAxisf(yaw_rad, Vec3f::UnitZ()) *
                    Eigen::AngleAxisf(pitch_rad, Vec3f::UnitY()) *
                    Eigen::AngleAxisf(roll_rad, Vec3f::UnitX());
    return q.toRotationMatrix();
}

Mat3f rotationCameraToBody(float mount_pitch_rad) noexcept {
    // Untilted: body x = camera z, body y = camera x, body z = camera y.
    Mat3f axes;
    axes << 0.0f, 0.0f, 1.0f,  //
        1.0f, 0.0f, 0.0f,      //
        0.0f, 1.0f, 0.0f;
    // A camera tilted up is the untilted one pitched by +tilt about body y (nose up).
    const Mat3f tilt = Eigen::AngleAxisf(mount_pitch_rad, Vec3f::UnitY()).toRotationMatrix();
    return tilt * axes;
}

float headingOf(const Quatf& q_body_to_ned) noexcept {
    const Vec3f fwd = q_body_to_ned * Vec3f::UnitX();
    return std::atan2(fwd.y(), fwd.x());
}

float azimuthOf(const Vec3f& v_ned) noexcept {
    if (std::fabs(v_ned.x()) < 1e-9f && std::fabs(v_ned.y()) < 1e-9f) return 0.0f;
    return std::atan2(v_ned.y(), v_ned.x());
}

}  // namespace guidance
