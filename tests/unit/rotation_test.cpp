// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "donut/math/rotation.hpp"
#include "mat3_checks.hpp"

namespace donut {
namespace {

constexpr double kPi = kTwoPi / 2.0;

void expect_near(const Mat3& a, const Mat3& b, double tolerance = 1e-12) {
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_NEAR(a.m[r][c], b.m[r][c], tolerance) << "entry [" << r << "][" << c << "]";
    }
  }
}

void expect_near(Vec3d a, Vec3d b, double tolerance = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

std::vector<EulerAngles> random_angles(int count) {
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> angle(-10.0, 10.0);
  std::vector<EulerAngles> angles;
  for (int i = 0; i < count; ++i) {
    angles.push_back({angle(random), angle(random), angle(random)});
  }
  return angles;
}

TEST(Rotation, QuarterTurnsMoveAxesTheRightWay) {
  // Right-handed: a quarter turn about x takes y to z, about y takes z to x, about z takes x to y.
  expect_near(rotation_x(kPi / 2) * Vec3d{0, 1, 0}, {0, 0, 1});
  expect_near(rotation_x(kPi / 2) * Vec3d{0, 0, 1}, {0, -1, 0});
  expect_near(rotation_y(kPi / 2) * Vec3d{0, 0, 1}, {1, 0, 0});
  expect_near(rotation_y(kPi / 2) * Vec3d{1, 0, 0}, {0, 0, -1});
  expect_near(rotation_z(kPi / 2) * Vec3d{1, 0, 0}, {0, 1, 0});
  expect_near(rotation_z(kPi / 2) * Vec3d{0, 1, 0}, {-1, 0, 0});
  // Each leaves its own axis alone.
  expect_near(rotation_x(0.7) * Vec3d{1, 0, 0}, {1, 0, 0});
  expect_near(rotation_y(0.7) * Vec3d{0, 1, 0}, {0, 1, 0});
  expect_near(rotation_z(0.7) * Vec3d{0, 0, 1}, {0, 0, 1});
}

TEST(Rotation, SeedSectionThreeFormulaForX) {
  // y2 = y1 cos(a) - z1 sin(a), z2 = y1 sin(a) + z1 cos(a).
  const double a = 0.4;
  const Vec3d p{0.3, -1.2, 2.5};
  expect_near(rotation_x(a) * p,
              {p.x, p.y * std::cos(a) - p.z * std::sin(a), p.y * std::sin(a) + p.z * std::cos(a)});
}

TEST(Rotation, ClosedFormEqualsProductZYX) {
  for (const EulerAngles& a : random_angles(200)) {
    expect_near(rotation_zyx(a), rotation_z(a.gamma) * rotation_y(a.beta) * rotation_x(a.alpha));
  }
}

TEST(Rotation, IsOrthonormalWithDeterminantOne) {
  for (const EulerAngles& a : random_angles(200)) {
    const Mat3 t = rotation_zyx(a);
    expect_near(t * transposed(t), Mat3::identity());
    EXPECT_NEAR(determinant(t), 1.0, 1e-12);
  }
}

TEST(Rotation, QuarterTurnsOfTheComposite) {
  expect_near(rotation_zyx({}), Mat3::identity());
  // alpha alone is X, beta alone is Y, gamma alone is Z.
  expect_near(rotation_zyx({kPi / 2, 0, 0}), rotation_x(kPi / 2));
  expect_near(rotation_zyx({0, kPi / 2, 0}), rotation_y(kPi / 2));
  expect_near(rotation_zyx({0, 0, kPi / 2}), rotation_z(kPi / 2));
  // X first, Z last: x stays put under X, goes to -z under Y, and Z leaves z alone.
  expect_near(rotation_zyx({kPi / 2, kPi / 2, kPi / 2}) * Vec3d{1, 0, 0}, {0, 0, -1});
  // y goes to z under X, to x under Y, to y under Z.
  expect_near(rotation_zyx({kPi / 2, kPi / 2, kPi / 2}) * Vec3d{0, 1, 0}, {0, 1, 0});
}

TEST(Rotation, SeedsPrintedBottomMiddleEntryIsWrong) {
  // The seed prints T[2][1] = sin(beta) cos(beta); the product gives sin(alpha) cos(beta).
  const EulerAngles a{0.3, 1.1, -0.8};
  const Mat3 product = rotation_z(a.gamma) * rotation_y(a.beta) * rotation_x(a.alpha);
  EXPECT_NEAR(product.m[2][1], std::sin(a.alpha) * std::cos(a.beta), 1e-15);
  EXPECT_GT(std::abs(product.m[2][1] - std::sin(a.beta) * std::cos(a.beta)), 0.1);
  EXPECT_NEAR(rotation_zyx(a).m[2][1], product.m[2][1], 1e-15);
}

TEST(Rotation, AboutAnAxisTurnsCounterclockwiseLookingDownIt) {
  expect_near(rotation_about({0, 0, 1}, kPi / 2) * Vec3d{1, 0, 0}, {0, 1, 0});
  expect_near(rotation_about({1, 0, 0}, kPi / 2) * Vec3d{0, 1, 0}, {0, 0, 1});
  expect_near(rotation_about({0, 1, 0}, kPi / 2) * Vec3d{0, 0, 1}, {1, 0, 0});
  expect_near(rotation_about({0, 0, 1}, 0.7), rotation_z(0.7));
  const double third = 1.0 / std::sqrt(3.0);
  const Mat3 r = rotation_about({third, third, third}, 2.0);
  expect_near(r * transposed(r), Mat3::identity());
  EXPECT_NEAR(determinant(r), 1.0, 1e-12);
  expect_near(r * Vec3d{third, third, third}, {third, third, third});  // the axis stays
}

TEST(Rotation, EulerAnglesGiveBackTheMatrixAndTheNearestTriple) {
  for (const EulerAngles& a : random_angles(500)) {
    const Mat3 t = rotation_zyx(a);
    const EulerAngles same = euler_angles(t, wrapped(a));
    expect_near(rotation_zyx(same), t, 1e-9);
    EXPECT_NEAR(same.alpha, wrap_angle(a.alpha), 1e-9);
    EXPECT_NEAR(same.beta, wrap_angle(a.beta), 1e-9);
    EXPECT_NEAR(same.gamma, wrap_angle(a.gamma), 1e-9);
    // The other triple of the same rotation, when asked for near it.
    const EulerAngles other = wrapped({a.alpha + kPi, kPi - a.beta, a.gamma + kPi});
    const EulerAngles near_other = euler_angles(t, other);
    expect_near(rotation_zyx(near_other), t, 1e-9);
    EXPECT_NEAR(std::remainder(near_other.beta - other.beta, kTwoPi), 0.0, 1e-9);
  }
  // Gimbal lock (cos beta = 0): alpha stays, gamma takes up the rest.
  for (const double beta : {kPi / 2, -kPi / 2}) {
    const Mat3 t = rotation_zyx({0.4, beta, 1.1});
    const EulerAngles locked = euler_angles(t, {2.0, 0.0, 0.0});
    expect_near(rotation_zyx(locked), t, 1e-9);
    EXPECT_NEAR(locked.alpha, 2.0, 1e-12);
  }
}

TEST(Angles, WrapIntoZeroToTwoPi) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_angle(kTwoPi), 0.0);
  EXPECT_NEAR(wrap_angle(-1.0), kTwoPi - 1.0, 1e-15);
  EXPECT_NEAR(wrap_angle(7.0), 7.0 - kTwoPi, 1e-15);
  for (double value : {-1e-300, -1e-17, 1e9, -1e9, 3.0 * kTwoPi}) {
    const double wrapped = wrap_angle(value);
    EXPECT_GE(wrapped, 0.0) << value;
    EXPECT_LT(wrapped, kTwoPi) << value;
  }
}

}  // namespace
}  // namespace donut
