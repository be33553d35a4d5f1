#pragma once

#include <string_view>
#include <vector>

#include "donut/vec3.hpp"

namespace donut {

// The seed's light: from the viewer, so Ill = z - nz (section 5).
inline constexpr Vec3d kLightFromViewer{0.0, 0.0, -1.0};

// Directions towards the light, in view coordinates (x right, y up, z away from the viewer),
// that the l key steps through; the first is the seed's.
struct LightPreset {
  std::string_view name;
  Vec3d toward;  // unit
};
const std::vector<LightPreset>& light_presets();

}  // namespace donut
