// SPDX-License-Identifier: MIT
#include "donut/render/facing_arcs.hpp"

#include <algorithm>
#include <cmath>

#include "donut/math/angles.hpp"

namespace donut {
namespace {

// atan2 to within 1.2e-5 rad (Abramowitz and Stegun 4.4.49 on [0, 1], extended by symmetry);
// about five times cheaper than the library's, and the strips are padded for the error.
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

FacingWave facing_wave(double a, double b) {
  return {std::sqrt(a * a + b * b), fast_atan2(b, a)};
}

FacingWave scaled_wave(const FacingWave& wave, double factor) {
  return {std::abs(factor) * wave.amplitude, factor < 0.0 ? wave.phase + kTwoPi / 2.0 : wave.phase};
}

SampleStrips front_facing_strips(double a, double b, double c, int count) {
  return front_facing_strips(facing_wave(a, b), c, count);
}

SampleStrips front_facing_strips(const FacingWave& wave, double c, int count) {
  // Slack in the facing test, far above float rounding, so no sample the per-sample test would
  // keep is left out; two more samples on each side cover fast_atan2's error (at most 2.4e-5 rad
  // for the two calls, less than one step of the finest circle, 2 pi / 100000).
  constexpr double kSlack = 1e-4;
  SampleStrips strips;
  // Front-facing where sin(phi + phase) <= -k.
  const double k = (c - kSlack) / std::max(wave.amplitude, 1e-300);
  if (k >= 1.0) {
    return strips;  // the whole circle faces away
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
  strips.begin[0] = first;
  strips.end[0] = std::min(count, first + length);
  strips.count = 1;
  if (first + length > count) {
    strips.begin[1] = 0;
    strips.end[1] = first + length - count;
    strips.count = 2;
  }
  return strips;
}

}  // namespace donut
