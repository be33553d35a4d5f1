// SPDX-License-Identifier: MIT
#pragma once

// What the torus's two passes over its samples share, the picture's (rasterizer.cpp) and the
// shadow map's (shadow_pass.cpp): the blocks pass 1 works in, the strips of samples it is given,
// and the walk over the arcs that face the viewer or the light.
// For render/ only.

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "donut/render/rasterizer.hpp"
#include "donut/render/sample_shading.hpp"

namespace donut {

// Pass 1 works in blocks of this many samples: one AVX2 vector, two SSE2 ones.
constexpr int kProjectBlock = 8;
static_assert(PristineCloud::kWrapPadding >= kProjectBlock);

// Pass 1 over a strip of samples, in whole blocks (`length` is a multiple of kProjectBlock and the
// arrays hold the extra samples), so the vectorised loop needs no scalar tail, which on short
// strips cost as much as the rest. Either along a ring (phi varies, the radial is the ring's) or
// along a circle around the axis (theta varies, phi is the circle's).
struct RingStrip {
  const float* __restrict sin_phi;
  const float* __restrict cos_phi;
  Vec3f radial;
};
struct CircleStrip {
  const float* __restrict radial_x;
  const float* __restrict radial_y;
  const float* __restrict radial_z;
  float sin_phi, cos_phi;
};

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
  // The arc of the strips as one stretch of a wrapped circle: its start and its length.
  const auto arc = [](const SampleStrips& strips) {
    return std::pair{strips.begin[0],
                     strips.count == 0
                         ? 0
                         : strips.end[0] - strips.begin[0] +
                               (strips.count == 2 ? strips.end[1] - strips.begin[1] : 0)};
  };

  if (counts.phi >= counts.theta) {
    // Ring by ring: T turns each ring's radial direction once. With normal n = s radial + c axis
    // and point p = R radial + n, n . p = R s + 1, so the facing test is linear in s and c.
    // Every ring's arc first, as for the circles below.
    const std::vector<PristineCloud::Ring>& rings = cloud.rings();
    arcs_.resize(rings.size());
    for (std::size_t i = 0; i < rings.size(); ++i) {
      const double radial_w = rings[i].cos_theta * x_w + rings[i].sin_theta * y_w;
      arcs_[i] = arc(front_facing_strips(facing.along_point * major_radius + radial_w, axis_w,
                                         facing.along_point, counts.phi));
    }
    for (std::size_t i = 0; i < rings.size(); ++i) {
      const auto [begin, length] = arcs_[i];
      const Vec3d radial = rings[i].cos_theta * turned_x + rings[i].sin_theta * turned_y;
      draw_arc(RingStrip{cloud.sin_phi_wrapped().data() + begin,
                         cloud.cos_phi_wrapped().data() + begin, to_float(radial)},
               length);
    }
    return;
  }
  // Circle by circle around the axis, when the rings are the short way: the same samples with
  // the same arithmetic, in longer strips (turn_radials() has turned the radial directions). Along
  // a circle the facing test is linear in cos theta and sin theta, and the wave's phase is the
  // same for every circle (its amplitude scales with sin phi), so it is found once. Every
  // circle's arc first, in a loop of its own: each is a chain of divisions and square roots,
  // which that way overlap.
  const FacingWave wave = facing_wave(y_w, x_w);
  arcs_.resize(static_cast<std::size_t>(counts.phi));
  for (std::size_t j = 0; j < arcs_.size(); ++j) {
    const double s = cloud.sin_phi_exact()[j];
    const double c = cloud.cos_phi_exact()[j];
    arcs_[j] = arc(front_facing_strips(scaled_wave(wave, s),
                                       facing.along_point * (major_radius * s + 1.0) + c * axis_w,
                                       counts.theta));
  }
  for (std::size_t j = 0; j < arcs_.size(); ++j) {
    const auto [begin, length] = arcs_[j];
    const auto at = static_cast<std::size_t>(begin);
    draw_arc(CircleStrip{radial_x_.data() + at, radial_y_.data() + at, radial_z_.data() + at,
                         cloud.sin_phi()[j], cloud.cos_phi()[j]},
             length);
  }
}

}  // namespace donut
