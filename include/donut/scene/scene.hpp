// SPDX-License-Identifier: MIT
#pragma once

#include "donut/math/vec3.hpp"
#include "donut/scene/lighting.hpp"
#include "donut/scene/projection.hpp"

namespace donut {

// What the rasterizer needs besides the cloud: where the picture lands and how it is lit. The
// model hands one out (Model::scene()) without knowing the rasterizer.
struct Scene {
  ScreenMapping mapping;
  Vec3d toward_light = kLightFromViewer;  // unit vector from the surface towards the light
  double ambient = 0.0;                   // see surface_brightness()
  double specular = 0.0;
  bool shadows = false;  // the torus shades itself: where it blocks the light, the fill alone

  // The seed's lighting alone: each pixel keeps n . L, negative where it faces away.
  bool plain_light() const { return ambient == 0.0 && specular == 0.0; }
};

}  // namespace donut
