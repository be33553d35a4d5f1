// SPDX-License-Identifier: MIT
#pragma once

// What the rasterizers' inner loops share (the torus's, the grid's and the triangles'): where a
// turned sample lands in the raster and how it is lit, in float and without branches, so that
// the loops around them vectorise. For render/ only.

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "donut/math/vec3.hpp"
#include "donut/render/raster.hpp"
#include "donut/scene/lighting.hpp"
#include "donut/scene/scene.hpp"

#if defined(__x86_64__) || defined(__i386__)
#define DONUT_HAS_AVX2_PASS 1  // the passes are built for AVX2 too (project_strip_avx2)
#endif

namespace donut {

// Whether the passes may take their AVX2 builds here (never off x86).
bool processor_has_avx2();

// The screen mapping and the raster, in float.
struct SampleScreen {
  float camera_distance;  // 0 in orthographic
  float center_x, center_y, scale_x, scale_y;
  float width, height;
  std::int32_t stride;
  std::int32_t spare_pixel;
};

inline SampleScreen sample_screen(const ScreenMapping& mapping, const Raster& raster) {
  return {static_cast<float>(mapping.projection == Projection::Perspective ? mapping.camera_distance
                                                                           : 0.0),
          static_cast<float>(mapping.center_x),
          static_cast<float>(mapping.center_y),
          static_cast<float>(mapping.scale_x),
          static_cast<float>(mapping.scale_y),
          static_cast<float>(raster.width()),
          static_cast<float>(raster.height()),
          raster.width(),
          static_cast<std::int32_t>(raster.spare_pixel())};
}

// The pixel that turned point (px, py), `shrink` its perspective's scale (1 in orthographic),
// lands in, or the raster's spare pixel when it falls outside or `keep` is false.
[[gnu::always_inline]] inline std::int32_t pixel_of(const SampleScreen& screen, float px, float py,
                                                    float shrink, bool keep) {
  const float column = screen.center_x + px * shrink * screen.scale_x;
  const float row = screen.center_y - py * shrink * screen.scale_y;
  const bool inside =
      keep & (column >= 0.0F) & (row >= 0.0F) & (column < screen.width) & (row < screen.height);
  // Clamped so that the conversion to int is defined whatever the sample.
  const auto x = static_cast<std::int32_t>(std::min(std::max(column, 0.0F), screen.width - 1.0F));
  const auto y = static_cast<std::int32_t>(std::min(std::max(row, 0.0F), screen.height - 1.0F));
  return inside ? y * screen.stride + x : screen.spare_pixel;
}

// The scene's light, in float.
struct SampleLight {
  Vec3f toward;
  Vec3f half;  // Blinn-Phong's half vector
  float ambient, specular;
};

inline SampleLight sample_light(const Scene& scene) {
  return {to_float(scene.toward_light), to_float(half_vector(scene.toward_light)),
          static_cast<float>(scene.ambient), static_cast<float>(scene.specular)};
}

// The light of a sample of turned unit normal (nx, ny, nz), the viewer looking along +z:
// surface_brightness() in float. Shaded, the ambient fill from the viewer's side, the diffuse
// part and the highlight, with `fill` set to the fill alone (what a shadow leaves); plain, the
// seed's n . L, and `fill` is left as it is.
template <bool kShaded>
[[gnu::always_inline]] inline float shade(const SampleLight& light, float nx, float ny, float nz,
                                          float& fill) {
  const float diffuse = nx * light.toward.x + ny * light.toward.y + nz * light.toward.z;
  if constexpr (kShaded) {
    float highlight = std::max(0.0F, nx * light.half.x + ny * light.half.y + nz * light.half.z);
    static_assert(kShininess == 32, "five squarings");
    for (int square = 0; square < 5; ++square) {
      highlight *= highlight;
    }
    fill = light.ambient * std::max(0.0F, -nz);
    return fill + (1.0F - light.ambient) * std::max(0.0F, diffuse) + light.specular * highlight;
  } else {
    return diffuse;
  }
}

// The same without the fill.
template <bool kShaded>
[[gnu::always_inline]] inline float shade(const SampleLight& light, float nx, float ny, float nz) {
  float fill = 0.0F;
  return shade<kShaded>(light, nx, ny, nz, fill);
}

// The nearest sample in each pixel wins. Samples that land nowhere go to the spare pixel, so the
// only branch is the depth test, which is well predicted: along a strip, depth changes smoothly.
// (A branch-free select measured slower: it chains each store to the next load.)
inline void depth_test(const std::int32_t* __restrict pixels, const float* __restrict depths,
                       const float* __restrict lights, std::size_t length,
                       float* __restrict raster_depth, float* __restrict raster_light) {
  for (std::size_t k = 0; k < length; ++k) {
    const std::int32_t pixel = pixels[k];
    if (depths[k] < raster_depth[pixel]) {
      raster_depth[pixel] = depths[k];
      raster_light[pixel] = lights[k];
    }
  }
}

}  // namespace donut
