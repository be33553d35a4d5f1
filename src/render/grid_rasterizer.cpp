// SPDX-License-Identifier: MIT
#include "donut/render/grid_rasterizer.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "donut/math/rotation.hpp"
#include "donut/render/sample_shading.hpp"

namespace donut {
namespace {

constexpr std::size_t kBlock = 1024;
// The pass projects whole groups of this many samples (one AVX2 vector), so that its vectorised
// loop needs no scalar tail; the rows and the scratch space hold the extra samples.
constexpr std::size_t kLanes = 8;
static_assert(kBlock % kLanes == 0);

std::size_t whole_lanes(std::size_t count) {
  return (count + kLanes - 1) / kLanes * kLanes;
}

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

// One sample, point (x, y, z) and normal (u, v, w): its depth, light and pixel (the raster's spare
// pixel when culled or outside). No branches, so the loop around it vectorises. The light is
// Rasterizer's (surface_brightness()).
template <bool kPerspective, bool kShaded, bool kCull>
[[gnu::always_inline]] inline void project_grid_sample(const GridFrame& f, const float (&point)[3],
                                                       const float (&normal)[3], float& depth_out,
                                                       float& light_out, std::int32_t& pixel_out) {
  const auto turned = [&f](const float(&v)[3], int r) {
    return f.m[r][0] * v[0] + f.m[r][1] * v[1] + f.m[r][2] * v[2];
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

// A block of samples: the rows of GridRasterizer::Samples from its first sample.
struct GridBlock {
  const float* __restrict x;
  const float* __restrict y;
  const float* __restrict z;
  const float* __restrict nx;
  const float* __restrict ny;
  const float* __restrict nz;
};

// The pass over `length` samples of a block (a multiple of kLanes).
template <bool kPerspective, bool kShaded, bool kCull>
[[gnu::always_inline]] inline void project_block(const GridFrame& frame, const GridBlock& block,
                                                 std::size_t length, float* __restrict depths,
                                                 float* __restrict lights,
                                                 std::int32_t* __restrict pixels) {
  const GridFrame f = frame;
  const GridBlock b = block;
  for (std::size_t k = 0; k < length; ++k) {
    const float point[3] = {b.x[k], b.y[k], b.z[k]};
    const float normal[3] = {b.nx[k], b.ny[k], b.nz[k]};
    project_grid_sample<kPerspective, kShaded, kCull>(f, point, normal, depths[k], lights[k],
                                                      pixels[k]);
  }
}

// Built for AVX2 and for any processor, as the torus's pass 1 (rasterizer.cpp).
using ProjectBlockFunction = void (*)(const GridFrame&, const GridBlock&, std::size_t, float*,
                                      float*, std::int32_t*);

#ifdef DONUT_HAS_AVX2_PASS
template <bool kPerspective, bool kShaded, bool kCull>
[[gnu::target("avx2")]] void project_block_avx2(const GridFrame& frame, const GridBlock& block,
                                                std::size_t length, float* depths, float* lights,
                                                std::int32_t* pixels) {
  project_block<kPerspective, kShaded, kCull>(frame, block, length, depths, lights, pixels);
}
#endif

template <bool kPerspective, bool kShaded, bool kCull>
void project_block_portable(const GridFrame& frame, const GridBlock& block, std::size_t length,
                            float* depths, float* lights, std::int32_t* pixels) {
  project_block<kPerspective, kShaded, kCull>(frame, block, length, depths, lights, pixels);
}

template <bool kPerspective, bool kShaded, bool kCull>
ProjectBlockFunction project_block_function() {
#ifdef DONUT_HAS_AVX2_PASS
  if (processor_has_avx2()) {
    return project_block_avx2<kPerspective, kShaded, kCull>;
  }
#endif
  return project_block_portable<kPerspective, kShaded, kCull>;
}

using Cone = GridRasterizer::Samples::Cone;

// The cone of the normals of samples [first, end), and their least n . p. A spread a little
// wider than measured, for the rounding.
Cone cone_of(const SurfaceGrid& grid, std::size_t first, std::size_t end) {
  Vec3d sum{0.0, 0.0, 0.0};
  double least_np = std::numeric_limits<double>::infinity();
  for (std::size_t k = first; k < end; ++k) {
    sum = sum + grid.normals[k];
    least_np = std::min(least_np, dot(grid.normals[k], grid.points[k]));
  }
  const double size = length(sum);
  if (!(size > 1e-9)) {
    return {{0.0, 0.0, 1.0}, -1.0, 0.0, least_np};  // normals every way: any spread
  }
  const Vec3d axis = (1.0 / size) * sum;
  double cos_spread = 1.0;
  for (std::size_t k = first; k < end; ++k) {
    cos_spread = std::min(cos_spread, dot(axis, grid.normals[k]));
  }
  cos_spread = std::clamp(cos_spread - 1e-6, -1.0, 1.0);
  return {axis, cos_spread, std::sqrt(1.0 - cos_spread * cos_spread), least_np};
}

// Whether every sample of a group faces away from the viewer, by a margin far above the float
// pass's rounding, so that the pass would cull each of them too: n . v > 0 in orthographic, v
// the view axis in the surface's frame, and n . p + D n . v > 0 in perspective. Over the cone,
// the least n . v is cos(angle to the axis + spread).
bool faces_away(const Cone& cone, const Vec3d& view, double distance, double margin) {
  const double cos_axis = dot(cone.axis, view);
  const double sin_axis = std::sqrt(std::max(0.0, 1.0 - cos_axis * cos_axis));
  const double least_nv =
      cos_axis <= -cone.cos_spread ? -1.0 : cos_axis * cone.cos_spread - sin_axis * cone.sin_spread;
  return (distance > 0.0 ? cone.least_np + distance * least_nv : least_nv) > margin;
}

}  // namespace

const GridRasterizer::Samples& GridRasterizer::samples_of(const SurfaceGrid& grid) {
  const std::size_t count = std::min(grid.points.size(), grid.normals.size());
  for (const Samples& kept : samples_) {
    if (grid.revision != 0 && kept.revision == grid.revision && kept.count == count) {
      return kept;
    }
  }
  Samples& samples = samples_[next_];
  next_ = (next_ + 1) % samples_.size();
  samples.revision = grid.revision;
  samples.count = count;
  samples.stride = whole_lanes(count);
  samples.rows.assign(6 * samples.stride, 0.0F);
  float* rows = samples.rows.data();
  const std::size_t stride = samples.stride;
  for (std::size_t k = 0; k < count; ++k) {
    const Vec3f point = to_float(grid.points[k]);
    const Vec3f normal = to_float(grid.normals[k]);
    rows[k] = point.x;
    rows[stride + k] = point.y;
    rows[2 * stride + k] = point.z;
    rows[3 * stride + k] = normal.x;
    rows[4 * stride + k] = normal.y;
    rows[5 * stride + k] = normal.z;
  }
  samples.cones.resize(stride / kLanes);
  samples.reach = 0.0;
  for (std::size_t group = 0; group < samples.cones.size(); ++group) {
    samples.cones[group] = cone_of(grid, group * kLanes, std::min(count, (group + 1) * kLanes));
  }
  for (std::size_t k = 0; k < count; ++k) {
    samples.reach = std::max(samples.reach, length(grid.points[k]));
  }
  return samples;
}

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
  const Samples& samples = samples_of(grid);
  const bool perspective = scene.mapping.projection == Projection::Perspective;
  const bool shaded = !scene.plain_light();
  // The eight builds of the pass, picked once a frame.
  using Draw = void (GridRasterizer::*)(const Samples&, const EulerAngles&, const Scene&, Raster&);
  static constexpr Draw kDraws[2][2][2] = {{{&GridRasterizer::draw_blocks<false, false, false>,
                                             &GridRasterizer::draw_blocks<false, false, true>},
                                            {&GridRasterizer::draw_blocks<false, true, false>,
                                             &GridRasterizer::draw_blocks<false, true, true>}},
                                           {{&GridRasterizer::draw_blocks<true, false, false>,
                                             &GridRasterizer::draw_blocks<true, false, true>},
                                            {&GridRasterizer::draw_blocks<true, true, false>,
                                             &GridRasterizer::draw_blocks<true, true, true>}}};
  (this->*kDraws[perspective][shaded][cull_back_faces])(samples, angles, scene, raster);
}

template <bool kPerspective, bool kShaded, bool kCull>
void GridRasterizer::draw_blocks(const Samples& samples, const EulerAngles& angles,
                                 const Scene& scene, Raster& raster) {
  const GridFrame frame = grid_frame(angles, scene, raster);
  const ProjectBlockFunction project = project_block_function<kPerspective, kShaded, kCull>();
  const Mat3 turn = rotation_zyx(angles);
  const Vec3d view{turn.m[2][0], turn.m[2][1], turn.m[2][2]};
  const double distance = kPerspective ? scene.mapping.camera_distance : 0.0;
  const double margin = 1e-3 * (1.0 + distance) * (1.0 + samples.reach);
  const auto culled = [&](std::size_t group) {
    return kCull && faces_away(samples.cones[group], view, distance, margin);
  };
  // Strips of groups not wholly facing away, each at most a block long.
  const std::size_t groups = samples.cones.size();
  std::size_t group = 0;
  while (group < groups) {
    const std::size_t first = group;
    while (group < groups && group - first < kBlock / kLanes && !culled(group)) {
      ++group;
    }
    if (group == first) {
      ++group;
      continue;
    }
    const std::size_t start = first * kLanes;
    const std::size_t length = std::min(group * kLanes, samples.count) - start;
    const GridBlock block{samples.row(0) + start, samples.row(1) + start, samples.row(2) + start,
                          samples.row(3) + start, samples.row(4) + start, samples.row(5) + start};
    project(frame, block, whole_lanes(length), depth_.data(), illumination_.data(), pixel_.data());
    depth_test(pixel_.data(), depth_.data(), illumination_.data(), length, raster.depth_data(),
               raster.illumination_data());
  }
}

}  // namespace donut
