// SPDX-License-Identifier: MIT
#include "sim/render/Background.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <opencv2/imgproc.hpp>

#include "sim/render/GroundTexture.hpp"

namespace sim::render {
namespace {

constexpr float kSunDiscCos = 0.99988f;    // ~0.9 deg radius: the disc as the sensor blooms it
constexpr float kSunEdgeCos = 0.99978f;
constexpr float kCloudCos = 0.93233f;      // cloud tile turned by 21.2 degrees
constexpr float kCloudSin = 0.36162f;

float smoothstep(float a, float b, float x) {
    const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// log2 to about 0.01: plenty for choosing a mip level, and several times cheaper than std::log2.
float fastLog2(float x) {
    uint32_t bits = 0;
    std::memcpy(&bits, &x, sizeof bits);
    const auto exponent = static_cast<float>(static_cast<int>(bits >> 23) - 128);  // poly adds ~1
    bits = (bits & 0x7fffffu) | 0x3f800000u;
    float m = 1.0f;
    std::memcpy(&m, &bits, sizeof m);  // mantissa in [1, 2)
    return exponent + (-0.34484843f * m + 2.02466578f) * m - 0.67487759f;
}

// A pixel's footprint on a plane seen at grazing sine s is 1/s longer along the view than across
// it. Filtering for s^-0.75 (between the geometric mean and the long side) keeps far ground and
// far clouds from sparkling without smearing the near field.
float grazing(float s) {
    const float r = std::sqrt(s);
    return r * std::sqrt(r);
}

}  // namespace

struct Background::Ctx {
    Eigen::Vector3f p_ned;
    float altitude_m;     // camera height above the ground, at least 0.1 m
    float cloud_above_m;  // cloud layer height above the camera (<= 0: no clouds seen from below)
    float ground_light;   // ambient + sun on a horizontal surface
};

Background::Background(const CameraModel& camera, const Appearance& look, int downscale)
    : m_camera(camera), m_look(look), m_downscale(std::max(1, downscale)) {
    m_low_w = (camera.width_px + m_downscale - 1) / m_downscale;
    m_low_h = (camera.height_px + m_downscale - 1) / m_downscale;
    m_pixel_angle_rad = static_cast<float>(m_downscale) / camera.fx_px;
    m_rays_cam.reserve(static_cast<size_t>(m_low_w) * static_cast<size_t>(m_low_h));
    const float sx = static_cast<float>(camera.width_px) / static_cast<float>(m_low_w);
    const float sy = static_cast<float>(camera.height_px) / static_cast<float>(m_low_h);
    for (int j = 0; j < m_low_h; ++j) {
        for (int i = 0; i < m_low_w; ++i) {
            // Centre of the low-resolution pixel in full-resolution image coordinates.
            const float u = (static_cast<float>(i) + 0.5f) * sx;
            const float v = (static_cast<float>(j) + 0.5f) * sy;
            m_rays_cam.push_back(camera.ray(u, v).normalized());
        }
    }
    const float ce = std::cos(look.sun_elevation_rad);
    m_sun_ned = Eigen::Vector3f(ce * std::cos(look.sun_azimuth_rad), ce * std::sin(look.sun_azimuth_rad),
                                -std::sin(look.sun_elevation_rad));
    m_fields = makeGroundTexture(look, m_field_texel_m);
    m_detail = Texture(8, 1);
    fillFractalNoise(m_detail, look.ground_seed * 7919U + 1U, 8, 5, 0.55f);
    m_detail_texel_m = 0.12f;
    // Eight large features across the tile (so the tile is 8 cloud scales wide), with the tile
    // turned off the compass axes: repeats lined up with the view show as rays to the horizon.
    m_clouds = Texture(9, 1);
    fillFractalNoise(m_clouds, look.cloud_seed, 8, 6, 0.55f);
    m_cloud_texel_m = look.cloud_scale_m / 64.0f;
    m_log2_field_texel = std::log2(m_field_texel_m);
    m_log2_detail_texel = std::log2(m_detail_texel_m);
    m_log2_cloud_texel = std::log2(m_cloud_texel_m);
    m_low.create(m_low_h, m_low_w, CV_8UC3);
}

Eigen::Vector3f Background::sky(const Ctx& ctx, const Eigen::Vector3f& d) const {
    const float s = std::max(0.0f, -d.z());  // sine of the elevation
    Eigen::Vector3f c = m_look.sky_horizon_rgb + (m_look.sky_zenith_rgb - m_look.sky_horizon_rgb) * std::min(1.0f, 1.15f * std::sqrt(s));
    const float cs = std::max(0.0f, d.dot(m_sun_ned));
    float p8 = cs * cs;
    p8 *= p8;
    p8 *= p8;
    float p64 = p8 * p8;
    p64 *= p64;
    p64 *= p64;
    float p512 = p64 * p64;
    p512 *= p512;
    p512 *= p512;
    // A broad brightening, a glare about 10 degrees across and a tight bloom round the disc.
    const float halo = m_look.sun_glow * (0.10f * p8 + 0.22f * p64 + 0.45f * p512);
    c += Eigen::Vector3f(1.0f, 0.95f, 0.85f) * halo;
    if (cs > kSunEdgeCos && m_look.sun_glow > 0.0f) {
        c += (Eigen::Vector3f::Constant(1.2f) - c) * smoothstep(kSunEdgeCos, kSunDiscCos, cs);
    }
    // Clouds go over the sun: thick ones hide it, their edges catch its light.
    if (m_look.cloud_cover > 0.0f && ctx.cloud_above_m > 0.0f && s > 1e-3f) {
        const float t = ctx.cloud_above_m / s;
        const float cn = (ctx.p_ned.x() + t * d.x()) / m_cloud_texel_m;
        const float ce = (ctx.p_ned.y() + t * d.y()) / m_cloud_texel_m;
        const float u = kCloudCos * cn - kCloudSin * ce;
        const float v = kCloudSin * cn + kCloudCos * ce;
        const float footprint_m = t * m_pixel_angle_rad / grazing(s);
        float n = 0.0f;
        const float lod = fastLog2(footprint_m + 1e-3f) - m_log2_cloud_texel;
        m_clouds.sample(u, v, lod, &n);
        const float thr = 0.78f - 0.6f * m_look.cloud_cover;
        // Filtered noise has less contrast; soften the edge with it, or far clouds turn to dots.
        const float soft = 0.12f + 0.06f * std::max(0.0f, lod - 1.0f);
        const float cover = smoothstep(thr + 0.06f - 0.5f * soft, thr + 0.06f + 0.5f * soft, n);
        if (cover > 0.0f) {
            const float thick = smoothstep(thr, thr + 0.4f, n);
            Eigen::Vector3f cloud = m_look.cloud_rgb * (1.0f - m_look.cloud_shadow * thick) + Eigen::Vector3f::Constant(0.6f * halo);
            // Far clouds fade into the horizon haze.
            const float fade = 1.0f - std::exp(-s * 14.0f);
            c += (cloud - c) * (cover * fade);
        }
    }
    return c;
}

Eigen::Vector3f Background::ground(const Ctx& ctx, const Eigen::Vector3f& d) const {
    const float down = std::max(d.z(), 1e-4f);  // sine of the depression below the horizon
    const float t = ctx.altitude_m / down;
    const float pn = ctx.p_ned.x() + t * d.x();
    const float pe = ctx.p_ned.y() + t * d.y();
    const float log2_footprint = fastLog2(t * m_pixel_angle_rad / grazing(down) + 1e-4f);
    float rgb[3];
    m_fields.sample(pn / m_field_texel_m, pe / m_field_texel_m, log2_footprint - m_log2_field_texel, rgb);
    Eigen::Vector3f c(rgb[0], rgb[1], rgb[2]);
    if (m_look.ground_detail > 0.0f) {
        float det = 0.5f;
        m_detail.sample(pn / m_detail_texel_m, pe / m_detail_texel_m, log2_footprint - m_log2_detail_texel, &det);
        c *= (1.0f + m_look.ground_detail * 0.7f * (det - 0.5f));
    }
    c *= ctx.ground_light;
    if (m_look.visibility_m > 0.0f) {
        const float haze = 1.0f - std::exp(-t / m_look.visibility_m);
        c += (m_look.sky_horizon_rgb - c) * haze;
    }
    return c;
}

Eigen::Vector3f Background::shade(const Eigen::Vector3f& p_ned, const Eigen::Vector3f& dir_ned) const {
    Ctx ctx;
    ctx.p_ned = p_ned;
    ctx.altitude_m = std::max(0.1f, -p_ned.z());
    ctx.cloud_above_m = m_look.cloud_altitude_m - ctx.altitude_m;
    ctx.ground_light = m_look.ground_brightness *
        (m_look.ambient + m_look.sun_strength * std::max(0.0f, -m_sun_ned.z()));
    return dir_ned.z() > 0.0f ? ground(ctx, dir_ned) : sky(ctx, dir_ned);
}

float Background::render(const world::CameraPose& pose, cv::Mat& bgr) {
    Ctx ctx;
    ctx.p_ned = pose.p_ned;
    ctx.altitude_m = std::max(0.1f, -pose.p_ned.z());
    ctx.cloud_above_m = m_look.cloud_altitude_m - ctx.altitude_m;
    ctx.ground_light = m_look.ground_brightness *
        (m_look.ambient + m_look.sun_strength * std::max(0.0f, -m_sun_ned.z()));
    const Eigen::Matrix3f r = pose.r_cam_to_ned;
    double sum = 0.0;
    size_t k = 0;
    for (int j = 0; j < m_low_h; ++j) {
        auto* row = m_low.ptr<uint8_t>(j);
        for (int i = 0; i < m_low_w; ++i, ++k) {
            const Eigen::Vector3f d = r * m_rays_cam[k];
            const Eigen::Vector3f c = d.z() > 0.0f ? ground(ctx, d) : sky(ctx, d);
            const float b = std::clamp(c.z(), 0.0f, 1.0f), g = std::clamp(c.y(), 0.0f, 1.0f), rr = std::clamp(c.x(), 0.0f, 1.0f);
            sum += static_cast<double>(0.11f * b + 0.59f * g + 0.3f * rr);
            row[3 * i + 0] = static_cast<uint8_t>(b * 255.0f + 0.5f);
            row[3 * i + 1] = static_cast<uint8_t>(g * 255.0f + 0.5f);
            row[3 * i + 2] = static_cast<uint8_t>(rr * 255.0f + 0.5f);
        }
    }
    if (m_downscale == 1) {
        m_low.copyTo(bgr);
    } else {
        cv::resize(m_low, bgr, cv::Size(m_camera.width_px, m_camera.height_px), 0.0, 0.0, cv::INTER_LINEAR);
    }
    return static_cast<float>(sum / static_cast<double>(k));
}

}  // namespace sim::render
