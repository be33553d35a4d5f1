// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "donut/math/angles.hpp"
#include "donut/mesh/mesh.hpp"
#include "donut/scene/lighting.hpp"
#include "donut/scene/projection.hpp"
#include "donut/scene/render_mode.hpp"
#include "donut/scene/scene.hpp"
#include "donut/scene/speed.hpp"
#include "donut/surface/surface_grid.hpp"
#include "donut/surface/surface_table.hpp"
#include "donut/surface/torus.hpp"

namespace donut {

inline constexpr double kDefaultMajorRadius = 2.0;
inline constexpr double kMinMajorRadius = 1.0;
inline constexpr double kMaxMajorRadius = 10.0;
inline constexpr double kMaxRate = 10.0;  // rad/s, either way
inline constexpr double kMinDensity = 0.01;
inline constexpr double kMaxDensity = 8.0;
inline constexpr int kDefaultFps = 30;
inline constexpr int kMinFps = 1;
inline constexpr int kMaxFps = 240;
// A tumble about all three axes, near donut.c's 1.2 rad/s about x and 0.6 rad/s about z.
inline constexpr AngularRates kDefaultRates{1.2, 0.35, 0.6};

enum class Axis { Alpha, Beta, Gamma };

// What a screensaver turns at, `seconds` after it started: `around` plus a slow, smooth drift
// of up to kWanderDrift each way, 0 at the start (sums of sines whose periods have irrational
// ratios, so the tumble never repeats), within +-kMaxRate. The same time gives the same rates.
inline constexpr double kWanderDrift = 1.0;  // rad/s
AngularRates wandering_rates(const AngularRates& around, double seconds);

// Everything a user can steer; the start state is one of these, and reset returns to it.
struct DonutState {
  EulerAngles angles;  // the running totals, wrapped to [0, 2pi)
  AngularRates rates = kDefaultRates;
  double major_radius = kDefaultMajorRadius;
  double density = 1.0;                 // linear sampling density asked for, times the base counts
  std::optional<SampleCounts> samples;  // base counts; automatic from the viewport when empty
  Projection projection = Projection::Perspective;
  Vec3d toward_light = kLightFromViewer;  // unit vector from the surface towards the light
  int light = 0;                          // index into light_presets(), or -1 for another direction
  std::optional<double> ambient;  // the fill light from the viewer's side, 0 to 1; empty: the
                                  // light preset's own
  double specular = 0.0;          // the highlight's strength, 0 to 1
  RenderMode mode = RenderMode::Text;
  std::size_t ramp = 0;         // index into the ramp library
  std::size_t palette = 0;      // index into colour_palettes(); kPaletteOff (0) is off
  std::optional<bool> shadows;  // self-shadowing; empty: on where a palette is (Model::shadows)
  bool paused = false;
  int speed = kDefaultSpeed;  // times every rate, see speed_factor(); 1 to 9
  // The surface drawn (its row of surface_table()) and every row's parameters; the torus's R is
  // major_radius above, its row's first value unused.
  std::size_t shape = 0;
  SurfaceValueTable shape_values = default_surface_values();
};

// A change of shape: the old one shrinks as the new one grows, over this long.
inline constexpr double kShapeTransitionSeconds = 0.6;

// A mesh's bounding sphere is drawn at the default torus's size (the fit makes any size the same
// picture).
inline constexpr double kMeshDrawnRadius = kDefaultMajorRadius + 1.0;

// A mesh read from a file (--model), and what the status line calls it (the file's base name).
struct LoadedMesh {
  std::shared_ptr<const Mesh> mesh;
  std::string name;
};

// One surface to draw: the torus's cloud, another surface's grid or a model's mesh, where and
// how it is lit.
struct ShapeLayer {
  const PristineCloud* cloud = nullptr;  // the torus, for its own rasterizer
  const SurfaceGrid* grid = nullptr;     // a surface of the table but the torus
  const Mesh* mesh = nullptr;            // the model, at kMeshDrawnRadius
  bool cull_back_faces = true;
  Scene scene;
};
// What a frame draws: one shape, or two during a change of shape (the torus, if either is it,
// first: its rasterizer starts from an empty raster; the others draw over what is there).
struct ShapeLayers {
  std::array<ShapeLayer, 2> layers;
  int count = 0;
};

// The donut: the state above, the pristine cloud it implies and the screen it is fitted to (the
// terminal's cells, drawn at the pixels of the mode). Time moves only through advance() and
// step(); drawing never changes the model. A loaded mesh is one more row of the shape cycle,
// after the table's (its index is surface_table().size()); `start.shape` may name it.
class Model {
 public:
  Model(const DonutState& start, CellGrid screen, int fps = kDefaultFps, LoadedMesh mesh = {});

  // Adds rate * speed_factor(speed) * seconds to the angle totals, unless paused.
  void advance(double seconds);
  // One frame (1 / fps seconds) of rotation, paused or not.
  void step();
  // Back to the start state, except that a paused donut stays paused and a spinning one spins.
  void reset();

  void toggle_pause() { state_.paused = !state_.paused; }
  // Within kMinSpeed to kMaxSpeed; the rates stay as they are, but for rates stopped by
  // stop_rotation() and not set since, which come back.
  void set_speed(int speed);
  // Moves the rate to the next multiple of |delta| in delta's direction, within +-kMaxRate.
  void change_rate(Axis axis, double delta);
  void stop_rotation();
  // Each rate within +-kMaxRate.
  void set_rates(const AngularRates& rates);
  void nudge(const EulerAngles& delta);
  // Turns the donut as a trackball turns under a drag of `columns` right and `rows` down (cells):
  // about the axis in the view plane at right angles to the drag, so that the side nearest the
  // viewer moves the way of the drag, by the drag's length on screen over the bounding radius.
  void turn_by_drag(int columns, int rows);
  void change_major_radius(double delta);
  // Steps (+1 or -1) through the shape cycle (the table's, then a loaded mesh), starting a change
  // of shape.
  void cycle_shape(int steps);
  std::size_t shape_count() const { return surface_table().size() + (mesh_.mesh ? 1 : 0); }
  // Steps the current surface's main parameter (R for the torus) by `steps` of its step.
  void change_main_parameter(int steps);
  // The current shape's row and parameters (the torus's R from major_radius); a mesh's row has
  // its name and no parameters.
  const SurfaceSpec& surface() const { return spec_of(state_.shape); }
  SurfaceValues surface_values() const;
  void scale_density(double factor);
  void toggle_projection();
  // Shadows off where they are on and on where they are off; from then on the palette no longer
  // decides.
  void toggle_shadows();
  // Steps (+1 or -1) through the light presets, the palettes, the ramps and the modes; a mode
  // that needs Unicode is skipped unless `unicode`.
  void cycle_light(int steps);
  void cycle_palette(int steps);
  void cycle_ramp(int steps, std::size_t ramp_count);
  void cycle_mode(int steps, bool unicode);
  // Turns the light about the view axis (counterclockwise as seen, for a positive angle).
  void orbit_light(double radians);
  // Takes from `dressed` the fields a look sets (ui/looks.hpp): the mode, the palette, the light
  // (preset and direction), the ambient, the specular and the ramp.
  void wear(const DonutState& dressed);
  void set_screen(CellGrid screen);
  // A mesh read from a file (--model) as the last row of the shape cycle, shown at once and
  // where reset returns to; null takes the row away again (back to the torus if it was shown).
  void set_mesh(std::shared_ptr<const Mesh> mesh, std::string name = "model");
  const Mesh* mesh() const { return mesh_.mesh.get(); }

  const DonutState& state() const { return state_; }
  const EulerAngles& angles() const { return state_.angles; }
  const AngularRates& rates() const { return state_.rates; }
  bool paused() const { return state_.paused; }
  int speed() const { return state_.speed; }
  int fps() const { return fps_; }
  CellGrid screen() const { return screen_; }
  // The raster the picture is drawn into: the screen's cells at the mode's pixels.
  RasterGeometry viewport() const { return viewport_; }
  const ScreenMapping& mapping() const { return mapping_; }
  // What the rasterizer needs besides the cloud: the mapping and the light.
  Scene scene() const;
  // Whether the torus shades itself: as set, or else in colour only, so that the monochrome
  // pictures stay the seed's.
  bool shadows() const;
  // The torus's cloud at its current parameters (kept whatever the shape), and the current
  // surface's grid when it is another.
  const PristineCloud& cloud() const { return cloud_; }
  const SurfaceGrid& grid() const { return grid_; }
  // The current surface's samples each way (the torus's theta and phi, a grid's u and v).
  SampleCounts sample_counts() const;
  // What to draw now; during a change of shape, both (see kShapeTransitionSeconds).
  ShapeLayers layers() const;
  bool changing_shape() const { return transition_left_ > 0.0; }
  // The density drawn: the one asked for, or less where the sample limit stops it. A resize to
  // a huge terminal and back does not lose what was asked for.
  double density() const { return std::min(state_.density, density_limit()); }
  bool density_at_limit() const { return state_.density >= density_limit(); }

 private:
  // Refits to the viewport and rebuilds the cloud when R, the density or the viewport changed.
  void refit();
  void refit_grid(const SurfaceValues& values);
  double density_limit() const;
  std::int64_t sample_limit() const;  // the mode's, and kMaxGridSamples for a grid
  SampleCounts base_counts() const;
  double cloud_radius() const;  // the torus's R over its tube radius
  SurfaceValues surface_values_of(std::size_t shape) const;
  const SurfaceSpec& spec_of(std::size_t shape) const;
  void install_mesh(LoadedMesh mesh);  // the mesh's row, or none; the shape as it was
  AngularRates stopped_rates_;  // the rates stop_rotation() stopped, for a speed to bring back
  void pass_time(double seconds);

  // The shape that was current before a change of shape, as it was drawn, while it shrinks.
  struct LeavingShape {
    std::size_t shape = 0;
    PristineCloud cloud{1.0, {4, 4}};
    SurfaceGrid grid;
    ScreenMapping mapping;
  };

  DonutState start_;
  DonutState state_;
  CellGrid screen_;
  RasterGeometry viewport_;
  int fps_;
  ScreenMapping mapping_;
  PristineCloud cloud_;
  // The grid of a surface other than the torus, and what it was built for.
  SurfaceGrid grid_;
  std::size_t grid_shape_ = 0;
  SurfaceValues grid_values_{};
  SampleCounts grid_counts_;
  SurfaceExtent extent_;  // of the current surface, in the units the mapping fits
  std::size_t drawn_shape_;
  LeavingShape leaving_;
  double transition_left_ = 0.0;  // seconds
  LoadedMesh mesh_;
  SurfaceSpec mesh_spec_{};                       // the mesh's row; its name is mesh_name_'s
  std::shared_ptr<const std::string> mesh_name_;  // shared: a copied model's row still names it
};

}  // namespace donut
