// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>

namespace donut {

// Light as the eye sees it. The raster holds linear intensities: n . L, the ambient fill and the
// highlight added as light adds, 0 (unlit) to kBrightest (a full highlight on full light). Each
// pixel's intensity goes through the tone curve to the luminance shown; a cell's pixels are
// averaged as luminances, as light mixes; only then does the average become a shade, 0 to 255,
// its perceived lightness, which picks a palette colour (their lightness rises in equal
// perceptual steps) or the share of pixels the monochrome dither draws. The text mode's glyphs
// still come from the intensity itself, as the seed's do.
inline constexpr float kBrightest = 2.0F;

// The tone curve: the luminance shown (0 to 1) for an intensity. A front light is flat where
// it is brightest (the cosine of a small angle hardly changes), so the curve follows the angle
// between the surface and the light rather than its cosine, and the brightest part of the
// surface keeps its gradation; diffuse light alone stays below the palette's top, which only a
// highlight reaches.
double displayed_luminance(double intensity);
// The perceived lightness (0 to 1) of a luminance: the OKLab lightness of a gray with it, as
// the palettes' lightness is measured. Luminance 0.5 is L* 76 (of 100 at 1), not 50.
double lightness_of_luminance(double luminance);

// The same through tables, per pixel: luminances as 16-bit codes (0 to 65535 for 0 to 1) that
// average as luminances do, and a code's lightness as a shade (0 to 255).
inline constexpr int kLuminanceCodeTop = 65535;
std::uint16_t luminance_code(float intensity);
std::uint8_t shade_of_luminance(std::uint16_t code);
inline std::uint8_t perceived_shade(float intensity) {
  return shade_of_luminance(luminance_code(intensity));
}

}  // namespace donut
