// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>

#include "donut/math/angles.hpp"
#include "donut/surface/torus.hpp"

namespace donut {
namespace {

// Distance from the torus surface: (sqrt(x^2 + y^2) - R)^2 + z^2 = 1 on it.
double off_surface(Vec3d p, double major_radius) {
  const double ring = std::hypot(p.x, p.y) - major_radius;
  return std::sqrt(ring * ring + p.z * p.z) - kTubeRadius;
}

TEST(Torus, ParameterisationMatchesSeed) {
  // G(phi, theta) = ((2 + sin phi) cos theta, (2 + sin phi) sin theta, cos phi).
  const double theta = 0.7, phi = 2.1;
  const Vec3d g = torus_point(2.0, theta, phi);
  EXPECT_NEAR(g.x, (2 + std::sin(phi)) * std::cos(theta), 1e-15);
  EXPECT_NEAR(g.y, (2 + std::sin(phi)) * std::sin(theta), 1e-15);
  EXPECT_NEAR(g.z, std::cos(phi), 1e-15);
}

TEST(Torus, NormalIsTheNormalisedCrossProductOfThePartials) {
  const double h = 1e-6;
  for (double theta : {0.0, 0.9, 2.5, 4.0}) {
    for (double phi : {0.3, 1.7, 3.3, 5.9}) {
      const Vec3d d_phi =
          (1 / (2 * h)) * (torus_point(2, theta, phi + h) - torus_point(2, theta, phi - h));
      const Vec3d d_theta =
          (1 / (2 * h)) * (torus_point(2, theta + h, phi) - torus_point(2, theta - h, phi));
      const Vec3d expected = normalized(cross(d_phi, d_theta));
      const Vec3d normal = torus_unit_normal(theta, phi);
      EXPECT_NEAR(normal.x, expected.x, 1e-8);
      EXPECT_NEAR(normal.y, expected.y, 1e-8);
      EXPECT_NEAR(normal.z, expected.z, 1e-8);
      EXPECT_NEAR(length(normal), 1.0, 1e-15);
    }
  }
}

TEST(Torus, CloudSamplesLieOnTheSurfaceWithOutwardUnitNormals) {
  for (double major_radius : {1.0, 2.0, 3.5}) {
    const PristineCloud cloud(major_radius, {36, 20});
    for (int i = 0; i < 36; ++i) {
      for (int j = 0; j < 20; ++j) {
        const SurfaceSample sample = cloud.sample(i, j);
        EXPECT_NEAR(off_surface(sample.point, major_radius), 0.0, 1e-12);
        const Vec3d normal = sample.normal_point - sample.point;
        EXPECT_NEAR(length(normal), 1.0, 1e-12);
        // Outward: the normal point is one unit further from the tube's core circle.
        const double theta = kTwoPi * i / 36;
        const Vec3d core{major_radius * std::cos(theta), major_radius * std::sin(theta), 0.0};
        EXPECT_NEAR(length(sample.point - core), kTubeRadius, 1e-12);
        EXPECT_NEAR(length(sample.normal_point - core), kTubeRadius + 1.0, 1e-12);
      }
    }
  }
}

TEST(Torus, CloudSamplesAreTheSeedsGridPoints) {
  const PristineCloud cloud(2.0, {8, 6});
  const SurfaceSample sample = cloud.sample(3, 5);
  const double theta = kTwoPi * 3 / 8, phi = kTwoPi * 5 / 6;
  const Vec3d g = torus_point(2.0, theta, phi);
  const Vec3d n = torus_unit_normal(theta, phi);
  EXPECT_NEAR(sample.point.x, g.x, 1e-14);
  EXPECT_NEAR(sample.point.y, g.y, 1e-14);
  EXPECT_NEAR(sample.point.z, g.z, 1e-14);
  EXPECT_NEAR(sample.normal_point.x, g.x + n.x, 1e-14);
  EXPECT_NEAR(sample.normal_point.y, g.y + n.y, 1e-14);
  EXPECT_NEAR(sample.normal_point.z, g.z + n.z, 1e-14);
  EXPECT_EQ(cloud.counts().total(), 48);
  EXPECT_EQ(cloud.rings().size(), 8U);
  EXPECT_EQ(cloud.sin_phi().size(), 6U);
}

TEST(Torus, RefusesAnEmptyGrid) {
  EXPECT_THROW(PristineCloud(2.0, {0, 10}), std::invalid_argument);
  EXPECT_THROW(PristineCloud(2.0, {10, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace donut
