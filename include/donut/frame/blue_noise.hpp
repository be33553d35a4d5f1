// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

namespace donut {

// The blue-noise threshold map of the monochrome dither: kBlueNoiseSize x kBlueNoiseSize ranks,
// each of 0 .. kBlueNoiseSize^2 - 1 once, made by the void-and-cluster method (Ulichney, 1993)
// on first use. Drawing the pixels whose rank is below n gives n pixels spread evenly, with no
// clumps and no repeating texture at any n: a flat shade dithers into fine grain, where a 4x4
// Bayer matrix shows checkers and bricks. The map tiles the plane.
inline constexpr int kBlueNoiseSize = 64;

// The rank at (x, y), any integers (the map repeats every kBlueNoiseSize pixels).
std::uint16_t blue_noise_rank(int x, int y);

}  // namespace donut
