// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "guidance/CameraModel.hpp"
#include "guidance/Params.hpp"

namespace guidance {

// One detector box, corners as fractions of the frame (0..1, x right, y down): the SSD output
// before Algorithm 1 multiplies it by W_I and H_I.
struct BoxDetection {
    uint8_t class_id = 0;
    float confidence = 0.0f;
    float x_min = 0.0f;
    float y_min = 0.0f;
    float x_max = 0.0f;
    float y_max = 0.0f;
};

// The part of the frame a scan's boxes come from, in frame fractions (x right, y down): the
// whole frame, or a full-resolution window the detector ran on. A track predicted outside it
// was not looked for, so that scan neither confirms nor counts against it.
struct ViewWindow {
    float u0 = 0.0f;
    float v0 = 0.0f;
    float u1 = 1.0f;
    float v1 = 1.0f;
    bool whole() const noexcept { return u0 <= 0.0f && v0 <= 0.0f && u1 >= 1.0f && v1 >= 1.0f; }
};

// A target position in the optical camera frame (x right, y down, z forward).
struct CameraMeasurement {
    bool valid = false;        // passed the confidence threshold and gave a position
    bool range_valid = false;  // p_cam_m has a range; false: bearing only (clipped box)
    bool clipped = false;      // the box touches the frame edge: its size is not the target's
    // Scored high enough to start a track and count toward confirming it; a box that is not
    // only updates, and keeps, a track the tracker already has (Pipeline: conf_confirm).
    bool confirms = true;
    uint8_t class_id = 0;
    float centre_x = 0.0f;  // Algorithm 1 centre_modified, [-1, 1], x right, y up
    float centre_y = 0.0f;
    float size = 0.0f;                     // box area / frame area
    Vec3f p_cam_m = Vec3f::Zero();         // position, or the unit bearing ray when !range_valid
    Mat3f cov_cam_m2 = Mat3f::Identity();  // frame-to-frame noise (what a filter weighs)
    float range_m = 0.0f;
    float sigma_range_m = 0.0f;  // total range uncertainty, class-size spread included
    float azimuth_rad = 0.0f;    // bearing, right positive
    float elevation_rad = 0.0f;  // up positive
};

// The paper's camera-frame output (x_D right, y_D up, z_D forward) from a measurement.
struct PaperXyz {
    float x_d;
    float y_d;
    float z_d;
};
inline PaperXyz paperXyzOf(const CameraMeasurement& m) noexcept {
    return {m.p_cam_m.x(), -m.p_cam_m.y(), m.p_cam_m.z()};
}

// A box with finite edges, each pair in order: the shape every use of a box needs, whatever
// its score.
bool boxWellFormed(const BoxDetection& box) noexcept;

// Algorithm 1 exactly as printed: three-piece depth law, applied only for size < 0.5, and
// x_D = tan(cm_x * 31.1 deg) z_D, y_D = tan(cm_y * 24.4 deg) z_D. The law's coefficients are
// the printed ones unless calibrated (PositioningParams::paper_law).
float paperDepthLaw(float size, const PaperDepthLaw& law = PaperDepthLaw{}) noexcept;
CameraMeasurement positionPaper(const BoxDetection& box, const CameraParams& cam,
                                const PositioningParams& p) noexcept;

// Stadiametric range from the class size table through the pinhole model, bearing by atan,
// an uncertainty that grows with range; clipped boxes are flagged and give a bearing only.
CameraMeasurement positionCorrected(const BoxDetection& box, const CameraModel& cam,
                                    const PositioningParams& p) noexcept;

}  // namespace guidance
