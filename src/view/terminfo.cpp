// SPDX-License-Identifier: MIT
#include "donut/view/terminfo.hpp"

#include <curses.h>
#include <term.h>
#include <unistd.h>

#include <cctype>
#include <cstring>

namespace donut::view {
namespace {

// Just past the padding that starts at `at`, or npos when none does there. Padding is $<, a
// delay in milliseconds (digits, maybe with a decimal point), * and / in any order, then >.
std::size_t padding_end(std::string_view text, std::size_t at) {
  if (text.compare(at, 2, "$<") != 0) {
    return std::string_view::npos;
  }
  std::size_t end = at + 2;
  std::size_t digits = 0;
  const auto skip_digits = [&] {
    for (; end < text.size() && std::isdigit(static_cast<unsigned char>(text[end])) != 0; ++end) {
      ++digits;
    }
  };
  skip_digits();
  if (end < text.size() && text[end] == '.') {
    ++end;
    skip_digits();
  }
  while (end < text.size() && (text[end] == '*' || text[end] == '/')) {
    ++end;
  }
  return digits > 0 && end < text.size() && text[end] == '>' ? end + 1 : std::string_view::npos;
}

}  // namespace

TerminfoProbe probe_terminfo(const char* term) {
  if (std::strlen(term) > kLongestTerminalName) {
    return TerminfoProbe::NameTooLong;
  }
  int status = 0;
  if (setupterm(term, STDOUT_FILENO, &status) != OK) {
    // Status 1 with an error: the entry was found but refused, for a hardcopy (printing)
    // terminal, and left loaded.
    const bool hardcopy = status == 1 && cur_term != nullptr && tigetflag("hc") > 0;
    if (status == 1 && cur_term != nullptr) {
      del_curterm(cur_term);
    }
    if (hardcopy) {
      return TerminfoProbe::Hardcopy;
    }
    return status == -1 ? TerminfoProbe::NoDatabase : TerminfoProbe::UnknownType;
  }
  const bool can_move = !terminfo_string("cup").empty();
  del_curterm(cur_term);
  return can_move ? TerminfoProbe::Usable : TerminfoProbe::CannotMoveCursor;
}

int terminfo_colours(const char* term) {
  if (std::strlen(term) > kLongestTerminalName) {
    return -1;
  }
  TERMINAL* const current = cur_term;
  int status = 0;
  int colours = -1;
  const bool loaded = setupterm(term, STDOUT_FILENO, &status) == OK;
  if (loaded) {
    colours = tigetnum("colors");
  }
  // Loaded, or refused after loading (a hardcopy entry, status 1): either way, not kept.
  if (cur_term != current) {
    del_curterm(cur_term);
  }
  set_curterm(current);
  return colours;
}

std::string terminfo_string(const char* name) {
  const char* value = tigetstr(name);
  // tigetstr answers (char*)-1 for a name that is not a string capability.
  if (value == nullptr || value == reinterpret_cast<const char*>(-1)) {
    return {};
  }
  return value;
}

std::string without_padding(std::string_view capability) {
  std::string text;
  std::size_t at = 0;
  while (at < capability.size()) {
    const std::size_t end = padding_end(capability, at);
    if (end != std::string_view::npos) {
      at = end;
    } else {
      text += capability[at++];
    }
  }
  return text;
}

std::string whole_screen_scroll_region(int rows) {
  if (change_scroll_region == nullptr) {
    return {};
  }
  if (rows > 0) {
    const char* bytes = tiparm(change_scroll_region, 0, rows - 1);
    return bytes != nullptr ? without_padding(bytes) : std::string();
  }
  // The rows unknown: DECSTBM without its numbers is all of them, where csr is DECSTBM.
  const char* example = tiparm(change_scroll_region, 0, 23);
  return example != nullptr && std::string_view(example) == "\033[1;24r" ? "\033[r" : "";
}

int terminfo_number(const char* name) {
  const int value = tigetnum(name);
  return value < 0 ? -1 : value;  // -2: not a number capability
}

}  // namespace donut::view
