// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "donut/input/actions.hpp"
#include "donut/input/input.hpp"
#include "donut/scene/model.hpp"

namespace donut {

// What the mouse does that a binding can answer.
enum class Gesture { LeftDrag, WheelUp, WheelDown };

// What sets a binding off: a key, or a gesture of the mouse.
using Trigger = std::variant<KeyCode, Gesture>;

struct KeyBinding {
  Trigger trigger;
  Action action;
};

// One row of the key table: what the help overlay and the README show, and the keys (or mouse
// gestures) behind it.
struct KeyCommand {
  std::string_view keys;
  std::string description;  // a key that steps through a table's choices names them from it
  std::vector<KeyBinding> bindings;
};

// The one key table: dispatch, the help overlay and the README's key list all come from it.
const std::vector<KeyCommand>& key_table();
std::optional<Action> action_for(const Trigger& trigger);

// An action and, for TurnByDrag, the drag behind it.
struct Command {
  Action action = Action::Redraw;
  DragStep drag;
};

// Input events into commands, through the key table. With the mouse off, mouse reports do
// nothing; as a screensaver, any key or click (the wheel included) quits and nothing else acts.
// Keeps where a left-button drag has got to.
class InputBindings {
 public:
  InputBindings(bool mouse, bool screensaver) : mouse_(mouse), screensaver_(screensaver) {}
  // Empty for an event that does nothing (a resize is the view's to handle).
  std::optional<Command> command_for(const InputEvent& event);

 private:
  std::optional<Command> mouse_command(const MouseReport& report);

  bool mouse_;
  bool screensaver_;
  bool dragging_ = false;
  int drag_column_ = 0;  // where the drag was last seen
  int drag_row_ = 0;
};

// The key table as aligned lines, as --help lists it.
std::vector<std::string> help_lines();

// The help overlay on a screen of `columns` x `rows`: a box over the picture, off the bottom row
// (the status line's), as large as the key table needs and the screen allows. When the table
// does not fit, its entries are wrapped at spaces and spread over pages; no entry is cut. Where
// that would break words or take more than 12 pages (below 30x8, 80x5 and the like), there is
// no box (height 0): the screen is too small for the help, which does not open.
struct HelpBox {
  int left = 0;
  int top = 0;
  int width = 0;       // borders included
  int height = 0;      // borders included; 0 when the screen has no room for a box
  int text_width = 0;  // inside the borders, less a column of margin each side
  int text_rows = 0;
};
HelpBox help_box(int columns, int rows);
std::string_view help_title();  // for the box's top border
int help_page_count(int columns, int rows);
bool help_readable(int columns, int rows);  // whether there is a box (see help_box)

// One line of a help page: the keys (only on an entry's first line) at column 0 of the text,
// the description's part at `text_column`. Views into the key table.
struct HelpLine {
  std::string_view keys;
  int text_column = 0;
  std::string_view text;
};
// The lines of page `page` (0 is the first); fills `lines`, reusing its storage.
void help_page(int columns, int rows, int page, std::vector<HelpLine>& lines);

// What the box's bottom border says: the page and what the help key does there, as much as
// `room` columns hold (perhaps nothing).
struct HelpFooter {
  std::array<char, 64> text{};
  int length = 0;
};
HelpFooter help_footer(int page, int pages, int room);

}  // namespace donut
