// SPDX-License-Identifier: MIT
#include "donut/scene/lighting.hpp"

#include <algorithm>
#include <cmath>

namespace donut {

const std::vector<LightPreset>& light_presets() {
  static const std::vector<LightPreset> presets = {
      {"front", kLightFromViewer},
      {"above", normalized(Vec3d{0.0, 1.0, -1.0})},  // donut.c's
      {"upper-left", normalized(Vec3d{-1.0, 1.0, -1.0})},
      {"right", normalized(Vec3d{1.0, 0.0, -0.4})},
      // Lit from behind, every visible point faces away: the ambient fill shows the shape.
      {"behind", Vec3d{0.0, 0.0, 1.0}},
  };
  return presets;
}

int find_light_preset(Vec3d toward) {
  const auto& presets = light_presets();
  const auto preset = std::find_if(presets.begin(), presets.end(), [toward](const LightPreset& p) {
    return length(p.toward - toward) < 1e-9;
  });
  return preset == presets.end() ? -1 : static_cast<int>(preset - presets.begin());
}

double light_ambient(Vec3d toward_light) {
  // The sine of half the angle between the light and the viewer's direction.
  const double away = (1.0 - dot(toward_light, kLightFromViewer)) / 2.0;
  return kMostAmbient * std::sqrt(std::clamp(away, 0.0, 1.0));
}

Vec3d half_vector(Vec3d toward_light) {
  const Vec3d sum = toward_light + kLightFromViewer;
  const double size = length(sum);
  return size < 1e-9 ? Vec3d{} : (1.0 / size) * sum;
}

double surface_brightness(Vec3d normal, Vec3d toward_light, double ambient, double specular) {
  const double diffuse = dot(normal, toward_light);
  if (ambient == 0.0 && specular == 0.0) {
    return diffuse;
  }
  const double fill = std::max(0.0, dot(normal, kLightFromViewer));
  const double highlight =
      std::pow(std::max(0.0, dot(normal, half_vector(toward_light))), kShininess);
  return ambient * fill + (1.0 - ambient) * std::max(0.0, diffuse) + specular * highlight;
}

}  // namespace donut
