// SPDX-License-Identifier: MIT
#include "donut/render/triangle_rasterizer.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "donut/math/rotation.hpp"
#include "donut/render/sample_shading.hpp"

namespace donut {
namespace {

using Corner = TriangleRasterizer::Corner;

// Per frame: where the view rays go (for lighting the side seen of an open mesh) and the light.
struct FrameSetup {
  SampleLight light;
  float center_x, center_y, scale_x, scale_y;
  float camera_distance;  // 0 in orthographic
  int width, height;
};

// Signed twice the area of (a, b, p), positive when p is left of a -> b on the raster (rows
// grow down): counterclockwise as seen.
float edge(const Corner& a, const Corner& b, float x, float y) {
  return (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
}

// Fills one triangle whose corners run counterclockwise as seen (area > 0).
template <bool kShaded, bool kTwoSided>
void fill(const FrameSetup& frame, const Corner& a, const Corner& b, const Corner& c, float area,
          Raster& raster) {
  // Pixel x is covered when its centre x + 0.5 is inside: from ceil(low - 0.5) to
  // floor(high - 0.5), by truncation and a correction (cheaper than the library's).
  const auto first = [](float low) {
    const float centre = std::max(low, 0.0F) - 0.5F;
    const auto n = static_cast<int>(centre);
    return static_cast<float>(n) < centre ? n + 1 : n;
  };
  const auto last = [](float high) {
    const float centre = std::max(high, 0.0F) - 0.5F;
    const auto n = static_cast<int>(centre);
    return static_cast<float>(n) > centre ? n - 1 : n;
  };
  const int first_x = first(std::min({a.x, b.x, c.x}));
  const int last_x = std::min(frame.width - 1, last(std::max({a.x, b.x, c.x})));
  const int first_y = first(std::min({a.y, b.y, c.y}));
  const int last_y = std::min(frame.height - 1, last(std::max({a.y, b.y, c.y})));
  if (first_x > last_x || first_y > last_y) {
    return;
  }
  const float inverse_area = 1.0F / area;
  float* depths = raster.depth_data();
  float* lights = raster.illumination_data();
  for (int y = first_y; y <= last_y; ++y) {
    const float row = static_cast<float>(y) + 0.5F;
    for (int x = first_x; x <= last_x; ++x) {
      const float column = static_cast<float>(x) + 0.5F;
      const float wa = edge(b, c, column, row);
      const float wb = edge(c, a, column, row);
      const float wc = edge(a, b, column, row);
      if (wa < 0.0F || wb < 0.0F || wc < 0.0F) {
        continue;
      }
      const float la = wa * inverse_area, lb = wb * inverse_area, lc = wc * inverse_area;
      const float q = la * a.q + lb * b.q + lc * c.q;
      const float depth = (la * a.depth_q + lb * b.depth_q + lc * c.depth_q) / q;
      const std::size_t pixel = raster.index(x, y);
      if (!(depth < depths[pixel])) {
        continue;
      }
      Vec3f n = la * a.normal_q + lb * b.normal_q + lc * c.normal_q;
      n = (1.0F / std::sqrt(std::max(dot(n, n), 1e-30F))) * n;
      if constexpr (kTwoSided) {
        // The side towards the viewer: the ray through the pixel runs along (X, Y, D).
        const Vec3f ray = frame.camera_distance > 0.0F
                              ? Vec3f{(column - frame.center_x) / frame.scale_x,
                                      (frame.center_y - row) / frame.scale_y, frame.camera_distance}
                              : Vec3f{0.0F, 0.0F, 1.0F};
        if (dot(n, ray) > 0.0F) {
          n = -1.0F * n;
        }
      }
      depths[pixel] = depth;
      lights[pixel] = shade<kShaded>(frame.light, n.x, n.y, n.z);
    }
  }
}

template <bool kShaded, bool kClosed>
void fill_all(const FrameSetup& frame, const Mesh& mesh, const std::vector<Corner>& corners,
              Raster& raster) {
  for (const TriangleIndices& t : mesh.triangles) {
    const Corner* a = &corners[t[0]];
    const Corner* b = &corners[t[1]];
    const Corner* c = &corners[t[2]];
    float area = (b->x - a->x) * (c->y - a->y) - (c->x - a->x) * (b->y - a->y);
    if constexpr (kClosed) {
      if (!(area > 0.0F)) {
        continue;  // seen from behind, edge-on, or not a number
      }
    } else {
      if (area < 0.0F) {
        std::swap(b, c);
        area = -area;
      }
      if (!(area > 0.0F)) {
        continue;
      }
    }
    fill<kShaded, !kClosed>(frame, *a, *b, *c, area, raster);
  }
}

}  // namespace

void TriangleRasterizer::draw(const Mesh& mesh, double scale, const EulerAngles& angles,
                              const Scene& scene, Raster& raster) {
  const ScreenMapping& mapping = scene.mapping;
  if (mapping.empty()) {
    return;
  }
  const bool perspective = mapping.projection == Projection::Perspective;
  FrameSetup frame{};
  frame.light = sample_light(scene);
  frame.center_x = static_cast<float>(mapping.center_x);
  frame.center_y = static_cast<float>(mapping.center_y);
  frame.scale_x = static_cast<float>(mapping.scale_x);
  frame.scale_y = static_cast<float>(mapping.scale_y);
  frame.camera_distance = perspective ? static_cast<float>(mapping.camera_distance) : 0.0F;
  frame.width = raster.width();
  frame.height = raster.height();

  const Mat3 turn = rotation_zyx(angles);
  const Vec3f x_axis = to_float(turn.column(0)), y_axis = to_float(turn.column(1)),
              z_axis = to_float(turn.column(2));
  const auto size = static_cast<float>(scale);
  corners_.resize(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3f v = mesh.vertices[i];
    const Vec3f n = mesh.normals[i];
    const Vec3f p = size * (v.x * x_axis + v.y * y_axis + v.z * z_axis);
    const float depth = p.z + frame.camera_distance;
    const float q = perspective ? 1.0F / depth : 1.0F;
    const float shrink = perspective ? frame.camera_distance * q : 1.0F;
    corners_[i] = {frame.center_x + p.x * shrink * frame.scale_x,
                   frame.center_y - p.y * shrink * frame.scale_y, q, depth * q,
                   q * (n.x * x_axis + n.y * y_axis + n.z * z_axis)};
  }
  const bool shaded = !scene.plain_light();
  if (mesh.closed) {
    shaded ? fill_all<true, true>(frame, mesh, corners_, raster)
           : fill_all<false, true>(frame, mesh, corners_, raster);
  } else {
    shaded ? fill_all<true, false>(frame, mesh, corners_, raster)
           : fill_all<false, false>(frame, mesh, corners_, raster);
  }
}

}  // namespace donut
