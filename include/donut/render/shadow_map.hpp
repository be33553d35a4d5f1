// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "donut/math/vec3.hpp"
#include "donut/render/raster.hpp"
#include "donut/scene/projection.hpp"

namespace donut {

// Where a directional light is blocked, found from the same turned samples the picture is drawn
// from: each is projected along the light into a depth buffer (light space: u and v across the
// rays, depth along them, smaller nearer the light), and a visible point is in shadow where the
// map holds a surface nearer the light than the point by more than a bias. The test is made at
// the 3x3 texels around the point and weighted by how much of a 2x2-texel square about it each
// covers (percentage-closer filtering), so the edge is soft, two texels wide, and moves smoothly
// as the surface turns instead of flickering from texel to texel.
//
// It takes world points, so any path that draws samples can feed it. A closed surface should add
// only its samples that face away from the light: along a ray from a lit point towards the light
// the nearest such sample is then an occluder's far side, or nothing, and the lit surface never
// meets itself in the map (no shadow acne); its own back is a tube's thickness behind it. An open
// surface adds every sample and relies on the bias.
class ShadowMap {
 public:
  // The light-space frame, in float for the callers' inner loops.
  struct Frame {
    Vec3f across;            // u
    Vec3f up;                // v
    Vec3f along;             // the way the light travels: depth = p . along
    float origin = 0.0F;     // the texel coordinate of the world origin, both ways
    float per_unit = 0.0F;   // texels per world unit
    std::int32_t size = 0;   // texels each way
    std::int32_t spare = 0;  // the texel past the end that takes samples landing nowhere
  };

  // Starts a frame and empties the map: light towards `toward_light` (unit), every occluder
  // within `bound` of the origin, texels `texel` world units wide, `bias` in world units.
  // Allocates only when the map grows.
  void begin(Vec3d toward_light, double bound, double texel, double bias);
  const Frame& frame() const { return frame_; }

  // The texel that light-space point (u, v) falls in, or the spare one; no branches, so that
  // the callers' loops vectorise.
  static std::int32_t texel_in(const Frame& frame, float u, float v) {
    const float column = frame.origin + u * frame.per_unit;
    const float row = frame.origin + v * frame.per_unit;
    const auto size = static_cast<float>(frame.size);
    const bool inside = (column >= 0.0F) & (row >= 0.0F) & (column < size) & (row < size);
    const auto x = static_cast<std::int32_t>(std::min(std::max(column, 0.0F), size - 1.0F));
    const auto y = static_cast<std::int32_t>(std::min(std::max(row, 0.0F), size - 1.0F));
    return inside ? y * frame.size + x : frame.spare;
  }
  // Adds an occluder at world point p.
  void add(Vec3f p) {
    const std::int32_t texel = texel_in(frame_, dot(p, frame_.across), dot(p, frame_.up));
    depth_[static_cast<std::size_t>(texel)] =
        std::min(depth_[static_cast<std::size_t>(texel)], dot(p, frame_.along));
  }
  // For inner loops that find texels and depths in a pass of their own: the nearest wins.
  float* depth_data() { return depth_.data(); }

  // How much of the light reaches world point p: 1 lit, 0 in shadow, between on the soft edge.
  float light_reaching(Vec3f p) const;

 private:
  float occluded(std::int32_t x, std::int32_t y, float depth) const;

  Frame frame_;
  float bias_ = 0.0F;
  std::vector<float> depth_;
};

// Shadows a drawn raster: each covered pixel's point, from its centre and depth through
// `mapping`, keeps its fill light, `fill[pixel]` (none when null), and the share of the rest of
// its light that map.light_reaching() gives it; a pixel with no light beyond the fill is left as
// it is.
void apply_shadows(const ShadowMap& map, const ScreenMapping& mapping, const float* fill,
                   Raster& raster);

}  // namespace donut
