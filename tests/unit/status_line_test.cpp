// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "donut/colour/palette.hpp"
#include "donut/input/keys.hpp"
#include "donut/scene/render_mode.hpp"
#include "donut/text/unicode_locale.hpp"
#include "donut/ui/status_line.hpp"

namespace donut {
namespace {

constexpr int kClassicWidth = 7;  // "classic", the longest name among the test's ramps

StatusExtras plain() {
  StatusExtras extras;
  extras.ramp_name_width = kClassicWidth;
  return extras;
}

// The status field an action's reaction features.
StatusField featured_by(Action action) {
  Model model(DonutState{}, {80, 24, 2.0});
  ViewState view;
  return apply(action, model, view, {}).featured;
}

StatusExtras featuring(StatusField field, bool colour_unavailable = false) {
  StatusExtras extras = plain();
  extras.featured = field;
  extras.colour_unavailable = colour_unavailable;
  return extras;
}

// Where each field starts on a line, by its label ("x " for the rates, "fps" by its number).
std::map<std::string, std::size_t> field_columns(const std::string& line) {
  std::map<std::string, std::size_t> columns;
  for (const char* label : {"PAUSED", "x ", " y ", " z ", "R ", "ramp ", "light ", "density ",
                            "colour ", "samples ", "? help"}) {
    if (const auto at = line.find(label); at != std::string::npos) {
      columns[label] = at;
    }
  }
  for (const char* projection : {"persp", "ortho"}) {
    if (const auto at = line.find(projection); at != std::string::npos) {
      columns["projection"] = at;
    }
  }
  if (const auto at = line.find(" fps"); at != std::string::npos) {
    columns["fps"] = line.rfind(' ', at - 1) + 1;
  }
  return columns;
}

TEST(StatusLine, ShowsTheStateAndFitsTheWidth) {
  DonutState state;
  state.paused = true;
  Model model(state, {120, 30, 2.0});
  const std::string wide = status_line(model, "classic", 200, plain());
  const std::string counts = "samples " + std::to_string(model.cloud().counts().theta) + "x" +
                             std::to_string(model.cloud().counts().phi);
  // Rates and R in five columns each, so that a minus sign or a ten moves nothing.
  for (const std::string& part :
       {std::string("PAUSED  x  1.20 y  0.35 z  0.60  R 2.00  "), counts, std::string("persp"),
        std::string("light front"), std::string("ramp classic"), std::string("? help")}) {
    EXPECT_NE(wide.find(part), std::string::npos) << wide;
  }
  EXPECT_EQ(wide.find("fps"), std::string::npos) << "paused: no frame rate";
  EXPECT_EQ(wide.size(), 200U) << "the hint sits at the right end";
  EXPECT_EQ(wide.substr(194), "? help");
  model.toggle_pause();
  const std::string running = status_line(model, "classic", 200, plain());
  EXPECT_EQ(running.rfind("30 fps  x  1.20", 0), 0U)
      << "the frame rate in PAUSED's slot: " << running;
  // At 80 columns (79 usable): the rates, R, the ramp, the projection and the hint.
  for (bool paused : {false, true}) {
    if (model.paused() != paused) {
      model.toggle_pause();
    }
    const std::string line = status_line(model, "letters", 79, plain());
    for (const char* part : {"x  1.20", "R 2.00", "persp", "ramp letters", "? help"}) {
      EXPECT_NE(line.find(part), std::string::npos) << line;
    }
  }
  for (int width : {0, 5, 20, 40, 60, 80}) {
    EXPECT_LE(static_cast<int>(status_line(model, "classic", width, plain()).size()), width);
  }
  EXPECT_NE(status_line(model, "classic", 50, plain()).find("? help"), std::string::npos);
  model.scale_density(1.25);
  EXPECT_NE(status_line(model, "classic", 200, plain()).find("  density 1.25  "),
            std::string::npos);
  for (int i = 0; i < 30; ++i) {
    model.scale_density(1.25);
  }
  EXPECT_NE(status_line(model, "classic", 200, plain()).find(" max  "), std::string::npos)
      << "at the limit, ']' says so";
  EXPECT_EQ(status_line(model, "classic", 200, plain()).find("colour"), std::string::npos) << "off";
  model.cycle_palette(1);
  EXPECT_NE(status_line(model, "classic", 200, plain()).find("  colour gray  "), std::string::npos);
}

TEST(StatusLine, ShortLinesDropTheFieldsFromTheRightEnd) {
  // The README: the sample counts go first, then the colour, the density, the light, the
  // projection, the ramp, the mode, the help hint and the frame rate; the rates and R stay
  // longest.
  DonutState state;
  state.palette = find_palette("amber");
  state.density = 0.8;
  Model model(state, {120, 30, 2.0});
  const std::vector<std::string> order = {"samples", "colour", "density", "light", "persp",
                                          "ramp",    "text",   "? help",  "fps"};
  std::size_t dropped = 0;
  for (int width = 220; width >= 33; --width) {
    const std::string line = status_line(model, "classic", width, plain());
    ASSERT_LE(static_cast<int>(line.size()), width);
    std::size_t gone = 0;
    while (gone < order.size() && line.find(order[gone]) == std::string::npos) {
      ++gone;
    }
    for (std::size_t later = gone; later < order.size(); ++later) {
      EXPECT_NE(line.find(order[later]), std::string::npos)
          << order[later] << " dropped before " << order[gone] << " at " << width << ": " << line;
    }
    EXPECT_GE(gone, dropped) << "a narrower line shows a field again at " << width;
    dropped = gone;
    for (const char* kept : {"x  1.20", "R 2.00"}) {
      EXPECT_NE(line.find(kept), std::string::npos) << width << ": " << line;
    }
    // Left to right in the order they are kept, the hint at the right end.
    std::size_t last = 0;
    for (auto field = order.rbegin(); field != order.rend(); ++field) {
      if (const auto at = line.find(*field);
          at != std::string::npos && *field != "? help" && *field != "fps") {
        EXPECT_GT(at, last) << *field << " out of order at " << width << ": " << line;
        last = at;
      }
    }
  }
  EXPECT_EQ(dropped, order.size()) << "at 33 columns only the rates and R are left";
  // Too narrow for the rates: nothing but PAUSED, never a field that matters less.
  EXPECT_EQ(status_line(model, "classic", 19, plain()), "");
  model.toggle_pause();
  EXPECT_EQ(status_line(model, "classic", 19, plain()), "PAUSED");
}

TEST(StatusLine, FieldsKeepTheirPlacesAsSettingsChange) {
  // Every key, from a few different states: no field that shows before and after it moves,
  // and only the fields that can be off (PAUSED, the frame rate, density, colour) come or go.
  std::vector<DonutState> starts(5);
  starts[1].paused = true;
  starts[2].palette = find_palette("ice");
  starts[2].density = 2.0;
  starts[2].light = 2;
  starts[3].rates = {9.8, -9.8, 0.35};
  starts[3].major_radius = 9.75;
  starts[3].projection = Projection::Orthographic;
  starts[4].rates = {0.0, 0.1, -9.9};  // x and y cross 0, z reaches -max
  starts[4].major_radius = 1.25;
  const std::vector<std::string> names = {"classic", "bold", "letters"};
  for (int width : {79, 99, 119, 139, 200}) {
    for (const DonutState& start : starts) {
      for (const KeyCommand& command : key_table()) {
        for (const KeyBinding& binding : command.bindings) {
          if (binding.action == Action::NextShape || binding.action == Action::PreviousShape) {
            continue;  // another shape shows its own field where the torus shows R
          }
          Model model(start, {140, 40, 2.0});
          ViewState view;
          const std::string before = status_line(model, names[model.state().ramp], width, plain());
          ActionContext context;
          context.ramp_count = names.size();
          apply(binding.action, model, view, context);
          const std::string after = status_line(model, names[model.state().ramp], width, plain());
          const auto was = field_columns(before);
          const auto now = field_columns(after);
          for (const auto& [label, column] : was) {
            const auto moved = now.find(label);
            if (moved == now.end()) {
              // The speed takes no room at 5: a digit that shows it may take the last fields.
              const bool speed =
                  binding.action >= Action::Speed1 && binding.action <= Action::Speed9;
              EXPECT_TRUE(label == "PAUSED" || label == "fps" || label == "density " ||
                          label == "colour " || speed)
                  << "'" << command.keys << "' took " << label << " away at " << width << ":\n"
                  << before << "\n"
                  << after;
            } else {
              EXPECT_EQ(moved->second, column)
                  << "'" << command.keys << "' moved " << label << " at " << width << ":\n"
                  << before << "\n"
                  << after;
            }
          }
        }
      }
    }
  }
}

TEST(StatusLine, TurningColourOnMovesNothingWhereItsSlotFits) {
  // The issue's example: c once, at widths where the colour shows.
  for (int width : {128, 139, 200}) {
    Model model(DonutState{}, {140, 40, 2.0});
    const std::string off = status_line(model, "classic", width, plain());
    model.cycle_palette(1);
    for (const StatusExtras& extras : {plain(), featuring(StatusField::Colour)}) {
      const std::string on = status_line(model, "classic", width, extras);
      ASSERT_NE(on.find("colour gray"), std::string::npos) << on;
      const auto was = field_columns(off);
      auto now = field_columns(on);
      now.erase("colour ");
      EXPECT_EQ(now, was) << width << ":\n" << off << "\n" << on;
    }
  }
}

TEST(StatusLine, SaysWhenShadowsAreOnAndAnswersTheKey) {
  Model model(DonutState{}, {200, 40, 2.0});
  EXPECT_EQ(status_line(model, "classic", 200, plain()).find("shadows"), std::string::npos);
  model.cycle_palette(1);  // colour: shadows on
  EXPECT_NE(status_line(model, "classic", 200, plain()).find("shadows"), std::string::npos);
  model.toggle_shadows();
  EXPECT_EQ(status_line(model, "classic", 200, plain()).find("shadows"), std::string::npos);
  const std::string answer = status_line(model, "classic", 40, featuring(StatusField::Shadows));
  EXPECT_NE(answer.find("shadows off"), std::string::npos) << answer;
}

// A mode the locale cannot show: the status line says why in the words the messages use, the
// missing locale named when the one asked for is not installed.
TEST(StatusLine, AModeTheLocaleCannotShowSaysWhyAsTheMessagesDo) {
  const Model model(DonutState{}, {120, 30, 2.0});
  StatusExtras extras = plain();
  extras.mode_unavailable = "braille";
  EXPECT_NE(status_line(model, "classic", 200, extras).find(" text (braille needs UTF-8) "),
            std::string::npos);
  std::map<std::string, std::string> saved;
  for (const char* variable : {"LC_ALL", "LC_CTYPE", "LANG"}) {
    if (const char* value = std::getenv(variable)) {
      saved[variable] = value;
    }
    ::unsetenv(variable);
  }
  ::setenv("LANG", "xx_XX.UTF-8", 1);
  const std::string note = missing_locale_note();
  const std::string message = needs_unicode_message("--mode braille draws Unicode glyphs", "x");
  ::unsetenv("LANG");
  for (const auto& [variable, value] : saved) {
    ::setenv(variable.c_str(), value.c_str(), 1);
  }
  EXPECT_EQ(note, "LANG='xx_XX.UTF-8' is not installed here");
  EXPECT_NE(message.find(note), std::string::npos) << message;
  extras.locale_note = note;
  const std::string line = status_line(model, "classic", 200, extras);
  EXPECT_NE(line.find(" text (braille needs UTF-8; " + note + ") "), std::string::npos) << line;
}

// At 100 columns the whole note does not fit: the mode says why in fewer words, or is named
// alone, rather than take the fields after it off the line.
TEST(StatusLine, AModeNoteTooLongForTheLineIsShortenedNotDropped) {
  const Model model(DonutState{}, {120, 30, 2.0});
  StatusExtras extras = plain();
  extras.mode_unavailable = "braille";
  extras.locale_note = "LC_ALL='de_DE.UTF-8' is not installed here";
  const std::string whole = status_line(model, "classic", 200, extras);
  EXPECT_NE(whole.find("(braille needs UTF-8; " + std::string(extras.locale_note) + ")"),
            std::string::npos)
      << whole;
  const std::string line = status_line(model, "classic", 99, extras);
  EXPECT_NE(line.find(" text (braille needs UTF-8) "), std::string::npos) << line;
  EXPECT_NE(line.find("? help"), std::string::npos) << line;
  const std::string narrow = status_line(model, "classic", 80, extras);
  EXPECT_NE(narrow.find(" text "), std::string::npos) << narrow;
  EXPECT_EQ(field_columns(narrow)["R "], field_columns(whole)["R "]);
}

// Every shape's field but the torus's fits one slot, as wide as the longest, so that n and N
// move nothing from one to the next; a model's long file name is cut to it.
TEST(StatusLine, TheShapeSlotHoldsTheLongestShapeAndMovesNothing) {
  Model model(DonutState{}, {140, 40, 2.0});
  model.set_mesh(std::make_shared<const Mesh>(Mesh{}), "a-model-whose-name-is-far-too-long.stl");
  model.cycle_shape(2);  // the sphere
  const auto columns = field_columns(status_line(model, "classic", 200, plain()));
  const std::size_t mode_column = status_line(model, "classic", 200, plain()).find(" text ");
  for (std::size_t k = 1; k < model.shape_count(); ++k) {
    const std::string line = status_line(model, "classic", 200, plain());
    auto now = field_columns(line);
    auto was = columns;
    if (model.surface().kind == SurfaceKind::Mesh) {
      was.erase("samples ");  // a mesh has triangles, not samples
    }
    EXPECT_EQ(now, was) << model.surface().name << ":\n" << line;
    EXPECT_EQ(line.find(" text "), mode_column) << line;
    model.cycle_shape(1);
  }
  model.cycle_shape(-1);  // from the torus back to the model
  const std::string named = status_line(model, "classic", 200, plain());
  EXPECT_NE(named.find("  a-model-whose-nam...  "), std::string::npos) << named;
}

TEST(StatusLine, PausedIsEmphasised) {
  DonutState state;
  state.paused = true;
  Model model(state, {120, 30, 2.0});
  StatusLine line;
  for (int width : {6, 19, 79, 200}) {
    compose_status_line(model, "classic", width, plain(), line);
    ASSERT_EQ(line.text.rfind("PAUSED", 0), 0U) << line.text;
    EXPECT_EQ(line.emphasised, 6) << "the view emphasises PAUSED, and nothing after it";
  }
  compose_status_line(model, "classic", 5, plain(), line);
  EXPECT_EQ(line.text, "");
  EXPECT_EQ(line.emphasised, 0);
  model.toggle_pause();
  compose_status_line(model, "classic", 200, plain(), line);
  EXPECT_EQ(line.emphasised, 0) << line.text;
}

TEST(StatusLine, NoHelpHintWhileTheHelpIsOpen) {
  const Model model(DonutState{}, {120, 30, 2.0});
  for (int width : {50, 79, 200}) {
    StatusExtras open = plain();
    open.help_shown = true;
    const std::string closed = status_line(model, "classic", width, plain());
    const std::string shown = status_line(model, "classic", width, open);
    ASSERT_NE(closed.find("? help"), std::string::npos) << closed;
    EXPECT_EQ(shown.find("help"), std::string::npos) << shown;
    EXPECT_EQ(shown, closed.substr(0, shown.size())) << "the rest stays where it was";
  }
}

TEST(StatusLine, RadiusAndRatesSayWhenTheyAreAtTheirLimits) {
  DonutState state;
  state.rates = {kMaxRate, -kMaxRate, 9.8};
  state.major_radius = kMaxMajorRadius;
  Model model(state, {120, 30, 2.0});
  std::string line = status_line(model, "classic", 200, plain());
  EXPECT_NE(line.find("x  +max y  -max z  9.80  R  max  "), std::string::npos) << line;
  model.change_rate(Axis::Alpha, -kRateStep);
  model.change_major_radius(-kRadiusStep);
  line = status_line(model, "classic", 200, plain());
  EXPECT_NE(line.find("x  9.80 y  -max z  9.80  R 9.75  "), std::string::npos) << line;
  state.rates = {-9.999, 9.999, -9.99};  // from --rates: just short of the limits
  line = status_line(Model(state, {120, 30, 2.0}), "classic", 200, plain());
  EXPECT_NE(line.find("x -10.0 y 10.00 z -9.99  R  max  "), std::string::npos) << line;
  for (int i = 0; i < 40; ++i) {
    model.change_major_radius(-kRadiusStep);
  }
  line = status_line(model, "classic", 200, plain());
  EXPECT_NE(line.find("  R  min  "), std::string::npos) << line;
  EXPECT_EQ(line.find("1.00"), std::string::npos) << line;
  // Between the limits, every value R and the rates can take keeps its five columns.
  for (double value : {-9.8, -0.2, 0.0, 1.25, 9.99}) {
    DonutState at;
    at.rates = {value, value, value};
    at.major_radius = std::clamp(std::abs(value), kMinMajorRadius + 0.25, kMaxMajorRadius - 0.25);
    EXPECT_EQ(
        status_line(Model(at, {120, 30, 2.0}), "classic", 200, plain()).find("  ramp "),
        status_line(Model(DonutState{}, {120, 30, 2.0}), "classic", 200, plain()).find("  ramp "))
        << value;
  }
}

TEST(StatusLine, ARateThatCannotKeepUpStaysAfterR) {
  Model model(DonutState{}, {120, 30, 2.0}, 30);
  StatusExtras lagging = plain();
  lagging.measured_fps = 12.0;
  const std::string line = status_line(model, "classic", 55, lagging);
  EXPECT_EQ(line, "12/30 fps  x  1.20 y  0.35 z  0.60  R 2.00       ? help") << line;
}

TEST(StatusLine, TheFieldJustChangedIsKeptFirst) {
  DonutState state;
  state.palette = find_palette("amber");
  state.density = 2.0;
  const Model model(state, {120, 30, 2.0});
  // At 80 columns the light, the density and the colour have given way...
  const std::string plain_line = status_line(model, "classic", 79, plain());
  for (const char* gone : {"light", "density", "colour"}) {
    EXPECT_EQ(plain_line.find(gone), std::string::npos) << plain_line;
  }
  // ...but the one a key just changed is kept first. Each case at a width where it is not
  // there otherwise: 39 columns hold the rates, R and PAUSED's slot, 30 only the rates.
  EXPECT_EQ(status_line(model, "classic", 39, plain()), "30 fps  x  1.20 y  0.35 z  0.60  R 2.00");
  EXPECT_EQ(status_line(model, "classic", 30, plain()), "x  1.20 y  0.35 z  0.60");
  for (const auto& [action, text, width] : {std::tuple{Action::NextLight, "light front", 39},
                                            std::tuple{Action::NextPalette, "colour amber", 39},
                                            std::tuple{Action::ToggleProjection, "persp", 39},
                                            std::tuple{Action::DensityUp, "density 2.00", 39},
                                            std::tuple{Action::NextRamp, "ramp classic", 39},
                                            std::tuple{Action::RadiusBigger, "R 2.00", 30}}) {
    const std::string line = status_line(model, "classic", width, featuring(featured_by(action)));
    EXPECT_NE(line.find(text), std::string::npos) << line;
  }
  EXPECT_EQ(featured_by(Action::TogglePause), StatusField::None);
  // On a very narrow line the answer comes before the rates; one too long is left out.
  DonutState paused = state;
  paused.paused = true;
  paused.light = 2;
  const Model narrow(paused, {120, 30, 2.0});
  EXPECT_EQ(status_line(narrow, "classic", 39, featuring(StatusField::Light)),
            "PAUSED  light upper-left");
  EXPECT_EQ(status_line(narrow, "classic", 31, featuring(StatusField::Colour, true)),
            "PAUSED  x  1.20 y  0.35 z  0.60");
  // Colour asked for on a terminal without: said at 80 columns too (with the default rates).
  EXPECT_NE(status_line(model, "classic", 79, featuring(StatusField::None, true))
                .find("colour amber (no colours here)"),
            std::string::npos);
  // Turning colour off says so too, and a palette the terminal cannot show says that.
  const Model off(DonutState{}, {120, 30, 2.0});
  EXPECT_NE(status_line(off, "classic", 79, featuring(StatusField::Colour)).find("colour off"),
            std::string::npos);
  EXPECT_EQ(status_line(off, "classic", 200, plain()).find("colour"), std::string::npos);
  EXPECT_NE(status_line(model, "classic", 200, featuring(StatusField::None, true))
                .find("colour amber (no colours here)"),
            std::string::npos);
}

// The speed: where it is not 5, and at 5 only while a digit features it (so that the line at the
// default speed is as it was); after the rest, so that it moves nothing; kept after the rates
// when the line is short. A digit's reaction features it.
TEST(StatusLine, TheSpeedShowsWhereItIsNotFiveOrJustChanged) {
  for (const Action digit : {Action::Speed1, Action::Speed5, Action::Speed9}) {
    EXPECT_EQ(featured_by(digit), StatusField::Speed);
  }
  const Model usual(DonutState{}, {120, 30, 2.0});
  const std::string line = status_line(usual, "classic", 119, plain());
  EXPECT_EQ(line.find("speed"), std::string::npos) << line;
  EXPECT_NE(status_line(usual, "classic", 119, featuring(StatusField::Speed)).find("speed 5"),
            std::string::npos);
  DonutState fast;
  fast.speed = 9;
  const Model model(fast, {120, 30, 2.0});
  EXPECT_EQ(status_line(model, "classic", 32, plain()), "x  1.20 y  0.35 z  0.60  speed 9");
  // Featured, it is kept before the rates on a line with room for little else.
  EXPECT_EQ(status_line(model, "classic", 20, featuring(StatusField::Speed)), "speed 9");
}

// COLORTERM=truecolor on a terminal without a direct-colour terminfo entry: the colour field
// says how many colours it fell back to, and why, and is kept before the fields that matter
// less, as "no colours here" is.
TEST(StatusLine, SaysWhen24BitColourFellBack) {
  DonutState state;
  state.palette = find_palette("amber");
  const Model model(state, {120, 30, 2.0});
  StatusExtras fell_back = plain();
  fell_back.direct_colour_fallback = 256;
  EXPECT_NE(status_line(model, "classic", 200, fell_back)
                .find("colour amber (256: no direct-colour terminfo)"),
            std::string::npos);
  // At 100 columns the colour field alone would have given way; the fallback is kept (in
  // fewer words: the whole note would push out the ramp).
  EXPECT_EQ(status_line(model, "classic", 99, plain()).find("colour"), std::string::npos);
  EXPECT_NE(status_line(model, "classic", 99, fell_back).find("colour amber (256)"),
            std::string::npos)
      << status_line(model, "classic", 99, fell_back);
  fell_back.direct_colour_fallback = 8;
  EXPECT_NE(status_line(model, "classic", 200, fell_back)
                .find("colour amber (8: no direct-colour terminfo)"),
            std::string::npos);
  // Nothing fell back: the palette's name alone.
  const std::string line = status_line(model, "classic", 200, plain());
  EXPECT_NE(line.find("colour amber  "), std::string::npos) << line;
  EXPECT_EQ(line.find("terminfo"), std::string::npos) << line;
}

// Where the whole note would push out the mode, the ramp and the projection (80 columns), they
// stay: the note is the number of colours alone, after them, where there is room for it (99
// columns, above); where even the rates barely fit (40), it takes no field's place.
TEST(StatusLine, ShortensTheDirectColourNoteWhereTheWholeOneDoesNotFit) {
  DonutState state;
  state.palette = find_palette("amber");
  const Model model(state, {120, 30, 2.0});
  StatusExtras fell_back = plain();
  fell_back.direct_colour_fallback = 256;
  const std::string line = status_line(model, "classic", 80, fell_back);
  const std::map<std::string, std::size_t> columns = field_columns(line);
  EXPECT_LE(line.size(), 80U) << line;
  EXPECT_EQ(line.find("terminfo"), std::string::npos) << line;
  for (const char* field : {"ramp ", "projection", "? help"}) {
    EXPECT_TRUE(columns.contains(field)) << field << " left out: " << line;
  }
  EXPECT_NE(line.find(std::string(mode_spec(state.mode).name)), std::string::npos) << line;
  // Each field where it is without the note.
  const std::map<std::string, std::size_t> without =
      field_columns(status_line(model, "classic", 80, plain()));
  for (const auto& [field, column] : without) {
    EXPECT_TRUE(columns.contains(field) && columns.at(field) == column)
        << field << " moved: " << line;
  }
  const std::string narrow = status_line(model, "classic", 40, fell_back);
  EXPECT_LE(narrow.size(), 40U) << narrow;
  EXPECT_EQ(narrow, status_line(model, "classic", 40, plain()));
}

TEST(StatusLine, ARateBackAtZeroReadsZero) {
  DonutState state;
  state.rates = {0.6 - 3 * 0.2, -0.004, 0.0};
  const std::string line = status_line(Model(state, {200, 50, 2.0}), "classic", 200, plain());
  EXPECT_NE(line.find("x  0.00 y  0.00 z  0.00"), std::string::npos) << line;
}

TEST(StatusLine, ShowsTheMeasuredRateOnlyWhenItLags) {
  Model model(DonutState{}, {200, 50, 2.0}, 30);
  const auto at = [](double fps) {
    StatusExtras extras = plain();
    extras.measured_fps = fps;
    return extras;
  };
  EXPECT_EQ(status_line(model, "classic", 200, at(29.5)).rfind("30 fps  ", 0), 0U);
  EXPECT_NE(status_line(model, "classic", 200, at(12.2)).find("12/30 fps"), std::string::npos);
  EXPECT_NE(status_line(model, "classic", 60, at(12.2)).find("12/30 fps"), std::string::npos);
}

TEST(StatusLine, TheRampSlotHoldsTheLongestName) {
  const RampLibrary ramps(
      {LuminanceRamp("a", {".", "#"}, "t"), LuminanceRamp("much-longer-name", {".", "#"}, "t")});
  EXPECT_EQ(longest_ramp_name(ramps), 16);
  Model model(DonutState{}, {200, 50, 2.0});
  StatusExtras extras = plain();
  extras.ramp_name_width = longest_ramp_name(ramps);
  const std::string short_name = status_line(model, "a", 200, extras);
  const std::string long_name = status_line(model, "much-longer-name", 200, extras);
  EXPECT_EQ(field_columns(short_name).at("projection"), field_columns(long_name).at("projection"));
}

}  // namespace
}  // namespace donut

namespace donut {
namespace {

// A notice (a snapshot saved) comes right after PAUSED, before everything else, and sits after
// the other fields on the line, which keep their places.
TEST(StatusLine, ANoticeComesFirstAndMovesNoOtherField) {
  DonutState state;
  state.paused = true;
  const Model model(state, {200, 50, 2.0});
  StatusExtras saved = plain();
  saved.notice = "saved donut-20260512-143005.txt";
  const std::string wide = status_line(model, "classic", 200, saved);
  const std::string without = status_line(model, "classic", 200, plain());
  EXPECT_EQ(field_columns(wide), field_columns(without)) << wide;
  const std::size_t notice = wide.find("saved donut-20260512-143005.txt");
  ASSERT_NE(notice, std::string::npos) << wide;
  EXPECT_GT(notice, wide.find("samples ")) << wide;
  EXPECT_LT(notice, wide.find("? help")) << wide;
  // At 80 columns it takes the place of what matters less than the rates.
  EXPECT_EQ(status_line(model, "classic", 79, saved),
            "PAUSED  x  1.20 y  0.35 z  0.60  R 2.00  saved donut-20260512-143005.txt");
  EXPECT_EQ(status_line(model, "classic", 40, saved), "PAUSED  saved donut-20260512-143005.txt");
  // One too long for the line is left out rather than taking the rest with it.
  EXPECT_EQ(status_line(model, "classic", 30, saved), status_line(model, "classic", 30, plain()));
}

TEST(StatusLine, NamesTheLookWornAfterTheOtherFieldsAndMovesNothing) {
  DonutState state;
  state.paused = true;
  const Model model(state, {200, 50, 2.0});
  StatusExtras worn = plain();
  worn.look = "glacier";
  const std::string wide = status_line(model, "classic", 200, worn);
  const std::string without = status_line(model, "classic", 200, plain());
  EXPECT_EQ(field_columns(wide), field_columns(without)) << wide;
  const std::size_t look = wide.find("  look glacier");
  ASSERT_NE(look, std::string::npos) << wide;
  EXPECT_GT(look, wide.find("samples ")) << wide;
  EXPECT_EQ(without.find("look"), std::string::npos) << without;
  // Short lines let it go before the colour and after the rest.
  EXPECT_EQ(status_line(model, "classic", 60, worn), status_line(model, "classic", 60, plain()));
}

TEST(StatusLine, ANoticeTooLongForTheLineIsSaidInItsShortForm) {
  // The UTF-8 notice at 40 columns (39 usable), paused: 43 columns with PAUSED.
  DonutState state;
  state.paused = true;
  const Model model(state, {40, 12, 2.0});
  StatusExtras utf8 = featuring(StatusField::Mode);
  utf8.notice = "the other modes need a UTF-8 locale";
  utf8.notice_short = "modes need UTF-8";
  EXPECT_EQ(status_line(model, "classic", 39, utf8), "PAUSED  text      modes need UTF-8");
  EXPECT_NE(status_line(model, "classic", 79, utf8).find("the other modes need a UTF-8 locale"),
            std::string::npos)
      << "the whole where it fits";
  // Where neither fits, neither is shown; the short form is nothing without the notice.
  EXPECT_EQ(status_line(model, "classic", 16, utf8), "PAUSED  text");
  utf8.notice = {};
  EXPECT_EQ(status_line(model, "classic", 39, utf8),
            status_line(model, "classic", 39, featuring(StatusField::Mode)));
}

TEST(StatusLine, StillWhenNothingTurns) {
  // After 0 every rate is 0 and nothing is drawn until a key: no "30 fps" then.
  DonutState state;
  state.rates = {0.0, 0.0, 0.0};
  const Model model(state, {120, 30, 2.0});
  StatusExtras still = plain();
  still.still = true;
  const std::string line = status_line(model, "classic", 79, still);
  EXPECT_EQ(line.rfind("still   x  0.00 y  0.00 z  0.00", 0), 0U) << line;
  EXPECT_EQ(line.find("fps"), std::string::npos) << line;
  auto running = field_columns(status_line(model, "classic", 79, plain()));
  running.erase("fps");
  EXPECT_EQ(field_columns(line), running) << "in the frame rate's slot: nothing moves";
}

}  // namespace
}  // namespace donut
