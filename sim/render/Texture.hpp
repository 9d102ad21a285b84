// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <vector>

namespace sim::render {

// A square, tileable, mip-mapped float texture with 1 or 3 channels. Sampling is trilinear and
// wraps, so a world-space texture never shows a seam and far-away ground averages out instead
// of aliasing into moire.
class Texture {
public:
    Texture() = default;
    Texture(int size_log2, int channels);

    int size() const { return m_levels.empty() ? 0 : m_levels[0].size; }
    int channels() const { return m_channels; }
    float* texels() { return m_levels[0].data.data(); }
    // Rebuilds the mip chain from level 0 by 2x2 averages (exact for tileable textures).
    void buildMips();
    // Trilinear sample at level-0 texel coordinates (u, v); lod = log2 of the footprint in
    // level-0 texels. Writes channels() floats to out.
    void sample(float u, float v, float lod, float* out) const;

private:
    struct Level {
        int size = 0;
        std::vector<float> data;
    };
    template <int C>
    void bilinear(const Level& level, float u, float v, float* out) const;
    template <int C>
    void sampleC(float u, float v, float lod, float* out) const;

    std::vector<Level> m_levels;
    int m_channels = 1;
};

// Tileable fractal value noise in [0, 1]: octaves of lattice noise starting at base_cells
// lattice cells across the tile, each octave twice as fine at persistence times the amplitude.
void fillFractalNoise(Texture& tex, uint32_t seed, int base_cells, int octaves, float persistence);

// 32-bit integer hash (used for lattice values and cell colours); deterministic everywhere.
uint32_t hash32(uint32_t x);

}  // namespace sim::render
