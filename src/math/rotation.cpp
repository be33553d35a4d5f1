// SPDX-License-Identifier: MIT
#include "donut/math/rotation.hpp"

#include <cmath>

namespace donut {
namespace {

// How far apart two angles are around the circle, 0 to pi.
double angle_between(double a, double b) {
  return std::abs(std::remainder(a - b, kTwoPi));
}

double distance(const EulerAngles& a, const EulerAngles& b) {
  return angle_between(a.alpha, b.alpha) + angle_between(a.beta, b.beta) +
         angle_between(a.gamma, b.gamma);
}

}  // namespace

Mat3 operator*(const Mat3& a, const Mat3& b) {
  Mat3 p;
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      p.m[r][c] = a.m[r][0] * b.m[0][c] + a.m[r][1] * b.m[1][c] + a.m[r][2] * b.m[2][c];
    }
  }
  return p;
}

Vec3d operator*(const Mat3& a, Vec3d v) {
  return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z,
          a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
          a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
}

Mat3 rotation_x(double alpha) {
  const double c = std::cos(alpha), s = std::sin(alpha);
  return {{{{1, 0, 0}, {0, c, -s}, {0, s, c}}}};
}

Mat3 rotation_y(double beta) {
  const double c = std::cos(beta), s = std::sin(beta);
  return {{{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}}};
}

Mat3 rotation_z(double gamma) {
  const double c = std::cos(gamma), s = std::sin(gamma);
  return {{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}}};
}

Mat3 rotation_zyx(const EulerAngles& angles) {
  const double ca = std::cos(angles.alpha), sa = std::sin(angles.alpha);
  const double cb = std::cos(angles.beta), sb = std::sin(angles.beta);
  const double cg = std::cos(angles.gamma), sg = std::sin(angles.gamma);
  return {{{
      {cb * cg, sa * sb * cg - ca * sg, ca * sb * cg + sa * sg},
      {cb * sg, sa * sb * sg + ca * cg, ca * sb * sg - sa * cg},
      {-sb, sa * cb, ca * cb},
  }}};
}

Mat3 rotation_about(Vec3d axis, double radians) {
  // Rodrigues: I + sin K + (1 - cos) K^2, K the cross-product matrix of the axis.
  const double s = std::sin(radians), c = std::cos(radians), v = 1.0 - c;
  const double x = axis.x, y = axis.y, z = axis.z;
  return {{{
      {c + x * x * v, x * y * v - z * s, x * z * v + y * s},
      {y * x * v + z * s, c + y * y * v, y * z * v - x * s},
      {z * x * v - y * s, z * y * v + x * s, c + z * z * v},
  }}};
}

EulerAngles euler_angles(const Mat3& t, const EulerAngles& near) {
  // From rotation_zyx: the bottom row is (-sin b, sin a cos b, cos a cos b), the first column
  // (cos b cos g, cos b sin g, -sin b).
  const double cos_beta = std::hypot(t.m[0][0], t.m[1][0]);
  const double beta = std::atan2(-t.m[2][0], cos_beta);
  if (cos_beta < 1e-9) {
    // Gimbal lock: only alpha - gamma (sin b = 1) or alpha + gamma (sin b = -1) is fixed; keep
    // alpha where it was.
    const double alpha = near.alpha;
    const double gamma = beta > 0.0 ? alpha - std::atan2(t.m[0][1], t.m[1][1])
                                    : std::atan2(-t.m[0][1], t.m[1][1]) - alpha;
    return wrapped({alpha, beta, gamma});
  }
  const EulerAngles first =
      wrapped({std::atan2(t.m[2][1], t.m[2][2]), beta, std::atan2(t.m[1][0], t.m[0][0])});
  const EulerAngles second =
      wrapped({first.alpha + kTwoPi / 2, kTwoPi / 2 - beta, first.gamma + kTwoPi / 2});
  return distance(first, near) <= distance(second, near) ? first : second;
}

}  // namespace donut
