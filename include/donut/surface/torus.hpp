// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

#include "donut/math/vec3.hpp"

namespace donut {

inline constexpr double kTubeRadius = 1.0;

// How many samples around the major circle (theta) and around the tube (phi).
struct SampleCounts {
  int theta = 0;
  int phi = 0;

  std::int64_t total() const { return std::int64_t{theta} * phi; }
  friend constexpr bool operator==(const SampleCounts&, const SampleCounts&) = default;
};

// The seed's per-sample struct (section 5): a surface point and the point one unit normal away.
struct SurfaceSample {
  Vec3d point;
  Vec3d normal_point;
};

// G(phi, theta) = ((R + sin phi) cos theta, (R + sin phi) sin theta, cos phi), seed section 2.
Vec3d torus_point(double major_radius, double theta, double phi);
// dG/dphi x dG/dtheta, normalised: (sin phi cos theta, sin phi sin theta, cos phi).
Vec3d torus_unit_normal(double theta, double phi);

// The pristine point cloud: the torus sampled once on a theta x phi grid and never modified.
// Every sample is stored through its two factors, since G splits into a per-ring and a per-circle
// term: normal(i, j) = sin(phi_j) radial_i + cos(phi_j) e_z and point(i, j) = R radial_i +
// normal(i, j), with radial_i = (cos theta_i, sin theta_i, 0). That keeps theta + phi numbers
// instead of theta * phi points, and lets the transform run once per ring instead of per point.
class PristineCloud {
 public:
  struct Ring {
    double cos_theta;
    double sin_theta;
  };

  PristineCloud(double major_radius, SampleCounts counts);

  double major_radius() const { return major_radius_; }
  SampleCounts counts() const { return counts_; }
  const std::vector<Ring>& rings() const { return rings_; }
  // The circle around the tube, in float for the per-sample loop.
  const std::vector<float>& sin_phi() const { return sin_phi_; }
  const std::vector<float>& cos_phi() const { return cos_phi_; }
  // The same circle twice over and a few samples more (kWrapPadding), so that any arc of it is
  // one run of consecutive entries, rounded up to whole vectors.
  static constexpr int kWrapPadding = 16;
  const std::vector<float>& sin_phi_wrapped() const { return sin_phi_wrapped_; }
  const std::vector<double>& sin_phi_exact() const { return sin_phi_exact_; }
  const std::vector<double>& cos_phi_exact() const { return cos_phi_exact_; }
  const std::vector<float>& cos_phi_wrapped() const { return cos_phi_wrapped_; }

  // Sample (i, j) at theta_i = 2 pi i / theta-count and phi_j = 2 pi j / phi-count.
  SurfaceSample sample(int theta_index, int phi_index) const;

  friend bool operator==(const PristineCloud&, const PristineCloud&) = default;

 private:
  double major_radius_;
  SampleCounts counts_;
  std::vector<Ring> rings_;
  std::vector<double> sin_phi_exact_;
  std::vector<double> cos_phi_exact_;
  std::vector<float> sin_phi_;
  std::vector<float> cos_phi_;
  std::vector<float> sin_phi_wrapped_;
  std::vector<float> cos_phi_wrapped_;
};

}  // namespace donut
