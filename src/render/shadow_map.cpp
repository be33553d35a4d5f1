// SPDX-License-Identifier: MIT
#include "donut/render/shadow_map.hpp"

#include <cmath>

namespace donut {
namespace {

// Texels kept empty around the bound, so the filter's taps around any point near the surface
// stay inside the map.
constexpr int kMarginTexels = 3;

}  // namespace

void ShadowMap::begin(Vec3d toward_light, double bound, double texel, double bias) {
  const Vec3d along = -1.0 * toward_light;
  // Any two directions across the light; the one least like it is crossed with it.
  const Vec3d least = std::abs(along.x) < 0.5 ? Vec3d{1.0, 0.0, 0.0} : Vec3d{0.0, 1.0, 0.0};
  const Vec3d across = normalized(cross(least, along));
  frame_.across = to_float(across);
  frame_.up = to_float(cross(along, across));
  frame_.along = to_float(along);
  const double per_unit = 1.0 / texel;
  frame_.per_unit = static_cast<float>(per_unit);
  frame_.origin = static_cast<float>(std::ceil(bound * per_unit) + kMarginTexels);
  frame_.size = 2 * static_cast<std::int32_t>(frame_.origin);
  frame_.spare = frame_.size * frame_.size;
  bias_ = static_cast<float>(bias);
  const auto texels = static_cast<std::size_t>(frame_.spare) + 1;
  if (depth_.size() < texels) {
    depth_.resize(texels);
  }
  std::fill(depth_.begin(), depth_.begin() + static_cast<std::ptrdiff_t>(texels), Raster::kEmpty);
}

float ShadowMap::occluded(std::int32_t x, std::int32_t y, float depth) const {
  const std::int32_t texel = y * frame_.size + x;
  return depth_[static_cast<std::size_t>(texel)] < depth - bias_ ? 1.0F : 0.0F;
}

float ShadowMap::light_reaching(Vec3f p) const {
  // The square two texels wide about the point covers parts of three texels each way: the first
  // by 1 - f, the second whole, the third by f.
  const float u = frame_.origin + dot(p, frame_.across) * frame_.per_unit - 1.0F;
  const float v = frame_.origin + dot(p, frame_.up) * frame_.per_unit - 1.0F;
  const auto size = static_cast<float>(frame_.size);
  if (!(u >= 0.0F && v >= 0.0F && u < size - 2.0F && v < size - 2.0F)) {
    return 1.0F;  // outside the bound: nothing there casts a shadow
  }
  const auto x = static_cast<std::int32_t>(u);
  const auto y = static_cast<std::int32_t>(v);
  const float fx = u - static_cast<float>(x);
  const float fy = v - static_cast<float>(y);
  const float wx[3] = {1.0F - fx, 1.0F, fx};
  const float wy[3] = {1.0F - fy, 1.0F, fy};
  const float depth = dot(p, frame_.along);
  float shadow = 0.0F;
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 3; ++column) {
      shadow += wx[column] * wy[row] * occluded(x + column, y + row, depth);
    }
  }
  return 1.0F - 0.25F * shadow;
}

void apply_shadows(const ShadowMap& map, const ScreenMapping& mapping, const float* fill,
                   Raster& raster) {
  // A pixel's point from its centre and depth: project() undone.
  const bool perspective = mapping.projection == Projection::Perspective;
  const auto distance = static_cast<float>(mapping.camera_distance);
  const auto per_x = static_cast<float>(1.0 / mapping.scale_x);
  const auto per_y = static_cast<float>(1.0 / mapping.scale_y);
  const auto center_x = static_cast<float>(mapping.center_x);
  const auto center_y = static_cast<float>(mapping.center_y);
  const float* depths = raster.depth_data();
  float* lights = raster.illumination_data();
  for (int y = 0; y < raster.height(); ++y) {
    const float on_plane_y = (center_y - (static_cast<float>(y) + 0.5F)) * per_y;
    for (int x = 0; x < raster.width(); ++x) {
      const std::size_t pixel = raster.index(x, y);
      const float depth = depths[pixel];
      const float base = fill == nullptr ? 0.0F : fill[pixel];
      if (depth == Raster::kEmpty || !(lights[pixel] > base)) {
        continue;  // nothing drawn, or nothing but the fill to take away
      }
      const float on_plane_x = (static_cast<float>(x) + 0.5F - center_x) * per_x;
      const float grow = perspective ? depth / distance : 1.0F;
      const Vec3f point{on_plane_x * grow, on_plane_y * grow,
                        perspective ? depth - distance : depth};
      lights[pixel] = base + map.light_reaching(point) * (lights[pixel] - base);
    }
  }
}

}  // namespace donut
