// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <string_view>

#include "donut/math/vec3.hpp"

namespace donut {

enum class Projection { Perspective, Orthographic };

// The projections' names, in the enum's order: --projection takes the name, the status line
// shows the short one.
struct ProjectionName {
  Projection projection;
  std::string_view name;
  std::string_view short_name;
};
inline constexpr std::array<ProjectionName, 2> kProjectionNames = {
    {{Projection::Perspective, "perspective", "persp"},
     {Projection::Orthographic, "orthographic", "ortho"}}};

// The grid the rasterizer draws into: pixels that are `pixel_aspect` times taller than wide,
// with `margin_x` and `margin_y` pixels kept empty on every side so the donut is never clipped.
// In text mode a pixel is a terminal cell; sub-cell modes use smaller pixels (see render_mode.hpp)
// and keep a margin of one cell, whatever that is in pixels.
struct RasterGeometry {
  int width = 0;
  int height = 0;
  double pixel_aspect = 2.0;
  double margin_x = 1.0;
  double margin_y = 1.0;

  friend constexpr bool operator==(const RasterGeometry&, const RasterGeometry&) = default;
};
// Perspective camera distance in units of the bounding radius R + 1: near enough for depth,
// far enough that the face-on donut still fills most of the screen.
inline constexpr double kCameraDistanceFactor = 2.0;

double bounding_radius(double major_radius);
double camera_distance(double major_radius);
// The largest distance from the centre that any point of the torus projects to, at any orientation.
double silhouette_radius(double major_radius, Projection projection);
// The same for any surface within a sphere of `radius` about the origin (the torus's is R + 1):
// the camera kCameraDistanceFactor radii away, the silhouette that of the sphere.
double camera_distance_for_sphere(double radius);
double silhouette_radius_of_sphere(double rho, Projection projection);

struct ProjectedPoint {
  double x;      // raster columns, growing right
  double y;      // raster rows, growing down (world y grows up)
  double depth;  // distance along the view axis; smaller is nearer
};

struct Ray {
  Vec3d origin;
  Vec3d direction;
};

// The seed's frame: the viewport is the xy plane and the viewer looks along +z. In perspective the
// camera sits at (0, 0, -D) and the plane z = 0 keeps its scale, so both projections agree there.
struct ScreenMapping {
  Projection projection = Projection::Perspective;
  double camera_distance = 0.0;
  double center_x = 0.0;
  double center_y = 0.0;
  double scale_x = 0.0;  // pixels per world unit across
  double scale_y = 0.0;  // pixels per world unit down

  bool empty() const { return scale_x <= 0.0 || scale_y <= 0.0; }
  ProjectedPoint project(Vec3d point) const;
  // The ray that projects onto raster position (x, y).
  Ray ray_through(double x, double y) const;
  // An upper bound on pixels moved per world unit moved, anywhere on the torus.
  double max_pixels_per_unit(double major_radius) const;
  // The same anywhere within a sphere of `radius` about the origin.
  double max_pixels_per_unit_within(double radius) const;
};

// Centres the donut and scales it as large as it can be while its silhouette keeps the margin.
ScreenMapping fit_to_raster(double major_radius, Projection projection, RasterGeometry geometry);
// The same for any surface within a sphere of `radius` about the origin.
ScreenMapping fit_sphere_to_raster(double rho, Projection projection, RasterGeometry geometry);

}  // namespace donut
