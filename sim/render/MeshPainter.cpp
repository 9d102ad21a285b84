// SPDX-License-Identifier: MIT
#include "sim/render/MeshPainter.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace sim::render {
namespace {

constexpr int kShift = 4;              // sub-pixel bits for fillConvexPoly
constexpr float kOne = 1 << kShift;
constexpr int kMaxPatchPx = 1024;      // largest supersampled patch side
constexpr int kMaxSupersample = 4;
constexpr float kCoordLimit = 1e5f;    // keeps fixed-point coordinates inside int

// Sutherland-Hodgman against z >= near: a convex polygon stays convex and gains at most one
// vertex.
void clipNear(const std::vector<Eigen::Vector3f>& in, std::vector<Eigen::Vector3f>& out, float near) {
    out.clear();
    const size_t n = in.size();
    for (size_t i = 0; i < n; ++i) {
        const Eigen::Vector3f& a = in[i];
        const Eigen::Vector3f& b = in[(i + 1) % n];
        const bool a_in = a.z() >= near;
        const bool b_in = b.z() >= near;
        if (a_in) out.push_back(a);
        if (a_in != b_in) out.push_back(a + (b - a) * ((near - a.z()) / (b.z() - a.z())));
    }
}

}  // namespace

cv::Scalar MeshPainter::shadeFace(const Face& f, const Eigen::Matrix3f& r_body_to_ned, bool flip, float range_m) const {
    Eigen::Vector3f n = r_body_to_ned * f.n_body;
    if (flip) n = -n;
    const float lambert = std::max(0.0f, n.dot(m_light.sun_ned));
    const float sky = 0.65f + 0.35f * (-n.z());  // up-facing sides see more sky
    Eigen::Vector3f c = f.rgb * (m_light.ambient * sky + m_light.sun_strength * lambert);
    if (m_light.visibility_m > 0.0f) {
        c += (m_light.haze_rgb - c) * (1.0f - std::exp(-range_m / m_light.visibility_m));
    }
    c = c.cwiseMax(0.0f).cwiseMin(1.0f) * 255.0f;
    return cv::Scalar(c.z(), c.y(), c.x());
}

MeshFootprint MeshPainter::paint(const Mesh& mesh, const Eigen::Matrix3f& r_body_to_ned, const Eigen::Vector3f& p_ned,
                                 const world::CameraPose& pose, cv::Mat* bgr) {
    const Eigen::Matrix3f r_ned_to_cam = pose.r_cam_to_ned.transpose();
    const Eigen::Matrix3f r_body_to_cam = r_ned_to_cam * r_body_to_ned;
    const Eigen::Vector3f t_cam = r_ned_to_cam * (p_ned - pose.p_ned);
    MeshFootprint fp;
    fp.x0 = fp.y0 = 1e30f;
    fp.x1 = fp.y1 = -1e30f;
    m_polys.clear();
    m_points.clear();
    for (const Face& f : mesh.faces) {
        m_clip_a.clear();
        for (const auto& v : f.v) {
            m_clip_a.push_back(r_body_to_cam * v + t_cam);
            fp.near_clipped |= m_clip_a.back().z() < kNear_m;
        }
        clipNear(m_clip_a, m_clip_b, kNear_m);
        if (m_clip_b.size() < 3) continue;
        fp.in_front = true;
        Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
        const size_t first = m_points.size();
        for (const auto& p : m_clip_b) {
            centroid += p;
            Eigen::Vector2f uv = m_camera.project(p).cwiseMax(-kCoordLimit).cwiseMin(kCoordLimit);
            fp.x0 = std::min(fp.x0, uv.x());
            fp.x1 = std::max(fp.x1, uv.x());
            fp.y0 = std::min(fp.y0, uv.y());
            fp.y1 = std::max(fp.y1, uv.y());
            m_points.push_back(uv);
        }
        centroid /= static_cast<float>(m_clip_b.size());
        const bool facing_away = (r_body_to_cam * f.n_body).dot(centroid) >= 0.0f;
        if (facing_away && !f.two_sided) {
            m_points.resize(first);
            continue;
        }
        const float depth = centroid.norm();
        m_polys.push_back(Poly{first, m_clip_b.size(), depth, shadeFace(f, r_body_to_ned, facing_away, depth), f.alpha});
    }
    if (!fp.in_front) return fp;
    if (bgr != nullptr) fp.drawn = drawPatch(*bgr, fp);
    return fp;
}

bool MeshPainter::drawPatch(cv::Mat& bgr, const MeshFootprint& fp) {
    const int x0 = std::max(0, static_cast<int>(std::floor(fp.x0)) - 1);
    const int y0 = std::max(0, static_cast<int>(std::floor(fp.y0)) - 1);
    const int x1 = std::min(bgr.cols, static_cast<int>(std::ceil(fp.x1)) + 1);
    const int y1 = std::min(bgr.rows, static_cast<int>(std::ceil(fp.y1)) + 1);
    if (x1 <= x0 || y1 <= y0 || m_polys.empty()) return false;
    const cv::Rect roi(x0, y0, x1 - x0, y1 - y0);
    const int s = std::clamp(kMaxPatchPx / std::max(roi.width, roi.height), 1, kMaxSupersample);
    cv::resize(bgr(roi), m_patch, cv::Size(roi.width * s, roi.height * s), 0.0, 0.0, cv::INTER_NEAREST);
    std::sort(m_polys.begin(), m_polys.end(), [](const Poly& a, const Poly& b) { return a.depth_m > b.depth_m; });
    const cv::Rect patch_rect(0, 0, m_patch.cols, m_patch.rows);
    const auto sf = static_cast<float>(s);
    for (const Poly& poly : m_polys) {
        m_ipts.clear();
        for (size_t k = 0; k < poly.count; ++k) {
            const Eigen::Vector2f& uv = m_points[poly.first + k];
            // Image coordinate u maps to patch pixel (u - x0) * s - 0.5 (OpenCV centres pixels on integers).
            m_ipts.emplace_back(static_cast<int>(std::lround(((uv.x() - static_cast<float>(x0)) * sf - 0.5f) * kOne)),
                                static_cast<int>(std::lround(((uv.y() - static_cast<float>(y0)) * sf - 0.5f) * kOne)));
        }
        if (poly.alpha >= 1.0f) {
            cv::fillConvexPoly(m_patch, m_ipts.data(), static_cast<int>(m_ipts.size()), poly.bgr, cv::LINE_8, kShift);
            continue;
        }
        const cv::Rect br = cv::boundingRect(m_ipts);
        const cv::Rect r(br.x >> kShift, br.y >> kShift, (br.width >> kShift) + 2, (br.height >> kShift) + 2);
        const cv::Rect clipped = r & patch_rect;
        if (clipped.empty()) continue;
        m_patch(clipped).copyTo(m_tmp);
        for (auto& p : m_ipts) p -= cv::Point(clipped.x << kShift, clipped.y << kShift);
        cv::fillConvexPoly(m_tmp, m_ipts.data(), static_cast<int>(m_ipts.size()), poly.bgr, cv::LINE_8, kShift);
        cv::Mat dst = m_patch(clipped);
        cv::addWeighted(m_tmp, poly.alpha, dst, 1.0 - poly.alpha, 0.0, dst);
    }
    cv::Mat out = bgr(roi);
    cv::resize(m_patch, out, roi.size(), 0.0, 0.0, cv::INTER_AREA);
    return true;
}

}  // namespace sim::render
