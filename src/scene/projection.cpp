// SPDX-License-Identifier: MIT
#include "donut/scene/projection.hpp"

#include <algorithm>
#include <cmath>

#include "donut/surface/torus.hpp"

namespace donut {

double bounding_radius(double major_radius) {
  return major_radius + kTubeRadius;
}

double camera_distance(double major_radius) {
  return camera_distance_for_sphere(bounding_radius(major_radius));
}

double camera_distance_for_sphere(double radius) {
  return kCameraDistanceFactor * radius;
}

double silhouette_radius(double major_radius, Projection projection) {
  // The torus touches its bounding sphere along the outer equator, and some orientation puts that
  // equator on the sphere's silhouette cone.
  return silhouette_radius_of_sphere(bounding_radius(major_radius), projection);
}

double silhouette_radius_of_sphere(double rho, Projection projection) {
  if (projection == Projection::Orthographic) {
    return rho;
  }
  // The silhouette cone's radius on the plane z = 0 is rho D / sqrt(D^2 - rho^2).
  const double d = camera_distance_for_sphere(rho);
  return rho * d / std::sqrt(d * d - rho * rho);
}

ProjectedPoint ScreenMapping::project(Vec3d point) const {
  double perspective = 1.0;
  double depth = point.z;
  if (projection == Projection::Perspective) {
    depth = point.z + camera_distance;
    perspective = camera_distance / depth;
  }
  return {center_x + point.x * perspective * scale_x, center_y - point.y * perspective * scale_y,
          depth};
}

Ray ScreenMapping::ray_through(double x, double y) const {
  const Vec3d on_plane{(x - center_x) / scale_x, (center_y - y) / scale_y, 0.0};
  if (projection == Projection::Orthographic) {
    return {on_plane - Vec3d{0.0, 0.0, 1e3}, {0.0, 0.0, 1.0}};
  }
  const Vec3d camera{0.0, 0.0, -camera_distance};
  return {camera, normalized(on_plane - camera)};
}

double ScreenMapping::max_pixels_per_unit(double major_radius) const {
  return max_pixels_per_unit_within(bounding_radius(major_radius));
}

double ScreenMapping::max_pixels_per_unit_within(double radius) const {
  const double scale = std::max(scale_x, scale_y);
  if (projection == Projection::Orthographic) {
    return scale;
  }
  // The nearest point of the surface is at most `radius` nearer than the plane z = 0.
  return scale * camera_distance / (camera_distance - radius);
}

ScreenMapping fit_to_raster(double major_radius, Projection projection, RasterGeometry geometry) {
  return fit_sphere_to_raster(bounding_radius(major_radius), projection, geometry);
}

ScreenMapping fit_sphere_to_raster(double rho, Projection projection, RasterGeometry geometry) {
  // Keep projected points strictly inside the margin after float rounding.
  constexpr double kSlack = 1e-3;
  const double half_width = geometry.width / 2.0 - geometry.margin_x - kSlack;
  const double half_height = geometry.height / 2.0 - geometry.margin_y - kSlack;
  const double radius = silhouette_radius_of_sphere(rho, projection);
  const double scale_x =
      std::max(0.0, std::min(half_width, half_height * geometry.pixel_aspect) / radius);

  ScreenMapping mapping;
  mapping.projection = projection;
  mapping.camera_distance =
      projection == Projection::Perspective ? camera_distance_for_sphere(rho) : 0.0;
  mapping.center_x = geometry.width / 2.0;
  mapping.center_y = geometry.height / 2.0;
  mapping.scale_x = scale_x;
  mapping.scale_y = scale_x / geometry.pixel_aspect;
  return mapping;
}

}  // namespace donut
