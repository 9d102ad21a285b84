// SPDX-License-Identifier: MIT
#include "sim/render/Texture.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sim::render {

uint32_t hash32(uint32_t x) {
    // lowbias32 (Wellons): good avalanche, no tables.
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

Texture::Texture(int size_log2, int channels) : m_channels(channels) {
    if (size_log2 < 1 || size_log2 > 12 || (channels != 1 && channels != 3)) {
        throw std::invalid_argument("Texture: size 2..4096, 1 or 3 channels");
    }
    Level l0;
    l0.size = 1 << size_log2;
    l0.data.assign(static_cast<size_t>(l0.size) * static_cast<size_t>(l0.size) * static_cast<size_t>(channels), 0.0f);
    m_levels.push_back(std::move(l0));
}

void Texture::buildMips() {
    m_levels.resize(1);
    const size_t c = static_cast<size_t>(m_channels);
    while (m_levels.back().size > 1) {
        const Level& src = m_levels.back();
        Level dst;
        dst.size = src.size / 2;
        dst.data.resize(static_cast<size_t>(dst.size) * static_cast<size_t>(dst.size) * c);
        const size_t ss = static_cast<size_t>(src.size);
        for (size_t y = 0; y < static_cast<size_t>(dst.size); ++y) {
            for (size_t x = 0; x < static_cast<size_t>(dst.size); ++x) {
                for (size_t k = 0; k < c; ++k) {
                    const float* s = src.data.data();
                    const float sum = s[((2 * y) * ss + 2 * x) * c + k] + s[((2 * y) * ss + 2 * x + 1) * c + k] +
                                      s[((2 * y + 1) * ss + 2 * x) * c + k] + s[((2 * y + 1) * ss + 2 * x + 1) * c + k];
                    dst.data[(y * static_cast<size_t>(dst.size) + x) * c + k] = 0.25f * sum;
                }
            }
        }
        m_levels.push_back(std::move(dst));
    }
}

template <int C>
void Texture::bilinear(const Level& level, float u, float v, float* out) const {
    // Texel centres sit at half-integers; clamp keeps the float-to-int conversion defined.
    const float x = std::clamp(u - 0.5f, -1e7f, 1e7f);
    const float y = std::clamp(v - 0.5f, -1e7f, 1e7f);
    const float xf = std::floor(x);
    const float yf = std::floor(y);
    const float ax = x - xf;
    const float ay = y - yf;
    const int mask = level.size - 1;
    const int x0 = static_cast<int>(xf) & mask;
    const int y0 = static_cast<int>(yf) & mask;
    const int x1 = (x0 + 1) & mask;
    const int y1 = (y0 + 1) & mask;
    constexpr int c = C;
    const float* d = level.data.data();
    const float* p00 = d + (y0 * level.size + x0) * c;
    const float* p01 = d + (y0 * level.size + x1) * c;
    const float* p10 = d + (y1 * level.size + x0) * c;
    const float* p11 = d + (y1 * level.size + x1) * c;
    for (int k = 0; k < c; ++k) {
        const float top = p00[k] + ax * (p01[k] - p00[k]);
        const float bottom = p10[k] + ax * (p11[k] - p10[k]);
        out[k] = top + ay * (bottom - top);
    }
}

void Texture::sample(float u, float v, float lod, float* out) const {
    if (m_channels == 3) {
        sampleC<3>(u, v, lod, out);
    } else {
        sampleC<1>(u, v, lod, out);
    }
}

template <int C>
void Texture::sampleC(float u, float v, float lod, float* out) const {
    const int top = static_cast<int>(m_levels.size()) - 1;
    const float l = std::clamp(lod, 0.0f, static_cast<float>(top));
    const int l0 = static_cast<int>(l);
    const float a = l - static_cast<float>(l0);
    const float s0 = 1.0f / static_cast<float>(1 << l0);
    bilinear<C>(m_levels[static_cast<size_t>(l0)], u * s0, v * s0, out);
    if (a <= 0.0f || l0 >= top) return;
    float hi[C];
    bilinear<C>(m_levels[static_cast<size_t>(l0 + 1)], u * s0 * 0.5f, v * s0 * 0.5f, hi);
    for (int k = 0; k < C; ++k) out[k] += a * (hi[k] - out[k]);
}

void fillFractalNoise(Texture& tex, uint32_t seed, int base_cells, int octaves, float persistence) {
    const int n = tex.size();
    float* t = tex.texels();
    const int c = tex.channels();
    std::vector<float> acc(static_cast<size_t>(n) * static_cast<size_t>(n), 0.0f);
    std::vector<float> lattice;
    std::vector<float> wx(static_cast<size_t>(n));
    std::vector<int> ix(static_cast<size_t>(n));
    float amp = 1.0f;
    for (int o = 0, cells = base_cells; o < octaves && cells <= n; ++o, cells *= 2, amp *= persistence) {
        const uint32_t oseed = hash32(seed * 0x9e3779b9U + static_cast<uint32_t>(o));
        const auto cs = static_cast<size_t>(cells);
        lattice.resize(cs * cs);
        for (size_t k = 0; k < lattice.size(); ++k) {
            lattice[k] = static_cast<float>(hash32(oseed ^ hash32(static_cast<uint32_t>(k)))) * (1.0f / 4294967296.0f);
        }
        // Lattice cell and smoothstep weight of every texel column (the same for rows).
        const float cell_texels = static_cast<float>(n) / static_cast<float>(cells);
        for (int x = 0; x < n; ++x) {
            const float f = (static_cast<float>(x) + 0.5f) / cell_texels;
            const int i = static_cast<int>(f);
            const float frac = f - static_cast<float>(i);
            ix[static_cast<size_t>(x)] = i;
            wx[static_cast<size_t>(x)] = frac * frac * (3.0f - 2.0f * frac);
        }
        for (int y = 0; y < n; ++y) {
            const auto j0 = static_cast<size_t>(ix[static_cast<size_t>(y)] % cells);
            const size_t j1 = (j0 + 1) % cs;
            const float ty = wx[static_cast<size_t>(y)];
            const float* r0 = lattice.data() + j0 * cs;
            const float* r1 = lattice.data() + j1 * cs;
            float* out = acc.data() + static_cast<size_t>(y) * static_cast<size_t>(n);
            for (int x = 0; x < n; ++x) {
                const auto i0 = static_cast<size_t>(ix[static_cast<size_t>(x)] % cells);
                const size_t i1 = (i0 + 1) % cs;
                const float tx = wx[static_cast<size_t>(x)];
                const float a = r0[i0] + tx * (r0[i1] - r0[i0]);
                const float b = r1[i0] + tx * (r1[i1] - r1[i0]);
                out[x] += amp * (a + ty * (b - a));
            }
        }
    }
    const auto [lo, hi] = std::minmax_element(acc.begin(), acc.end());
    const float scale = *hi > *lo ? 1.0f / (*hi - *lo) : 0.0f;
    for (size_t i = 0; i < acc.size(); ++i) {
        for (int k = 0; k < c; ++k) t[i * static_cast<size_t>(c) + static_cast<size_t>(k)] = (acc[i] - *lo) * scale;
    }
    tex.buildMips();
}

}  // namespace sim::render
