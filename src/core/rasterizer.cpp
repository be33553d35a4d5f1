#include "donut/rasterizer.hpp"

#include "donut/rotation.hpp"

namespace donut {
namespace {

// Pixel index for raster position (column, row), or false when it is outside the raster.
bool pixel_at(const Raster& raster, float column, float row, std::size_t& pixel) {
  // Written so that NaN fails too.
  if (!(column >= 0.0F && row >= 0.0F && column < static_cast<float>(raster.width()) &&
        row < static_cast<float>(raster.height()))) {
    return false;
  }
  pixel = raster.index(static_cast<int>(column), static_cast<int>(row));
  return true;
}

}  // namespace

void rasterize(const PristineCloud& cloud, const EulerAngles& angles, const Scene& scene,
               Raster& raster) {
  raster.clear();
  if (scene.mapping.empty()) {
    return;
  }
  const Mat3 turn = rotation_zyx(angles);
  const Vec3d turned_x = turn.column(0);
  const Vec3d turned_y = turn.column(1);
  const Vec3f turned_axis = to_float(turn.column(2));
  const Vec3f light = to_float(scene.toward_light);
  const auto major_radius = static_cast<float>(cloud.major_radius());
  const bool perspective = scene.mapping.projection == Projection::Perspective;
  const auto camera_distance = static_cast<float>(scene.mapping.camera_distance);
  const auto center_x = static_cast<float>(scene.mapping.center_x);
  const auto center_y = static_cast<float>(scene.mapping.center_y);
  const auto scale_x = static_cast<float>(scene.mapping.scale_x);
  const auto scale_y = static_cast<float>(scene.mapping.scale_y);
  const float* sin_phi = cloud.sin_phi().data();
  const float* cos_phi = cloud.cos_phi().data();
  const int phi_count = cloud.counts().phi;

  for (const PristineCloud::Ring& ring : cloud.rings()) {
    // T applied to the ring's radial direction: the only per-ring work.
    const Vec3f radial = to_float(ring.cos_theta * turned_x + ring.sin_theta * turned_y);
    const Vec3f center = major_radius * radial;
    for (int j = 0; j < phi_count; ++j) {
      const Vec3f normal = sin_phi[j] * radial + cos_phi[j] * turned_axis;
      const Vec3f point = center + normal;
      float depth = point.z;
      float perspective_scale = 1.0F;
      float facing = normal.z;
      if (perspective) {
        depth = point.z + camera_distance;
        perspective_scale = camera_distance / depth;
        facing = normal.x * point.x + normal.y * point.y + normal.z * depth;
      }
      if (facing > 0.0F) {
        continue;
      }
      const float column = center_x + point.x * perspective_scale * scale_x;
      const float row = center_y - point.y * perspective_scale * scale_y;
      std::size_t pixel = 0;
      if (pixel_at(raster, column, row, pixel)) {
        raster.plot(pixel, depth, dot(normal, light));
      }
    }
  }
}

void rasterize_per_sample(const PristineCloud& cloud, const EulerAngles& angles,
                          const Scene& scene, Raster& raster) {
  raster.clear();
  if (scene.mapping.empty()) {
    return;
  }
  const Mat3 turn = rotation_zyx(angles);
  const Vec3d camera{0.0, 0.0, -scene.mapping.camera_distance};
  const bool perspective = scene.mapping.projection == Projection::Perspective;
  for (int i = 0; i < cloud.counts().theta; ++i) {
    for (int j = 0; j < cloud.counts().phi; ++j) {
      const SurfaceSample sample = cloud.sample(i, j);
      const Vec3d point = turn * sample.point;
      const Vec3d normal = turn * sample.normal_point - point;
      const Vec3d view = perspective ? point - camera : Vec3d{0.0, 0.0, 1.0};
      if (dot(normal, view) > 0.0) {
        continue;
      }
      const ProjectedPoint projected = scene.mapping.project(point);
      // With the default light (0, 0, -1) this is the seed's Ill = z - nz.
      const double illumination = dot(normal, scene.toward_light);
      std::size_t pixel = 0;
      if (pixel_at(raster, static_cast<float>(projected.x), static_cast<float>(projected.y),
                   pixel)) {
        raster.plot(pixel, static_cast<float>(projected.depth),
                    static_cast<float>(illumination));
      }
    }
  }
}

}  // namespace donut
