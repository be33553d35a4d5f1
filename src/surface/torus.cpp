// SPDX-License-Identifier: MIT
#include "donut/surface/torus.hpp"

#include <cmath>
#include <stdexcept>

#include "donut/math/angles.hpp"

namespace donut {

Vec3d torus_point(double major_radius, double theta, double phi) {
  const double ring = major_radius + kTubeRadius * std::sin(phi);
  return {ring * std::cos(theta), ring * std::sin(theta), kTubeRadius * std::cos(phi)};
}

Vec3d torus_unit_normal(double theta, double phi) {
  return {std::sin(phi) * std::cos(theta), std::sin(phi) * std::sin(theta), std::cos(phi)};
}

PristineCloud::PristineCloud(double major_radius, SampleCounts counts)
    : major_radius_(major_radius), counts_(counts) {
  if (counts.theta < 1 || counts.phi < 1) {
    throw std::invalid_argument("a torus needs at least one sample each way");
  }
  rings_.reserve(static_cast<std::size_t>(counts.theta));
  for (int i = 0; i < counts.theta; ++i) {
    const double theta = kTwoPi * i / counts.theta;
    rings_.push_back({std::cos(theta), std::sin(theta)});
  }
  const auto phi_count = static_cast<std::size_t>(counts.phi);
  sin_phi_exact_.reserve(phi_count);
  cos_phi_exact_.reserve(phi_count);
  for (int j = 0; j < counts.phi; ++j) {
    const double phi = kTwoPi * j / counts.phi;
    sin_phi_exact_.push_back(std::sin(phi));
    cos_phi_exact_.push_back(std::cos(phi));
  }
  sin_phi_.assign(sin_phi_exact_.begin(), sin_phi_exact_.end());
  cos_phi_.assign(cos_phi_exact_.begin(), cos_phi_exact_.end());
  const std::size_t wrapped = 2 * phi_count + kWrapPadding;
  sin_phi_wrapped_.reserve(wrapped);
  cos_phi_wrapped_.reserve(wrapped);
  for (std::size_t j = 0; j < wrapped; ++j) {
    sin_phi_wrapped_.push_back(sin_phi_[j % phi_count]);
    cos_phi_wrapped_.push_back(cos_phi_[j % phi_count]);
  }
}

SurfaceSample PristineCloud::sample(int theta_index, int phi_index) const {
  const Ring& ring = rings_.at(static_cast<std::size_t>(theta_index));
  const auto j = static_cast<std::size_t>(phi_index);
  const Vec3d radial{ring.cos_theta, ring.sin_theta, 0.0};
  const Vec3d normal = sin_phi_exact_.at(j) * radial + Vec3d{0.0, 0.0, cos_phi_exact_.at(j)};
  const Vec3d point = major_radius_ * radial + kTubeRadius * normal;
  return {point, point + normal};
}

}  // namespace donut
