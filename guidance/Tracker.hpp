// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "common/Span.hpp"
#include "guidance/CameraModel.hpp"
#include "guidance/Frames.hpp"
#include "guidance/Params.hpp"
#include "guidance/TargetPositioning.hpp"

namespace guidance {

using Vec6f = Eigen::Matrix<float, 6, 1>;
using Mat6f = Eigen::Matrix<float, 6, 6>;

// What the tracker needs of the vehicle at the time of a frame (from PX4 telemetry).
struct VehicleState {
    uint64_t time_us = 0;
    Vec3f p_ned_m = Vec3f::Zero();
    Vec3f v_ned_mps = Vec3f::Zero();
    Quatf q_body_to_ned = Quatf::Identity();
};

enum class TrackStatus : uint8_t { kFree = 0, kTentative, kConfirmed };

// One target: constant-velocity Kalman filter on its absolute NED position and velocity.
struct Track {
    TrackStatus status = TrackStatus::kFree;
    uint16_t id = 0;
    Vec6f x = Vec6f::Zero();  // p_ned_m (0..2), v_ned_mps (3..5)
    Mat6f p = Mat6f::Identity();
    uint64_t time_us = 0;         // time x refers to
    uint64_t last_update_us = 0;  // last measurement that updated it
    uint64_t seeded_us = 0;       // when its velocity was last unknown: birth or reseed
    uint16_t history = 0;         // hit bits of the last scans, newest in bit 0
    uint8_t scans = 0;            // scans seen since birth (saturating)
    bool updated_last_scan = false;
    uint8_t range_disagreements = 0;  // boxes in a row ranged a factor off the track ...
    bool range_off_far = false;       // ... and to which side
    CameraMeasurement last_meas;      // for the image-plane parts of the laws
};

// Relative state of a track seen from the vehicle, and its closest approach.
struct TargetState {
    bool valid = false;
    uint16_t id = 0;
    bool fresh = false;                   // updated by the latest scan
    uint64_t time_us = 0;                 // the time the state is predicted to
    Vec3f r_ned_m = Vec3f::Zero();        // target - vehicle
    Vec3f v_rel_ned_mps = Vec3f::Zero();  // target - vehicle
    Vec3f v_target_ned_mps = Vec3f::Zero();
    float range_m = 0.0f;
    float tca_s = 0.0f;   // time to closest approach, 0 when opening
    float miss_m = 0.0f;  // predicted miss distance
    // 1-sigma of the closing speed (velocity along the LOS): at 30 m a stadiametric range is
    // 30 % noise and the range rate the least certain state of the filter.
    float closing_sigma_mps = 0.0f;
    CameraMeasurement last_meas;
};

// Closest approach of a relative position and velocity: t* = -r.v / |v|^2 (not before now).
void closestApproach(const Vec3f& r_m, const Vec3f& v_mps, float& tca_s, float& miss_m) noexcept;

// Fixed-capacity multi-target tracker: Mahalanobis gating, nearest-neighbour association,
// M-of-N confirmation, coasting up to t_R, then deletion.
class Tracker {
public:
    Tracker(const TrackerParams& p, const CameraParams& cam, float t_r_s) noexcept;

    void reset() noexcept;
    // One detection scan (a processed frame, with or without detections) at veh.time_us, of
    // `view` (a window: tracks predicted outside it sit the scan out).
    void step(const VehicleState& veh, common::Span<const CameraMeasurement> meas,
              const ViewWindow& view = ViewWindow{}) noexcept;
    // Where a track is predicted in the image at veh's time, frame fractions; false when behind
    // the camera.
    bool imagePosition(const Track& t, const VehicleState& veh, float& u, float& v) const noexcept;

    // Nearest confirmed track the detector still sees (a coasting one only when none is),
    // predicted to the vehicle's time; invalid when none.
    TargetState primary(const VehicleState& veh) const noexcept;
    TargetState stateOf(const Track& t, const VehicleState& veh) const noexcept;

    const Track& track(size_t i) const noexcept { return m_tracks[i]; }
    size_t confirmedCount() const noexcept;
    uint32_t gatedOut() const noexcept { return m_gatedOut; }
    uint32_t rejectedFull() const noexcept { return m_rejectedFull; }
    uint32_t deleted() const noexcept { return m_deleted; }
    // Tracks born again at a range their boxes agreed on, away from the one they held.
    uint32_t reseeded() const noexcept { return m_reseeded; }

    // Camera frame -> NED rotation at veh's attitude, through the mount.
    Mat3f cameraToNed(const VehicleState& veh) const noexcept {
        return veh.q_body_to_ned.toRotationMatrix() * m_rCamToBody;
    }
    // Where the camera is at veh's pose: the vehicle's position plus the mount's lever arm.
    Vec3f cameraPositionNed(const VehicleState& veh) const noexcept {
        return veh.p_ned_m + veh.q_body_to_ned.toRotationMatrix() * m_camOffsetBody;
    }
    // Camera measurement -> NED position and covariance through attitude, mount and offset.
    void measurementToNed(const CameraMeasurement& m, const VehicleState& veh, Vec3f& z_ned,
                          Mat3f& r_ned) const noexcept;

private:
    // What a box says of its track's range.
    enum class RangeSide : uint8_t { kOffBearing, kAgrees, kFar, kNear };

    void predict(Track& t, uint64_t time_us) const noexcept;
    // What keeps a young track's boxes from reading it as opening (Tracker.cpp, kYoungUs).
    struct OpeningHold {
        bool active = false;
        Vec3f ray_u = Vec3f::Zero();          // camera -> track, NED
        Vec3f v_own_ned_mps = Vec3f::Zero();  // the vehicle's velocity at the box
    };
    void update(Track& t, const Vec3f& z, const Mat3f& r, const OpeningHold& hold) const noexcept;
    bool mahalanobis(const Track& t, const Vec3f& z, const Mat3f& r, float& d2) const noexcept;
    void associateByBearing(const VehicleState& veh, common::Span<const CameraMeasurement> meas,
                            bool (&used)[kMaxMeasurementsPerScan]) noexcept;
    void associate(const VehicleState& veh, common::Span<const CameraMeasurement> meas,
                   bool (&used)[kMaxMeasurementsPerScan]) noexcept;
    void spawn(const VehicleState& veh, const CameraMeasurement& m) noexcept;
    void seed(Track& t, const VehicleState& veh, const CameraMeasurement& m) const noexcept;
    void updateWithBox(Track& t, const VehicleState& veh, const CameraMeasurement& m,
                       const Vec3f& z, const Mat3f& r) noexcept;
    RangeSide rangeSide(const Track& t, const VehicleState& veh, const CameraMeasurement& m) const noexcept;
    void manage(uint64_t time_us) noexcept;
    bool noiseAtPredictedRange(const Track& t, const VehicleState& veh, const Vec3f& z_ned,
                               Mat3f& r_ned) const noexcept;
    bool bearingOnlyToNed(const Track& t, const CameraMeasurement& m, const VehicleState& veh,
                          Vec3f& z_ned, Mat3f& r_ned) const noexcept;

    TrackerParams m_p;
    Mat3f m_rCamToBody;
    Vec3f m_camOffsetBody;
    CameraModel m_cam;
    float m_tR_us;
    Track m_tracks[kTrackCapacity];
    uint16_t m_nextId = 1;
    uint32_t m_gatedOut = 0;
    uint32_t m_rejectedFull = 0;
    uint32_t m_deleted = 0;
    uint32_t m_reseeded = 0;
};

}  // namespace guidance
