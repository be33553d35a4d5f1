// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "donut/surface/surface_grid.hpp"
#include "donut/surface/torus.hpp"

namespace donut {

// One parameter of a surface: `--shape NAME:key=value` sets it, the status line shows it after
// its label, and the first of a surface's parameters is its main one, which `-` and `+` step.
struct SurfaceParameter {
  std::string_view key;
  std::string_view label;
  std::string_view description;
  double low;
  double high;
  double default_value;
  double step;
  bool whole = false;  // a count (a knot's turns): whole numbers only
};

inline constexpr std::size_t kMaxSurfaceParameters = 3;
using SurfaceValues = std::array<double, kMaxSurfaceParameters>;

// How the renderer draws a surface: the torus by its own ring-and-circle cloud and closed-form
// facing tests (PristineCloud, Rasterizer), every other by its sampled grid (GridRasterizer); a
// mesh read from a file (--model) is a row of the shape cycle too, though not of this table (the
// model makes its row: scene/model.hpp), drawn by the triangle rasterizer.
enum class SurfaceKind { Torus, Grid, Mesh };

// One row of the surface table: the options, the keys, the status line, the help, the man page
// and the model all read it.
struct SurfaceSpec {
  std::string_view name;
  std::string_view description;
  SurfaceKind kind;
  std::size_t parameter_count;
  std::array<SurfaceParameter, kMaxSurfaceParameters> parameters;
  // A closed, orientable surface hides its back faces behind its front ones, so they may be
  // culled; any other is lit on both sides, its normal turned towards the viewer.
  bool closed;
  bool orientable;
  // The bounding radius and the longest grid lines at `values`, for the fit and the counts.
  SurfaceExtent (*extent)(const SurfaceValues& values);
  // Fills `grid` with at least `u` x `v` samples (a surface may round them up to its own shape).
  void (*build)(const SurfaceValues& values, int u, int v, SurfaceGrid& grid);

  bool culls_back_faces() const { return closed && orientable; }
  SurfaceValues default_values() const;
  // Each value within its parameter's bounds.
  SurfaceValues clamped(const SurfaceValues& values) const;
};

inline constexpr std::size_t kMaxSurfaces = 16;  // rows the table may grow to
using SurfaceValueTable = std::array<SurfaceValues, kMaxSurfaces>;

std::span<const SurfaceSpec> surface_table();
// Every row's default values, at its index.
SurfaceValueTable default_surface_values();
// The row called `name`, or none.
std::optional<std::size_t> find_surface(std::string_view name);
// "torus, sphere, ..." for the help and the errors.
std::string surface_names();

// The torus of `values` (R, tube radius) as the fast path draws it: of tube radius 1 and
// R / r, which fitted to the screen is the same picture.
double torus_cloud_radius(const SurfaceValues& values);

}  // namespace donut
