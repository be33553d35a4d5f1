// SPDX-License-Identifier: MIT
#include "donut/render/rasterizer.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "donut/math/rotation.hpp"
#include "donut/scene/sampling.hpp"

#if defined(__x86_64__) || defined(__i386__)
#define DONUT_HAS_AVX2_PASS 1  // see project_run_avx2
#endif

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

// Pass 1 works in blocks of this many samples: one AVX2 vector, two SSE2 ones.
constexpr int kProjectBlock = 8;
static_assert(PristineCloud::kWrapPadding >= kProjectBlock);

// Everything pass 1 needs for a frame, in float.
struct FrameProjection {
  Vec3f axis;  // T applied to e_z
  Vec3f light;
  Vec3f half;  // Blinn-Phong's half vector
  float ambient, specular;
  float major_radius;
  float camera_distance;
  float center_x, center_y, scale_x, scale_y;
  float width, height;
  std::int32_t stride;
  std::int32_t spare_pixel;
};

// One sample: (s, c) = (sin phi, cos phi) around the tube, (rx, ry, rz) its ring's radial
// direction T (cos theta, sin theta, 0). Stores its depth, light and pixel (the raster's spare
// pixel when it faces away or falls outside). No branches, so the loops around it vectorise.
// Shaded, the light adds the ambient fill and the highlight of surface_brightness(); plain, it
// is the seed's n . L.
// Samples, their depths, lights and pixels; with kFill, also the part of the light that is the
// ambient fill, which a shadow leaves.
struct ProjectedRun {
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
    depth = pz + r.camera_distance;
    facing = nx * px + ny * py + nz * depth;
    shrink = r.camera_distance / depth;
  }
  const float column = r.center_x + px * shrink * r.scale_x;
  const float row = r.center_y - py * shrink * r.scale_y;
  const bool inside =
      (facing <= 0.0F) & (column >= 0.0F) & (row >= 0.0F) & (column < r.width) & (row < r.height);
  // Clamped so that the conversion to int is defined whatever the sample.
  const auto x = static_cast<std::int32_t>(std::min(std::max(column, 0.0F), r.width - 1.0F));
  const auto y = static_cast<std::int32_t>(std::min(std::max(row, 0.0F), r.height - 1.0F));
  pixel_out = inside ? y * r.stride + x : r.spare_pixel;
  depth_out = depth;
  const float diffuse = nx * r.light.x + ny * r.light.y + nz * r.light.z;
  if constexpr (kShaded) {
    float highlight = std::max(0.0F, nx * r.half.x + ny * r.half.y + nz * r.half.z);
    static_assert(kShininess == 32, "five squarings");
    for (int square = 0; square < 5; ++square) {
      highlight *= highlight;
    }
    const float fill = r.ambient * std::max(0.0F, -nz);
    light_out = fill + (1.0F - r.ambient) * std::max(0.0F, diffuse) + r.specular * highlight;
    if constexpr (kFill) {
      fill_out = fill;
    }
  } else {
    light_out = diffuse;
  }
}

// Pass 1 over a run of samples, in whole blocks (`length` is a multiple of kProjectBlock and the
// arrays hold the extra samples), so the vectorised loop needs no scalar tail, which on short
// runs cost as much as the rest. Either along a ring (phi varies, the radial is the ring's) or
// along a circle around the axis (theta varies, phi is the circle's).
struct RingRun {
  const float* __restrict sin_phi;
  const float* __restrict cos_phi;
  Vec3f radial;
};
struct CircleRun {
  const float* __restrict radial_x;
  const float* __restrict radial_y;
  const float* __restrict radial_z;
  float sin_phi, cos_phi;
};

template <bool kPerspective, bool kShaded, bool kFill, typename Run>
[[gnu::always_inline]] inline void project_run(const FrameProjection& frame, const Run& run,
                                               int length, const ProjectedRun& out) {
  const FrameProjection r = frame;
  const Run u = run;
  float* __restrict depths = out.depths;
  float* __restrict lights = out.lights;
  float* __restrict fills = out.fills;
  std::int32_t* __restrict pixels = out.pixels;
  float unused = 0.0F;
  for (int block = 0; block < length; block += kProjectBlock) {
    for (int k = block; k < block + kProjectBlock; ++k) {
      float& fill = kFill ? fills[k] : unused;
      if constexpr (std::is_same_v<Run, RingRun>) {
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

// On x86, pass 1 built twice, for AVX2 and for any x86-64, one picked at run time: twice the
// lanes where the processor has them. (No FMA in either, so both give the same bits.) Chosen by
// hand rather than with target_clones, which clang does not take on templates. Elsewhere, the
// portable pass alone, which the compiler vectorises for that processor's baseline.
using ProjectRunFunction = void (*)(const FrameProjection&, const void*, int, const ProjectedRun&);

#ifdef DONUT_HAS_AVX2_PASS
template <bool kPerspective, bool kShaded, bool kFill, typename Run>
[[gnu::target("avx2")]] void project_run_avx2(const FrameProjection& frame, const void* run,
                                              int length, const ProjectedRun& out) {
  project_run<kPerspective, kShaded, kFill>(frame, *static_cast<const Run*>(run), length, out);
}
#endif

template <bool kPerspective, bool kShaded, bool kFill, typename Run>
void project_run_portable(const FrameProjection& frame, const void* run, int length,
                          const ProjectedRun& out) {
  project_run<kPerspective, kShaded, kFill>(frame, *static_cast<const Run*>(run), length, out);
}

bool processor_has_avx2() {
#ifdef DONUT_HAS_AVX2_PASS
  static const bool avx2 = __builtin_cpu_supports("avx2") != 0;
  return avx2;
#else
  return false;
#endif
}

template <bool kPerspective, bool kShaded, bool kFill, typename Run>
ProjectRunFunction project_run_function([[maybe_unused]] bool avx2) {
#ifdef DONUT_HAS_AVX2_PASS
  if (avx2) {
    return project_run_avx2<kPerspective, kShaded, kFill, Run>;
  }
#endif
  return project_run_portable<kPerspective, kShaded, kFill, Run>;
}

// Pass 2: the nearest sample in each pixel wins. Samples that land nowhere go to the spare
// pixel, so the only branch is the depth test, which is well predicted: along a ring, depth
// changes smoothly. (A branch-free select measured slower: it chains each store to the next load.)
void depth_test(const std::int32_t* __restrict pixels, const float* __restrict depths,
                const float* __restrict lights, int length, float* __restrict raster_depth,
                float* __restrict raster_light) {
  for (int k = 0; k < length; ++k) {
    const std::int32_t pixel = pixels[k];
    if (depths[k] < raster_depth[pixel]) {
      raster_depth[pixel] = depths[k];
      raster_light[pixel] = lights[k];
    }
  }
}

// Pass 2 keeping the fill too, for the shadows.
void depth_test_with_fill(const ProjectedRun& run, int length, float* __restrict raster_depth,
                          float* __restrict raster_light, float* __restrict raster_fill) {
  for (int k = 0; k < length; ++k) {
    const std::int32_t pixel = run.pixels[k];
    if (run.depths[k] < raster_depth[pixel]) {
      raster_depth[pixel] = run.depths[k];
      raster_light[pixel] = run.lights[k];
      raster_fill[pixel] = run.fills[k];
    }
  }
}

// The shadow pass, the samples seen from the light: per sample its depth along the light and
// its texel, the spare one unless it faces away from the light (see ShadowMap). As pass 1,
// branch-free and in whole blocks, built for AVX2 too.
struct ShadowProjection {
  Vec3f axis;
  float major_radius;
  ShadowMap::Frame light;
};

template <typename Run>
[[gnu::always_inline]] inline void project_shadow_run(const ShadowProjection& frame, const Run& run,
                                                      int length, float* __restrict depths,
                                                      std::int32_t* __restrict texels) {
  const ShadowProjection r = frame;
  const Run u = run;
  for (int block = 0; block < length; block += kProjectBlock) {
    for (int k = block; k < block + kProjectBlock; ++k) {
      float s, c, rx, ry, rz;
      if constexpr (std::is_same_v<Run, RingRun>) {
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

using ShadowRunFunction = void (*)(const ShadowProjection&, const void*, int, float*,
                                   std::int32_t*);

#ifdef DONUT_HAS_AVX2_PASS
template <typename Run>
[[gnu::target("avx2")]] void project_shadow_run_avx2(const ShadowProjection& frame, const void* run,
                                                     int length, float* depths,
                                                     std::int32_t* texels) {
  project_shadow_run(frame, *static_cast<const Run*>(run), length, depths, texels);
}
#endif

template <typename Run>
void project_shadow_run_portable(const ShadowProjection& frame, const void* run, int length,
                                 float* depths, std::int32_t* texels) {
  project_shadow_run(frame, *static_cast<const Run*>(run), length, depths, texels);
}

template <typename Run>
ShadowRunFunction shadow_run_function([[maybe_unused]] bool avx2) {
#ifdef DONUT_HAS_AVX2_PASS
  if (avx2) {
    return project_shadow_run_avx2<Run>;
  }
#endif
  return project_shadow_run_portable<Run>;
}

// As pass 2, the nearest sample to the light wins, but without a branch: texels are wider than
// the samples are apart, so the test would often compare near-equal depths, mispredicted.
void shadow_depth_test(const std::int32_t* __restrict texels, const float* __restrict depths,
                       int length, float* __restrict map) {
  for (int k = 0; k < length; ++k) {
    map[texels[k]] = std::min(map[texels[k]], depths[k]);
  }
}

// atan2 to within 1.2e-5 rad (Abramowitz and Stegun 4.4.49 on [0, 1], extended by symmetry);
// about five times cheaper than the library's, and the runs are padded for the error.
double fast_atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double big = std::max(ax, ay);
  if (big == 0.0) {
    return 0.0;
  }
  const double t = std::min(ax, ay) / big;
  const double t2 = t * t;
  double angle =
      t * (0.9998660 + t2 * (-0.3302995 + t2 * (0.1801410 + t2 * (-0.0851330 + t2 * 0.0208351))));
  if (ay > ax) {
    angle = kTwoPi / 4.0 - angle;
  }
  if (x < 0.0) {
    angle = kTwoPi / 2.0 - angle;
  }
  return y < 0.0 ? -angle : angle;
}

}  // namespace

bool projection_pass_available(ProjectionPass pass) {
  return pass != ProjectionPass::Avx2 || processor_has_avx2();
}

void Rasterizer::use_projection_pass(ProjectionPass pass) {
  pass_ = projection_pass_available(pass) ? pass : ProjectionPass::Automatic;
}

FacingWave facing_wave(double a, double b) {
  return {std::sqrt(a * a + b * b), fast_atan2(b, a)};
}

FacingWave scaled_wave(const FacingWave& wave, double factor) {
  return {std::abs(factor) * wave.amplitude, factor < 0.0 ? wave.phase + kTwoPi / 2.0 : wave.phase};
}

SampleRuns front_facing_runs(double a, double b, double c, int count) {
  return front_facing_runs(facing_wave(a, b), c, count);
}

SampleRuns front_facing_runs(const FacingWave& wave, double c, int count) {
  // Slack in the facing test, far above float rounding, so no sample the per-sample test would
  // keep is left out; two more samples on each side cover fast_atan2's error (at most 2.4e-5 rad
  // for the two calls, less than one step of the finest circle, 2 pi / 100000).
  constexpr double kSlack = 1e-4;
  SampleRuns runs;
  // Front-facing where sin(phi + phase) <= -k.
  const double k = (c - kSlack) / std::max(wave.amplitude, 1e-300);
  if (k >= 1.0) {
    return runs;  // the whole circle faces away
  }
  int first = 0;
  int length = count;
  if (k > -1.0) {
    const double asin_k = fast_atan2(k, std::sqrt(1.0 - k * k));
    const double pi = kTwoPi / 2.0;
    const double per_radian = count / kTwoPi;
    const double begin = std::floor((pi + asin_k - wave.phase) * per_radian) - 2.0;
    const double end = std::ceil((kTwoPi - asin_k - wave.phase) * per_radian) + 3.0;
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
  if (scene.plain_light()) {
    draw_runs<true, false, false>(cloud, angles, scene, raster);
  } else if (scene.shadows) {
    draw_runs<true, true, true>(cloud, angles, scene, raster);
  } else {
    draw_runs<true, true, false>(cloud, angles, scene, raster);
  }
  if (scene.shadows && !scene.mapping.empty()) {
    cast_shadows(cloud, rotation_zyx(angles), scene);
    apply_shadows(shadow_map_, scene.mapping, scene.plain_light() ? nullptr : pixel_fill_.data(),
                  raster);
  }
}

void Rasterizer::transform_only(const PristineCloud& cloud, const EulerAngles& angles,
                                const Scene& scene, Raster& raster) {
  draw_runs<false, false, false>(cloud, angles, scene, raster);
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

template <typename DrawArc>
void Rasterizer::visit_arcs(const PristineCloud& cloud, const Mat3& turn, const Facing& facing,
                            DrawArc&& draw_arc) {
  const SampleCounts counts = cloud.counts();
  const Vec3d turned_x = turn.column(0);
  const Vec3d turned_y = turn.column(1);
  const double x_w = dot(turned_x, facing.toward);
  const double y_w = dot(turned_y, facing.toward);
  const double axis_w = dot(turn.column(2), facing.toward);
  const double major_radius = cloud.major_radius();
  // The arc of the runs as one stretch of a wrapped circle: its start and its length.
  const auto arc = [](const SampleRuns& runs) {
    return std::pair{runs.begin[0], runs.runs == 0
                                        ? 0
                                        : runs.end[0] - runs.begin[0] +
                                              (runs.runs == 2 ? runs.end[1] - runs.begin[1] : 0)};
  };

  if (counts.phi >= counts.theta) {
    // Ring by ring: T turns each ring's radial direction once. With normal n = s radial + c axis
    // and point p = R radial + n, n . p = R s + 1, so the facing test is linear in s and c.
    // Every ring's arc first, as for the circles below.
    const std::vector<PristineCloud::Ring>& rings = cloud.rings();
    arcs_.resize(rings.size());
    for (std::size_t i = 0; i < rings.size(); ++i) {
      const double radial_w = rings[i].cos_theta * x_w + rings[i].sin_theta * y_w;
      arcs_[i] = arc(front_facing_runs(facing.along_point * major_radius + radial_w, axis_w,
                                       facing.along_point, counts.phi));
    }
    for (std::size_t i = 0; i < rings.size(); ++i) {
      const auto [begin, length] = arcs_[i];
      const Vec3d radial = rings[i].cos_theta * turned_x + rings[i].sin_theta * turned_y;
      draw_arc(RingRun{cloud.sin_phi_wrapped().data() + begin,
                       cloud.cos_phi_wrapped().data() + begin, to_float(radial)},
               length);
    }
    return;
  }
  // Circle by circle around the axis, when the rings are the short way: the same samples with
  // the same arithmetic, in longer runs (turn_radials() has turned the radial directions). Along
  // a circle the facing test is linear in cos theta and sin theta, and the wave's phase is the
  // same for every circle (its amplitude scales with sin phi), so it is found once. Every
  // circle's arc first, in a loop of its own: each is a chain of divisions and square roots,
  // which that way overlap.
  const FacingWave wave = facing_wave(y_w, x_w);
  arcs_.resize(static_cast<std::size_t>(counts.phi));
  for (std::size_t j = 0; j < arcs_.size(); ++j) {
    const double s = cloud.sin_phi_exact()[j];
    const double c = cloud.cos_phi_exact()[j];
    arcs_[j] = arc(front_facing_runs(scaled_wave(wave, s),
                                     facing.along_point * (major_radius * s + 1.0) + c * axis_w,
                                     counts.theta));
  }
  for (std::size_t j = 0; j < arcs_.size(); ++j) {
    const auto [begin, length] = arcs_[j];
    const auto at = static_cast<std::size_t>(begin);
    draw_arc(CircleRun{radial_x_.data() + at, radial_y_.data() + at, radial_z_.data() + at,
                       cloud.sin_phi()[j], cloud.cos_phi()[j]},
             length);
  }
}

template <bool kDepthTest, bool kShaded, bool kFill>
void Rasterizer::draw_runs(const PristineCloud& cloud, const EulerAngles& angles,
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
  FrameProjection frame{};
  frame.axis = to_float(turn.column(2));
  frame.light = to_float(scene.toward_light);
  frame.half = to_float(half_vector(scene.toward_light));
  frame.ambient = static_cast<float>(scene.ambient);
  frame.specular = static_cast<float>(scene.specular);
  frame.major_radius = static_cast<float>(cloud.major_radius());
  frame.camera_distance = static_cast<float>(distance);
  frame.center_x = static_cast<float>(scene.mapping.center_x);
  frame.center_y = static_cast<float>(scene.mapping.center_y);
  frame.scale_x = static_cast<float>(scene.mapping.scale_x);
  frame.scale_y = static_cast<float>(scene.mapping.scale_y);
  frame.width = static_cast<float>(raster.width());
  frame.height = static_cast<float>(raster.height());
  frame.stride = raster.width();
  frame.spare_pixel = static_cast<std::int32_t>(raster.spare_pixel());
  const bool avx2 =
      pass_ == ProjectionPass::Avx2 || (pass_ == ProjectionPass::Automatic && processor_has_avx2());
  const ProjectedRun out{depth_.data(), illumination_.data(), fill_.data(), pixel_.data()};

  if (counts.phi < counts.theta) {
    turn_radials(cloud, turn);
  }
  // The viewer sees the samples with n . (p - camera) = R s + 1 + D n.z <= 0 (perspective) or
  // n.z <= 0 (orthographic).
  const Facing facing =
      perspective ? Facing{Vec3d{0.0, 0.0, distance}, 1.0} : Facing{Vec3d{0.0, 0.0, 1.0}, 0.0};
  // Projects and depth-tests one arc of `length` samples from `begin` of a wrapped run.
  visit_arcs(cloud, turn, facing, [&](const auto& run, int length) {
    const int blocks = (length + kProjectBlock - 1) / kProjectBlock * kProjectBlock;
    using Run = std::decay_t<decltype(run)>;
    (perspective
         ? project_run_function<true, kShaded, kFill, Run>(avx2)
         : project_run_function<false, kShaded, kFill, Run>(avx2))(frame, &run, blocks, out);
    if constexpr (kDepthTest && kFill) {
      depth_test_with_fill(out, length, raster.depth_data(), raster.illumination_data(),
                           pixel_fill_.data());
    } else if constexpr (kDepthTest) {
      depth_test(pixel_.data(), depth_.data(), illumination_.data(), length, raster.depth_data(),
                 raster.illumination_data());
    }
  });
}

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
  const bool avx2 =
      pass_ == ProjectionPass::Avx2 || (pass_ == ProjectionPass::Automatic && processor_has_avx2());
  // The light's back faces: n . L <= 0.
  visit_arcs(*shadow_cloud_, turn, Facing{scene.toward_light, 0.0},
             [&](const auto& run, int length) {
               const int blocks = (length + kProjectBlock - 1) / kProjectBlock * kProjectBlock;
               shadow_run_function<std::decay_t<decltype(run)>>(avx2)(frame, &run, blocks,
                                                                      depth_.data(), pixel_.data());
               shadow_depth_test(pixel_.data(), depth_.data(), length, shadow_map_.depth_data());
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
