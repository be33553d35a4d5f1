// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <string_view>

#include "donut/scene/model.hpp"

namespace donut {

// What a key or a gesture can do; the key table (keys.hpp) binds them, the action table
// (actions.cpp) says what each does.
enum class Action {
  Quit,
  CloseHelpOrQuit,
  TogglePause,
  Step,
  AlphaRateDown,
  AlphaRateUp,
  BetaRateDown,
  BetaRateUp,
  GammaRateDown,
  GammaRateUp,
  StopRotation,
  Speed1,  // the digits: the speed (see speed_factor), Speed1 to Speed9 in a row
  Speed2,
  Speed3,
  Speed4,
  Speed5,
  Speed6,
  Speed7,
  Speed8,
  Speed9,
  RadiusSmaller,
  RadiusBigger,
  DensityDown,
  DensityUp,
  NextRamp,
  PreviousRamp,
  ToggleProjection,
  ToggleShadows,
  NextLight,
  PreviousLight,
  OrbitLightLeft,
  OrbitLightRight,
  NextPalette,
  PreviousPalette,
  NextMode,
  PreviousMode,
  NextShape,
  PreviousShape,
  NextLook,
  PreviousLook,
  NudgeUp,
  NudgeDown,
  NudgeLeft,
  NudgeRight,
  TurnByDrag,
  Reset,
  ToggleStatusLine,
  ToggleHelp,
  Redraw,
  SaveSnapshot,
};
inline constexpr std::size_t kActionCount = static_cast<std::size_t>(Action::SaveSnapshot) + 1;

// A setting an action changes: the status line keeps its field first for a while, so that the
// key gets a visible answer even when the line is short.
enum class StatusField {
  None,
  Radius,
  Shape,
  Mode,
  Density,
  Projection,
  Light,
  Ramp,
  Colour,
  Shadows,
  Speed
};

inline constexpr double kRateStep = 0.2;                // rad/s per press
inline constexpr double kRadiusStep = 0.25;             // per press
inline constexpr double kDensityStep = 1.25;            // factor per press
inline constexpr double kNudgeStep = 0.1;               // rad per press
inline constexpr double kLightOrbitStep = kTwoPi / 24;  // 15 degrees per press

// How far the mouse moved with the left button held: cells right and down.
struct DragStep {
  int columns = 0;
  int rows = 0;
};

// What the view shows besides the donut.
struct ViewState {
  bool status_line = true;
  bool help = false;
  int help_page = 0;  // of help_page_count() for the model's screen (the terminal's cells)
};

// What an action needs to know besides the model and the view.
struct ActionContext {
  std::size_t ramp_count = 1;
  bool unicode = true;  // the terminal shows Unicode (a UTF-8 locale): the sub-cell modes work
  bool ramps_left_out = false;  // ramps with non-ASCII glyphs are not in the Tab cycle
  DragStep drag;                // for TurnByDrag
};

// A key's answer in words, shown in the status line for a while. Static text.
struct Notice {
  std::string_view text;
  std::string_view short_text;  // for a line with no room for the text; empty: none
};

// What should happen after an action (htop's reaction), for the interactive loop to do: the
// action itself only changes the model and the view state. Every action's answer is drawn at
// once; besides that, by default, nothing.
struct Reaction {
  bool quit = false;
  bool repaint = false;   // repaint the whole screen, not only what changed (Ctrl-L)
  bool snapshot = false;  // save the picture on the screen to a file
  int look_steps = 0;     // wear the look this many steps on (back when negative; ui/looks.hpp)
  StatusField featured = StatusField::None;  // the setting changed, shown first for a while
  Notice notice;                             // empty: none

  static Reaction featuring(StatusField field);  // features `field`, nothing else
  static Reaction saying(Notice notice);         // shows `notice`, nothing else
};

// Does what `action` does (one row of the action table in keys.cpp each) and says what should
// happen next. ToggleHelp opens the help (where the terminal's cells have room for it, see
// help_box; else it says so), then shows its next page, and closes it after the last page; the
// pages are those of the terminal's cells. TurnByDrag turns the donut by the context's drag (see
// Model::turn_by_drag). A mode or ramp key that finds nothing else to show says why, when the
// locale is the reason.
Reaction apply(Action action, Model& model, ViewState& view, const ActionContext& context);

}  // namespace donut
