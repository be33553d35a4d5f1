#include "donut/lighting.hpp"

namespace donut {

const std::vector<LightPreset>& light_presets() {
  static const std::vector<LightPreset> presets = {
      {"front", kLightFromViewer},
      {"above", normalized(Vec3d{0.0, 1.0, -1.0})},  // donut.c's
      {"upper-left", normalized(Vec3d{-1.0, 1.0, -1.0})},
      {"right", normalized(Vec3d{1.0, 0.0, -0.4})},
      {"behind", Vec3d{0.0, 0.0, 1.0}},  // only the silhouette, in the dimmest glyph
  };
  return presets;
}

}  // namespace donut
