// SPDX-License-Identifier: MIT
#pragma once

// What the pixel tests of the surfaces share: a model of a surface table row, turned to an
// orientation, and its description for a failure.

#include <gtest/gtest.h>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "donut/scene/model.hpp"
#include "donut/surface/surface_table.hpp"
#include "render_checks.hpp"

namespace donut::testing {

inline std::size_t row(std::string_view name) {
  const auto index = find_surface(name);
  EXPECT_TRUE(index.has_value()) << name;
  return index.value_or(0);
}

// A model of the surface `shape` at `values` (its defaults when empty).
inline Model surface_model(std::size_t shape, CellGrid cells, RenderMode mode,
                           Projection projection, const EulerAngles& angles,
                           std::optional<SurfaceValues> values = {}) {
  DonutState start;
  start.shape = shape;
  if (values) {
    start.shape_values[shape] = *values;
  }
  start.mode = mode;
  start.projection = projection;
  start.angles = angles;
  return Model(start, cells);
}

inline void turn_to(Model& model, const EulerAngles& angles) {
  const EulerAngles& now = model.angles();
  model.nudge({angles.alpha - now.alpha, angles.beta - now.beta, angles.gamma - now.gamma});
}

inline std::string describe_model(const Model& model) {
  std::string text =
      std::string(model.surface().name) + " " + std::string(mode_spec(model.state().mode).name) +
      (model.state().projection == Projection::Perspective ? " perspective" : " orthographic");
  for (std::size_t k = 0; k < model.surface().parameter_count; ++k) {
    text += ' ';  // appended piece by piece: GCC 12 warns (-Wrestrict) at " " + a temporary
    text += model.surface().parameters[k].key;
    text += '=';
    text += std::to_string(model.surface_values()[k]);
  }
  const EulerAngles& a = model.angles();
  return text + " angles " + std::to_string(a.alpha) + "," + std::to_string(a.beta) + "," +
         std::to_string(a.gamma);
}

// Something is drawn, and nothing in the margin the viewport keeps: never clipped.
inline void expect_within_the_margin(const Raster& raster, const Model& model) {
  const Bounds box = covered_bounds(raster);
  const RasterGeometry g = model.viewport();
  ASSERT_GE(box.bottom, 0) << describe_model(model);
  ASSERT_GE(box.left, static_cast<int>(g.margin_x)) << describe_model(model);
  ASSERT_GE(box.top, static_cast<int>(g.margin_y)) << describe_model(model);
  ASSERT_LT(box.right, g.width - static_cast<int>(g.margin_x)) << describe_model(model);
  ASSERT_LT(box.bottom, g.height - static_cast<int>(g.margin_y)) << describe_model(model);
}

}  // namespace donut::testing
