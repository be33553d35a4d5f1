// SPDX-License-Identifier: MIT
#include "donut/input/keys.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <tuple>

#include "donut/colour/palette.hpp"
#include "donut/scene/lighting.hpp"
#include "donut/scene/model.hpp"
#include "donut/scene/projection.hpp"
#include "donut/scene/render_mode.hpp"

namespace donut {

namespace {

// "what: first, second, ... / back", for a key that steps through `rows` forward (and its capital
// back): the choices named from their table, so that none is left out.
template <typename Rows>
std::string stepping_through(std::string_view what, const Rows& rows) {
  std::string text(what);
  const char* separator = ": ";
  for (const auto& row : rows) {
    text += separator;
    text += row.name;
    separator = ", ";
  }
  return text + " / back";
}

// "first or second", for a key that toggles between the two rows of `rows`.
template <typename Rows>
std::string either_of(const Rows& rows) {
  static_assert(std::tuple_size_v<Rows> == 2, "a toggle has two sides");
  return std::string(rows[0].name) + " or " + std::string(rows[1].name);
}

}  // namespace

const std::vector<KeyCommand>& key_table() {
  static const std::vector<KeyCommand> table = {
      {"q / Q / Esc",
       "quit (Esc closes the help first)",
       {{'q', Action::Quit}, {'Q', Action::Quit}, {key::kEscape, Action::CloseHelpOrQuit}}},
      {"space / p", "pause or resume", {{' ', Action::TogglePause}, {'p', Action::TogglePause}}},
      {".", "step one frame (also while paused)", {{'.', Action::Step}}},
      {"x y z / X Y Z",
       "rate about x, y or z (alpha, beta, gamma; rad/s) down / up",
       {{'x', Action::AlphaRateDown},
        {'y', Action::BetaRateDown},
        {'z', Action::GammaRateDown},
        {'X', Action::AlphaRateUp},
        {'Y', Action::BetaRateUp},
        {'Z', Action::GammaRateUp}}},
      {"0 / 1 to 9",
       "stop all rotation / speed: 1 slow, 5 as set, 9 fast",
       {{'0', Action::StopRotation},
        {'1', Action::Speed1},
        {'2', Action::Speed2},
        {'3', Action::Speed3},
        {'4', Action::Speed4},
        {'5', Action::Speed5},
        {'6', Action::Speed6},
        {'7', Action::Speed7},
        {'8', Action::Speed8},
        {'9', Action::Speed9}}},
      {"- / + or =, n / N",
       "main parameter (R) down / up, next / previous shape",
       {{'-', Action::RadiusSmaller},
        {'+', Action::RadiusBigger},
        {'=', Action::RadiusBigger},
        {'n', Action::NextShape},
        {'N', Action::PreviousShape}}},
      {"[ / ]",
       "sampling density down / up",
       {{'[', Action::DensityDown}, {']', Action::DensityUp}}},
      {"Tab / Shift-Tab",
       "next / previous ramp",
       {{key::kTab, Action::NextRamp}, {key::kBackTab, Action::PreviousRamp}}},
      {"g, o",
       "g: shadows on or off; o: " + either_of(kProjectionNames),
       {{'o', Action::ToggleProjection}, {'g', Action::ToggleShadows}}},
      {"l / L",
       stepping_through("light", light_presets()),
       {{'l', Action::NextLight}, {'L', Action::PreviousLight}}},
      {"< / >",
       "turn the light about the view axis, 15 degrees",
       {{'<', Action::OrbitLightLeft}, {'>', Action::OrbitLightRight}}},
      {"c / C",
       stepping_through("colour", colour_palettes()),
       {{'c', Action::NextPalette}, {'C', Action::PreviousPalette}}},
      {"m / M",
       stepping_through("mode", render_modes()),
       {{'m', Action::NextMode}, {'M', Action::PreviousMode}}},
      {"arrows",
       "nudge alpha (up, down) or beta (left, right)",
       {{key::kUp, Action::NudgeUp},
        {key::kDown, Action::NudgeDown},
        {key::kLeft, Action::NudgeLeft},
        {key::kRight, Action::NudgeRight}}},
      {"left drag / wheel",
       "turn the donut like a trackball / R bigger, smaller",
       {{Gesture::LeftDrag, Action::TurnByDrag},
        {Gesture::WheelUp, Action::RadiusBigger},
        {Gesture::WheelDown, Action::RadiusSmaller}}},
      {"r, v / V",
       "reset to the start (pausing aside); look: next / back",
       {{'r', Action::Reset}, {'v', Action::NextLook}, {'V', Action::PreviousLook}}},
      {"i", "show / hide the status line", {{'i', Action::ToggleStatusLine}}},
      {"? / h / F1",
       "show this help, its next page, or hide it",
       {{'?', Action::ToggleHelp}, {'h', Action::ToggleHelp}, {key::kF1, Action::ToggleHelp}}},
      {"Ctrl-L", "redraw the screen", {{key::kCtrlL, Action::Redraw}}},
      // Capital: a stray key should not write files.
      {"S", "snapshot: the picture to donut-*.txt, .ans and .png", {{'S', Action::SaveSnapshot}}},
  };
  return table;
}

std::optional<Action> action_for(const Trigger& trigger) {
  for (const KeyCommand& command : key_table()) {
    for (const KeyBinding& binding : command.bindings) {
      if (binding.trigger == trigger) {
        return binding.action;
      }
    }
  }
  return std::nullopt;
}

std::optional<Command> InputBindings::command_for(const InputEvent& event) {
  if (const auto* key = std::get_if<KeyPress>(&event)) {
    if (screensaver_) {
      return Command{Action::Quit, {}};
    }
    if (const auto action = action_for(key->code)) {
      return Command{*action, {}};
    }
  } else if (const auto* report = std::get_if<MouseReport>(&event); report != nullptr && mouse_) {
    return mouse_command(*report);
  }
  return std::nullopt;
}

std::optional<Command> InputBindings::mouse_command(const MouseReport& report) {
  if (screensaver_) {
    return report.motion == MouseMotion::Press ? std::optional(Command{Action::Quit, {}})
                                               : std::nullopt;
  }
  std::optional<Gesture> gesture;
  DragStep drag;
  if (report.motion == MouseMotion::Release) {
    dragging_ = false;
  } else if (report.button == MouseButton::Left) {
    // A press starts a drag, and so does a move with the button held whose press we missed.
    if (report.motion == MouseMotion::Move && dragging_) {
      drag = {report.column - drag_column_, report.row - drag_row_};
      gesture = Gesture::LeftDrag;
    }
    dragging_ = true;
    drag_column_ = report.column;
    drag_row_ = report.row;
  } else if (report.motion == MouseMotion::Press && report.button == MouseButton::WheelUp) {
    gesture = Gesture::WheelUp;
  } else if (report.motion == MouseMotion::Press && report.button == MouseButton::WheelDown) {
    gesture = Gesture::WheelDown;
  }
  if (!gesture || (*gesture == Gesture::LeftDrag && drag.columns == 0 && drag.rows == 0)) {
    return std::nullopt;
  }
  if (const auto action = action_for(*gesture)) {
    return Command{*action, drag};
  }
  return std::nullopt;
}

namespace {

constexpr std::string_view kHelpTitle = " donut-tui keys ";
// Below this many columns for the descriptions, an entry's description goes under its keys.
constexpr int kNarrowestDescription = 16;
constexpr int kHangingIndent = 2;
// More pages than this (85 at 12x5) is no help to read: the help does not open (30x8 opens).
constexpr int kMostHelpPages = 15;

// The longest word of the key table: a box narrower than it would break words.
int longest_word() {
  std::size_t longest = 0;
  for (const KeyCommand& command : key_table()) {
    for (const std::string_view text :
         std::array<std::string_view, 2>{command.keys, command.description}) {
      for (std::size_t start = 0; start < text.size();) {
        const std::size_t end = std::min(text.find(' ', start), text.size());
        longest = std::max(longest, end - start);
        start = end + 1;
      }
    }
  }
  return static_cast<int>(longest);
}

int widest_keys() {
  std::size_t width = 0;
  for (const KeyCommand& command : key_table()) {
    width = std::max(width, command.keys.size());
  }
  return static_cast<int>(width);
}

// The longest start of `rest` that ends at a space and fits `width` (at least one character,
// split mid-word when a word is wider); takes it and the space after it off `rest`.
std::string_view take_piece(std::string_view& rest, int width) {
  const auto room = static_cast<std::size_t>(std::max(width, 1));
  std::size_t end = rest.size();
  if (end > room) {
    end = rest.rfind(' ', room);
    if (end == std::string_view::npos || end == 0) {
      end = room;
    }
  }
  const std::string_view piece = rest.substr(0, end);
  rest.remove_prefix(end);
  if (!rest.empty() && rest.front() == ' ') {
    rest.remove_prefix(1);
  }
  return piece;
}

// Calls emit(HelpLine) for each line of one key table entry at `text_width` columns: keys and
// description side by side when there is room, else the description under its keys.
template <typename Emit>
void entry_lines(const KeyCommand& command, int text_width, Emit&& emit) {
  const int keys_column = widest_keys() + 2;
  std::string_view description = command.description;
  if (text_width - keys_column >= kNarrowestDescription) {
    std::string_view keys = command.keys;
    do {
      emit(HelpLine{keys, keys_column, take_piece(description, text_width - keys_column)});
      keys = {};
    } while (!description.empty());
    return;
  }
  std::string_view keys = command.keys;
  std::string_view last_keys;
  while (!keys.empty()) {
    last_keys = take_piece(keys, text_width);
    if (!keys.empty()) {
      emit(HelpLine{last_keys, 0, {}});
    }
  }
  // The description starts beside the last line of keys when its first word fits there.
  const int beside = static_cast<int>(last_keys.size()) + 2;
  const std::size_t first_word = std::min(description.find(' '), description.size());
  if (text_width - beside >= static_cast<int>(first_word)) {
    emit(HelpLine{last_keys, beside, take_piece(description, text_width - beside)});
  } else {
    emit(HelpLine{last_keys, 0, {}});
  }
  while (!description.empty()) {
    emit(HelpLine{{}, kHangingIndent, take_piece(description, text_width - kHangingIndent)});
  }
}

int entry_line_count(const KeyCommand& command, int text_width) {
  int count = 0;
  entry_lines(command, text_width, [&count](const HelpLine&) { ++count; });
  return count;
}

// Calls emit(page, HelpLine) for every line of the help, `rows` lines a page. An entry that
// would straddle two pages starts the next one, unless it is longer than a page.
template <typename Emit>
int paged_lines(int text_width, int rows, Emit&& emit) {
  int page = 0;
  int used = 0;
  for (const KeyCommand& command : key_table()) {
    if (used > 0 && used + entry_line_count(command, text_width) > rows) {
      ++page;
      used = 0;
    }
    entry_lines(command, text_width, [&](const HelpLine& line) {
      if (used == rows) {
        ++page;
        used = 0;
      }
      emit(page, line);
      ++used;
    });
  }
  return page + 1;
}

}  // namespace

HelpBox help_box(int columns, int rows) {
  // As wide as the widest entry with keys and description side by side, or the title.
  const int keys_column = widest_keys() + 2;
  int natural = static_cast<int>(kHelpTitle.size());
  for (const KeyCommand& command : key_table()) {
    natural = std::max(natural, keys_column + static_cast<int>(command.description.size()));
  }
  HelpBox box;
  box.width = std::min(natural + 4, columns);
  const int most_rows = rows - 1;  // the bottom row is the status line's
  if (box.width < 8 || most_rows < 3) {
    return HelpBox{};
  }
  box.text_width = box.width - 4;
  int lines = 0;
  for (const KeyCommand& command : key_table()) {
    lines += entry_line_count(command, box.text_width);
  }
  box.height = std::min(lines + 2, most_rows);
  box.text_rows = box.height - 2;
  if (box.text_width < longest_word() ||
      paged_lines(box.text_width, box.text_rows, [](int, const HelpLine&) {}) > kMostHelpPages) {
    return HelpBox{};  // too small for the help to read
  }
  box.left = (columns - box.width) / 2;
  box.top = (rows - box.height) / 2;
  return box;
}

bool help_readable(int columns, int rows) {
  return help_box(columns, rows).height > 0;
}

int help_page_count(int columns, int rows) {
  const HelpBox box = help_box(columns, rows);
  if (box.height == 0) {
    return 1;
  }
  return paged_lines(box.text_width, box.text_rows, [](int, const HelpLine&) {});
}

void help_page(int columns, int rows, int page, std::vector<HelpLine>& lines) {
  lines.clear();
  const HelpBox box = help_box(columns, rows);
  if (box.height == 0) {
    return;
  }
  paged_lines(box.text_width, box.text_rows, [&](int on, const HelpLine& line) {
    if (on == page) {
      lines.push_back(line);
    }
  });
}

HelpFooter help_footer(int page, int pages, int room) {
  std::string_view keys = "?";
  for (const KeyCommand& command : key_table()) {
    if (command.bindings.front().action == Action::ToggleHelp) {
      keys = command.keys;
    }
  }
  const std::string_view key = keys.substr(0, keys.find(' '));
  // The page as "page 1/3:" or "1/3", then what the keys do there; the longest that fits.
  std::array<char, 24> long_page{};
  std::array<char, 16> short_page{};
  std::snprintf(long_page.data(), long_page.size(), "page %d/%d:", page + 1, pages);
  std::snprintf(short_page.data(), short_page.size(), "%d/%d", page + 1, pages);
  struct Candidate {
    const char* page;
    std::string_view keys;
    const char* action;
  };
  const bool last = page + 1 >= pages;
  const std::array<Candidate, 4> single = {{{"", keys, " or Esc closes"},
                                            {"", key, " or Esc closes"},
                                            {"", "", "Esc closes"},
                                            {"", "", ""}}};
  const std::array<Candidate, 4> paged = {
      {{long_page.data(), key, last ? " or Esc closes" : " next, Esc closes"},
       {short_page.data(), key, last ? " or Esc closes" : " next, Esc closes"},
       {short_page.data(), key, last ? " closes" : " next"},
       {short_page.data(), "", ""}}};
  HelpFooter footer;
  for (const Candidate& candidate : pages <= 1 ? single : paged) {
    const bool apart = *candidate.page != '\0' && !candidate.keys.empty();
    const int written = std::snprintf(
        footer.text.data(), footer.text.size(), " %s%s%.*s%s ", candidate.page, apart ? " " : "",
        static_cast<int>(candidate.keys.size()), candidate.keys.data(), candidate.action);
    if (written > 2 && written <= room && written < static_cast<int>(footer.text.size())) {
      footer.length = written;
      return footer;
    }
  }
  footer.text[0] = '\0';
  return footer;
}

std::string_view help_title() {
  return kHelpTitle;
}

std::vector<std::string> help_lines() {
  const auto width = static_cast<std::size_t>(widest_keys());
  std::vector<std::string> lines;
  for (const KeyCommand& command : key_table()) {
    std::string line(command.keys);
    line.resize(width + 2, ' ');
    line += command.description;
    lines.push_back(std::move(line));
  }
  return lines;
}

}  // namespace donut
