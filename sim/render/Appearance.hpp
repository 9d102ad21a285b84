// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include <Eigen/Core>

namespace sim::render {

// Everything that decides how a frame looks apart from the geometry: sky, clouds, sun, ground,
// light, haze and the camera's own effects. Colours are RGB in [0, 1]. One struct so that a
// dataset generator can draw a whole look from one seed (randomised()).
struct Appearance {
    // Sky: gradient by elevation from the horizon colour to the zenith colour.
    Eigen::Vector3f sky_zenith_rgb = Eigen::Vector3f(0.22f, 0.42f, 0.78f);
    Eigen::Vector3f sky_horizon_rgb = Eigen::Vector3f(0.70f, 0.80f, 0.90f);
    // Sun: direction (azimuth from north towards east, elevation above the horizon).
    float sun_azimuth_rad = 0.6f;
    float sun_elevation_rad = 0.55f;
    float sun_glow = 1.0f;  // strength of the disc's halo in the sky (0 = none)
    // Clouds: a layer at cloud_altitude_m above the ground; cover 0 = clear, 1 = overcast.
    float cloud_cover = 0.45f;
    float cloud_altitude_m = 1200.0f;
    float cloud_scale_m = 900.0f;  // size of the larger cloud features
    Eigen::Vector3f cloud_rgb = Eigen::Vector3f(0.96f, 0.96f, 0.97f);
    float cloud_shadow = 0.35f;  // how much darker the thick parts are underneath
    uint32_t cloud_seed = 11;
    // Ground: patchwork of fields (field_size_m across) from a palette, with fine texture.
    enum class GroundKind : uint8_t { kFarmland, kGrassland, kDesert, kSnow, kPlain };
    GroundKind ground_kind = GroundKind::kFarmland;
    float field_size_m = 60.0f;
    float ground_detail = 1.0f;  // contrast of the fine texture (0 = none)
    float ground_brightness = 1.0f;
    uint32_t ground_seed = 23;
    // Light on the ground and on objects: sky ambient plus Lambert sun.
    float ambient = 0.45f;
    float sun_strength = 0.75f;
    // Aerial perspective: distance at which the ground is ~63 % haze; <= 0 turns haze off.
    float visibility_m = 2500.0f;
    // Camera effects, applied in this order after the scene is drawn.
    float exposure_s = 1.0f / 250.0f;  // motion blur length = angular rate x exposure time
    bool motion_blur = true;
    float exposure_ev = 0.0f;          // fixed gain, 2^ev
    float exposure_wobble_ev = 0.0f;   // slow seeded drift of the gain over time (amplitude)
    float auto_exposure = 0.0f;        // 0 = off, 1 = full: gain pulls the scene mean to 0.45
    float vignetting = 0.25f;          // brightness loss in the corners (0 = none)
    float noise_sigma = 2.5f;          // Gaussian sensor noise, 8-bit levels (0 = none)
    int jpeg_quality = 85;             // 0 = no JPEG round trip
    uint32_t effects_seed = 5;

    // A plain look for tests: flat sky and flat ground of fixed colours, no clouds, sun, haze
    // or camera effects.
    static Appearance plain();
    // A random but plausible look; the same seed always gives the same look.
    static Appearance randomised(uint32_t seed);
};

}  // namespace sim::render
