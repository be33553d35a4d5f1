// SPDX-License-Identifier: MIT
// No heap allocation per frame in steady state (issue 3). This executable replaces the global
// operator new and delete with counting ones, which is why it is not part of donut_unit_tests.

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include "donut/frame/frame_renderer.hpp"
#include "donut/frame/screen_plan.hpp"
#include "donut/mesh/mesh_file.hpp"
#include "donut/ramps/ramp.hpp"
#include "donut/scene/model.hpp"
#include "donut/ui/status_line.hpp"

// The replacements below pair malloc with free on purpose; GCC sees them inlined into gtest's
// new/delete pairs and takes them for a mismatch.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {

std::atomic<long> g_allocations{0};

void* counted_allocation(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}

void* counted_aligned_allocation(std::size_t size, std::align_val_t alignment) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const auto align = static_cast<std::size_t>(alignment);
  // aligned_alloc wants the size to be a multiple of the alignment.
  return std::aligned_alloc(align, (size + align - 1) / align * align);
}

}  // namespace

void* operator new(std::size_t size) {
  if (void* p = counted_allocation(size)) {
    return p;
  }
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return counted_allocation(size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return counted_allocation(size);
}
void* operator new(std::size_t size, std::align_val_t alignment) {
  if (void* p = counted_aligned_allocation(size, alignment)) {
    return p;
  }
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return operator new(size, alignment);
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return counted_aligned_allocation(size, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return counted_aligned_allocation(size, alignment);
}
// The sized forms are in <new> only with sized deallocation, which clang 14 does not turn on by
// default; declared here too, so that each replacement follows a declaration.
void operator delete(void* p, std::size_t) noexcept;
void operator delete[](void* p, std::size_t) noexcept;
void operator delete(void* p, std::size_t, std::align_val_t) noexcept;
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept;
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}

namespace donut {
namespace {

// Keeps the compiler from eliding a new/delete pair in the self-check.
void* volatile g_sink = nullptr;

LuminanceRamp classic_ramp() {
  return LuminanceRamp("classic", {".", ",", "-", "~", ":", ";", "=", "!", "*", "#", "$", "@"},
                       "no_allocation_test");
}

struct Screen {
  int width;
  int height;
};

// What the interactive loop does every frame, minus the curses calls: advance, render, status.
// Returns the allocations made by `frames` frames after `warm_up` frames.
long allocations_in_frames(Model& model, const LuminanceRamp& ramp, int warm_up, int frames,
                           bool colour = false) {
  FrameRenderer renderer;
  StatusLine status;
  const auto frame = [&](int index) {
    model.advance(1.0 / model.fps());
    const CellFrame& text = renderer.render(model, ramp, colour);
    // A measured rate that wanders below the target, so the "measured/target fps" field shows.
    const double measured_fps = index % 3 == 0 ? 0.0 : 12.0 + index % 17;
    // A featured field and the colour note now and then, as after a key press.
    StatusExtras extras;
    extras.measured_fps = measured_fps;
    extras.featured = static_cast<StatusField>(index % 8);
    extras.colour_unavailable = index % 5 == 0;
    extras.help_shown = index % 4 == 0;
    extras.ramp_name_width = 7;
    extras.colour_levels = index % 6 == 0 ? 8 : 0;
    extras.mode_unavailable = index % 9 == 0 ? "braille" : "";
    compose_status_line(model, ramp.name(), text.width(), extras, status);
  };
  for (int i = 0; i < warm_up; ++i) {
    frame(i);
  }
  const long before = g_allocations.load();
  for (int i = 0; i < frames; ++i) {
    frame(i);
  }
  return g_allocations.load() - before;
}

TEST(CountingAllocator, CountsEveryNew) {
  const long before = g_allocations.load();
  g_sink = new int(1);
  delete static_cast<int*>(g_sink);
  std::vector<double> numbers(100);
  g_sink = numbers.data();
  std::string text(100, 'x');
  g_sink = text.data();
  EXPECT_EQ(g_allocations.load() - before, 3);
}

class SteadyState : public ::testing::TestWithParam<Screen> {};

TEST_P(SteadyState, ThousandFramesMakeNoAllocation) {
  const Screen screen = GetParam();
  Model model(DonutState{}, {screen.width, screen.height, 2.0});
  const LuminanceRamp ramp = classic_ramp();
  const long allocations = allocations_in_frames(model, ramp, 3, 1000);
  RecordProperty("allocations", static_cast<int>(allocations));
  EXPECT_EQ(allocations, 0) << "in 1000 frames at " << screen.width << "x" << screen.height;
}

INSTANTIATE_TEST_SUITE_P(Screens, SteadyState,
                         ::testing::Values(Screen{80, 24}, Screen{20, 6}, Screen{200, 60},
                                           Screen{400, 150}),
                         [](const ::testing::TestParamInfo<Screen>& screen) {
                           return std::to_string(screen.param.width) + "x" +
                                  std::to_string(screen.param.height);
                         });

TEST(SteadyStateAfterChanges, NoAllocationOnceTheNewCloudIsWarm) {
  // Changing R, the density or the projection rebuilds the cloud (that allocates, once); the
  // frames after it must not.
  Model model(DonutState{}, {80, 24, 2.0});
  const LuminanceRamp ramp = classic_ramp();
  model.change_major_radius(1.0);
  model.scale_density(1.25);
  model.toggle_projection();
  EXPECT_EQ(allocations_in_frames(model, ramp, 3, 1000), 0);
}

TEST(SteadyStateWhilePaused, NoAllocation) {
  DonutState start;
  start.paused = true;
  Model model(start, {80, 24, 2.0});
  const LuminanceRamp ramp = classic_ramp();
  EXPECT_EQ(allocations_in_frames(model, ramp, 3, 1000), 0);
}

// Every mode, with colour (the block modes' two-colour cells) and without (the dither), and after
// the m key changed the mode.
struct ModeCase {
  RenderMode mode;
  bool colour;
  int width;
  int height;
};

class EveryMode : public ::testing::TestWithParam<ModeCase> {};

std::string mode_case_name(const ::testing::TestParamInfo<ModeCase>& c) {
  return std::string(mode_spec(c.param.mode).name) + (c.param.colour ? "_colour_" : "_plain_") +
         std::to_string(c.param.width) + "x" + std::to_string(c.param.height);
}

// The default donut in the case's mode, at its size.
Model model_of(const ModeCase& c) {
  DonutState start;
  start.mode = c.mode;
  return Model(start, {c.width, c.height, 2.0});
}

TEST_P(EveryMode, ThousandFramesMakeNoAllocation) {
  const ModeCase c = GetParam();
  Model model = model_of(c);
  const LuminanceRamp ramp = classic_ramp();
  EXPECT_EQ(allocations_in_frames(model, ramp, 3, 1000, c.colour), 0);
  model.cycle_mode(1, true);
  model.cycle_mode(-1, true);
  EXPECT_EQ(allocations_in_frames(model, ramp, 3, 300, c.colour), 0) << "after m and M";
}

INSTANTIATE_TEST_SUITE_P(Modes, EveryMode,
                         ::testing::Values(ModeCase{RenderMode::Text, true, 80, 24},
                                           ModeCase{RenderMode::Half, false, 80, 24},
                                           ModeCase{RenderMode::Half, true, 80, 24},
                                           ModeCase{RenderMode::Quadrant, false, 80, 24},
                                           ModeCase{RenderMode::Quadrant, true, 200, 60},
                                           ModeCase{RenderMode::Sextant, false, 200, 60},
                                           ModeCase{RenderMode::Sextant, true, 80, 24},
                                           ModeCase{RenderMode::Braille, false, 80, 24},
                                           ModeCase{RenderMode::Braille, true, 200, 60}),
                         mode_case_name);

// Self-shadowing in every mode, under a low light with the fill and the highlight, after the
// light, the projection and R changed.
class EveryModeShadowed : public ::testing::TestWithParam<ModeCase> {};

TEST_P(EveryModeShadowed, ThousandFramesMakeNoAllocation) {
  const ModeCase c = GetParam();
  DonutState start;
  start.mode = c.mode;
  start.shadows = true;
  start.light = 3;
  start.toward_light = light_presets()[3].toward;
  start.ambient = 0.2;
  start.specular = 0.4;
  Model model(start, {c.width, c.height, 2.0});
  const LuminanceRamp ramp = classic_ramp();
  EXPECT_EQ(allocations_in_frames(model, ramp, 3, 1000, c.colour), 0);
  model.cycle_light(1);
  model.toggle_projection();
  model.change_major_radius(-0.5);
  EXPECT_EQ(allocations_in_frames(model, ramp, 3, 300, c.colour), 0) << "after l, p and R";
}

INSTANTIATE_TEST_SUITE_P(Modes, EveryModeShadowed,
                         ::testing::Values(ModeCase{RenderMode::Text, true, 80, 24},
                                           ModeCase{RenderMode::Half, true, 200, 60},
                                           ModeCase{RenderMode::Quadrant, false, 80, 24},
                                           ModeCase{RenderMode::Sextant, true, 80, 24},
                                           ModeCase{RenderMode::Braille, true, 200, 60}),
                         mode_case_name);

// What Screen::draw works out before it calls curses: the span of each row to write over the
// frame shown, each cell's pair and attributes, and the frame kept for the next diff.
TEST_P(EveryMode, TheScreensSpansAndStylesMakeNoAllocation) {
  const ModeCase c = GetParam();
  Model model = model_of(c);
  const LuminanceRamp ramp = classic_ramp();
  const ColourPlan plan =
      plan_colours(1, true, {ColourDepth::Indexed, 32767, -1, true, true, true});
  FrameRenderer renderer;
  CellFrame shown;
  CellFrame settled;
  long written = 0;  // kept, so that the work is not optimised away
  const auto draw = [&] {
    model.advance(1.0 / model.fps());
    // As Screen::draw: the frame settled over what shows, then its spans.
    settled = renderer.render(model, ramp, c.colour, plan.backgrounds);
    const bool same = shown.width() == settled.width() && shown.height() == settled.height();
    settle_frame(settled, same ? &shown : nullptr, plan);
    for (int row = 0; row < settled.height(); ++row) {
      const Span span = span_to_write(settled, same ? &shown : nullptr, row);
      for (int x = span.first; x < span.end; ++x) {
        written += plan.style_of(settled.at(x, row), x, row).pair;
      }
    }
    std::swap(shown, settled);
  };
  for (int i = 0; i < 3; ++i) {
    draw();
  }
  const long before = g_allocations.load();
  for (int i = 0; i < 1000; ++i) {
    draw();
  }
  EXPECT_EQ(g_allocations.load() - before, 0) << written;
}

// A ramp file may hold non-ASCII glyphs; a row's length in bytes then depends on how many of its
// cells are covered, so a row could outgrow the capacity earlier frames gave it.
TEST(SteadyStateWithMultibyteGlyphs, NoAllocation) {
  Model model(DonutState{}, {80, 24, 2.0});
  const LuminanceRamp ramp("blocks", {"\u00b7", "\u2591", "\u2592", "\u2593", "\u2588"},
                           "no_allocation_test");
  EXPECT_EQ(allocations_in_frames(model, ramp, 3, 1000), 0);
}

// A model's mesh: reading it allocates, drawing it frame after frame does not, in the sub-cell
// modes too.
TEST(SteadyStateWithAMesh, NoAllocation) {
  const LuminanceRamp ramp = classic_ramp();
  for (RenderMode mode : {RenderMode::Text, RenderMode::Braille}) {
    DonutState start;
    start.mode = mode;
    Model model(start, {200, 60, 2.0});
    model.set_mesh(std::make_shared<const Mesh>(
        load_mesh_file(std::string(DONUT_SOURCE_DIR) + "/assets/models/asteroid.ply")));
    EXPECT_EQ(allocations_in_frames(model, ramp, 3, 1000, true), 0);
  }
}

}  // namespace
}  // namespace donut
