// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstddef>

#include "donut/math/angles.hpp"
#include "donut/math/vec3.hpp"

namespace donut {

// Row-major 3x3 matrix: m[row][column].
struct Mat3 {
  std::array<std::array<double, 3>, 3> m{};

  static constexpr Mat3 identity() { return {{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}}; }
  constexpr Vec3d column(std::size_t c) const { return {m[0][c], m[1][c], m[2][c]}; }
};

Mat3 operator*(const Mat3& a, const Mat3& b);
Vec3d operator*(const Mat3& a, Vec3d v);

Mat3 rotation_x(double alpha);
Mat3 rotation_y(double beta);
Mat3 rotation_z(double gamma);

// T = Z(gamma) Y(beta) X(alpha), written out in closed form. The seed prints the bottom-middle
// entry as sin(beta)cos(beta); the product gives sin(alpha)cos(beta).
Mat3 rotation_zyx(const EulerAngles& angles);

// A turn by `radians` about the unit vector `axis` (counterclockwise, looking down the axis).
Mat3 rotation_about(Vec3d axis, double radians);

// Angles whose rotation_zyx is `t` (a rotation), wrapped. Every rotation has two such triples (one
// when cos(beta) is 0, with alpha and gamma then tied): this takes the one nearest to `near`, so
// that a small turn moves the angles a little.
EulerAngles euler_angles(const Mat3& t, const EulerAngles& near);

}  // namespace donut
