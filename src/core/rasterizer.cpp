#include "donut/rasterizer.hpp"

#include <algorithm>
#include <cmath>

#include "donut/rotation.hpp"

namespace donut {
namespace {

constexpr std::int32_t kNoPixel = -1;

// Pixel index for raster position (column, row), or kNoPixel when it is outside the raster.
std::int32_t pixel_at(const Raster& raster, float column, float row) {
  // Written so that NaN fails too.
  if (!(column >= 0.0F && row >= 0.0F && column < static_cast<float>(raster.width()) &&
        row < static_cast<float>(raster.height()))) {
    return kNoPixel;
  }
  return static_cast<std::int32_t>(raster.index(static_cast<int>(column), static_cast<int>(row)));
}

}  // namespace

SampleRuns front_facing_runs(double a, double b, double c, int count) {
  // Slack in the facing test, far above float rounding, so no sample the per-sample test would
  // keep is left out; one more sample on each side covers the rounding of the arc's ends.
  constexpr double kSlack = 1e-4;
  SampleRuns runs;
  const double amplitude = std::hypot(a, b);
  // a sin(phi) + b cos(phi) = amplitude sin(phi + delta); front-facing where
  // sin(phi + delta) <= -k.
  const double k = (c - kSlack) / std::max(amplitude, 1e-300);
  if (k >= 1.0) {
    return runs;  // the whole circle faces away
  }
  int first = 0;
  int length = count;
  if (k > -1.0) {
    const double delta = std::atan2(b, a);
    const double pi = kTwoPi / 2.0;
    const double low = pi + std::asin(k) - delta;
    const double high = kTwoPi - std::asin(k) - delta;
    const double step = kTwoPi / count;
    const double begin = std::floor(low / step) - 1.0;
    const double end = std::ceil(high / step) + 2.0;
    if (end - begin < count) {
      first = static_cast<int>(begin - std::floor(begin / count) * count);
      length = static_cast<int>(end - begin);
    }
  }
  runs.begin[0] = first;
  runs.end[0] = std::min(count, first + length);
  runs.runs = 1;
  if (first + length > count) {
    runs.begin[1] = 0;
    runs.end[1] = first + length - count;
    runs.runs = 2;
  }
  return runs;
}

void Rasterizer::draw(const PristineCloud& cloud, const EulerAngles& angles, const Scene& scene,
                      Raster& raster) {
  raster.clear();
  if (scene.mapping.empty()) {
    return;
  }
  const auto phi_count = static_cast<std::size_t>(cloud.counts().phi);
  if (pixel_.size() < phi_count) {
    depth_.resize(phi_count);
    illumination_.resize(phi_count);
    pixel_.resize(phi_count);
  }
  const Mat3 turn = rotation_zyx(angles);
  const Vec3d turned_x = turn.column(0);
  const Vec3d turned_y = turn.column(1);
  const Vec3d turned_axis = turn.column(2);
  const Vec3f axis = to_float(turned_axis);
  const Vec3f light = to_float(scene.toward_light);
  const double major_radius = cloud.major_radius();
  const bool perspective = scene.mapping.projection == Projection::Perspective;
  const double distance = perspective ? scene.mapping.camera_distance : 0.0;
  const auto camera_distance = static_cast<float>(distance);
  const auto center_x = static_cast<float>(scene.mapping.center_x);
  const auto center_y = static_cast<float>(scene.mapping.center_y);
  const auto scale_x = static_cast<float>(scene.mapping.scale_x);
  const auto scale_y = static_cast<float>(scene.mapping.scale_y);
  const auto width = static_cast<float>(raster.width());
  const auto height = static_cast<float>(raster.height());
  const std::int32_t stride = raster.width();
  const float* sin_phi = cloud.sin_phi().data();
  const float* cos_phi = cloud.cos_phi().data();
  float* depths = depth_.data();
  float* lights = illumination_.data();
  std::int32_t* pixels = pixel_.data();

  for (const PristineCloud::Ring& ring : cloud.rings()) {
    // T applied to the ring's radial direction: the only per-ring transform.
    const Vec3d radial_exact = ring.cos_theta * turned_x + ring.sin_theta * turned_y;
    const Vec3f radial = to_float(radial_exact);
    const auto radius = static_cast<float>(major_radius);
    // With normal n = s radial + c axis and point p = R radial + n, the facing test
    // n . (p - camera) = R s + 1 + D n.z (perspective) or n.z (orthographic) is linear in s, c.
    const SampleRuns runs =
        perspective ? front_facing_runs(major_radius + distance * radial_exact.z,
                                        distance * turned_axis.z, 1.0, cloud.counts().phi)
                    : front_facing_runs(radial_exact.z, turned_axis.z, 0.0, cloud.counts().phi);
    for (int run = 0; run < runs.runs; ++run) {
      const int begin = runs.begin[run];
      const int length = runs.end[run] - begin;
      // Pass 1, branch-free: project every sample of the run.
      for (int k = 0; k < length; ++k) {
        const float s = sin_phi[begin + k];
        const float c = cos_phi[begin + k];
        const float nx = s * radial.x + c * axis.x;
        const float ny = s * radial.y + c * axis.y;
        const float nz = s * radial.z + c * axis.z;
        const float px = radius * radial.x + nx;
        const float py = radius * radial.y + ny;
        const float pz = radius * radial.z + nz;
        const float depth = pz + camera_distance;
        const float facing = perspective ? nx * px + ny * py + nz * depth : nz;
        const float shrink = perspective ? camera_distance / depth : 1.0F;
        const float column = center_x + px * shrink * scale_x;
        const float row = center_y - py * shrink * scale_y;
        const bool inside = facing <= 0.0F && column >= 0.0F && row >= 0.0F && column < width &&
                            row < height;
        const std::int32_t pixel = static_cast<std::int32_t>(row) * stride +
                                   static_cast<std::int32_t>(column);
        pixels[k] = inside ? pixel : kNoPixel;
        depths[k] = perspective ? depth : pz;
        lights[k] = nx * light.x + ny * light.y + nz * light.z;
      }
      // Pass 2: the depth test.
      for (int k = 0; k < length; ++k) {
        if (pixels[k] != kNoPixel) {
          raster.plot(static_cast<std::size_t>(pixels[k]), depths[k], lights[k]);
        }
      }
    }
  }
}

void rasterize(const PristineCloud& cloud, const EulerAngles& angles, const Scene& scene,
               Raster& raster) {
  Rasterizer().draw(cloud, angles, scene, raster);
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
      const std::int32_t pixel = pixel_at(raster, static_cast<float>(projected.x),
                                          static_cast<float>(projected.y));
      if (pixel != kNoPixel) {
        raster.plot(static_cast<std::size_t>(pixel), static_cast<float>(projected.depth),
                    static_cast<float>(illumination));
      }
    }
  }
}

}  // namespace donut
