#pragma once

#include "donut/angles.hpp"
#include "donut/projection.hpp"
#include "donut/raster.hpp"
#include "donut/torus.hpp"
#include "donut/vec3.hpp"

namespace donut {

// The seed's light: from the viewer, so Ill = z - nz (section 5).
inline constexpr Vec3d kLightFromViewer{0.0, 0.0, -1.0};

struct Scene {
  ScreenMapping mapping;
  Vec3d toward_light = kLightFromViewer;  // unit vector from the surface towards the light
};

// Draws the pristine cloud turned by T(angles) into `raster`: in each pixel the nearest sample
// wins, then it is lit. Samples facing away from the viewer are skipped: on a closed surface a
// nearer front-facing sample always hides them. Transforms once per ring (see PristineCloud).
void rasterize(const PristineCloud& cloud, const EulerAngles& angles, const Scene& scene,
               Raster& raster);

// The same picture by the seed's method, point by point: each sample's point and normal point go
// through T and the illumination is their difference. Slower; kept to check `rasterize`.
void rasterize_per_sample(const PristineCloud& cloud, const EulerAngles& angles,
                          const Scene& scene, Raster& raster);

}  // namespace donut
