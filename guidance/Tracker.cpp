// SPDX-License-Identifier: MIT
#include "guidance/Tracker.hpp"

#include <cmath>

namespace guidance {
namespace {

constexpr float kUsToS = 1e-6f;
constexpr float kSameBearingCos = 0.99939f;  // cos(2 deg): one target's bearing, frame to frame
constexpr uint64_t kLiveUs = 300000;  // updated this recently: the detector still sees it
constexpr float kBearingOnlyRangeFrac = 0.5f;  // range spread of a clipped-box pseudo-measurement
// A box on its track's bearing (within 2 degrees) but ranged off it, either way, by this factor
// and by kRangeOffSigma of the box's and the track's range spreads together, is held to that
// bearing; this many in a row to the same side and the track is born again at the last one's
// range. A first box on a drone at the horizon can take in the horizon band (2-3 times too
// large, so ranged 2-3 times short); a track born on a run of them reached the drone's range
// only as the fitting boxes pulled it out, and the filter read that climb as the drone receding
// at 10-14 m/s while it closed head-on. The factor alone is not enough: a 3 px box at 40 m is
// ranged to 50 %, and on the factor alone the simulator's noisy boxes reseeded a head-on track
// twice and its range error rose from 7 % to 10 %.
constexpr float kRangeOffFactor = 1.5f;
constexpr float kRangeOffSigma = 2.0f;
constexpr uint8_t kReseedBoxes = 3;
// For this long after its velocity was last unknown, a track's boxes cannot read it as opening
// along the camera's ray: its range rate may come back from closing to zero, not past it. One
// box ranged 1.6 times the one a track was born on is within a stadiametric range's noise, and
// in one update it set a head-on drone's young track opening at 13 m/s; no box came for 0.9 s
// and the avoid law read the drone opening while it closed (512x384 model, headon_12mps seed
// 22, docs/detector.md). A drone's first boxes at the horizon take in the horizon band and
// range it short, so a young track's range climbs whether the drone opens or not. The hold
// is on the range rate, which is what boxes measure, not on the target's own velocity: held
// on that, a target flying away ahead of a faster vehicle was read as hovering, and the
// median of the suite's range errors rose from 11.8 % to 12.8 % (make compare).
constexpr uint64_t kYoungUs = 1000000;

uint8_t popcount16(uint16_t v) noexcept {
    uint8_t n = 0;
    for (; v != 0; v = static_cast<uint16_t>(v & (v - 1u))) ++n;
    return n;
}

// What a box that updated a track's filter leaves on it. A box under conf_confirm updates a
// candidate without counting toward its M of N: a weak box that happens to fall in the gate
// must not confirm what only strong ones started. Once confirmed, every box is a hit, so a
// drone whose score dips at range keeps its track.
void recordUpdate(Track& t, const CameraMeasurement& m, uint64_t time_us) noexcept {
    t.last_update_us = time_us;
    t.updated_last_scan = true;
    if (m.confirms || t.status == TrackStatus::kConfirmed) t.history = static_cast<uint16_t>(t.history | 1u);
    t.last_meas = m;
}

}  // namespace

void closestApproach(const Vec3f& r_m, const Vec3f& v_mps, float& tca_s, float& miss_m) noexcept {
    const float vv = v_mps.squaredNorm();
    float t = 0.0f;
    if (vv > 1e-6f) t = -r_m.dot(v_mps) / vv;
    if (t < 0.0f) t = 0.0f;  // opening: the closest point is now
    tca_s = t;
    miss_m = (r_m + v_mps * t).norm();
}

Tracker::Tracker(const TrackerParams& p, const CameraParams& cam, float t_r_s) noexcept
    : m_p(p),
      m_rCamToBody(rotationCameraToBody(degToRad(cam.mount_pitch_deg))),
      m_camOffsetBody(cam.mount_x_m, cam.mount_y_m, cam.mount_z_m),
      m_cam(cam),
      m_tR_us(t_r_s * 1e6f) {}

bool Tracker::imagePosition(const Track& t, const VehicleState& veh, float& u, float& v) const noexcept {
    Track pred = t;
    predict(pred, veh.time_us);
    const Mat3f r_nb = veh.q_body_to_ned.toRotationMatrix();
    const Vec3f p_cam = m_rCamToBody.transpose() * (r_nb.transpose() * (pred.x.head<3>() - veh.p_ned_m) - m_camOffsetBody);
    if (!(p_cam.z() > 0.1f)) return false;
    const Vec2f px = m_cam.project(p_cam);
    u = px.x() / m_cam.width();
    v = px.y() / m_cam.height();
    return true;
}

void Tracker::reset() noexcept {
    for (Track& t : m_tracks) t = Track{};
}

void Tracker::measurementToNed(const CameraMeasurement& m, const VehicleState& veh, Vec3f& z_ned,
                               Mat3f& r_ned) const noexcept {
    const Mat3f r_nb = veh.q_body_to_ned.toRotationMatrix();
    const Mat3f r_nc = cameraToNed(veh);
    z_ned = veh.p_ned_m + r_nb * (m_rCamToBody * m.p_cam_m + m_camOffsetBody);
    r_ned = r_nc * m.cov_cam_m2 * r_nc.transpose();
}

bool Tracker::noiseAtPredictedRange(const Track& t, const VehicleState& veh, const Vec3f& z_ned,
                                    Mat3f& r_ned) const noexcept {
    // A stadiametric range's noise grows as z^2 along the ray and as z across it, so noise
    // computed at the measured range makes every short (noise-shrunk) box count more than
    // every long one, and the filter drifts short (at 35 m it sat at 15 m). Evaluated at the
    // track's predicted range, the weight no longer depends on the noise it weighs.
    const Vec3f cam_ned = cameraPositionNed(veh);
    const float z_meas = (z_ned - cam_ned).norm();
    const float z_pred = (t.x.head<3>() - cam_ned).norm();
    if (!(z_meas > 0.1f) || !(z_pred > 0.1f)) return false;
    float k = z_pred / z_meas;
    k = k < 0.5f ? 0.5f : (k > 2.0f ? 2.0f : k);
    const Vec3f u = (z_ned - cam_ned) / z_meas;
    // Along the ray (z^2) and across it (z), split exactly so the result stays positive
    // definite: scaling the whole matrix and correcting the along part leaves the cross terms
    // too large when k < 1, and the update then moved the track away from the box.
    const float along = u.dot(r_ned * u);
    const Mat3f across = Mat3f::Identity() - u * u.transpose();
    r_ned = u * u.transpose() * (along * k * k * k * k) + across * r_ned * across * (k * k);
    return k > 1.0f;  // true: the rescaled noise is the wider one
}

bool Tracker::bearingOnlyToNed(const Track& t, const CameraMeasurement& m, const VehicleState& veh,
                               Vec3f& z_ned, Mat3f& r_ned) const noexcept {
    // A clipped box keeps its bearing: place it at the track's predicted range along the ray,
    // with a wide spread along the ray so only the bearing really informs the filter.
    const Mat3f r_nc = cameraToNed(veh);
    const Vec3f cam_ned = cameraPositionNed(veh);
    const float range = (t.x.head<3>() - cam_ned).norm();
    if (!(range > 0.1f)) return false;
    const Vec3f u = (r_nc * m.p_cam_m).normalized();
    z_ned = cam_ned + u * range;
    const float s_along = kBearingOnlyRangeFrac * range;
    const float s_across = 0.02f * range;  // about a degree: the box centre is still there
    r_ned = Mat3f::Identity() * (s_across * s_across) +
            u * u.transpose() * (s_along * s_along - s_across * s_across);
    return true;
}

void Tracker::predict(Track& t, uint64_t time_us) const noexcept {
    if (time_us <= t.time_us) return;
    const float dt = static_cast<float>(time_us - t.time_us) * kUsToS;
    Mat6f f = Mat6f::Identity();
    f.block<3, 3>(0, 3) = Mat3f::Identity() * dt;
    const float q = m_p.accel_psd_m2ps3;
    Mat6f qm = Mat6f::Zero();
    qm.block<3, 3>(0, 0) = Mat3f::Identity() * (q * dt * dt * dt / 3.0f);
    qm.block<3, 3>(0, 3) = Mat3f::Identity() * (q * dt * dt / 2.0f);
    qm.block<3, 3>(3, 0) = Mat3f::Identity() * (q * dt * dt / 2.0f);
    qm.block<3, 3>(3, 3) = Mat3f::Identity() * (q * dt);
    t.x = f * t.x;
    t.p = f * t.p * f.transpose() + qm;
    t.time_us = time_us;
}

bool Tracker::mahalanobis(const Track& t, const Vec3f& z, const Mat3f& r,
                          float& d2) const noexcept {
    const Mat3f s = t.p.block<3, 3>(0, 0) + r;
    const Eigen::LLT<Mat3f> llt(s);
    if (llt.info() != Eigen::Success) return false;
    const Vec3f y = z - t.x.head<3>();
    d2 = y.dot(llt.solve(y));
    return std::isfinite(d2);
}

void Tracker::update(Track& t, const Vec3f& z, const Mat3f& r, const OpeningHold& hold) const noexcept {
    const Mat3f s = t.p.block<3, 3>(0, 0) + r;
    const Eigen::Matrix<float, 6, 3> pht = t.p.block<6, 3>(0, 0);
    Eigen::Matrix<float, 6, 3> k = pht * s.inverse();
    const Vec3f y = z - t.x.head<3>();
    if (hold.active) {
        // What is held comes out of the gain, not the state, so the Joseph form below keeps
        // the velocity's spread along the ray as wide as it was, and the avoid law, which
        // judges the closing speed at its worst case, still sees that closing as unknown.
        const Vec3f& u = hold.ray_u;
        const float dv_along = u.dot(k.bottomRows<3>() * y);
        const float opening = u.dot(t.x.tail<3>() - hold.v_own_ned_mps);
        const float room = opening < 0.0f ? -opening : 0.0f;
        if (dv_along > room) {
            const float held = 1.0f - room / dv_along;
            k.bottomRows<3>() = (Mat3f::Identity() - held * u * u.transpose()) * k.bottomRows<3>();
        }
    }
    t.x += k * y;
    // Joseph form keeps P symmetric positive definite in float, for any gain.
    Eigen::Matrix<float, 3, 6> h = Eigen::Matrix<float, 3, 6>::Zero();
    h.block<3, 3>(0, 0) = Mat3f::Identity();
    const Mat6f ikh = Mat6f::Identity() - k * h;
    t.p = ikh * t.p * ikh.transpose() + k * r * k.transpose();
}

void Tracker::associate(const VehicleState& veh, common::Span<const CameraMeasurement> meas,
                        bool (&used)[kMaxMeasurementsPerScan]) noexcept {
    Vec3f z[kMaxMeasurementsPerScan];
    Mat3f r[kMaxMeasurementsPerScan];
    bool track_done[kTrackCapacity] = {};
    const size_t n = meas.size() < kMaxMeasurementsPerScan ? meas.size() : kMaxMeasurementsPerScan;
    // Greedy global nearest neighbour: the closest gated pair first, until none is left.
    for (size_t round = 0; round < kTrackCapacity; ++round) {
        float best = m_p.gate_chi2;
        size_t bi = kTrackCapacity;
        size_t bj = 0;
        for (size_t i = 0; i < kTrackCapacity; ++i) {
            if (track_done[i] || m_tracks[i].status == TrackStatus::kFree) continue;
            for (size_t j = 0; j < n; ++j) {
                if (used[j] || !meas[j].valid) continue;
                Vec3f zj;
                Mat3f rj;
                Mat3f r_gate;
                if (meas[j].range_valid) {
                    measurementToNed(meas[j], veh, zj, r_gate);
                    rj = r_gate;
                    // Gate with the wider of the two noises: a long-ranged box must not be
                    // gated out (and start a rival track) because the track is nearer.
                    if (noiseAtPredictedRange(m_tracks[i], veh, zj, rj)) r_gate = rj;
                } else if (!bearingOnlyToNed(m_tracks[i], meas[j], veh, zj, rj)) {
                    continue;
                } else {
                    r_gate = rj;
                }
                float d2 = 0.0f;
                if (mahalanobis(m_tracks[i], zj, r_gate, d2) && d2 <= best) {
                    best = d2;
                    bi = i;
                    bj = j;
                    z[j] = zj;
                    r[j] = rj;
                }
            }
        }
        if (bi == kTrackCapacity) break;
        updateWithBox(m_tracks[bi], veh, meas[bj], z[bj], r[bj]);
        track_done[bi] = true;
        used[bj] = true;
    }
}

void Tracker::associateByBearing(const VehicleState& veh, common::Span<const CameraMeasurement> meas,
                                 bool (&used)[kMaxMeasurementsPerScan]) noexcept {
    // A box outside every gate but on the bearing of a track that got no box this scan is that
    // track's target with a wild range (1 px on a 5 px box is 20 %), not a second target: two
    // targets within a degree or two are rare, a duplicate track from range noise is not. It
    // updates the track with its noise inflated to the gate's edge (a robust update), instead
    // of starting a rival track that takes over as the primary and splits the encounter.
    const Vec3f cam_ned = cameraPositionNed(veh);
    const size_t n = meas.size() < kMaxMeasurementsPerScan ? meas.size() : kMaxMeasurementsPerScan;
    for (size_t j = 0; j < n; ++j) {
        if (used[j] || !meas[j].valid || !meas[j].range_valid) continue;
        Vec3f z;
        Mat3f r;
        measurementToNed(meas[j], veh, z, r);
        const Vec3f ray = (z - cam_ned).normalized();
        for (Track& t : m_tracks) {
            if (t.status == TrackStatus::kFree || t.updated_last_scan) continue;
            const Vec3f to_track = t.x.head<3>() - cam_ned;
            const float dist = to_track.norm();
            if (!(dist > 0.1f) || ray.dot(to_track / dist) < kSameBearingCos) continue;
            (void)noiseAtPredictedRange(t, veh, z, r);
            float d2 = 0.0f;
            if (!mahalanobis(t, z, r, d2)) continue;
            if (d2 > m_p.gate_chi2) r *= d2 / m_p.gate_chi2;
            updateWithBox(t, veh, meas[j], z, r);
            used[j] = true;
            break;
        }
    }
}

void Tracker::seed(Track& t, const VehicleState& veh, const CameraMeasurement& m) const noexcept {
    // Position from the box alone, velocity unknown: what a birth knows, and what a reseed
    // knows once the range the velocity was learnt on is found wrong.
    Vec3f z;
    Mat3f r;
    measurementToNed(m, veh, z, r);
    t.x = Vec6f::Zero();
    t.x.head<3>() = z;
    t.p = Mat6f::Identity();
    t.p.block<3, 3>(0, 0) = r;
    t.p.block<3, 3>(3, 3) = Mat3f::Identity() * (m_p.init_speed_sigma_mps * m_p.init_speed_sigma_mps);
    t.time_us = veh.time_us;
    t.seeded_us = veh.time_us;
    t.range_disagreements = 0;
}

Tracker::RangeSide Tracker::rangeSide(const Track& t, const VehicleState& veh, const CameraMeasurement& m) const noexcept {
    Vec3f z_ned;
    Mat3f r_ned;
    measurementToNed(m, veh, z_ned, r_ned);
    const Vec3f cam_ned = cameraPositionNed(veh);
    const Vec3f to_box = z_ned - cam_ned;
    const Vec3f to_track = t.x.head<3>() - cam_ned;
    const float z_meas = to_box.norm();
    const float z_pred = to_track.norm();
    if (!(z_meas > 0.1f) || !(z_pred > 0.1f)) return RangeSide::kOffBearing;
    // Only a box on the track's bearing: one a few degrees off it, placed at the track's range
    // with a bearing-only update, drags the track along its old ray by about its whole range
    // (a 13 m track went to 1.7 m at 47 m/s on one such box). Off the bearing it is weighed as
    // it always was.
    if (to_box.dot(to_track) < kSameBearingCos * z_meas * z_pred) return RangeSide::kOffBearing;
    const float ratio = z_meas / z_pred;
    if (ratio < kRangeOffFactor && ratio * kRangeOffFactor > 1.0f) return RangeSide::kAgrees;
    // Relative spreads: along the ray, a box's noise over its range, the track's over its own.
    const Vec3f u = to_box / z_meas;
    const float rel_box2 = u.dot(r_ned * u) / (z_meas * z_meas);
    const float rel_trk2 = u.dot(t.p.block<3, 3>(0, 0) * u) / (z_pred * z_pred);
    const float log_ratio = std::log(ratio);
    if (log_ratio * log_ratio < kRangeOffSigma * kRangeOffSigma * (rel_box2 + rel_trk2)) return RangeSide::kAgrees;
    return log_ratio > 0.0f ? RangeSide::kFar : RangeSide::kNear;
}

void Tracker::updateWithBox(Track& t, const VehicleState& veh, const CameraMeasurement& m,
                            const Vec3f& z, const Mat3f& r) noexcept {
    OpeningHold hold;
    hold.active = veh.time_us < t.seeded_us + kYoungUs;
    hold.ray_u = (t.x.head<3>() - cameraPositionNed(veh)).normalized();
    hold.v_own_ned_mps = veh.v_ned_mps;
    const RangeSide side = m.range_valid ? rangeSide(t, veh, m) : RangeSide::kOffBearing;
    if (side == RangeSide::kAgrees || side == RangeSide::kOffBearing) {
        if (side == RangeSide::kAgrees) t.range_disagreements = 0;
        update(t, z, r, hold);
    } else {
        // A run is of boxes off to the same side: one far and one near is noise, not a range.
        const bool same_side = t.range_disagreements == 0 || t.range_off_far == (side == RangeSide::kFar);
        t.range_disagreements = same_side ? static_cast<uint8_t>(t.range_disagreements + 1u) : uint8_t{1};
        t.range_off_far = side == RangeSide::kFar;
        if (t.range_disagreements >= kReseedBoxes) {
            seed(t, veh, m);
            ++m_reseeded;
        } else {
            Vec3f z_b;
            Mat3f r_b;
            if (bearingOnlyToNed(t, m, veh, z_b, r_b)) update(t, z_b, r_b, hold);
        }
    }
    recordUpdate(t, m, veh.time_us);
}

void Tracker::spawn(const VehicleState& veh, const CameraMeasurement& m) noexcept {
    for (Track& t : m_tracks) {
        if (t.status != TrackStatus::kFree) continue;
        t = Track{};
        t.status = TrackStatus::kTentative;
        t.id = m_nextId++;
        seed(t, veh, m);
        t.last_update_us = veh.time_us;
        t.history = 1u;
        t.scans = 1;
        t.updated_last_scan = true;
        t.last_meas = m;
        return;
    }
    ++m_rejectedFull;
}

void Tracker::manage(uint64_t time_us) noexcept {
    const uint16_t window = static_cast<uint16_t>((1u << m_p.confirm_n) - 1u);
    for (Track& t : m_tracks) {
        if (t.status == TrackStatus::kFree) continue;
        const uint8_t hits = popcount16(static_cast<uint16_t>(t.history & window));
        const uint8_t seen = t.scans < m_p.confirm_n ? t.scans : m_p.confirm_n;
        if (t.status == TrackStatus::kTentative) {
            if (hits >= m_p.confirm_m) {
                t.status = TrackStatus::kConfirmed;
            } else if (hits + (m_p.confirm_n - seen) < m_p.confirm_m) {
                t = Track{};  // can no longer reach M of N
                ++m_deleted;
                continue;
            }
        }
        if (static_cast<float>(time_us - t.last_update_us) > m_tR_us) {
            t = Track{};  // coasted for t_R without an update
            ++m_deleted;
        }
    }
}

void Tracker::step(const VehicleState& veh, common::Span<const CameraMeasurement> meas,
                   const ViewWindow& view) noexcept {
    for (Track& t : m_tracks) {
        if (t.status == TrackStatus::kFree) continue;
        predict(t, veh.time_us);
        if (!view.whole()) {
            // A window the track is predicted outside of did not look for it: no hit, no miss.
            // (A sliver inside the edge counts as outside: a box there is cut and dropped.)
            constexpr float kEdge = 0.01f;
            float u = 0.0f, v = 0.0f;
            const bool inside = imagePosition(t, veh, u, v) && u > view.u0 + kEdge && u < view.u1 - kEdge &&
                                v > view.v0 + kEdge && v < view.v1 - kEdge;
            if (!inside) {
                t.updated_last_scan = false;
                continue;
            }
        }
        t.history = static_cast<uint16_t>(t.history << 1u);
        if (t.scans < 255) ++t.scans;
        t.updated_last_scan = false;
    }
    bool used[kMaxMeasurementsPerScan] = {};
    associate(veh, meas, used);
    associateByBearing(veh, meas, used);
    const size_t n = meas.size() < kMaxMeasurementsPerScan ? meas.size() : kMaxMeasurementsPerScan;
    for (size_t j = 0; j < n; ++j) {
        if (used[j] || !meas[j].valid) continue;
        if (!meas[j].range_valid) continue;  // a bearing alone cannot start a track
        if (!meas[j].confirms) continue;     // nor can a box scored under conf_confirm
        bool gated = false;
        for (const Track& t : m_tracks) gated = gated || t.status != TrackStatus::kFree;
        if (gated) ++m_gatedOut;
        spawn(veh, meas[j]);
    }
    manage(veh.time_us);
}

size_t Tracker::confirmedCount() const noexcept {
    size_t n = 0;
    for (const Track& t : m_tracks) n += t.status == TrackStatus::kConfirmed ? 1u : 0u;
    return n;
}

TargetState Tracker::stateOf(const Track& t, const VehicleState& veh) const noexcept {
    TargetState s;
    if (t.status == TrackStatus::kFree) return s;
    Track pred = t;
    predict(pred, veh.time_us);
    s.valid = true;
    s.id = t.id;
    s.fresh = t.updated_last_scan;
    s.time_us = veh.time_us;
    s.r_ned_m = pred.x.head<3>() - veh.p_ned_m;
    s.v_target_ned_mps = pred.x.tail<3>();
    s.v_rel_ned_mps = s.v_target_ned_mps - veh.v_ned_mps;
    s.range_m = s.r_ned_m.norm();
    closestApproach(s.r_ned_m, s.v_rel_ned_mps, s.tca_s, s.miss_m);
    if (s.range_m > 1e-3f) {
        const Vec3f u = s.r_ned_m / s.range_m;
        const float var = u.dot(pred.p.block<3, 3>(3, 3) * u);
        s.closing_sigma_mps = var > 0.0f ? std::sqrt(var) : 0.0f;
    }
    s.last_meas = t.last_meas;
    return s;
}

TargetState Tracker::primary(const VehicleState& veh) const noexcept {
    // The nearest confirmed track that the detector still sees; a coasting one only when none
    // is seen. A duplicate spawned from one noisy box (and then left to coast) is often the
    // nearer one: picked by range alone it took the vehicle off the real target and, never
    // fresh, ended the engagement after t_R.
    TargetState best;
    bool best_live = false;
    for (const Track& t : m_tracks) {
        if (t.status != TrackStatus::kConfirmed) continue;
        const bool live = veh.time_us < t.last_update_us + kLiveUs;
        if (best.valid && best_live && !live) continue;
        const TargetState s = stateOf(t, veh);
        if (!best.valid || (live && !best_live) || s.range_m < best.range_m) {
            best = s;
            best_live = live;
        }
    }
    return best;
}

}  // namespace guidance
