// SPDX-License-Identifier: MIT
#include "sim/render/GroundTexture.hpp"

#include <array>
#include <cmath>

namespace sim::render {
namespace {

using Rgb = std::array<float, 3>;
constexpr int kSizeLog2 = 9;
constexpr int kCellsAcross = 8;  // 64 fields per tile

struct Palette {
    const Rgb* colours;
    size_t count;
};

constexpr Rgb kFarmland[] = {{0.25f, 0.36f, 0.15f}, {0.33f, 0.44f, 0.19f}, {0.60f, 0.54f, 0.30f}, {0.42f, 0.33f, 0.22f},
                             {0.45f, 0.50f, 0.24f}, {0.20f, 0.28f, 0.13f}, {0.52f, 0.47f, 0.33f}};
constexpr Rgb kGrassland[] = {{0.24f, 0.36f, 0.15f}, {0.30f, 0.42f, 0.18f}, {0.18f, 0.27f, 0.12f},
                              {0.36f, 0.45f, 0.22f}, {0.14f, 0.22f, 0.10f}};
constexpr Rgb kDesert[] = {{0.76f, 0.65f, 0.47f}, {0.70f, 0.58f, 0.42f}, {0.55f, 0.47f, 0.38f},
                           {0.80f, 0.70f, 0.55f}, {0.64f, 0.52f, 0.38f}};
constexpr Rgb kSnow[] = {{0.92f, 0.93f, 0.95f}, {0.85f, 0.87f, 0.90f}, {0.40f, 0.38f, 0.36f},
                         {0.78f, 0.80f, 0.84f}, {0.95f, 0.95f, 0.97f}};
constexpr Rgb kPlain[] = {{0.33f, 0.40f, 0.24f}};

template <size_t N>
constexpr Palette paletteFrom(const Rgb (&p)[N]) {
    return Palette{p, N};
}

Palette paletteOf(Appearance::GroundKind kind) {
    switch (kind) {
        case Appearance::GroundKind::kFarmland: return paletteFrom(kFarmland);
        case Appearance::GroundKind::kGrassland: return paletteFrom(kGrassland);
        case Appearance::GroundKind::kDesert: return paletteFrom(kDesert);
        case Appearance::GroundKind::kSnow: return paletteFrom(kSnow);
        case Appearance::GroundKind::kPlain: break;
    }
    return paletteFrom(kPlain);
}

float unitHash(uint32_t seed, uint32_t i) { return static_cast<float>(hash32(seed ^ hash32(i))) / 4294967296.0f; }

struct Cell {
    float x, y;       // seed point, texels
    Rgb rgb;          // field colour
    float stripe_cos, stripe_sin, stripe_period;  // crop rows
};

std::vector<Cell> makeCells(const Appearance& look, int n) {
    const Palette palette = paletteOf(look.ground_kind);
    std::vector<Cell> cells;
    const float cell = static_cast<float>(n) / kCellsAcross;
    for (uint32_t j = 0; j < kCellsAcross; ++j) {
        for (uint32_t i = 0; i < kCellsAcross; ++i) {
            const uint32_t id = j * kCellsAcross + i;
            Cell c;
            c.x = (static_cast<float>(i) + 0.15f + 0.7f * unitHash(look.ground_seed, 4 * id)) * cell;
            c.y = (static_cast<float>(j) + 0.15f + 0.7f * unitHash(look.ground_seed, 4 * id + 1)) * cell;
            const auto pick = static_cast<size_t>(unitHash(look.ground_seed, 4 * id + 2) * static_cast<float>(palette.count));
            const bool plain = look.ground_kind == Appearance::GroundKind::kPlain;
            const float jitter = plain ? 1.0f : 0.9f + 0.2f * unitHash(look.ground_seed, 4 * id + 3);
            for (int k = 0; k < 3; ++k) c.rgb[static_cast<size_t>(k)] = palette.colours[pick % palette.count][static_cast<size_t>(k)] * jitter;
            const float ang = 3.14159f * unitHash(look.ground_seed, 1000 + id);
            c.stripe_cos = std::cos(ang);
            c.stripe_sin = std::sin(ang);
            c.stripe_period = 3.0f + 4.0f * unitHash(look.ground_seed, 2000 + id);
            cells.push_back(c);
        }
    }
    return cells;
}

// Wrapped difference on a tile of n texels.
float wrapDelta(float d, float n) {
    if (d > 0.5f * n) return d - n;
    if (d < -0.5f * n) return d + n;
    return d;
}

// The cell nearest to (px, py) and the squared distances to the nearest two seeds. Seeds sit
// one per grid cell, so the nearest two lie in the 3x3 grid cells around the point.
const Cell* nearestTwo(const std::vector<Cell>& cells, float px, float py, float nf, float& d1, float& d2) {
    const float cell_texels = nf / kCellsAcross;
    d1 = d2 = 1e9f;
    const Cell* best = &cells[0];
    const int gx = static_cast<int>(std::floor(px / cell_texels));
    const int gy = static_cast<int>(std::floor(py / cell_texels));
    for (int oy = -1; oy <= 1; ++oy) {
        for (int ox = -1; ox <= 1; ++ox) {
            const int cx = ((gx + ox) % kCellsAcross + kCellsAcross) % kCellsAcross;
            const int cy = ((gy + oy) % kCellsAcross + kCellsAcross) % kCellsAcross;
            const Cell& c = cells[static_cast<size_t>(cy * kCellsAcross + cx)];
            const float dx = wrapDelta(px - c.x, nf);
            const float dy = wrapDelta(py - c.y, nf);
            const float d = dx * dx + dy * dy;
            if (d < d1) {
                d2 = d1;
                d1 = d;
                best = &c;
            } else if (d < d2) {
                d2 = d;
            }
        }
    }
    return best;
}

}  // namespace

Texture makeGroundTexture(const Appearance& look, float& texel_m) {
    Texture tex(kSizeLog2, 3);
    const int n = tex.size();
    const auto nf = static_cast<float>(n);
    texel_m = look.field_size_m * kCellsAcross / nf;
    const std::vector<Cell> cells = makeCells(look, n);
    Texture warp(7, 1);
    fillFractalNoise(warp, look.ground_seed ^ 0xabcdU, 4, 4, 0.5f);
    // Patchiness inside fields (wet and dry ground, thin crops) on a scale of tens of metres.
    Texture patches(7, 1);
    fillFractalNoise(patches, look.ground_seed ^ 0x5eedU, 8, 4, 0.6f);
    const bool plain = look.ground_kind == Appearance::GroundKind::kPlain;
    const bool striped = look.ground_kind == Appearance::GroundKind::kFarmland;
    float* t = tex.texels();
    for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
            float w[1];
            // Domain warp bends the straight Voronoi borders into field-like edges.
            warp.sample(static_cast<float>(x) * 0.25f, static_cast<float>(y) * 0.25f, 0.0f, w);
            const float px = static_cast<float>(x) + 18.0f * (w[0] - 0.5f);
            const float py = static_cast<float>(y) + 18.0f * (w[0] - 0.5f) * -0.7f;
            float d1 = 0.0f, d2 = 0.0f;
            const Cell* best = nearestTwo(cells, px, py, nf, d1, d2);
            float shade = 1.0f;
            if (striped) {
                const float s = (px * best->stripe_cos + py * best->stripe_sin) / best->stripe_period;
                shade *= 1.0f + 0.07f * std::sin(6.2831853f * s);
            }
            // Dark hedgerow where the nearest two cells are about equally near.
            const float border = std::sqrt(d2) - std::sqrt(d1);
            if (border < 1.6f && !plain) shade *= 0.6f + 0.25f * border;
            float patch[1];
            patches.sample(static_cast<float>(x) * 0.25f, static_cast<float>(y) * 0.25f, 0.0f, patch);
            shade *= 1.0f + look.ground_detail * 0.45f * (patch[0] - 0.5f);
            float* p = t + (static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x)) * 3;
            for (size_t k = 0; k < 3; ++k) p[k] = plain ? best->rgb[k] : best->rgb[k] * shade;
        }
    }
    tex.buildMips();
    return tex;
}

}  // namespace sim::render
