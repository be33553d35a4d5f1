// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace donut::view {

// Kept apart because <term.h> defines macros (columns, lines, ...) that clash with ordinary names.
enum class TerminfoProbe {
  Usable,
  NoDatabase,
  NameTooLong,
  UnknownType,
  Hardcopy,
  CannotMoveCursor
};

// The longest terminal type name ncurses looks up; a longer TERM fails as if there were no
// database at all.
inline constexpr std::size_t kLongestTerminalName = 512;

// Looks `term` up without printing anything or touching the terminal.
TerminfoProbe probe_terminfo(const char* term);

// How many colours the terminal type `term` has (its terminfo `colors`), -1 when unknown. Looks
// it up as probe_terminfo does, leaving the current terminal as it was.
int terminfo_colours(const char* term);

// A string capability of the current terminal, empty when it has none.
std::string terminfo_string(const char* name);

// `capability` without its padding ($<5>, $<2*/>): delays for terminals that no longer exist,
// which tputs would turn into waits or pad bytes. Written as they are, they show as text.
std::string without_padding(std::string_view capability);

// What sets the current terminal's scroll region to the whole screen of `rows` rows (csr), or
// of however many it has when `rows` is 0 (DECSTBM's "\033[r", where csr is DECSTBM); empty when
// it has no scroll region or that cannot be said.
std::string whole_screen_scroll_region(int rows);

// A number capability of the current terminal, -1 when it has none.
int terminfo_number(const char* name);

}  // namespace donut::view
