// SPDX-License-Identifier: MIT
// The torus's shadow pass: its samples seen from the light, into the shadow map (ShadowMap).
#include <algorithm>
#include <cstdint>
#include <type_traits>

#include "donut/render/rasterizer.hpp"
#include "donut/render/torus_arcs.hpp"
#include "donut/scene/sampling.hpp"

namespace donut {
namespace {

// The shadow pass, the samples seen from the light: per sample its depth along the light and
// its texel, the spare one unless it faces away from the light (see ShadowMap). As pass 1,
// branch-free and in whole blocks, built for AVX2 too.
struct ShadowProjection {
  Vec3f axis;
  float major_radius;
  ShadowMap::Frame light;
};

template <typename Strip>
[[gnu::always_inline]] inline void project_shadow_strip(const ShadowProjection& frame,
                                                        const Strip& strip, int length,
                                                        float* __restrict depths,
                                                        std::int32_t* __restrict texels) {
  const ShadowProjection r = frame;
  const Strip u = strip;
  for (int block = 0; block < length; block += kProjectBlock) {
    for (int k = block; k < block + kProjectBlock; ++k) {
      float s, c, rx, ry, rz;
      if constexpr (std::is_same_v<Strip, RingStrip>) {
        s = u.sin_phi[k], c = u.cos_phi[k], rx = u.radial.x, ry = u.radial.y, rz = u.radial.z;
      } else {
        s = u.sin_phi, c = u.cos_phi, rx = u.radial_x[k], ry = u.radial_y[k], rz = u.radial_z[k];
      }
      const Vec3f normal{s * rx + c * r.axis.x, s * ry + c * r.axis.y, s * rz + c * r.axis.z};
      const Vec3f point =
          Vec3f{r.major_radius * rx, r.major_radius * ry, r.major_radius * rz} + normal;
      const std::int32_t texel =
          ShadowMap::texel_in(r.light, dot(point, r.light.across), dot(point, r.light.up));
      texels[k] = dot(normal, r.light.along) >= 0.0F ? texel : r.light.spare;
      depths[k] = dot(point, r.light.along);
    }
  }
}

using ShadowStripFunction = void (*)(const ShadowProjection&, const void*, int, float*,
                                     std::int32_t*);

#ifdef DONUT_HAS_AVX2_PASS
template <typename Strip>
[[gnu::target("avx2")]] void project_shadow_strip_avx2(const ShadowProjection& frame,
                                                       const void* strip, int length, float* depths,
                                                       std::int32_t* texels) {
  project_shadow_strip(frame, *static_cast<const Strip*>(strip), length, depths, texels);
}
#endif

template <typename Strip>
void project_shadow_strip_portable(const ShadowProjection& frame, const void* strip, int length,
                                   float* depths, std::int32_t* texels) {
  project_shadow_strip(frame, *static_cast<const Strip*>(strip), length, depths, texels);
}

template <typename Strip>
ShadowStripFunction shadow_strip_function([[maybe_unused]] bool avx2) {
#ifdef DONUT_HAS_AVX2_PASS
  if (avx2) {
    return project_shadow_strip_avx2<Strip>;
  }
#endif
  return project_shadow_strip_portable<Strip>;
}

// As pass 2, the nearest sample to the light wins, but without a branch: texels are wider than
// the samples are apart, so the test would often compare near-equal depths, mispredicted.
void shadow_depth_test(const std::int32_t* __restrict texels, const float* __restrict depths,
                       int length, float* __restrict map) {
  for (int k = 0; k < length; ++k) {
    map[texels[k]] = std::min(map[texels[k]], depths[k]);
  }
}

}  // namespace

void Rasterizer::cast_shadows(const PristineCloud& cloud, const Mat3& turn, const Scene& scene) {
  // Texels a pixel wide at the donut's middle, wider where the samples are sparse: each texel the
  // surface covers must hold a sample, so they lie no further apart than kMaxSampleSpacingPixels
  // of a texel. Where the samples are closer than that need (in perspective, at the automatic
  // density, they are close enough for the nearest points, twice as near), the map is drawn
  // from a cloud with fewer of them: a quarter.
  const SampleCounts counts = cloud.counts();
  const double major_radius = cloud.major_radius();
  const double bound = bounding_radius(major_radius);
  const double spacing = kTwoPi * std::max(bound / counts.theta, kTubeRadius / counts.phi);
  const double pixel = 1.0 / std::max(scene.mapping.scale_x, scene.mapping.scale_y);
  const int stride = std::clamp(static_cast<int>(pixel * kMaxSampleSpacingPixels / spacing), 1, 2);
  const SampleCounts sparse{(counts.theta + stride - 1) / stride,
                            (counts.phi + stride - 1) / stride};
  if (!shadow_cloud_ || shadow_cloud_->counts() != sparse ||
      shadow_cloud_->major_radius() != major_radius) {
    shadow_cloud_.emplace(major_radius, sparse);
  }
  const double texel = std::max(pixel, stride * spacing / kMaxSampleSpacingPixels);
  // A lit point meets only occluders' far sides (see ShadowMap): the bias covers the half pixel
  // by which its point, taken at the pixel's centre, may be off the surface.
  shadow_map_.begin(scene.toward_light, bound, texel, texel);
  const ShadowProjection frame{to_float(turn.column(2)), static_cast<float>(major_radius),
                               shadow_map_.frame()};
  if (sparse.phi < sparse.theta) {
    turn_radials(*shadow_cloud_, turn);
  }
  const bool avx2 = use_avx2();
  // The light's back faces: n . L <= 0.
  visit_arcs(*shadow_cloud_, turn, Facing{scene.toward_light, 0.0},
             [&](const auto& strip, int length) {
               const int blocks = (length + kProjectBlock - 1) / kProjectBlock * kProjectBlock;
               shadow_strip_function<std::decay_t<decltype(strip)>>(avx2)(
                   frame, &strip, blocks, depth_.data(), pixel_.data());
               shadow_depth_test(pixel_.data(), depth_.data(), length, shadow_map_.depth_data());
             });
}

}  // namespace donut
