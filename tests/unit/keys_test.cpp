// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>

#include "donut/colour/palette.hpp"
#include "donut/input/keys.hpp"
#include "donut/mesh/mesh_file.hpp"
#include "donut/scene/lighting.hpp"

namespace donut {
namespace {

const CellGrid kScreen{80, 24, 2.0};
constexpr std::size_t kRamps = 3;

const ActionContext kContext = [] {
  ActionContext context;
  context.ramp_count = kRamps;
  return context;
}();

// What a terminal without a UTF-8 locale tells the actions.
ActionContext plain_context() {
  ActionContext context = kContext;
  context.unicode = false;
  return context;
}

struct Pressed {
  Model model;
  ViewState view;
  Reaction reaction;
};

Pressed press(Action action, ViewState view = {}, const ActionContext& context = kContext) {
  DonutState start;
  start.angles = {1.0, 1.0, 1.0};
  start.ramp = 1;
  Pressed pressed{Model(start, kScreen), view, {}};
  pressed.reaction = apply(action, pressed.model, pressed.view, context);
  return pressed;
}

// A key code, or a gesture's number past them all, for messages.
std::string trigger_name(const Trigger& trigger) {
  if (const auto* key = std::get_if<KeyCode>(&trigger)) {
    return "key " + std::to_string(*key);
  }
  return "gesture " + std::to_string(static_cast<int>(std::get<Gesture>(trigger)));
}

TEST(KeyTable, NoKeyIsBoundTwice) {
  std::set<Trigger> seen;
  for (const KeyCommand& command : key_table()) {
    EXPECT_FALSE(command.keys.empty());
    EXPECT_FALSE(command.description.empty());
    EXPECT_FALSE(command.bindings.empty()) << command.keys;
    for (const KeyBinding& binding : command.bindings) {
      EXPECT_TRUE(seen.insert(binding.trigger).second)
          << trigger_name(binding.trigger) << " bound twice";
    }
  }
}

TEST(KeyTable, TheRequiredBindingsExist) {
  EXPECT_EQ(action_for('q'), Action::Quit);
  EXPECT_EQ(action_for(key::kEscape), Action::CloseHelpOrQuit);
  EXPECT_EQ(action_for(' '), Action::TogglePause);
  EXPECT_EQ(action_for('.'), Action::Step);
  EXPECT_EQ(action_for('x'), Action::AlphaRateDown);
  EXPECT_EQ(action_for('X'), Action::AlphaRateUp);
  EXPECT_EQ(action_for('y'), Action::BetaRateDown);
  EXPECT_EQ(action_for('Y'), Action::BetaRateUp);
  EXPECT_EQ(action_for('z'), Action::GammaRateDown);
  EXPECT_EQ(action_for('Z'), Action::GammaRateUp);
  EXPECT_EQ(action_for('+'), Action::RadiusBigger);
  EXPECT_EQ(action_for('-'), Action::RadiusSmaller);
  EXPECT_EQ(action_for(']'), Action::DensityUp);
  EXPECT_EQ(action_for('['), Action::DensityDown);
  EXPECT_EQ(action_for(key::kTab), Action::NextRamp);
  EXPECT_EQ(action_for(key::kBackTab), Action::PreviousRamp);
  EXPECT_EQ(action_for('r'), Action::Reset);
  EXPECT_EQ(action_for(key::kUp), Action::NudgeUp);
  EXPECT_EQ(action_for(key::kDown), Action::NudgeDown);
  EXPECT_EQ(action_for(key::kLeft), Action::NudgeLeft);
  EXPECT_EQ(action_for(key::kRight), Action::NudgeRight);
  EXPECT_EQ(action_for('i'), Action::ToggleStatusLine);
  EXPECT_EQ(action_for('?'), Action::ToggleHelp);
  EXPECT_EQ(action_for('m'), Action::NextMode);
  EXPECT_EQ(action_for('M'), Action::PreviousMode);
  EXPECT_EQ(action_for('L'), Action::PreviousLight);
  EXPECT_EQ(action_for('C'), Action::PreviousPalette);
  EXPECT_EQ(action_for('Q'), Action::Quit);  // Caps Lock on
  EXPECT_EQ(action_for('S'), Action::SaveSnapshot);
  EXPECT_EQ(action_for('v'), Action::NextLook);
  EXPECT_EQ(action_for('V'), Action::PreviousLook);
  EXPECT_EQ(action_for('s'), std::nullopt) << "only the capital saves a file";
  EXPECT_EQ(action_for('k'), std::nullopt);
  EXPECT_EQ(action_for(key::kOther), std::nullopt);
  EXPECT_EQ(action_for('0'), Action::StopRotation) << "0 keeps its meaning";
  EXPECT_EQ(action_for('1'), Action::Speed1);
  EXPECT_EQ(action_for('5'), Action::Speed5);
  EXPECT_EQ(action_for('9'), Action::Speed9);
  EXPECT_EQ(action_for(Gesture::LeftDrag), Action::TurnByDrag);
  EXPECT_EQ(action_for(Gesture::WheelUp), Action::RadiusBigger);
  EXPECT_EQ(action_for(Gesture::WheelDown), Action::RadiusSmaller);
}

// What each action must change, seen from outside.
bool has_effect(Action action) {
  const Pressed before = press(Action::Redraw);  // a baseline that changes nothing in the model
  const Pressed after = press(action);
  const DonutState& a = before.model.state();
  const DonutState& b = after.model.state();
  switch (action) {
    case Action::Quit: return after.reaction.quit;
    case Action::CloseHelpOrQuit: {
      ViewState help_open;
      help_open.help = true;
      const Pressed closing = press(action, help_open);
      return after.reaction.quit && !closing.view.help && !closing.reaction.quit;
    }
    case Action::TogglePause: return b.paused != a.paused;
    case Action::Step: return b.angles.alpha > a.angles.alpha;
    case Action::AlphaRateDown: return b.rates.alpha < a.rates.alpha;
    case Action::AlphaRateUp: return b.rates.alpha > a.rates.alpha;
    case Action::BetaRateDown: return b.rates.beta < a.rates.beta;
    case Action::BetaRateUp: return b.rates.beta > a.rates.beta;
    case Action::GammaRateDown: return b.rates.gamma < a.rates.gamma;
    case Action::GammaRateUp: return b.rates.gamma > a.rates.gamma;
    case Action::StopRotation: return b.rates == AngularRates{};
    case Action::Speed1:
    case Action::Speed2:
    case Action::Speed3:
    case Action::Speed4:
    case Action::Speed5:
    case Action::Speed6:
    case Action::Speed7:
    case Action::Speed8:
    case Action::Speed9:
      return b.speed == static_cast<int>(action) - static_cast<int>(Action::Speed1) + 1 &&
             b.rates == a.rates;
    case Action::RadiusSmaller: return b.major_radius < a.major_radius;
    case Action::RadiusBigger: return b.major_radius > a.major_radius;
    case Action::NextShape: return b.shape == 1 && after.model.changing_shape();
    case Action::PreviousShape: return b.shape == surface_table().size() - 1;
    case Action::DensityDown:
      return after.model.cloud().counts().total() < before.model.cloud().counts().total();
    case Action::DensityUp:
      return after.model.cloud().counts().total() > before.model.cloud().counts().total();
    case Action::NextRamp: return b.ramp == 2;
    case Action::PreviousRamp: return b.ramp == 0;
    case Action::ToggleProjection: return b.projection != a.projection;
    case Action::ToggleShadows: return after.model.shadows() != before.model.shadows();
    case Action::NextLight: return b.light == 1 && b.toward_light != a.toward_light;
    case Action::PreviousLight:
      return b.light == static_cast<int>(light_presets().size()) - 1 &&
             b.toward_light == light_presets().back().toward;
    // From the front light (0, 0, -1), a turn about the view axis changes nothing; from above,
    // '<' (counterclockwise as seen) moves it left and '>' right.
    case Action::OrbitLightLeft:
    case Action::OrbitLightRight: {
      Pressed above = press(Action::NextLight);
      apply(action, above.model, above.view, kContext);
      const Vec3d& turned = above.model.state().toward_light;
      const bool left = action == Action::OrbitLightLeft;
      return b.toward_light == a.toward_light && (left ? turned.x < -0.1 : turned.x > 0.1) &&
             turned.y > 0.0 && above.model.state().light == -1;
    }
    case Action::NextPalette: return b.palette == 1;
    case Action::PreviousPalette: return b.palette == colour_palettes().size() - 1;
    case Action::NextMode:
      return b.mode == RenderMode::Half &&
             press(action, {}, plain_context()).model.state().mode == a.mode;
    case Action::PreviousMode:
      return b.mode == RenderMode::Braille &&
             press(action, {}, plain_context()).model.state().mode == a.mode;
    // The loop wears the look (ui/looks.hpp); the model stays as it was.
    case Action::NextLook: return after.reaction.look_steps == 1 && b.mode == a.mode;
    case Action::PreviousLook: return after.reaction.look_steps == -1 && b.mode == a.mode;
    case Action::NudgeUp: return b.angles.alpha > a.angles.alpha;
    case Action::NudgeDown: return b.angles.alpha < a.angles.alpha;
    case Action::NudgeLeft: return b.angles.beta > a.angles.beta;
    case Action::NudgeRight: return b.angles.beta < a.angles.beta;
    case Action::TurnByDrag: {
      Pressed dragged = press(Action::Redraw);
      ActionContext drag = kContext;
      drag.drag = DragStep{3, -2};
      apply(action, dragged.model, dragged.view, drag);
      return b.angles == a.angles && dragged.model.angles() != a.angles;
    }
    case Action::Reset: {
      Pressed moved = press(Action::RadiusBigger);
      apply(Action::AlphaRateUp, moved.model, moved.view, kContext);
      apply(Action::Reset, moved.model, moved.view, kContext);
      return moved.model.state().major_radius == a.major_radius &&
             moved.model.state().rates == a.rates;
    }
    case Action::ToggleStatusLine: return after.view.status_line != before.view.status_line;
    case Action::ToggleHelp: return after.view.help != before.view.help;
    case Action::Redraw: return after.reaction.repaint;
    case Action::SaveSnapshot: return after.reaction.snapshot && !before.reaction.snapshot;
  }
  return false;
}

TEST(KeyTable, EveryBindingReachesItsAction) {
  for (const KeyCommand& command : key_table()) {
    for (const KeyBinding& binding : command.bindings) {
      ASSERT_EQ(action_for(binding.trigger), binding.action);
      EXPECT_TRUE(has_effect(binding.action))
          << "keys '" << command.keys << "', " << trigger_name(binding.trigger);
    }
  }
}

// What each action asks of the loop besides its change: the setting whose field answers it in
// the status line, and for a few quitting, a repaint or a snapshot. Nothing else, and no notice
// where the locale shows everything.
TEST(ActionTable, EachActionReactsAsTheLoopNeeds) {
  using enum Action;
  const std::map<Action, StatusField> featured = {{RadiusSmaller, StatusField::Radius},
                                                  {RadiusBigger, StatusField::Radius},
                                                  {DensityDown, StatusField::Density},
                                                  {DensityUp, StatusField::Density},
                                                  {NextRamp, StatusField::Ramp},
                                                  {PreviousRamp, StatusField::Ramp},
                                                  {ToggleProjection, StatusField::Projection},
                                                  {ToggleShadows, StatusField::Shadows},
                                                  {NextLight, StatusField::Light},
                                                  {PreviousLight, StatusField::Light},
                                                  {OrbitLightLeft, StatusField::Light},
                                                  {OrbitLightRight, StatusField::Light},
                                                  {NextPalette, StatusField::Colour},
                                                  {PreviousPalette, StatusField::Colour},
                                                  {NextMode, StatusField::Mode},
                                                  {NextShape, StatusField::Shape},
                                                  {PreviousShape, StatusField::Shape},
                                                  {PreviousMode, StatusField::Mode},
                                                  {Speed1, StatusField::Speed},
                                                  {Speed2, StatusField::Speed},
                                                  {Speed3, StatusField::Speed},
                                                  {Speed4, StatusField::Speed},
                                                  {Speed5, StatusField::Speed},
                                                  {Speed6, StatusField::Speed},
                                                  {Speed7, StatusField::Speed},
                                                  {Speed8, StatusField::Speed},
                                                  {Speed9, StatusField::Speed}};
  for (std::size_t i = 0; i < kActionCount; ++i) {
    const auto action = static_cast<Action>(i);
    const Reaction reaction = press(action).reaction;
    const auto answer = featured.find(action);
    EXPECT_EQ(reaction.featured, answer == featured.end() ? StatusField::None : answer->second)
        << "action " << i;
    EXPECT_EQ(reaction.quit, action == Quit || action == CloseHelpOrQuit) << "action " << i;
    EXPECT_EQ(reaction.repaint, action == Redraw) << "action " << i;
    EXPECT_EQ(reaction.snapshot, action == SaveSnapshot) << "action " << i;
    EXPECT_EQ(reaction.look_steps, action == NextLook       ? 1
                                   : action == PreviousLook ? -1
                                                            : 0)
        << "action " << i;
    EXPECT_TRUE(reaction.notice.text.empty()) << "action " << i;
  }
}

// Without a UTF-8 locale, m finds no other mode to show, and Tab (when the ramps with non-ASCII
// glyphs are left out) perhaps no other ramp: the answer says why.
TEST(ActionTable, AModeOrRampKeyThatFindsNoOtherSaysWhy) {
  const Reaction mode = press(Action::NextMode, {}, plain_context()).reaction;
  EXPECT_EQ(mode.featured, StatusField::Mode);
  EXPECT_EQ(mode.notice.text, "the other modes need a UTF-8 locale");
  EXPECT_EQ(mode.notice.short_text, "modes need UTF-8");
  EXPECT_EQ(press(Action::PreviousMode, {}, plain_context()).reaction.notice.text,
            mode.notice.text);

  ActionContext one_ramp = plain_context();
  one_ramp.ramp_count = 1;
  one_ramp.ramps_left_out = true;
  Model model(DonutState{}, kScreen);
  ViewState view;
  const Reaction ramp = apply(Action::NextRamp, model, view, one_ramp);
  EXPECT_EQ(ramp.featured, StatusField::Ramp);
  EXPECT_EQ(ramp.notice.text, "the other ramps need a UTF-8 locale");
  EXPECT_EQ(ramp.notice.short_text, "ramps need UTF-8");
  one_ramp.ramps_left_out = false;  // the one ramp there is: nothing to explain
  EXPECT_TRUE(apply(Action::NextRamp, model, view, one_ramp).notice.text.empty());
  ActionContext three = plain_context();
  three.ramps_left_out = true;  // another ramp to show: the change is the answer
  EXPECT_TRUE(apply(Action::PreviousRamp, model, view, three).notice.text.empty());
}

// The descriptions that list what a key cycles through name every choice there is.
// "o / g: perspective / orthographic projection; shadows on / off" read as o for perspective and
// g for orthographic: the entry says which key does which, and each toggle names both sides.
TEST(KeyTable, TheToggleEntrySaysWhichKeyDoesWhich) {
  std::map<Action, const KeyCommand*> entry;
  for (const KeyCommand& command : key_table()) {
    for (const KeyBinding& binding : command.bindings) {
      entry[binding.action] = &command;
    }
  }
  const KeyCommand& projection = *entry.at(Action::ToggleProjection);
  EXPECT_EQ(&projection, entry.at(Action::ToggleShadows));
  EXPECT_EQ(projection.keys, "g, o");
  EXPECT_EQ(projection.description, "g: shadows on or off; o: perspective or orthographic");
}

TEST(KeyTable, CyclingKeysNameEveryChoice) {
  const auto description = [](Action action) {
    for (const KeyCommand& command : key_table()) {
      for (const KeyBinding& binding : command.bindings) {
        if (binding.action == action) {
          return std::string(command.description);
        }
      }
    }
    return std::string();
  };
  const std::string lights = description(Action::NextLight);
  for (const LightPreset& preset : light_presets()) {
    EXPECT_NE(lights.find(preset.name), std::string::npos) << lights << " lacks " << preset.name;
  }
  const std::string palettes = description(Action::NextPalette);
  for (const ColourPalette& palette : colour_palettes()) {
    EXPECT_NE(palettes.find(palette.name), std::string::npos)
        << palettes << " lacks " << palette.name;
  }
  const std::string modes = description(Action::NextMode);
  for (const ModeSpec& mode : render_modes()) {
    EXPECT_NE(modes.find(mode.name), std::string::npos) << modes << " lacks " << mode.name;
  }
}

TEST(KeyTable, HelpLinesShowEveryCommandAligned) {
  const auto lines = help_lines();
  ASSERT_EQ(lines.size(), key_table().size());
  const std::size_t column = lines[0].find(key_table()[0].description);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    EXPECT_EQ(lines[i].rfind(key_table()[i].keys, 0), 0U);
    EXPECT_EQ(lines[i].find(key_table()[i].description), column) << lines[i];
  }
}

MouseReport report(MouseMotion motion, MouseButton button, int column, int row) {
  return {motion, button, column, row};
}

TEST(InputBindings, KeysGoThroughTheTableAndAResizeIsNoKey) {
  InputBindings bindings(true, false);
  ASSERT_TRUE(bindings.command_for(KeyPress{'q'}));
  EXPECT_EQ(bindings.command_for(KeyPress{'q'})->action, Action::Quit);
  EXPECT_EQ(bindings.command_for(KeyPress{key::kUp})->action, Action::NudgeUp);
  EXPECT_FALSE(bindings.command_for(KeyPress{'k'}));
  EXPECT_FALSE(bindings.command_for(KeyPress{key::kOther}));
  EXPECT_FALSE(bindings.command_for(Resize{}));
}

TEST(InputBindings, ALeftDragTurnsByEachStepAndTheWheelStepsR) {
  InputBindings bindings(true, false);
  EXPECT_FALSE(bindings.command_for(report(MouseMotion::Press, MouseButton::Left, 10, 5)));
  const auto right = bindings.command_for(report(MouseMotion::Move, MouseButton::Left, 13, 5));
  ASSERT_TRUE(right);
  EXPECT_EQ(right->action, Action::TurnByDrag);
  EXPECT_EQ(right->drag.columns, 3);
  EXPECT_EQ(right->drag.rows, 0);
  const auto down = bindings.command_for(report(MouseMotion::Move, MouseButton::Left, 12, 7));
  ASSERT_TRUE(down);
  EXPECT_EQ(down->drag.columns, -1);
  EXPECT_EQ(down->drag.rows, 2);
  EXPECT_FALSE(bindings.command_for(report(MouseMotion::Move, MouseButton::Left, 12, 7)))
      << "no move, no turn";
  EXPECT_FALSE(bindings.command_for(report(MouseMotion::Release, MouseButton::None, 12, 7)));
  // After the release a move with the button held starts a new drag from where it is.
  EXPECT_FALSE(bindings.command_for(report(MouseMotion::Move, MouseButton::Left, 40, 20)));
  EXPECT_EQ(
      bindings.command_for(report(MouseMotion::Move, MouseButton::Left, 41, 20))->drag.columns, 1);
  // Other buttons do not drag; the wheel steps R as + and - do.
  EXPECT_FALSE(bindings.command_for(report(MouseMotion::Press, MouseButton::Right, 1, 1)));
  EXPECT_FALSE(bindings.command_for(report(MouseMotion::Move, MouseButton::Right, 5, 1)));
  EXPECT_FALSE(bindings.command_for(report(MouseMotion::Move, MouseButton::None, 9, 1)));
  EXPECT_EQ(bindings.command_for(report(MouseMotion::Press, MouseButton::WheelUp, 1, 1))->action,
            Action::RadiusBigger);
  EXPECT_EQ(bindings.command_for(report(MouseMotion::Press, MouseButton::WheelDown, 1, 1))->action,
            Action::RadiusSmaller);
}

TEST(InputBindings, WithTheMouseOffReportsDoNothing) {
  InputBindings bindings(false, false);
  for (const MouseReport& event : {report(MouseMotion::Press, MouseButton::Left, 1, 1),
                                   report(MouseMotion::Move, MouseButton::Left, 5, 1),
                                   report(MouseMotion::Move, MouseButton::Left, 9, 1),
                                   report(MouseMotion::Press, MouseButton::WheelUp, 1, 1)}) {
    EXPECT_FALSE(bindings.command_for(event));
  }
  EXPECT_EQ(bindings.command_for(KeyPress{'q'})->action, Action::Quit);
}

TEST(InputBindings, AScreensaverQuitsOnAnyKeyOrClickAndNothingElse) {
  for (const bool mouse : {true, false}) {
    InputBindings bindings(mouse, true);
    for (const KeyCode code :
         {KeyCode{'x'}, KeyCode{'?'}, key::kEscape, key::kUp, key::kOther, KeyCode{0xE9}}) {
      const auto command = bindings.command_for(KeyPress{code});
      ASSERT_TRUE(command) << code;
      EXPECT_EQ(command->action, Action::Quit);
    }
    EXPECT_FALSE(bindings.command_for(Resize{}));
    for (const MouseButton button : {MouseButton::Left, MouseButton::Right, MouseButton::Middle,
                                     MouseButton::WheelUp, MouseButton::WheelDown}) {
      const auto click = bindings.command_for(report(MouseMotion::Press, button, 3, 3));
      EXPECT_EQ(click.has_value(), mouse);
      if (click) {
        EXPECT_EQ(click->action, Action::Quit);
      }
    }
    EXPECT_FALSE(bindings.command_for(report(MouseMotion::Move, MouseButton::None, 3, 3)));
    EXPECT_FALSE(bindings.command_for(report(MouseMotion::Release, MouseButton::None, 3, 3)));
  }
}

// Joins the pieces of every help page back into entries: keys, then description.
std::vector<std::pair<std::string, std::string>> rejoined_help(int columns, int rows) {
  std::vector<std::pair<std::string, std::string>> entries;
  std::vector<HelpLine> lines;
  const auto join = [](std::string& to, std::string_view piece) {
    if (!piece.empty()) {
      if (!to.empty()) {
        to += ' ';
      }
      to += piece;
    }
  };
  bool in_keys = false;  // the keys of an entry go on until its description starts
  for (int page = 0; page < help_page_count(columns, rows); ++page) {
    help_page(columns, rows, page, lines);
    for (const HelpLine& line : lines) {
      if (!line.keys.empty() && !in_keys) {
        entries.emplace_back();
        in_keys = true;
      }
      join(entries.back().first, line.keys);
      join(entries.back().second, line.text);
      in_keys = in_keys && line.text.empty();
    }
  }
  return entries;
}

// A --model mesh is one more row of the shape cycle: n goes on from it to the torus and N back
// from the torus to it, each with the change of shape every other row has.
TEST(ActionTable, TheShapeKeysStepThroughAModelAsOneMoreShape) {
  Model model(DonutState{}, {80, 24, 2.0});
  model.set_mesh(std::make_shared<const Mesh>(
                     load_mesh_file(std::string(DONUT_SOURCE_DIR) + "/assets/models/gem.obj")),
                 "gem.obj");
  const std::size_t row = surface_table().size();
  ASSERT_EQ(model.shape_count(), row + 1);
  EXPECT_EQ(model.state().shape, row);
  EXPECT_EQ(model.surface().name, "gem.obj");
  EXPECT_FALSE(model.changing_shape()) << "loading it is no change of shape";
  ViewState view;
  const Reaction next = apply(Action::NextShape, model, view, kContext);
  EXPECT_EQ(model.state().shape, 0U);
  EXPECT_TRUE(next.notice.text.empty());
  EXPECT_EQ(next.featured, StatusField::Shape);
  EXPECT_TRUE(model.changing_shape());
  apply(Action::PreviousShape, model, view, kContext);
  EXPECT_EQ(model.state().shape, row);
  EXPECT_TRUE(model.changing_shape());
  apply(Action::PreviousShape, model, view, kContext);
  EXPECT_EQ(model.surface().name, "klein");
  // Without a model the cycle is the table's: back from the torus is the last row.
  Model plain(DonutState{}, {80, 24, 2.0});
  apply(Action::PreviousShape, plain, view, kContext);
  EXPECT_EQ(plain.state().shape, row - 1);
}

TEST(HelpBox, EveryEntryCanBeReadWholeAtEverySize) {
  for (const auto& [columns, rows] :
       {std::pair{80, 24}, std::pair{80, 20}, std::pair{30, 8}, std::pair{16, 24},
        std::pair{40, 12}, std::pair{200, 60}, std::pair{66, 30}, std::pair{1000, 1000}}) {
    const HelpBox box = help_box(columns, rows);
    ASSERT_GT(box.height, 0) << columns << "x" << rows;
    EXPECT_LE(box.left + box.width, columns);
    EXPECT_LE(box.top + box.height, rows - 1) << "the bottom row is the status line's";
    const int pages = help_page_count(columns, rows);
    std::vector<HelpLine> lines;
    for (int page = 0; page < pages; ++page) {
      help_page(columns, rows, page, lines);
      EXPECT_FALSE(lines.empty()) << "page " << page << " at " << columns << "x" << rows;
      EXPECT_LE(static_cast<int>(lines.size()), box.text_rows);
      for (const HelpLine& line : lines) {
        EXPECT_LE(static_cast<int>(line.keys.size()), box.text_width);
        EXPECT_LE(line.text_column + static_cast<int>(line.text.size()), box.text_width)
            << line.text << " at " << columns << "x" << rows;
        if (!line.keys.empty() && !line.text.empty()) {
          EXPECT_GE(line.text_column, static_cast<int>(line.keys.size()) + 2);
        }
      }
    }
    // Nothing cut, nothing lost: the pages hold the table, entry by entry, broken at spaces.
    const auto entries = rejoined_help(columns, rows);
    ASSERT_EQ(entries.size(), key_table().size()) << columns << "x" << rows;
    const auto no_spaces = [](std::string_view text) {
      std::string kept;
      std::copy_if(text.begin(), text.end(), std::back_inserter(kept),
                   [](char c) { return c != ' '; });
      return kept;
    };
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const KeyCommand& command = key_table()[i];
      if (columns >= 30) {
        EXPECT_EQ(entries[i].first, command.keys) << columns << "x" << rows;
        EXPECT_EQ(entries[i].second, command.description) << columns << "x" << rows;
      } else {
        EXPECT_EQ(no_spaces(entries[i].first), no_spaces(command.keys));
        EXPECT_EQ(no_spaces(entries[i].second), no_spaces(command.description));
      }
    }
  }
  EXPECT_EQ(help_page_count(80, 24), 1) << "the whole table fits 80x24 (the README)";
  EXPECT_GT(help_page_count(80, 23), 1);
  EXPECT_GT(help_page_count(30, 8), 1);
  // An entry that fits a page is not split over two.
  std::vector<HelpLine> lines;
  help_page(80, 22, 1, lines);
  ASSERT_FALSE(lines.empty());
  EXPECT_FALSE(lines.front().keys.empty()) << "page 2 starts with an entry";
}

TEST(HelpBox, TooSmallForTheHelpItDoesNotOpen) {
  // 12x5 would take 85 pages, 12x24 would break words: no box, and ? leaves the help closed.
  for (const auto& [columns, rows] : {std::pair{12, 5}, std::pair{12, 24}, std::pair{30, 7},
                                      std::pair{80, 4}, std::pair{20, 8}}) {
    EXPECT_FALSE(help_readable(columns, rows)) << columns << "x" << rows;
    EXPECT_EQ(help_box(columns, rows).height, 0) << columns << "x" << rows;
    EXPECT_EQ(help_page_count(columns, rows), 1);
    Model model(DonutState{}, {columns, rows, 2.0});
    ViewState view;
    const Reaction reaction = apply(Action::ToggleHelp, model, view, kContext);
    EXPECT_FALSE(view.help) << columns << "x" << rows;
    EXPECT_EQ(reaction.notice.text, "too small for the help");
    EXPECT_EQ(reaction.notice.short_text, "too small");
  }
  // Where it reads: at most 15 pages, no word broken.
  for (const auto& [columns, rows] : {std::pair{30, 8}, std::pair{16, 24}, std::pair{80, 5}}) {
    EXPECT_TRUE(help_readable(columns, rows)) << columns << "x" << rows;
    EXPECT_LE(help_page_count(columns, rows), 15) << columns << "x" << rows;
  }
}

TEST(HelpBox, TheHelpKeyTurnsThePagesAndClosesAfterTheLast) {
  // In every mode: the help is laid out in the terminal's cells, not in the mode's pixels.
  for (const ModeSpec& mode : render_modes()) {
    for (const auto& [columns, rows] : {std::pair{30, 8}, std::pair{80, 20}, std::pair{80, 24}}) {
      DonutState start;
      start.mode = mode.mode;
      Model model(start, {columns, rows, 2.0});
      ViewState view;
      const int pages = help_page_count(columns, rows);
      for (int page = 0; page < pages; ++page) {
        apply(Action::ToggleHelp, model, view, kContext);
        EXPECT_TRUE(view.help) << mode.name;
        EXPECT_EQ(view.help_page, page) << mode.name << " " << columns << "x" << rows;
      }
      apply(Action::ToggleHelp, model, view, kContext);
      EXPECT_FALSE(view.help) << "after the last of " << pages << " pages";
      apply(Action::ToggleHelp, model, view, kContext);
      EXPECT_TRUE(view.help);
      EXPECT_EQ(view.help_page, 0) << "opens on the first page again";
      if (pages > 1) {
        apply(Action::ToggleHelp, model, view, kContext);
        EXPECT_FALSE(apply(Action::CloseHelpOrQuit, model, view, kContext).quit);
        EXPECT_FALSE(view.help) << "Esc closes on any page";
      }
      // Every other key still works on the donut while the help is open.
      view = ViewState{};
      apply(Action::ToggleHelp, model, view, kContext);
      const double radius = model.state().major_radius;
      apply(Action::RadiusBigger, model, view, kContext);
      EXPECT_GT(model.state().major_radius, radius);
      EXPECT_TRUE(view.help);
    }
  }
}

TEST(HelpBox, TheFooterSaysWhichPageAndWhatTheKeyDoes) {
  const auto text = [](const HelpFooter& footer) {
    return std::string(footer.text.data(), static_cast<std::size_t>(footer.length));
  };
  EXPECT_EQ(text(help_footer(0, 1, 60)), " ? / h / F1 or Esc closes ");
  EXPECT_EQ(text(help_footer(0, 3, 60)), " page 1/3: ? next, Esc closes ");
  EXPECT_EQ(text(help_footer(2, 3, 60)), " page 3/3: ? or Esc closes ");
  for (int room = 0; room <= 40; ++room) {
    for (int page = 0; page < 3; ++page) {
      const std::string footer = text(help_footer(page, 3, room));
      EXPECT_LE(static_cast<int>(footer.size()), room);
      if (room >= 8) {
        EXPECT_NE(footer.find(std::to_string(page + 1) + "/3"), std::string::npos)
            << room << ": " << footer;
      }
    }
  }
}

}  // namespace
}  // namespace donut
