// SPDX-License-Identifier: MIT
#include "donut/scene/model.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "donut/colour/palette.hpp"
#include "donut/math/rotation.hpp"
#include "donut/scene/sampling.hpp"

namespace donut {
namespace {

// `index` moved `steps` along a cycle of `count` (count > 0).
std::size_t cycled(long long index, int steps, std::size_t count) {
  const auto size = static_cast<long long>(count);
  return static_cast<std::size_t>(((index + steps) % size + size) % size);
}

// Two sines an axis, each of half the drift, all 0 at the start; the periods (seconds) are 50
// times sqrt 2, pi, sqrt 3, e, the golden ratio and sqrt 5: over a minute each, and no two with a
// common multiple. The signs send the axes off different ways.
struct WanderTerm {
  double period;
  double sign;
};
constexpr std::array<std::array<WanderTerm, 2>, 3> kWanderTerms = {{
    {{{70.7107, 1.0}, {157.0796, 1.0}}},
    {{{86.6025, -1.0}, {135.9141, 1.0}}},
    {{{80.9017, 1.0}, {111.8034, -1.0}}},
}};

// The row of a mesh read from a file: no parameters, drawn at kMeshDrawnRadius.
SurfaceExtent mesh_extent(const SurfaceValues&) {
  return {kMeshDrawnRadius, 0.0, 0.0};
}
void build_nothing(const SurfaceValues&, int, int, SurfaceGrid&) {}

double drift(const std::array<WanderTerm, 2>& terms, double seconds) {
  double sum = 0.0;
  for (const WanderTerm& term : terms) {
    sum += term.sign * 0.5 * kWanderDrift * std::sin(kTwoPi * seconds / term.period);
  }
  return sum;
}

}  // namespace

AngularRates wandering_rates(const AngularRates& around, double seconds) {
  const auto within = [](double rate) { return std::clamp(rate, -kMaxRate, kMaxRate); };
  return {within(around.alpha + drift(kWanderTerms[0], seconds)),
          within(around.beta + drift(kWanderTerms[1], seconds)),
          within(around.gamma + drift(kWanderTerms[2], seconds))};
}

Model::Model(const DonutState& start, CellGrid screen, int fps, LoadedMesh mesh)
    : start_(start),
      state_(start),
      screen_(screen),
      viewport_(pixel_grid(screen, start.mode)),
      fps_(std::clamp(fps, kMinFps, kMaxFps)),
      mapping_(fit_to_raster(start.major_radius, start.projection, viewport_)),
      cloud_(start.major_radius, {4, 4}),
      drawn_shape_(start.shape) {
  start_.angles = wrapped(start_.angles);
  if (start_.palette >= colour_palettes().size()) {
    start_.palette = kPaletteOff;
  }
  install_mesh(std::move(mesh));
  if (start_.shape >= shape_count()) {
    start_.shape = 0;
  }
  state_.angles = start_.angles;
  state_.palette = start_.palette;
  state_.shape = drawn_shape_ = start_.shape;
  refit();
}

void Model::advance(double seconds) {
  if (!state_.paused) {
    state_.angles =
        donut::advanced(state_.angles, state_.rates, seconds * speed_factor(state_.speed));
  }
  pass_time(seconds);
}

void Model::step() {
  state_.angles = donut::advanced(state_.angles, state_.rates, speed_factor(state_.speed) / fps_);
  pass_time(1.0 / fps_);
}

void Model::set_speed(int speed) {
  state_.speed = std::clamp(speed, kMinSpeed, kMaxSpeed);
  if (state_.rates == AngularRates{}) {
    state_.rates = stopped_rates_;
  }
  stopped_rates_ = {};
}

void Model::pass_time(double seconds) {
  // A change of shape runs paused or not: it is no rotation, and a half-drawn one would stay.
  transition_left_ = std::max(0.0, transition_left_ - seconds);
}

void Model::reset() {
  const bool paused = state_.paused;
  state_ = start_;
  state_.paused = paused;
  refit();
}

void Model::change_rate(Axis axis, double delta) {
  double& rate = axis == Axis::Alpha  ? state_.rates.alpha
                 : axis == Axis::Beta ? state_.rates.beta
                                      : state_.rates.gamma;
  if (delta == 0.0) {
    return;
  }
  // To the next multiple of |delta| that way, counted in whole steps, so that 0.35 goes 0.2, 0
  // and 0 is exactly 0. The tolerance keeps 3 * 0.2 (0.6000000000000001) a multiple.
  const double step = std::abs(delta);
  const double steps = rate / step;
  const double next = delta > 0.0 ? std::floor(steps + 1e-9) + 1.0 : std::ceil(steps - 1e-9) - 1.0;
  rate = std::clamp(next * step, -kMaxRate, kMaxRate);
}

void Model::stop_rotation() {
  if (state_.rates != AngularRates{}) {
    stopped_rates_ = state_.rates;
  }
  state_.rates = {};
}

void Model::set_rates(const AngularRates& rates) {
  state_.rates = {std::clamp(rates.alpha, -kMaxRate, kMaxRate),
                  std::clamp(rates.beta, -kMaxRate, kMaxRate),
                  std::clamp(rates.gamma, -kMaxRate, kMaxRate)};
}

void Model::turn_by_drag(int columns, int rows) {
  if (mapping_.empty()) {
    return;
  }
  // The drag in world units, x right and y up (rows grow down).
  const ModeSpec& mode = mode_spec(state_.mode);
  const double right = columns * mode.pixels_wide / mapping_.scale_x;
  const double up = -rows * mode.pixels_tall / mapping_.scale_y;
  const double length = std::hypot(right, up);
  if (length == 0.0) {
    return;
  }
  // The viewer looks along +z: about this axis the nearest point, (0, 0, -1), moves along the drag.
  const Vec3d axis{up / length, -right / length, 0.0};
  const Mat3 turned =
      rotation_about(axis, length / extent_.bounding_radius) * rotation_zyx(state_.angles);
  state_.angles = euler_angles(turned, state_.angles);
}

void Model::nudge(const EulerAngles& delta) {
  state_.angles = wrapped({state_.angles.alpha + delta.alpha, state_.angles.beta + delta.beta,
                           state_.angles.gamma + delta.gamma});
}

void Model::change_major_radius(double delta) {
  state_.major_radius = std::clamp(state_.major_radius + delta, kMinMajorRadius, kMaxMajorRadius);
  refit();
}

void Model::scale_density(double factor) {
  // From the density drawn, so that a press always shows; a step across 1 stops at 1. A press
  // that cannot change it (up at the sample limit) leaves what was asked for.
  const double from = density();
  const double to = std::clamp(from * factor, kMinDensity, density_limit());
  if (to != from) {
    state_.density = (from - 1.0) * (to - 1.0) < 0.0 ? 1.0 : to;
  }
  refit();
}

double Model::density_limit() const {
  return std::max(kMinDensity, std::min(kMaxDensity, max_density(base_counts(), sample_limit())));
}

std::int64_t Model::sample_limit() const {
  const std::int64_t mode_limit = mode_spec(state_.mode).max_samples;
  return surface().kind == SurfaceKind::Torus ? mode_limit : std::min(mode_limit, kMaxGridSamples);
}

SampleCounts Model::base_counts() const {
  if (surface().kind == SurfaceKind::Torus) {
    return state_.samples.value_or(automatic_sample_counts(cloud_radius(), mapping_));
  }
  return state_.samples.value_or(automatic_grid_counts(extent_, mapping_));
}

void Model::toggle_projection() {
  state_.projection = state_.projection == Projection::Perspective ? Projection::Orthographic
                                                                   : Projection::Perspective;
  refit();
}

void Model::toggle_shadows() {
  state_.shadows = !shadows();
}

void Model::cycle_light(int steps) {
  // From a direction that is no preset, forward starts at the first and back at the last.
  const auto count = static_cast<int>(light_presets().size());
  const int from = state_.light >= 0 ? state_.light : (steps > 0 ? -1 : count);
  state_.light = static_cast<int>(cycled(from, steps, light_presets().size()));
  state_.toward_light = light_presets()[static_cast<std::size_t>(state_.light)].toward;
}

void Model::orbit_light(double radians) {
  const Vec3d& l = state_.toward_light;
  const double c = std::cos(radians);
  const double s = std::sin(radians);
  state_.toward_light = normalized(Vec3d{c * l.x - s * l.y, s * l.x + c * l.y, l.z});
  state_.light = find_light_preset(state_.toward_light);
}

void Model::wear(const DonutState& dressed) {
  state_.mode = dressed.mode;
  state_.palette = dressed.palette;
  state_.light = dressed.light;
  state_.toward_light = dressed.toward_light;
  state_.ambient = dressed.ambient;
  state_.specular = dressed.specular;
  state_.ramp = dressed.ramp;
  refit();
}

void Model::cycle_palette(int steps) {
  state_.palette = cycled(static_cast<long long>(state_.palette), steps, colour_palettes().size());
}

void Model::cycle_ramp(int steps, std::size_t ramp_count) {
  if (ramp_count > 0) {
    state_.ramp = cycled(static_cast<long long>(state_.ramp), steps, ramp_count);
  }
}

void Model::cycle_mode(int steps, bool unicode) {
  state_.mode = next_mode(state_.mode, steps, unicode);
  refit();
}

void Model::set_screen(CellGrid screen) {
  if (screen != screen_) {
    screen_ = screen;
    refit();
  }
}

Scene Model::scene() const {
  return {mapping_, state_.toward_light,
          state_.ambient.value_or(light_ambient(state_.toward_light)), state_.specular, shadows()};
}

bool Model::shadows() const {
  return state_.shadows.value_or(state_.palette != kPaletteOff);
}

void Model::refit() {
  if (state_.shape != drawn_shape_) {
    // The shape drawn so far shrinks away as it was.
    leaving_.shape = drawn_shape_;
    leaving_.mapping = mapping_;
    const SurfaceKind leaving = spec_of(drawn_shape_).kind;
    if (leaving == SurfaceKind::Torus) {
      leaving_.cloud = cloud_;
    } else if (leaving == SurfaceKind::Grid) {
      std::swap(leaving_.grid, grid_);
      grid_counts_ = {};
    }
    drawn_shape_ = state_.shape;
    transition_left_ = kShapeTransitionSeconds;
  }
  viewport_ = pixel_grid(screen_, state_.mode);
  const SurfaceValues values = surface_values();
  const SurfaceKind kind = surface().kind;
  const bool torus = kind == SurfaceKind::Torus;
  if (torus) {
    extent_ = {bounding_radius(cloud_radius()), 0.0, 0.0};
  } else if (kind == SurfaceKind::Mesh || state_.shape != grid_shape_ || values != grid_values_ ||
             extent_.u_length == 0.0) {
    extent_ = surface().extent(values);
  }
  mapping_ = fit_sphere_to_raster(extent_.bounding_radius, state_.projection, viewport_);
  if (torus) {
    const SampleCounts counts =
        scaled_counts(base_counts(), density(), mode_spec(state_.mode).max_samples);
    if (counts != cloud_.counts() || cloud_radius() != cloud_.major_radius()) {
      cloud_ = PristineCloud(cloud_radius(), counts);
    }
  } else if (kind == SurfaceKind::Grid) {
    refit_grid(values);
  }
}

void Model::refit_grid(const SurfaceValues& values) {
  const SampleCounts counts = scaled_counts(base_counts(), density(), sample_limit());
  if (counts != grid_counts_ || values != grid_values_ || state_.shape != grid_shape_) {
    surface().build(values, counts.theta, counts.phi, grid_);
    grid_.revision = new_grid_revision();
    grid_counts_ = counts;
    grid_values_ = values;
    grid_shape_ = state_.shape;
  }
}

double Model::cloud_radius() const {
  return torus_cloud_radius(surface_values_of(0));
}

SurfaceValues Model::surface_values_of(std::size_t shape) const {
  SurfaceValues values = spec_of(shape).clamped(state_.shape_values[shape]);
  if (spec_of(shape).kind == SurfaceKind::Torus) {
    values[0] = state_.major_radius;
  }
  return values;
}

SurfaceValues Model::surface_values() const {
  return surface_values_of(state_.shape);
}

void Model::cycle_shape(int steps) {
  state_.shape = cycled(static_cast<long long>(state_.shape), steps, shape_count());
  refit();
}

void Model::install_mesh(LoadedMesh mesh) {
  mesh_ = std::move(mesh);
  if (!mesh_.mesh) {
    mesh_name_.reset();
    mesh_spec_ = {};
    return;
  }
  mesh_name_ = std::make_shared<const std::string>(std::move(mesh_.name));
  mesh_spec_ = {.name = *mesh_name_,
                .description = "a mesh read from a file",
                .kind = SurfaceKind::Mesh,
                .parameter_count = 0,
                .parameters = {},
                .closed = mesh_.mesh->closed,
                .orientable = true,
                .extent = mesh_extent,
                .build = build_nothing};
}

void Model::set_mesh(std::shared_ptr<const Mesh> mesh, std::string name) {
  const std::size_t row = surface_table().size();
  install_mesh({std::move(mesh), std::move(name)});
  // A load (or an unload) is no change of shape: no transition.
  transition_left_ = 0.0;
  if (this->mesh() != nullptr) {
    start_.shape = state_.shape = row;
  } else {
    start_.shape = start_.shape < row ? start_.shape : 0;
    state_.shape = state_.shape < row ? state_.shape : 0;
  }
  drawn_shape_ = state_.shape;
  refit();
}

const SurfaceSpec& Model::spec_of(std::size_t shape) const {
  return shape < surface_table().size() ? surface_table()[shape] : mesh_spec_;
}

void Model::change_main_parameter(int steps) {
  const SurfaceSpec& spec = surface();
  if (spec.parameter_count == 0) {
    return;
  }
  const SurfaceParameter& main = spec.parameters[0];
  if (spec.kind == SurfaceKind::Torus) {
    change_major_radius(steps * main.step);
    return;
  }
  double& value = state_.shape_values[state_.shape][0];
  value = std::clamp(value + steps * main.step, main.low, main.high);
  refit();
}

SampleCounts Model::sample_counts() const {
  switch (surface().kind) {
    case SurfaceKind::Torus: return cloud_.counts();
    case SurfaceKind::Grid: return {grid_.u_count, grid_.v_count};
    case SurfaceKind::Mesh: break;
  }
  return {};  // a mesh has its triangles, no samples
}

ShapeLayers Model::layers() const {
  const Scene lit = scene();
  const auto layer = [this, &lit](std::size_t shape, const PristineCloud& cloud,
                                  const SurfaceGrid& grid, const ScreenMapping& mapping,
                                  double scale) {
    ShapeLayer drawn;
    const SurfaceSpec& spec = spec_of(shape);
    drawn.cloud = spec.kind == SurfaceKind::Torus ? &cloud : nullptr;
    drawn.grid = spec.kind == SurfaceKind::Grid ? &grid : nullptr;
    drawn.mesh = spec.kind == SurfaceKind::Mesh ? mesh() : nullptr;
    drawn.cull_back_faces = spec.culls_back_faces();
    drawn.scene = lit;
    drawn.scene.mapping = mapping;
    drawn.scene.mapping.scale_x *= scale;
    drawn.scene.mapping.scale_y *= scale;
    return drawn;
  };
  ShapeLayers drawing;
  if (!changing_shape()) {
    drawing.layers[0] = layer(state_.shape, cloud_, grid_, mapping_, 1.0);
    drawing.count = 1;
    return drawing;
  }
  // Smoothstep: the new shape grows from nothing as the old one shrinks to nothing.
  const double p = 1.0 - transition_left_ / kShapeTransitionSeconds;
  const double grown = p * p * (3.0 - 2.0 * p);
  drawing.layers[0] =
      layer(leaving_.shape, leaving_.cloud, leaving_.grid, leaving_.mapping, 1.0 - grown);
  drawing.layers[1] = layer(state_.shape, cloud_, grid_, mapping_, grown);
  if (drawing.layers[1].cloud != nullptr) {
    std::swap(drawing.layers[0], drawing.layers[1]);
  }
  drawing.count = 2;
  return drawing;
}

}  // namespace donut
