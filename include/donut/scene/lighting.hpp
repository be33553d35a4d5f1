// SPDX-License-Identifier: MIT
#pragma once

#include <string_view>
#include <vector>

#include "donut/math/vec3.hpp"

namespace donut {

// The seed's light: from the viewer, so Ill = z - nz (section 5).
inline constexpr Vec3d kLightFromViewer{0.0, 0.0, -1.0};
// How tight the specular highlight is (Blinn-Phong's exponent).
inline constexpr int kShininess = 32;

// Directions towards the light, in view coordinates (x right, y up, z away from the viewer),
// that the l key steps through; the first is the seed's.
struct LightPreset {
  std::string_view name;
  Vec3d toward;  // unit
};
const std::vector<LightPreset>& light_presets();

// The preset whose direction `toward` (unit) is, or -1.
int find_light_preset(Vec3d toward);

// How bright a surface point with unit normal `normal` is, the reference the rasterizer's
// single-precision path is checked against. Without ambient and specular light this is the
// seed's n . L, negative where the point faces away from the light; with them it is
//   ambient * max(0, n . V) + (1 - ambient) * max(0, n . L) + specular * max(0, n . H)^kShininess
// where V points at the viewer and H halves the angle between L and V (Blinn-Phong).
double surface_brightness(Vec3d normal, Vec3d toward_light, double ambient, double specular);

// The ambient fill a light brings unless --ambient says otherwise, so that the side it leaves
// dark still shows its shape: none for the seed's light from the viewer, which leaves no visible
// side dark, rising with the angle between the light and the viewer's direction as the share of
// the visible surface it leaves dark does, to kMostAmbient for a light from behind.
inline constexpr double kMostAmbient = 0.35;
double light_ambient(Vec3d toward_light);

// Blinn-Phong's half vector for a light and a viewer straight ahead; zero when the light is
// exactly behind the donut, where there is no highlight to see.
Vec3d half_vector(Vec3d toward_light);

}  // namespace donut
