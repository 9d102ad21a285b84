// SPDX-License-Identifier: MIT
#pragma once
#include "sim/render/Appearance.hpp"
#include "sim/render/Texture.hpp"

namespace sim::render {

// The ground's colour texture for a look: a tile of 64 fields (warped Voronoi cells) coloured
// from the ground kind's palette, with crop rows on farmland and dark hedgerows between fields.
// texel_m receives the size of one texel on the ground.
Texture makeGroundTexture(const Appearance& look, float& texel_m);

}  // namespace sim::render
