// SPDX-License-Identifier: MIT
#include "sim/render/Appearance.hpp"

#include <algorithm>
#include <random>

#include "sim/world/Draws.hpp"

namespace sim::render {

Appearance Appearance::plain() {
    Appearance a;
    a.sky_zenith_rgb = Eigen::Vector3f(0.55f, 0.70f, 0.90f);
    a.sky_horizon_rgb = a.sky_zenith_rgb;
    a.sun_glow = 0.0f;
    a.cloud_cover = 0.0f;
    a.ground_kind = GroundKind::kPlain;
    a.ground_detail = 0.0f;
    a.visibility_m = 0.0f;
    a.motion_blur = false;
    a.vignetting = 0.0f;
    a.noise_sigma = 0.0f;
    a.jpeg_quality = 0;
    return a;
}

Appearance Appearance::randomised(uint32_t seed) {
    std::mt19937 rng(seed);
    // One draw per statement (Draws says why): the sky's colours once came out different
    // under GCC and Clang because three draws sat in one constructor call.
    sim::world::Draws draws(rng);
    Appearance a;
    a.cloud_cover = draws.unit() < 0.15f ? 0.0f : draws.uniform(0.05f, 1.0f);
    const float overcast = std::max(0.0f, (a.cloud_cover - 0.6f) / 0.4f);
    a.sun_elevation_rad = draws.uniform(0.06f, 1.2f);
    a.sun_azimuth_rad = draws.uniform(0.0f, 6.2831853f);
    const float low_sun = std::max(0.0f, 1.0f - a.sun_elevation_rad / 0.35f);  // golden hour
    const Eigen::Vector3f clear_zenith =
        draws.within(Eigen::Vector3f(0.12f, 0.3f, 0.65f), Eigen::Vector3f(0.3f, 0.5f, 0.9f));
    const Eigen::Vector3f grey = Eigen::Vector3f::Constant(draws.uniform(0.5f, 0.75f));
    a.sky_zenith_rgb = clear_zenith + overcast * (grey - clear_zenith);
    const Eigen::Vector3f warm(0.95f, 0.72f, 0.5f);
    Eigen::Vector3f horizon =
        draws.within(Eigen::Vector3f(0.62f, 0.74f, 0.85f), Eigen::Vector3f(0.8f, 0.86f, 0.95f));
    horizon += low_sun * (warm - horizon);
    a.sky_horizon_rgb = horizon + overcast * (grey * 1.1f - horizon);
    a.sun_glow = (1.0f - overcast) * draws.uniform(0.5f, 1.2f);
    a.cloud_altitude_m = draws.uniform(500.0f, 3000.0f);
    a.cloud_scale_m = draws.uniform(500.0f, 1500.0f);
    a.cloud_rgb = Eigen::Vector3f::Constant(draws.uniform(0.85f, 1.0f)) +
                  low_sun * Eigen::Vector3f(0.0f, -0.08f, -0.15f);
    a.cloud_shadow = draws.uniform(0.15f, 0.5f);
    a.cloud_seed = static_cast<uint32_t>(rng());
    a.ground_kind = static_cast<GroundKind>(rng() % 4u);
    a.field_size_m = draws.uniform(20.0f, 150.0f);
    a.ground_detail = draws.uniform(0.3f, 1.3f);
    a.ground_brightness = draws.uniform(0.7f, 1.2f);
    a.ground_seed = static_cast<uint32_t>(rng());
    a.ambient = draws.uniform(0.35f, 0.6f) + 0.15f * overcast;
    a.sun_strength = (1.0f - 0.8f * overcast) * draws.uniform(0.5f, 0.9f);
    a.visibility_m = draws.uniform(700.0f, 6000.0f);
    a.exposure_s = 1.0f / draws.uniform(60.0f, 1000.0f);
    a.motion_blur = draws.unit() < 0.8f;
    a.exposure_ev = draws.uniform(-0.7f, 0.7f);
    a.exposure_wobble_ev = draws.uniform(0.0f, 0.3f);
    a.auto_exposure = draws.uniform(0.0f, 0.7f);
    a.vignetting = draws.uniform(0.0f, 0.45f);
    a.noise_sigma = draws.uniform(0.5f, 7.0f);
    a.jpeg_quality = draws.unit() < 0.25f ? 0 : static_cast<int>(draws.uniform(35.0f, 95.0f));
    a.effects_seed = static_cast<uint32_t>(rng());
    return a;
}

}  // namespace sim::render
