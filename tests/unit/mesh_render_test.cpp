// SPDX-License-Identifier: MIT
// The triangle rasterizer against a ray-cast of the same triangles: every pixel is covered
// exactly when the ray through its centre meets a triangle (one pixel of tolerance at edges),
// with the nearest triangle's depth and light.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "donut/frame/frame_renderer.hpp"
#include "donut/math/rotation.hpp"
#include "donut/mesh/mesh_file.hpp"
#include "donut/render/triangle_rasterizer.hpp"
#include "donut/scene/model.hpp"
#include "donut/scene/render_mode.hpp"
#include "raycast.hpp"
#include "render_checks.hpp"

namespace donut {
namespace {

using testing::RayHit;

Mesh shipped(const std::string& name) {
  return load_mesh_file(std::string(DONUT_SOURCE_DIR) + "/assets/models/" + name);
}

// An open box (no lid), each face its own four corners with the face's normal: flat, so that
// the light of a pixel is the light of its triangle's face.
Mesh open_box() {
  MeshSource source;
  const std::vector<std::array<Vec3f, 4>> faces = {
      {{{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}}},
      {{{-1, -1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, -1, -1}}},
      {{{-1, 1, -1}, {1, 1, -1}, {1, 1, 1}, {-1, 1, 1}}},
      {{{-1, -1, -1}, {-1, 1, -1}, {-1, 1, 1}, {-1, -1, 1}}},
      {{{1, -1, -1}, {1, -1, 1}, {1, 1, 1}, {1, 1, -1}}}};
  for (const auto& f : faces) {
    const auto base = static_cast<std::uint32_t>(source.positions.size());
    const Vec3f normal = normalized(cross(f[1] - f[0], f[2] - f[0]));
    for (const Vec3f corner : f) {
      source.positions.push_back(corner);
      source.normals.push_back(normal);
    }
    source.triangles.push_back({base, base + 1, base + 2});
    source.triangles.push_back({base, base + 2, base + 3});
  }
  return build_mesh(std::move(source), "open box");
}

struct Agreement {
  int covered = 0;         // pixels the rays say are covered
  int wrong_coverage = 0;  // away from edges, drawn where no ray hits or not where one does
  int wrong_depth = 0;     // away from edges, another depth than the nearest hit's
  int wrong_light = 0;     // ... and another light than its face's (flat meshes only)
};

Agreement compare(const Mesh& mesh, Projection projection, RasterGeometry geometry,
                  const EulerAngles& angles, bool flat, Vec3d light) {
  constexpr double kScale = 3.0;  // the bounding radius of the default torus
  const ScreenMapping mapping = fit_to_raster(kScale - 1.0, projection, geometry);
  Raster raster(geometry);
  TriangleRasterizer().draw(mesh, kScale, angles, {mapping, light}, raster);
  const Mat3 turn = rotation_zyx(angles);
  const int width = geometry.width, height = geometry.height;
  std::vector<std::optional<RayHit>> rays(static_cast<std::size_t>(width * height));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      rays[raster.index(x, y)] =
          testing::cast(mapping.ray_through(x + 0.5, y + 0.5), turn, kScale, mesh, mapping);
    }
  }
  // An edge: a neighbour's ray misses where this one hits (or the other way), or meets the
  // surface at a depth further off than a slope could make it.
  // With `creases`, also where a neighbour's ray meets a face turned another way: a pixel centre
  // on the edge between two faces may take either's light.
  const auto at_edge = [&](int x, int y, bool creases) {
    const auto& here = rays[raster.index(x, y)];
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= width || ny >= height) {
          continue;
        }
        const auto& there = rays[raster.index(nx, ny)];
        if (there.has_value() != here.has_value() ||
            (here && std::abs(there->depth - here->depth) > 0.5) ||
            (creases && here && length(there->normal - here->normal) > 1e-3)) {
          return true;
        }
      }
    }
    return false;
  };
  Agreement result;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const auto& ray = rays[raster.index(x, y)];
      result.covered += ray ? 1 : 0;
      if (at_edge(x, y, false)) {
        continue;
      }
      if (raster.covered(x, y) != ray.has_value()) {
        ++result.wrong_coverage;
      } else if (ray) {
        const double depth = static_cast<double>(raster.depth(x, y));
        result.wrong_depth +=
            std::abs(depth - ray->depth) > 1e-3 * (1.0 + std::abs(ray->depth)) ? 1 : 0;
        const double expected = dot(ray->normal, light);
        result.wrong_light +=
            flat && !at_edge(x, y, true) &&
                    std::abs(static_cast<double>(raster.illumination(x, y)) - expected) > 2e-3
                ? 1
                : 0;
      }
    }
  }
  return result;
}

void expect_agreement(const Mesh& mesh, bool flat, Vec3d light = kLightFromViewer) {
  const CellGrid screen{80, 24, 2.0};
  for (RenderMode mode : {RenderMode::Text, RenderMode::Braille}) {
    const RasterGeometry geometry = pixel_grid(screen, mode);
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
      for (const EulerAngles& angles : testing::test_orientations(6)) {
        SCOPED_TRACE(testing::describe(2.0, projection, geometry, angles));
        const Agreement a = compare(mesh, projection, geometry, angles, flat, light);
        EXPECT_GT(a.covered, geometry.width * geometry.height / 100);
        EXPECT_EQ(a.wrong_coverage, 0);
        EXPECT_EQ(a.wrong_depth, 0);
        EXPECT_EQ(a.wrong_light, 0);
      }
    }
  }
}

TEST(MeshRender, TheGemAgreesWithItsRayCast) {
  expect_agreement(shipped("gem.obj"), true);
  expect_agreement(shipped("gem.obj"), true, light_presets()[2].toward);
}

TEST(MeshRender, TheAsteroidAgreesWithItsRayCast) {
  expect_agreement(shipped("asteroid.ply"), false);
}

TEST(MeshRender, TheRocketAgreesWithItsRayCast) {
  expect_agreement(shipped("rocket.stl"), true);
}

TEST(MeshRender, AnOpenMeshShowsBothSidesLitAsSeen) {
  const Mesh box = open_box();
  ASSERT_FALSE(box.closed);
  expect_agreement(box, true);
  expect_agreement(box, true, light_presets()[1].toward);
}

TEST(MeshRender, TheModelDrawsItsMeshInsteadOfTheTorus) {
  Model model(DonutState{}, CellGrid{60, 20, 2.0});
  FrameRenderer renderer;
  const Raster torus = renderer.rasterize(model);
  model.set_mesh(std::make_shared<const Mesh>(shipped("gem.obj")));
  const Raster gem = renderer.rasterize(model);
  int differ = 0, covered = 0;
  for (int y = 0; y < gem.height(); ++y) {
    for (int x = 0; x < gem.width(); ++x) {
      covered += gem.covered(x, y) ? 1 : 0;
      differ += gem.covered(x, y) != torus.covered(x, y) ? 1 : 0;
    }
  }
  EXPECT_GT(covered, 100);
  EXPECT_GT(differ, 100);
  model.set_mesh(nullptr);
  const Raster again = renderer.rasterize(model);
  for (int y = 0; y < gem.height(); ++y) {
    for (int x = 0; x < gem.width(); ++x) {
      EXPECT_EQ(again.covered(x, y), torus.covered(x, y));
    }
  }
  // Never clipped: the margin stays empty at any angle.
  model.set_mesh(std::make_shared<const Mesh>(shipped("rocket.stl")));
  for (const EulerAngles& angles : testing::test_orientations(20)) {
    model.nudge(angles);
    const testing::Bounds box = testing::covered_bounds(renderer.rasterize(model));
    EXPECT_GE(box.left, 1);
    EXPECT_GE(box.top, 1);
    EXPECT_LE(box.right, gem.width() - 2);
    EXPECT_LE(box.bottom, gem.height() - 2);
  }
}

}  // namespace
}  // namespace donut
