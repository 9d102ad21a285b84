// SPDX-License-Identifier: MIT
#include "sim/scenario/VideoRecorder.hpp"

#include <opencv2/imgproc.hpp>


namespace sim::scenario {

VideoRecorder::VideoRecorder(const std::string& path, double fps, int width_px, int height_px, uint32_t seed)
    : m_period_s(1.0 / fps),
      m_w(width_px),
      m_h(height_px),
      m_renderer(render::CameraModel::piCameraV2(width_px, height_px), render::Appearance::randomised(seed)) {
    m_writer.open(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, cv::Size(width_px, height_px));
}

void VideoRecorder::frame(const world::CameraPose& pose, const world::World& world, double t_s,
                          const std::vector<TruthBox>& truth, const FirmwareView& firmware, const Px4Vehicle& vehicle,
                          const OnboardDetections* onboard) {
    m_next_s += m_period_s;
    if (!m_writer.isOpened()) return;
    m_renderer.render(pose, world, t_s, m_bgr, m_truth);
    const double sx = static_cast<double>(m_w) / 640.0, sy = static_cast<double>(m_h) / 480.0;
    for (const TruthBox& b : truth) {
        if (!b.visible) continue;
        const cv::Rect r(cv::Point(static_cast<int>(b.x0_px * sx) - 2, static_cast<int>(b.y0_px * sy) - 2),
                         cv::Point(static_cast<int>(b.x1_px * sx) + 2, static_cast<int>(b.y1_px * sy) + 2));
        cv::rectangle(m_bgr, r, cv::Scalar(40, 220, 40), 1);
        char label[64];
        if (firmware.target_valid) std::snprintf(label, sizeof label, "true %.1f m  est %.1f m", b.range_m, firmware.target_range_m);
        else std::snprintf(label, sizeof label, "true %.1f m", b.range_m);
        cv::putText(m_bgr, label, r.tl() + cv::Point(0, -4), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(40, 220, 40), 1);
    }
    if (onboard != nullptr) {
        const OnboardDetections::Box& v = onboard->view;
        if (v.x0_px > 0.0f || v.y0_px > 0.0f || v.x1_px < 640.0f || v.y1_px < 480.0f) {
            // The full-resolution window the detector last looked through.
            cv::rectangle(m_bgr, cv::Rect(cv::Point(static_cast<int>(v.x0_px * sx), static_cast<int>(v.y0_px * sy)),
                                          cv::Point(static_cast<int>(v.x1_px * sx) - 1, static_cast<int>(v.y1_px * sy) - 1)),
                          cv::Scalar(160, 160, 160), 1);
        }
        for (const OnboardDetections::Box& b : onboard->boxes) {
            const cv::Rect r(cv::Point(static_cast<int>(b.x0_px * sx), static_cast<int>(b.y0_px * sy)),
                             cv::Point(static_cast<int>(b.x1_px * sx), static_cast<int>(b.y1_px * sy)));
            cv::rectangle(m_bgr, r, cv::Scalar(0, 140, 255), 1);
            char score[16];
            std::snprintf(score, sizeof score, "%.2f", b.score);
            cv::putText(m_bgr, score, r.br() + cv::Point(2, 0), cv::FONT_HERSHEY_SIMPLEX, 0.35, cv::Scalar(0, 140, 255), 1);
        }
    }
    char line[128];
    std::snprintf(line, sizeof line, "t %.1f s  PX4 %s  kestrel %s", t_s, navStateName(vehicle.navState()),
                  firmware.gnc_state.c_str());
    cv::rectangle(m_bgr, cv::Rect(0, 0, m_w, 40), cv::Scalar(0, 0, 0), cv::FILLED);
    cv::putText(m_bgr, line, cv::Point(6, 16), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 1);
    const Eigen::Vector3d v = vehicle.body().velocityNed();
    const Eigen::Vector3d sp = vehicle.offboardVelocitySetpoint();
    if (vehicle.navState() == NavState::kOffboard) {
        std::snprintf(line, sizeof line, "cmd v_ned (%.1f %.1f %.1f) m/s   v (%.1f %.1f %.1f)", sp.x(), sp.y(), sp.z(), v.x(),
                      v.y(), v.z());
    } else {
        std::snprintf(line, sizeof line, "v_ned (%.1f %.1f %.1f) m/s", v.x(), v.y(), v.z());
    }
    cv::putText(m_bgr, line, cv::Point(6, 33), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(200, 230, 255), 1);
    m_writer.write(m_bgr);
    ++m_frames;
}

void VideoRecorder::close() { m_writer.release(); }

}  // namespace sim::scenario
