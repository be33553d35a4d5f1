// SPDX-License-Identifier: MIT
#include "donut/input/actions.hpp"

#include <array>

#include "donut/input/keys.hpp"

namespace donut {

namespace {

// What an action acts on: the model, the view state, and what the loop knows besides.
struct Target {
  Model& model;
  ViewState& view;
  const ActionContext& context;
};
using Effect = Reaction (*)(const Target&);

Reaction quitting() {
  Reaction reaction;
  reaction.quit = true;
  return reaction;
}

Reaction rate(const Target& t, Axis axis, double delta) {
  t.model.change_rate(axis, delta);
  return {};
}

Reaction toggle_help(const Target& t) {
  const CellGrid screen = t.model.screen();  // the help is laid out in cells, whatever the mode
  ViewState& view = t.view;
  if (!view.help) {
    view.help = help_readable(screen.columns, screen.rows);
    view.help_page = 0;
    if (!view.help) {
      return Reaction::saying({"too small for the help", "too small"});
    }
  } else if (view.help_page + 1 < help_page_count(screen.columns, screen.rows)) {
    ++view.help_page;
  } else {
    view.help = false;
  }
  return {};
}

Reaction close_help_or_quit(const Target& t) {
  if (!t.view.help) {
    return quitting();
  }
  t.view.help = false;
  t.view.help_page = 0;
  return {};
}

// A digit: its speed.
template <int Speed>
Reaction to_speed(const Target& t) {
  t.model.set_speed(Speed);
  return Reaction::featuring(StatusField::Speed);
}

// The mode key: the next mode this terminal shows, or why there is no other.
Reaction cycle_mode(const Target& t, int step) {
  const RenderMode before = t.model.state().mode;
  t.model.cycle_mode(step, t.context.unicode);
  Reaction reaction = Reaction::featuring(StatusField::Mode);
  if (t.model.state().mode == before && !t.context.unicode) {
    reaction.notice = {"the other modes need a UTF-8 locale", "modes need UTF-8"};
  }
  return reaction;
}

// Tab: the next ramp of the cycle, or why there is no other.
Reaction cycle_ramp(const Target& t, int step) {
  const std::size_t before = t.model.state().ramp;
  t.model.cycle_ramp(step, t.context.ramp_count);
  Reaction reaction = Reaction::featuring(StatusField::Ramp);
  if (t.model.state().ramp == before && t.context.ramps_left_out) {
    reaction.notice = {"the other ramps need a UTF-8 locale", "ramps need UTF-8"};
  }
  return reaction;
}

// v and V: the loop wears the look `steps` on (the looks are the ui layer's).
Reaction stepping_looks(int steps) {
  Reaction reaction;
  reaction.look_steps = steps;
  return reaction;
}

// n and N: the next shape of the cycle (a --model mesh is one of them).
Reaction step_shape(const Target& t, int step) {
  t.model.cycle_shape(step);
  return Reaction::featuring(StatusField::Shape);
}

// One row per action, in the enum's order: what it does and what should happen next. The key
// table binds keys and gestures to these.
struct ActionRow {
  Action action;
  Effect effect;
};

using enum Action;
using F = StatusField;
constexpr std::array<ActionRow, kActionCount> kActions = {{
    {Quit, [](const Target&) { return quitting(); }},
    {CloseHelpOrQuit, close_help_or_quit},
    {TogglePause,
     [](const Target& t) {
       t.model.toggle_pause();
       return Reaction{};
     }},
    {Step,
     [](const Target& t) {
       t.model.step();
       return Reaction{};
     }},
    {AlphaRateDown, [](const Target& t) { return rate(t, Axis::Alpha, -kRateStep); }},
    {AlphaRateUp, [](const Target& t) { return rate(t, Axis::Alpha, kRateStep); }},
    {BetaRateDown, [](const Target& t) { return rate(t, Axis::Beta, -kRateStep); }},
    {BetaRateUp, [](const Target& t) { return rate(t, Axis::Beta, kRateStep); }},
    {GammaRateDown, [](const Target& t) { return rate(t, Axis::Gamma, -kRateStep); }},
    {GammaRateUp, [](const Target& t) { return rate(t, Axis::Gamma, kRateStep); }},
    {StopRotation,
     [](const Target& t) {
       t.model.stop_rotation();
       return Reaction{};
     }},
    {Speed1, to_speed<1>},
    {Speed2, to_speed<2>},
    {Speed3, to_speed<3>},
    {Speed4, to_speed<4>},
    {Speed5, to_speed<5>},
    {Speed6, to_speed<6>},
    {Speed7, to_speed<7>},
    {Speed8, to_speed<8>},
    {Speed9, to_speed<9>},
    {RadiusSmaller,
     [](const Target& t) {
       t.model.change_main_parameter(-1);  // R for the torus, by kRadiusStep
       return Reaction::featuring(F::Radius);
     }},
    {RadiusBigger,
     [](const Target& t) {
       t.model.change_main_parameter(1);
       return Reaction::featuring(F::Radius);
     }},
    {DensityDown,
     [](const Target& t) {
       t.model.scale_density(1.0 / kDensityStep);
       return Reaction::featuring(F::Density);
     }},
    {DensityUp,
     [](const Target& t) {
       t.model.scale_density(kDensityStep);
       return Reaction::featuring(F::Density);
     }},
    {NextRamp, [](const Target& t) { return cycle_ramp(t, 1); }},
    {PreviousRamp, [](const Target& t) { return cycle_ramp(t, -1); }},
    {ToggleProjection,
     [](const Target& t) {
       t.model.toggle_projection();
       return Reaction::featuring(F::Projection);
     }},
    {ToggleShadows,
     [](const Target& t) {
       t.model.toggle_shadows();
       return Reaction::featuring(F::Shadows);
     }},
    {NextLight,
     [](const Target& t) {
       t.model.cycle_light(1);
       return Reaction::featuring(F::Light);
     }},
    {PreviousLight,
     [](const Target& t) {
       t.model.cycle_light(-1);
       return Reaction::featuring(F::Light);
     }},
    // Seen from the viewer, '<' turns the light counterclockwise.
    {OrbitLightLeft,
     [](const Target& t) {
       t.model.orbit_light(kLightOrbitStep);
       return Reaction::featuring(F::Light);
     }},
    {OrbitLightRight,
     [](const Target& t) {
       t.model.orbit_light(-kLightOrbitStep);
       return Reaction::featuring(F::Light);
     }},
    {NextPalette,
     [](const Target& t) {
       t.model.cycle_palette(1);
       return Reaction::featuring(F::Colour);
     }},
    {PreviousPalette,
     [](const Target& t) {
       t.model.cycle_palette(-1);
       return Reaction::featuring(F::Colour);
     }},
    {NextMode, [](const Target& t) { return cycle_mode(t, 1); }},
    {PreviousMode, [](const Target& t) { return cycle_mode(t, -1); }},
    {NextShape, [](const Target& t) { return step_shape(t, 1); }},
    {PreviousShape, [](const Target& t) { return step_shape(t, -1); }},
    {NextLook, [](const Target&) { return stepping_looks(1); }},
    {PreviousLook, [](const Target&) { return stepping_looks(-1); }},
    // Seen face-on, the near side of the donut moves the way the arrow points.
    {NudgeUp,
     [](const Target& t) {
       t.model.nudge({kNudgeStep, 0.0, 0.0});
       return Reaction{};
     }},
    {NudgeDown,
     [](const Target& t) {
       t.model.nudge({-kNudgeStep, 0.0, 0.0});
       return Reaction{};
     }},
    {NudgeLeft,
     [](const Target& t) {
       t.model.nudge({0.0, kNudgeStep, 0.0});
       return Reaction{};
     }},
    {NudgeRight,
     [](const Target& t) {
       t.model.nudge({0.0, -kNudgeStep, 0.0});
       return Reaction{};
     }},
    {TurnByDrag,
     [](const Target& t) {
       t.model.turn_by_drag(t.context.drag.columns, t.context.drag.rows);
       return Reaction{};
     }},
    {Reset,
     [](const Target& t) {
       t.model.reset();
       return Reaction{};
     }},
    {ToggleStatusLine,
     [](const Target& t) {
       t.view.status_line = !t.view.status_line;
       return Reaction{};
     }},
    {ToggleHelp, toggle_help},
    {Redraw,
     [](const Target&) {
       Reaction reaction;
       reaction.repaint = true;
       return reaction;
     }},
    {SaveSnapshot,
     [](const Target&) {
       Reaction reaction;
       reaction.snapshot = true;
       return reaction;
     }},
}};

// A row for every action, in the enum's order: apply() finds an action's row by its number.
constexpr bool in_the_enums_order(const std::array<ActionRow, kActionCount>& rows) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (static_cast<std::size_t>(rows[i].action) != i) {
      return false;
    }
  }
  return true;
}
static_assert(in_the_enums_order(kActions), "kActions: one row per Action, in the enum's order");

}  // namespace

Reaction Reaction::featuring(StatusField field) {
  Reaction reaction;
  reaction.featured = field;
  return reaction;
}

Reaction Reaction::saying(Notice notice) {
  Reaction reaction;
  reaction.notice = notice;
  return reaction;
}

Reaction apply(Action action, Model& model, ViewState& view, const ActionContext& context) {
  return kActions[static_cast<std::size_t>(action)].effect({model, view, context});
}

}  // namespace donut
