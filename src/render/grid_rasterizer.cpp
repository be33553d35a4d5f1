// SPDX-License-Identifier: MIT
#include "donut/render/grid_rasterizer.hpp"

#include <algorithm>
#include <cstddef>

#include "donut/math/rotation.hpp"
#include "donut/render/sample_shading.hpp"

namespace donut {
namespace {

constexpr std::size_t kBlock = 1024;

// Everything the per-sample pass needs for a frame, in float.
struct GridFrame {
  float m[3][3];  // T
  SampleLight light;
  SampleScreen screen;
};

GridFrame grid_frame(const EulerAngles& angles, const Scene& scene, const Raster& raster) {
  const Mat3 turn = rotation_zyx(angles);
  GridFrame frame{};
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      frame.m[r][c] = static_cast<float>(turn.m[r][c]);
    }
  }
  frame.light = sample_light(scene);
  frame.screen = sample_screen(scene.mapping, raster);
  return frame;
}

// One sample: its depth, light and pixel (the raster's spare pixel when culled or outside). No
// branches, so the loop around it vectorises. The light is Rasterizer's (surface_brightness()).
template <bool kPerspective, bool kShaded, bool kCull>
[[gnu::always_inline]] inline void project_grid_sample(const GridFrame& f, const Vec3d& point,
                                                       const Vec3d& normal, float& depth_out,
                                                       float& light_out, std::int32_t& pixel_out) {
  const auto turned = [&f](const Vec3d& v, int r) {
    return f.m[r][0] * static_cast<float>(v.x) + f.m[r][1] * static_cast<float>(v.y) +
           f.m[r][2] * static_cast<float>(v.z);
  };
  const float px = turned(point, 0), py = turned(point, 1), pz = turned(point, 2);
  float nx = turned(normal, 0), ny = turned(normal, 1), nz = turned(normal, 2);
  float depth = pz;
  float facing = nz;
  float shrink = 1.0F;
  if constexpr (kPerspective) {
    depth = pz + f.screen.camera_distance;
    facing = nx * px + ny * py + nz * depth;
    shrink = f.screen.camera_distance / depth;
  }
  if constexpr (!kCull) {
    // The side the viewer sees.
    const float side = facing > 0.0F ? -1.0F : 1.0F;
    nx *= side;
    ny *= side;
    nz *= side;
  }
  pixel_out = pixel_of(f.screen, px, py, shrink, !kCull || facing <= 0.0F);
  depth_out = depth;
  light_out = shade<kShaded>(f.light, nx, ny, nz);
}

}  // namespace

void GridRasterizer::draw(const SurfaceGrid& grid, bool cull_back_faces, const EulerAngles& angles,
                          const Scene& scene, Raster& raster) {
  if (scene.mapping.empty() || grid.points.empty()) {
    return;
  }
  if (pixel_.size() < kBlock) {
    depth_.resize(kBlock);
    illumination_.resize(kBlock);
    pixel_.resize(kBlock);
  }
  const bool perspective = scene.mapping.projection == Projection::Perspective;
  const bool shaded = !scene.plain_light();
  // The eight builds of the pass, picked once a frame.
  using Draw =
      void (GridRasterizer::*)(const SurfaceGrid&, const EulerAngles&, const Scene&, Raster&);
  static constexpr Draw kDraws[2][2][2] = {{{&GridRasterizer::draw_blocks<false, false, false>,
                                             &GridRasterizer::draw_blocks<false, false, true>},
                                            {&GridRasterizer::draw_blocks<false, true, false>,
                                             &GridRasterizer::draw_blocks<false, true, true>}},
                                           {{&GridRasterizer::draw_blocks<true, false, false>,
                                             &GridRasterizer::draw_blocks<true, false, true>},
                                            {&GridRasterizer::draw_blocks<true, true, false>,
                                             &GridRasterizer::draw_blocks<true, true, true>}}};
  (this->*kDraws[perspective][shaded][cull_back_faces])(grid, angles, scene, raster);
}

template <bool kPerspective, bool kShaded, bool kCull>
void GridRasterizer::draw_blocks(const SurfaceGrid& grid, const EulerAngles& angles,
                                 const Scene& scene, Raster& raster) {
  const GridFrame frame = grid_frame(angles, scene, raster);
  const std::size_t total = std::min(grid.points.size(), grid.normals.size());
  float* __restrict depths = depth_.data();
  float* __restrict lights = illumination_.data();
  std::int32_t* __restrict pixels = pixel_.data();
  float* __restrict raster_depth = raster.depth_data();
  float* __restrict raster_light = raster.illumination_data();
  for (std::size_t start = 0; start < total; start += kBlock) {
    const std::size_t length = std::min(kBlock, total - start);
    const Vec3d* __restrict points = grid.points.data() + start;
    const Vec3d* __restrict normals = grid.normals.data() + start;
    for (std::size_t k = 0; k < length; ++k) {
      project_grid_sample<kPerspective, kShaded, kCull>(frame, points[k], normals[k], depths[k],
                                                        lights[k], pixels[k]);
    }
    // The nearest sample in each pixel wins; those that land nowhere go to the spare pixel.
    for (std::size_t k = 0; k < length; ++k) {
      const std::int32_t pixel = pixels[k];
      if (depths[k] < raster_depth[pixel]) {
        raster_depth[pixel] = depths[k];
        raster_light[pixel] = lights[k];
      }
    }
  }
}

}  // namespace donut
