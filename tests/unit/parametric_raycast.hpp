// SPDX-License-Identifier: MIT
#pragma once

// Pictures of the tubes and the strips (knot, spring, mobius, klein) for the pixel tests, made
// without their grids: rays against the tube around a densely sampled centre curve, or against a
// triangulation of the strip's parametrisation much finer than any grid the renderer draws.
// Both find the nearest of many primitives through a tree of boxes (BoxTree).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numeric>
#include <optional>
#include <utility>
#include <vector>

#include "donut/math/rotation.hpp"
#include "donut/scene/projection.hpp"
#include "mat3_checks.hpp"
#include "raycast.hpp"

namespace donut::testing {

struct Box {
  Vec3d low{1e300, 1e300, 1e300};
  Vec3d high{-1e300, -1e300, -1e300};

  void add(Vec3d p) {
    low = {std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z)};
    high = {std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z)};
  }
  void add(const Box& box) {
    add(box.low);
    add(box.high);
  }
  Vec3d centre() const { return 0.5 * (low + high); }
};

// Where the ray enters the box, if it does within [0, before] (the slab test).
inline std::optional<double> enters_before(const Box& box, const Ray& ray, double before) {
  double near = 0.0, far = before;
  const double origin[3] = {ray.origin.x, ray.origin.y, ray.origin.z};
  const double direction[3] = {ray.direction.x, ray.direction.y, ray.direction.z};
  const double low[3] = {box.low.x, box.low.y, box.low.z};
  const double high[3] = {box.high.x, box.high.y, box.high.z};
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(direction[axis]) < 1e-300) {
      if (origin[axis] < low[axis] || origin[axis] > high[axis]) {
        return std::nullopt;
      }
      continue;
    }
    double a = (low[axis] - origin[axis]) / direction[axis];
    double b = (high[axis] - origin[axis]) / direction[axis];
    if (a > b) {
      std::swap(a, b);
    }
    near = std::max(near, a);
    far = std::min(far, b);
  }
  return near <= far ? std::optional(near) : std::nullopt;
}

// A bounding-box tree over primitives given by their boxes: nearest() visits only the primitives
// whose box the ray passes before the nearest hit found so far.
class BoxTree {
 public:
  explicit BoxTree(const std::vector<Box>& boxes) : order_(boxes.size()) {
    std::iota(order_.begin(), order_.end(), std::size_t{0});
    nodes_.reserve(2 * boxes.size() / kLeafSize + 2);
    build(boxes, 0, boxes.size());
  }

  // `hit(k, ray, before)`: where the ray meets primitive k first, if before `before`. The
  // nearest hit of all: its primitive and distance along the ray.
  template <typename Hit>
  std::optional<std::pair<std::size_t, double>> nearest(const Ray& ray, const Hit& hit) const {
    std::optional<std::pair<std::size_t, double>> best;
    double before = 1e300;
    std::array<std::pair<std::uint32_t, double>, 64> stack{};  // deeper than any tree here
    std::size_t depth = 0;
    if (const auto entry = enters_before(nodes_[0].box, ray, before)) {
      stack[depth++] = {0, *entry};
    }
    while (depth > 0) {
      const auto [here, entry] = stack[--depth];
      const Node& node = nodes_[here];
      if (entry > before) {
        continue;  // something nearer was found since
      }
      if (node.count > 0) {
        for (std::size_t k = node.first; k < node.first + node.count; ++k) {
          if (const std::optional<double> t = hit(order_[k], ray, before)) {
            before = *t;
            best = std::pair{order_[k], *t};
          }
        }
        continue;
      }
      // The nearer child is looked at first (the left child follows its parent).
      const auto left = enters_before(nodes_[here + 1].box, ray, before);
      const auto right = enters_before(nodes_[node.right].box, ray, before);
      const bool right_first = right && (!left || *right < *left);
      if (left && right_first) {
        stack[depth++] = {here + 1, *left};
      }
      if (right) {
        stack[depth++] = {node.right, *right};
      }
      if (left && !right_first) {
        stack[depth++] = {here + 1, *left};
      }
    }
    return best;
  }

 private:
  static constexpr std::size_t kLeafSize = 4;
  struct Node {
    Box box;
    std::size_t first = 0;
    std::size_t count = 0;    // primitives in a leaf; 0 for an inner node
    std::uint32_t right = 0;  // an inner node's second child
  };

  // Splits at the median along the longest axis of the boxes' centres.
  std::uint32_t build(const std::vector<Box>& boxes, std::size_t first, std::size_t last) {
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.emplace_back();
    Box box, centres;
    for (std::size_t k = first; k < last; ++k) {
      box.add(boxes[order_[k]]);
      centres.add(boxes[order_[k]].centre());
    }
    nodes_[index].box = box;
    if (last - first <= kLeafSize) {
      nodes_[index].first = first;
      nodes_[index].count = last - first;
      return index;
    }
    const Vec3d size = centres.high - centres.low;
    const int axis = size.x >= size.y && size.x >= size.z ? 0 : size.y >= size.z ? 1 : 2;
    const auto along = [axis](const Box& b) {
      const Vec3d c = b.centre();
      return axis == 0 ? c.x : axis == 1 ? c.y : c.z;
    };
    const std::size_t middle = first + (last - first) / 2;
    std::nth_element(
        order_.begin() + static_cast<std::ptrdiff_t>(first),
        order_.begin() + static_cast<std::ptrdiff_t>(middle),
        order_.begin() + static_cast<std::ptrdiff_t>(last),
        [&](std::size_t a, std::size_t b) { return along(boxes[a]) < along(boxes[b]); });
    build(boxes, first, middle);
    const std::uint32_t right = build(boxes, middle, last);
    nodes_[index].right = right;
    return index;
  }

  std::vector<Node> nodes_;
  std::vector<std::size_t> order_;
};

// A hit in the surface's own frame: distance along the ray and the unit normal there.
struct LocalHit {
  double t;
  Vec3d normal;
};

// The surface's picture once turned by `turn`: the local ray is the view ray turned back, and
// the normal is the side the ray sees (one-sided surfaces are lit on that side).
template <typename Surface>
std::optional<RayHit> cast_turned(const Surface& surface, const Ray& ray, const Mat3& turn,
                                  const ScreenMapping& mapping) {
  const Mat3 back = transposed(turn);
  const auto hit = surface.nearest({back * ray.origin, back * ray.direction});
  if (!hit) {
    return std::nullopt;
  }
  Vec3d normal = turn * hit->normal;
  if (dot(normal, ray.direction) > 0.0) {
    normal = -1.0 * normal;
  }
  return RayHit{view_depth(ray.origin + hit->t * ray.direction, mapping), normal};
}

// The tube of `radius` around a polyline: every point within `radius` of it, which is the union
// of one capsule (a cylinder with round ends) per segment. A ray enters the union where it
// enters the first capsule, in closed form. Exact for the polyline; against the curve it
// samples, a chord of length h on a bend of curvature k is off by at most h^2 k / 8.
class TubeAroundPolyline {
 public:
  TubeAroundPolyline(std::vector<Vec3d> polyline, double radius)
      : points_(std::move(polyline)), radius_(radius), tree_(segment_boxes(points_, radius)) {}

  std::optional<LocalHit> nearest(const Ray& ray) const {
    const auto hit = tree_.nearest(
        ray, [this](std::size_t k, const Ray& r, double before) { return enters(k, r, before); });
    if (!hit) {
      return std::nullopt;
    }
    // The normal points from the nearest point of the segment hit.
    const Vec3d at = ray.origin + hit->second * ray.direction;
    const Vec3d a = points_[hit->first], ab = points_[hit->first + 1] - a;
    const double s = std::clamp(dot(at - a, ab) / dot(ab, ab), 0.0, 1.0);
    return LocalHit{hit->second, normalized(at - (a + s * ab))};
  }

 private:
  static std::vector<Box> segment_boxes(const std::vector<Vec3d>& points, double radius) {
    std::vector<Box> boxes(points.size() - 1);
    const Vec3d pad{radius, radius, radius};
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      boxes[k].add(points[k] - pad);
      boxes[k].add(points[k] + pad);
      boxes[k].add(points[k + 1] - pad);
      boxes[k].add(points[k + 1] + pad);
    }
    return boxes;
  }

  // Where the ray enters the sphere of the tube's radius about `centre`, if it does.
  std::optional<double> enters_ball(Vec3d centre, const Ray& ray) const {
    const Vec3d m = ray.origin - centre;
    const double b = dot(m, ray.direction);
    const double disc = b * b - (dot(m, m) - radius_ * radius_);
    return disc < 0.0 ? std::nullopt : std::optional(-b - std::sqrt(disc));
  }

  // Where the ray enters capsule k (its cylinder's side, or either end's ball), before `before`.
  std::optional<double> enters(std::size_t k, const Ray& ray, double before) const {
    const Vec3d a = points_[k];
    const double span = length(points_[k + 1] - a);
    const Vec3d axis = (1.0 / span) * (points_[k + 1] - a);
    const Vec3d m = ray.origin - a;
    const Vec3d m_across = m - dot(m, axis) * axis;
    const Vec3d w_across = ray.direction - dot(ray.direction, axis) * axis;
    double first = before;
    const double aa = dot(w_across, w_across);
    if (aa > 1e-18) {
      const double b = dot(m_across, w_across);
      const double disc = b * b - aa * (dot(m_across, m_across) - radius_ * radius_);
      if (disc >= 0.0) {
        const double t = (-b - std::sqrt(disc)) / aa;
        const double along = dot(m + t * ray.direction, axis);
        if (t > 0.0 && along >= 0.0 && along <= span) {
          first = std::min(first, t);
        }
      }
    }
    for (const Vec3d end : {a, points_[k + 1]}) {
      const std::optional<double> t = enters_ball(end, ray);
      if (t && *t > 0.0) {
        first = std::min(first, *t);
      }
    }
    return first < before ? std::optional(first) : std::nullopt;
  }

  std::vector<Vec3d> points_;
  double radius_;
  BoxTree tree_;
};

// A parametric surface P(u, v) over [0, u_end] x [v_low, v_high], cut into n_u x n_v cells of
// two triangles each. Where the ray meets a triangle the normal is the surface's own at the
// (u, v) found there (central differences of P), not the flat triangle's.
class FineTriangulation {
 public:
  using Point = std::function<Vec3d(double u, double v)>;

  FineTriangulation(Point point, double u_end, double v_low, double v_high, int n_u, int n_v)
      : point_(std::move(point)), n_v_(n_v) {
    for (int i = 0; i <= n_u; ++i) {
      for (int j = 0; j <= n_v; ++j) {
        const double u = u_end * i / n_u, v = v_low + (v_high - v_low) * j / n_v;
        corners_.push_back({point_(u, v), u, v});
      }
    }
    std::vector<Box> boxes(static_cast<std::size_t>(2 * n_u * n_v));
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      for (const std::size_t c : triangle(k)) {
        boxes[k].add(corners_[c].point);
      }
    }
    tree_.emplace(boxes);
  }

  std::optional<LocalHit> nearest(const Ray& ray) const {
    double u = 0.0, v = 0.0;
    const auto hit = tree_->nearest(
        ray, [&](std::size_t k, const Ray& r, double before) { return meets(k, r, before, u, v); });
    if (!hit) {
      return std::nullopt;
    }
    constexpr double kDelta = 1e-6;
    const Vec3d du = point_(u + kDelta, v) - point_(u - kDelta, v);
    const Vec3d dv = point_(u, v + kDelta) - point_(u, v - kDelta);
    return LocalHit{hit->second, normalized(cross(du, dv))};
  }

 private:
  struct Corner {
    Vec3d point;
    double u, v;
  };

  std::array<std::size_t, 3> triangle(std::size_t k) const {
    const std::size_t cell = k / 2, rows = static_cast<std::size_t>(n_v_);
    const std::size_t i = cell / rows, j = cell % rows;
    const std::size_t a = i * (rows + 1) + j, b = a + rows + 1;  // (i, j) and (i + 1, j)
    return k % 2 == 0 ? std::array{a, b, a + 1} : std::array{a + 1, b, b + 1};
  }

  // On a hit before `before`, (u, v) are the parameters there.
  std::optional<double> meets(std::size_t k, const Ray& ray, double before, double& u,
                              double& v) const {
    const auto [ia, ib, ic] = triangle(k);
    const Vec3d a = corners_[ia].point;
    const auto met =
        meet_triangle(ray, a, corners_[ib].point - a, corners_[ic].point - a, before, 1e-300);
    if (!met) {
      return std::nullopt;
    }
    const double b0 = 1.0 - met->weight_b - met->weight_c;
    u = b0 * corners_[ia].u + met->weight_b * corners_[ib].u + met->weight_c * corners_[ic].u;
    v = b0 * corners_[ia].v + met->weight_b * corners_[ib].v + met->weight_c * corners_[ic].v;
    return met->distance;
  }

  Point point_;
  int n_v_;
  std::vector<Corner> corners_;
  std::optional<BoxTree> tree_;
};

}  // namespace donut::testing
