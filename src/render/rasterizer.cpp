// SPDX-License-Identifier: MIT
#include "donut/render/rasterizer.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "donut/math/rotation.hpp"
#include "donut/render/sample_shading.hpp"
#include "donut/render/torus_arcs.hpp"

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

// Everything pass 1 needs for a frame, in float.
struct FrameProjection {
  Vec3f axis;  // T applied to e_z
  float major_radius;
  SampleLight light;
  SampleScreen screen;
};

FrameProjection frame_projection(const PristineCloud& cloud, const Mat3& turn, const Scene& scene,
                                 const Raster& raster) {
  return {to_float(turn.column(2)), static_cast<float>(cloud.major_radius()), sample_light(scene),
          sample_screen(scene.mapping, raster)};
}

// One sample: (s, c) = (sin phi, cos phi) around the tube, (rx, ry, rz) its ring's radial
// direction T (cos theta, sin theta, 0). Stores its depth, light and pixel (the raster's spare
// pixel when it faces away or falls outside). No branches, so the loops around it vectorise.
// Shaded, the light adds the ambient fill and the highlight of surface_brightness(); plain, it
// is the seed's n . L.
// Samples, their depths, lights and pixels; with kFill, also the part of the light that is the
// ambient fill, which a shadow leaves.
struct ProjectedStrip {
  float* __restrict depths;
  float* __restrict lights;
  float* __restrict fills;
  std::int32_t* __restrict pixels;
};

template <bool kPerspective, bool kShaded, bool kFill>
[[gnu::always_inline]] inline void project_sample(const FrameProjection& r, float s, float c,
                                                  float rx, float ry, float rz, float& depth_out,
                                                  float& light_out, float& fill_out,
                                                  std::int32_t& pixel_out) {
  const float nx = s * rx + c * r.axis.x;
  const float ny = s * ry + c * r.axis.y;
  const float nz = s * rz + c * r.axis.z;
  const float px = r.major_radius * rx + nx;
  const float py = r.major_radius * ry + ny;
  const float pz = r.major_radius * rz + nz;
  float depth = pz;
  float facing = nz;
  float shrink = 1.0F;
  if constexpr (kPerspective) {
    depth = pz + r.screen.camera_distance;
    facing = nx * px + ny * py + nz * depth;
    shrink = r.screen.camera_distance / depth;
  }
  pixel_out = pixel_of(r.screen, px, py, shrink, facing <= 0.0F);
  depth_out = depth;
  float fill = 0.0F;
  light_out = shade<kShaded>(r.light, nx, ny, nz, fill);
  if constexpr (kFill) {
    fill_out = fill;
  }
}

template <bool kPerspective, bool kShaded, bool kFill, typename Strip>
[[gnu::always_inline]] inline void project_strip(const FrameProjection& frame, const Strip& strip,
                                                 int length, const ProjectedStrip& out) {
  const FrameProjection r = frame;
  const Strip u = strip;
  float* __restrict depths = out.depths;
  float* __restrict lights = out.lights;
  float* __restrict fills = out.fills;
  std::int32_t* __restrict pixels = out.pixels;
  float unused = 0.0F;
  for (int block = 0; block < length; block += kProjectBlock) {
    for (int k = block; k < block + kProjectBlock; ++k) {
      float& fill = kFill ? fills[k] : unused;
      if constexpr (std::is_same_v<Strip, RingStrip>) {
        project_sample<kPerspective, kShaded, kFill>(r, u.sin_phi[k], u.cos_phi[k], u.radial.x,
                                                     u.radial.y, u.radial.z, depths[k], lights[k],
                                                     fill, pixels[k]);
      } else {
        project_sample<kPerspective, kShaded, kFill>(r, u.sin_phi, u.cos_phi, u.radial_x[k],
                                                     u.radial_y[k], u.radial_z[k], depths[k],
                                                     lights[k], fill, pixels[k]);
      }
    }
  }
}

// On x86, pass 1 built twice, for AVX2 and for any x86-64, one picked for the processor: twice the
// lanes where the processor has them. (No FMA in either, so both give the same bits.) Chosen by
// hand rather than with target_clones, which clang does not take on templates. Elsewhere, the
// portable pass alone, which the compiler vectorises for that processor's baseline.
using ProjectStripFunction = void (*)(const FrameProjection&, const void*, int,
                                      const ProjectedStrip&);

#ifdef DONUT_HAS_AVX2_PASS
template <bool kPerspective, bool kShaded, bool kFill, typename Strip>
[[gnu::target("avx2")]] void project_strip_avx2(const FrameProjection& frame, const void* strip,
                                                int length, const ProjectedStrip& out) {
  project_strip<kPerspective, kShaded, kFill>(frame, *static_cast<const Strip*>(strip), length,
                                              out);
}
#endif

template <bool kPerspective, bool kShaded, bool kFill, typename Strip>
void project_strip_portable(const FrameProjection& frame, const void* strip, int length,
                            const ProjectedStrip& out) {
  project_strip<kPerspective, kShaded, kFill>(frame, *static_cast<const Strip*>(strip), length,
                                              out);
}

template <bool kPerspective, bool kShaded, bool kFill, typename Strip>
ProjectStripFunction project_strip_function([[maybe_unused]] bool avx2) {
#ifdef DONUT_HAS_AVX2_PASS
  if (avx2) {
    return project_strip_avx2<kPerspective, kShaded, kFill, Strip>;
  }
#endif
  return project_strip_portable<kPerspective, kShaded, kFill, Strip>;
}

// Pass 2 is depth_test() (sample_shading.hpp).

// Pass 2 keeping the fill too, for the shadows.
void depth_test_with_fill(const ProjectedStrip& strip, int length, float* __restrict raster_depth,
                          float* __restrict raster_light, float* __restrict raster_fill) {
  for (int k = 0; k < length; ++k) {
    const std::int32_t pixel = strip.pixels[k];
    if (strip.depths[k] < raster_depth[pixel]) {
      raster_depth[pixel] = strip.depths[k];
      raster_light[pixel] = strip.lights[k];
      raster_fill[pixel] = strip.fills[k];
    }
  }
}
}  // namespace

bool processor_has_avx2() {
#ifdef DONUT_HAS_AVX2_PASS
  static const bool avx2 = __builtin_cpu_supports("avx2") != 0;
  return avx2;
#else
  return false;
#endif
}

bool projection_pass_available(ProjectionPass pass) {
  return pass != ProjectionPass::Avx2 || processor_has_avx2();
}

void Rasterizer::use_projection_pass(ProjectionPass pass) {
  pass_ = projection_pass_available(pass) ? pass : ProjectionPass::Automatic;
}
bool Rasterizer::use_avx2() const {
  return pass_ == ProjectionPass::Avx2 ||
         (pass_ == ProjectionPass::Automatic && processor_has_avx2());
}

void Rasterizer::draw(const PristineCloud& cloud, const EulerAngles& angles, const Scene& scene,
                      Raster& raster) {
  if (scene.plain_light()) {
    draw_strips<true, false, false>(cloud, angles, scene, raster);
  } else if (scene.shadows) {
    draw_strips<true, true, true>(cloud, angles, scene, raster);
  } else {
    draw_strips<true, true, false>(cloud, angles, scene, raster);
  }
  if (scene.shadows && !scene.mapping.empty()) {
    cast_shadows(cloud, rotation_zyx(angles), scene);
    apply_shadows(shadow_map_, scene.mapping, scene.plain_light() ? nullptr : pixel_fill_.data(),
                  raster);
  }
}

void Rasterizer::transform_only(const PristineCloud& cloud, const EulerAngles& angles,
                                const Scene& scene, Raster& raster) {
  draw_strips<false, false, false>(cloud, angles, scene, raster);
}

void Rasterizer::turn_radials(const PristineCloud& cloud, const Mat3& turn) {
  // Every ring's radial direction, turned once, wrapped as the tube circle is, for the circles
  // around the axis.
  const auto thetas = static_cast<std::size_t>(cloud.counts().theta);
  radial_x_.resize(2 * thetas + PristineCloud::kWrapPadding);
  radial_y_.resize(radial_x_.size());
  radial_z_.resize(radial_x_.size());
  for (std::size_t i = 0; i < thetas; ++i) {
    const PristineCloud::Ring& ring = cloud.rings()[i];
    const Vec3f radial =
        to_float(ring.cos_theta * turn.column(0) + ring.sin_theta * turn.column(1));
    radial_x_[i] = radial.x;
    radial_y_[i] = radial.y;
    radial_z_[i] = radial.z;
  }
  for (std::vector<float>* radials : {&radial_x_, &radial_y_, &radial_z_}) {
    for (std::size_t i = thetas; i < radials->size(); ++i) {
      (*radials)[i] = (*radials)[i - thetas];
    }
  }
}

template <bool kDepthTest, bool kShaded, bool kFill>
void Rasterizer::draw_strips(const PristineCloud& cloud, const EulerAngles& angles,
                             const Scene& scene, Raster& raster) {
  raster.clear();
  if (scene.mapping.empty()) {
    return;
  }
  const SampleCounts counts = cloud.counts();
  const auto longest = static_cast<std::size_t>(std::max(counts.theta, counts.phi));
  if (pixel_.size() < longest + kProjectBlock) {
    depth_.resize(longest + kProjectBlock);
    illumination_.resize(longest + kProjectBlock);
    fill_.resize(longest + kProjectBlock);
    pixel_.resize(longest + kProjectBlock);
  }
  if (kFill && pixel_fill_.size() < raster.spare_pixel() + 1) {
    pixel_fill_.resize(raster.spare_pixel() + 1);
  }
  const Mat3 turn = rotation_zyx(angles);
  const bool perspective = scene.mapping.projection == Projection::Perspective;
  const double distance = perspective ? scene.mapping.camera_distance : 0.0;
  const FrameProjection frame = frame_projection(cloud, turn, scene, raster);
  const bool avx2 = use_avx2();
  const ProjectedStrip out{depth_.data(), illumination_.data(), fill_.data(), pixel_.data()};

  if (counts.phi < counts.theta) {
    turn_radials(cloud, turn);
  }
  // The viewer sees the samples with n . (p - camera) = R s + 1 + D n.z <= 0 (perspective) or
  // n.z <= 0 (orthographic).
  const Facing facing =
      perspective ? Facing{Vec3d{0.0, 0.0, distance}, 1.0} : Facing{Vec3d{0.0, 0.0, 1.0}, 0.0};
  // Projects and depth-tests one arc of `length` samples from `begin` of a wrapped strip.
  visit_arcs(cloud, turn, facing, [&](const auto& strip, int length) {
    const int blocks = (length + kProjectBlock - 1) / kProjectBlock * kProjectBlock;
    using Strip = std::decay_t<decltype(strip)>;
    (perspective
         ? project_strip_function<true, kShaded, kFill, Strip>(avx2)
         : project_strip_function<false, kShaded, kFill, Strip>(avx2))(frame, &strip, blocks, out);
    if constexpr (kDepthTest && kFill) {
      depth_test_with_fill(out, length, raster.depth_data(), raster.illumination_data(),
                           pixel_fill_.data());
    } else if constexpr (kDepthTest) {
      depth_test(pixel_.data(), depth_.data(), illumination_.data(),
                 static_cast<std::size_t>(length), raster.depth_data(), raster.illumination_data());
    }
  });
}

void rasterize(const PristineCloud& cloud, const EulerAngles& angles, const Scene& scene,
               Raster& raster) {
  Rasterizer().draw(cloud, angles, scene, raster);
}

void rasterize_per_sample(const PristineCloud& cloud, const EulerAngles& angles, const Scene& scene,
                          Raster& raster) {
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
      const double illumination =
          surface_brightness(normal, scene.toward_light, scene.ambient, scene.specular);
      const std::int32_t pixel =
          pixel_at(raster, static_cast<float>(projected.x), static_cast<float>(projected.y));
      if (pixel != kNoPixel) {
        raster.plot(static_cast<std::size_t>(pixel), static_cast<float>(projected.depth),
                    static_cast<float>(illumination));
      }
    }
  }
}

}  // namespace donut
