// SPDX-License-Identifier: MIT
#include "donut/render/grid_rasterizer.hpp"

#include <algorithm>
#include <cstddef>

#include "donut/math/rotation.hpp"

namespace donut {
namespace {

constexpr std::size_t kBlock = 1024;

// Everything the per-sample pass needs for a frame, in float.
struct GridFrame {
  float m[3][3];  // T
  Vec3f light;
  Vec3f half;  // Blinn-Phong's half vector
  float ambient, specular;
  float camera_distance;
  float center_x, center_y, scale_x, scale_y;
  float width, height;
  std::int32_t stride;
  std::int32_t spare_pixel;
};

GridFrame grid_frame(const EulerAngles& angles, const Scene& scene, const Raster& raster) {
  const Mat3 turn = rotation_zyx(angles);
  GridFrame frame{};
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      frame.m[r][c] = static_cast<float>(turn.m[r][c]);
    }
  }
  frame.light = to_float(scene.toward_light);
  frame.half = to_float(half_vector(scene.toward_light));
  frame.ambient = static_cast<float>(scene.ambient);
  frame.specular = static_cast<float>(scene.specular);
  frame.camera_distance = static_cast<float>(
      scene.mapping.projection == Projection::Perspective ? scene.mapping.camera_distance : 0.0);
  frame.center_x = static_cast<float>(scene.mapping.center_x);
  frame.center_y = static_cast<float>(scene.mapping.center_y);
  frame.scale_x = static_cast<float>(scene.mapping.scale_x);
  frame.scale_y = static_cast<float>(scene.mapping.scale_y);
  frame.width = static_cast<float>(raster.width());
  frame.height = static_cast<float>(raster.height());
  frame.stride = raster.width();
  frame.spare_pixel = static_cast<std::int32_t>(raster.spare_pixel());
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
    depth = pz + f.camera_distance;
    facing = nx * px + ny * py + nz * depth;
    shrink = f.camera_distance / depth;
  }
  if constexpr (!kCull) {
    // The side the viewer sees.
    const float side = facing > 0.0F ? -1.0F : 1.0F;
    nx *= side;
    ny *= side;
    nz *= side;
  }
  const float column = f.center_x + px * shrink * f.scale_x;
  const float row = f.center_y - py * shrink * f.scale_y;
  bool inside = (column >= 0.0F) & (row >= 0.0F) & (column < f.width) & (row < f.height);
  if constexpr (kCull) {
    inside = inside & (facing <= 0.0F);
  }
  const auto x = static_cast<std::int32_t>(std::min(std::max(column, 0.0F), f.width - 1.0F));
  const auto y = static_cast<std::int32_t>(std::min(std::max(row, 0.0F), f.height - 1.0F));
  pixel_out = inside ? y * f.stride + x : f.spare_pixel;
  depth_out = depth;
  const float diffuse = nx * f.light.x + ny * f.light.y + nz * f.light.z;
  if constexpr (kShaded) {
    float highlight = std::max(0.0F, nx * f.half.x + ny * f.half.y + nz * f.half.z);
    static_assert(kShininess == 32, "five squarings");
    for (int square = 0; square < 5; ++square) {
      highlight *= highlight;
    }
    light_out = f.ambient * std::max(0.0F, -nz) + (1.0F - f.ambient) * std::max(0.0F, diffuse) +
                f.specular * highlight;
  } else {
    light_out = diffuse;
  }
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
