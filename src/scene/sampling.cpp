// SPDX-License-Identifier: MIT
#include "donut/scene/sampling.hpp"

#include <algorithm>
#include <cmath>

#include "donut/math/angles.hpp"

namespace donut {
namespace {

constexpr int kMinSamplesPerCircle = 4;

int circle_samples(double circumference_pixels) {
  const double wanted = std::ceil(circumference_pixels / kMaxSampleSpacingPixels);
  // Multiples of four keep the grid symmetric under quarter turns.
  const int count = static_cast<int>(std::min(wanted, double{kMaxSamplesPerCircle}));
  return std::max(kMinSamplesPerCircle, (count + 3) / 4 * 4);
}

}  // namespace

SampleCounts automatic_sample_counts(double major_radius, const ScreenMapping& mapping) {
  const double pixels_per_unit = mapping.max_pixels_per_unit(major_radius);
  return {circle_samples(kTwoPi * bounding_radius(major_radius) * pixels_per_unit),
          circle_samples(kTwoPi * kTubeRadius * pixels_per_unit)};
}

SampleCounts automatic_grid_counts(const SurfaceExtent& extent, const ScreenMapping& mapping) {
  const double pixels_per_unit = mapping.max_pixels_per_unit_within(extent.bounding_radius);
  return {circle_samples(extent.u_length * pixels_per_unit),
          circle_samples(extent.v_length * pixels_per_unit)};
}

double max_density(SampleCounts base, std::int64_t max_samples) {
  const double total = std::max(1.0, static_cast<double>(base.total()));
  const double longest = std::max(1, std::max(base.theta, base.phi));
  return std::min(std::sqrt(static_cast<double>(max_samples) / total),
                  kMaxSamplesPerCircle / longest);
}

SampleCounts scaled_counts(SampleCounts base, double density, std::int64_t max_samples) {
  double theta = std::max(double{kMinSamplesPerCircle}, std::round(base.theta * density));
  double phi = std::max(double{kMinSamplesPerCircle}, std::round(base.phi * density));
  theta = std::min(theta, double{kMaxSamplesPerCircle});
  phi = std::min(phi, double{kMaxSamplesPerCircle});
  const double total = theta * phi;
  if (total > static_cast<double>(max_samples)) {
    const double shrink = std::sqrt(static_cast<double>(max_samples) / total);
    theta = std::floor(theta * shrink);
    phi = std::floor(phi * shrink);
  }
  return {static_cast<int>(theta), static_cast<int>(phi)};
}

}  // namespace donut
