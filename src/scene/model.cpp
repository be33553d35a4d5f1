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

SampleCounts base_counts(const DonutState& state, const ScreenMapping& mapping) {
  return state.samples.value_or(automatic_sample_counts(state.major_radius, mapping));
}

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

Model::Model(const DonutState& start, CellGrid screen, int fps)
    : start_(start),
      state_(start),
      screen_(screen),
      viewport_(pixel_grid(screen, start.mode)),
      fps_(std::clamp(fps, kMinFps, kMaxFps)),
      mapping_(fit_to_raster(start.major_radius, start.projection, viewport_)),
      cloud_(start.major_radius, scaled_counts(base_counts(start, mapping_), start.density,
                                               mode_spec(start.mode).max_samples)) {
  start_.angles = wrapped(start_.angles);
  if (start_.palette >= colour_palettes().size()) {
    start_.palette = kPaletteOff;
  }
  state_.angles = start_.angles;
  state_.palette = start_.palette;
  refit();
}

void Model::advance(double seconds) {
  if (!state_.paused) {
    state_.angles =
        donut::advanced(state_.angles, state_.rates, seconds * speed_factor(state_.speed));
  }
}

void Model::step() {
  state_.angles = donut::advanced(state_.angles, state_.rates, speed_factor(state_.speed) / fps_);
}

void Model::set_speed(int speed) {
  state_.speed = std::clamp(speed, kMinSpeed, kMaxSpeed);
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
  const Mat3 turned = rotation_about(axis, length / bounding_radius(state_.major_radius)) *
                      rotation_zyx(state_.angles);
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
  return std::max(kMinDensity,
                  std::min(kMaxDensity, max_density(base_counts(state_, mapping_),
                                                    mode_spec(state_.mode).max_samples)));
}

void Model::toggle_projection() {
  state_.projection = state_.projection == Projection::Perspective ? Projection::Orthographic
                                                                   : Projection::Perspective;
  refit();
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
  const double preset_ambient =
      state_.light >= 0 ? light_presets()[static_cast<std::size_t>(state_.light)].ambient : 0.0;
  return {mapping_, state_.toward_light, state_.ambient.value_or(preset_ambient), state_.specular};
}

void Model::refit() {
  viewport_ = pixel_grid(screen_, state_.mode);
  mapping_ = fit_to_raster(state_.major_radius, state_.projection, viewport_);
  const SampleCounts counts =
      scaled_counts(base_counts(state_, mapping_), density(), mode_spec(state_.mode).max_samples);
  if (counts != cloud_.counts() || state_.major_radius != cloud_.major_radius()) {
    cloud_ = PristineCloud(state_.major_radius, counts);
  }
}

}  // namespace donut
