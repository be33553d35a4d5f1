// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "donut/colour/palette.hpp"
#include "donut/ramps/ramp.hpp"
#include "donut/ramps/ramp_search.hpp"
#include "donut/scene/lighting.hpp"
#include "donut/scene/model.hpp"
#include "donut/ui/looks.hpp"

namespace donut {
namespace {

RampLibrary classic_and_fine() {
  return RampLibrary(
      {built_in_ramp(), parse_ramp("name = fine\nglyphs = .:-=+*#%@\n", "fine", "x")});
}

// A state whose every field differs from the defaults and from every look.
DonutState unusual() {
  DonutState state;
  state.angles = {0.5, 1.5, 2.5};
  state.rates = {0.1, -0.2, 0.3};
  state.major_radius = 3.5;
  state.density = 2.0;
  state.samples = SampleCounts{100, 40};
  state.projection = Projection::Orthographic;
  state.toward_light = light_presets()[3].toward;
  state.light = 3;
  state.ambient = 0.77;
  state.specular = 0.99;
  state.mode = RenderMode::Braille;
  state.ramp = 1;
  state.palette = colour_palettes().size() - 1;
  state.paused = true;
  return state;
}

TEST(Looks, ClassicIsTheSeedsPicture) {
  const Look& classic = looks()[0];
  EXPECT_EQ(classic.name, "classic");
  const RampLibrary ramps = classic_and_fine();
  DonutState state = unusual();
  wear_look(classic, ramps, state);
  EXPECT_EQ(state.mode, RenderMode::Text);
  EXPECT_EQ(state.palette, kPaletteOff);
  EXPECT_EQ(state.light, 0);
  EXPECT_EQ(state.toward_light, kLightFromViewer);
  EXPECT_FALSE(state.ambient.has_value());
  EXPECT_EQ(state.specular, 0.0);
  EXPECT_EQ(state.ramp, 0U);
  EXPECT_TRUE(wears_look(classic, ramps, DonutState{})) << "the default state is classic";
}

TEST(Looks, EachSetsExactlyItsFieldsAndNamesThatResolve) {
  const RampLibrary ramps = classic_and_fine();
  std::set<std::string> names;
  for (const Look& look : looks()) {
    EXPECT_TRUE(names.insert(std::string(look.name)).second) << look.name << " twice";
    EXPECT_LT(find_palette(look.palette), colour_palettes().size()) << look.name;
    EXPECT_LT(ramps.find(look.ramp), ramps.size()) << look.name;
    const DonutState before = unusual();
    DonutState state = before;
    wear_look(look, ramps, state);
    EXPECT_TRUE(wears_look(look, ramps, state)) << look.name;
    EXPECT_EQ(light_presets()[static_cast<std::size_t>(state.light)].name, look.light);
    EXPECT_EQ(state.toward_light, light_presets()[static_cast<std::size_t>(state.light)].toward);
    EXPECT_EQ(state.mode, look.mode);
    EXPECT_EQ(state.ambient, look.ambient);
    EXPECT_EQ(state.specular, look.specular);
    EXPECT_EQ(state.ramp, ramps.find(look.ramp));
    // Nothing else.
    EXPECT_EQ(state.angles.alpha, before.angles.alpha);
    EXPECT_EQ(state.rates.alpha, before.rates.alpha);
    EXPECT_EQ(state.major_radius, before.major_radius);
    EXPECT_EQ(state.density, before.density);
    EXPECT_EQ(state.samples.has_value(), before.samples.has_value());
    EXPECT_EQ(state.projection, before.projection);
    EXPECT_EQ(state.paused, before.paused);
  }
  EXPECT_GE(names.size(), 5U);
}

TEST(Looks, ChangingAnyFieldTheLookSetsDropsIt) {
  const RampLibrary ramps = classic_and_fine();
  for (const Look& look : looks()) {
    DonutState worn;
    wear_look(look, ramps, worn);
    const auto changed = [&](auto change) {
      DonutState state = worn;
      change(state);
      return wears_look(look, ramps, state);
    };
    EXPECT_FALSE(changed([](DonutState& s) {
      s.mode = s.mode == RenderMode::Text ? RenderMode::Half : RenderMode::Text;
    })) << look.name;
    EXPECT_FALSE(changed([](DonutState& s) { s.palette = s.palette == 1 ? 2 : 1; })) << look.name;
    EXPECT_FALSE(changed([](DonutState& s) { s.light = s.light == 4 ? 3 : 4; })) << look.name;
    EXPECT_FALSE(changed([](DonutState& s) { s.ambient = 0.42; })) << look.name;
    EXPECT_FALSE(changed([](DonutState& s) { s.specular += 0.1; })) << look.name;
    EXPECT_FALSE(changed([](DonutState& s) { s.ramp = 1 - s.ramp; })) << look.name;
    // Turning the donut or changing R keeps the look.
    EXPECT_TRUE(changed([](DonutState& s) { s.major_radius = 4.0; })) << look.name;
  }
}

TEST(Looks, AModelWearsTheLookAndKeepsTheRest) {
  const RampLibrary ramps = classic_and_fine();
  Model model(unusual(), {80, 24, 2.0});
  for (const Look& look : looks()) {
    DonutState dressed = model.state();
    wear_look(look, ramps, dressed);
    model.wear(dressed);
    EXPECT_TRUE(wears_look(look, ramps, model.state())) << look.name;
    EXPECT_EQ(model.state().major_radius, 3.5) << look.name;
    EXPECT_EQ(model.state().rates.beta, -0.2) << look.name;
    // Drawn at the look's mode's pixels.
    EXPECT_EQ(model.viewport().width, pixel_grid(model.screen(), look.mode).width) << look.name;
    EXPECT_EQ(model.viewport().height, pixel_grid(model.screen(), look.mode).height) << look.name;
  }
}

TEST(Looks, AreFoundByNameAndListed) {
  EXPECT_EQ(find_look("classic"), 0U);
  EXPECT_EQ(find_look("glacier"), 1U);
  EXPECT_EQ(find_look("nope"), looks().size());
  EXPECT_EQ(look_names().rfind("classic, glacier, ", 0), 0U) << look_names();
}

// The look key (v / V) steps through the table and round, from the look worn or, with none, from
// the first (or the last); without Unicode it skips the looks whose mode needs it.
TEST(Looks, TheLookKeyStepsThroughTheTable) {
  const std::size_t count = looks().size();
  EXPECT_EQ(next_look(std::nullopt, 1, true), 0U);
  EXPECT_EQ(next_look(std::nullopt, -1, true), count - 1);
  EXPECT_EQ(next_look(0, 1, true), 1U);
  EXPECT_EQ(next_look(count - 1, 1, true), 0U);
  EXPECT_EQ(next_look(0, -1, true), count - 1);
  std::set<std::size_t> seen;
  std::optional<std::size_t> at;
  for (std::size_t i = 0; i < count; ++i) {
    at = next_look(at, 1, false);
    EXPECT_FALSE(mode_spec(looks()[*at].mode).needs_unicode) << looks()[*at].name;
    seen.insert(*at);
  }
  EXPECT_TRUE(seen.contains(find_look("classic")));
  EXPECT_TRUE(seen.contains(find_look("phosphor")));
  EXPECT_FALSE(seen.contains(find_look("glacier")));
}

}  // namespace
}  // namespace donut
