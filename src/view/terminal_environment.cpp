// SPDX-License-Identifier: MIT
#include "donut/view/terminal_environment.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "donut/colour/palette.hpp"
#include "donut/files/write_all.hpp"
#include "donut/text/input_error.hpp"
#include "donut/text/printable.hpp"
#include "donut/view/terminfo.hpp"

namespace donut::view {
namespace {

constexpr int kEscapeDelayMs = 25;
constexpr int kLongestEscapeDelayMs = 10'000;

}  // namespace

TerminalType terminal_type() {
  const char* term = std::getenv("TERM");
  if (term == nullptr || !announces_direct_colour(std::getenv("COLORTERM"))) {
    return {};
  }
  const int colours = terminfo_colours(term);
  if (colours < 8 || colours > 256) {
    return {};
  }
  std::string base = term;
  for (const std::string_view suffix : {"-256color", "-88color", "-color"}) {
    if (base.size() > suffix.size() && base.ends_with(suffix)) {
      base.resize(base.size() - suffix.size());
      break;
    }
  }
  std::vector<std::string> candidates = {base + "-direct"};
  if (base.starts_with("xterm-")) {
    candidates.push_back(base.substr(6) + "-direct");  // xterm-kitty: kitty-direct
  }
  for (const std::string& candidate : candidates) {
    if (terminfo_colours(candidate.c_str()) > 256) {
      return {candidate, false};
    }
  }
  return {{}, true};
}

int escape_delay_ms() {
  const char* value = std::getenv("ESCDELAY");
  if (value == nullptr || *value == '\0') {
    return kEscapeDelayMs;
  }
  const std::string_view text(value);
  int delay = -1;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), delay);
  if (error != std::errc() || end != text.data() + text.size() || delay < 0 ||
      delay > kLongestEscapeDelayMs) {
    throw InputError("ESCDELAY=" + in_quotes(text) +
                     " is not a whole number of milliseconds from 0 to " +
                     std::to_string(kLongestEscapeDelayMs) + "; unset it for the default, " +
                     std::to_string(kEscapeDelayMs) + " ms");
  }
  return delay;
}

int positive_environment_number(const char* name) {
  const char* value = std::getenv(name);
  int number = 0;
  if (value != nullptr) {
    const std::string_view text(value);
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), number);
    if (error != std::errc() || end != text.data() + text.size()) {
      number = 0;
    }
  }
  return std::max(number, 0);
}

BlockingTerminal::BlockingTerminal() {
  take(STDOUT_FILENO);
}

BlockingTerminal::~BlockingTerminal() {
  put_back(STDOUT_FILENO);
}

void BlockingTerminal::take(int output_fd) {
  // Both read before either is changed: they are often one open file, which shares its flags.
  const int input = ::fcntl(STDIN_FILENO, F_GETFL);
  const int output = ::fcntl(output_fd, F_GETFL);
  clear_nonblocking(STDIN_FILENO);
  clear_nonblocking(output_fd);
  if (!taken_) {  // taken still (a stop from outside, not ours): the flags noted first stay
    input_flags_ = input;
    output_flags_ = output;
    taken_ = true;
  }
}

void BlockingTerminal::put_back(int output_fd) {
  if (!taken_) {
    return;
  }
  taken_ = false;
  if (output_flags_ >= 0) {
    ::fcntl(output_fd, F_SETFL, output_flags_);
  }
  if (input_flags_ >= 0) {
    ::fcntl(STDIN_FILENO, F_SETFL, input_flags_);
  }
}

void check_terminal_usable() {
  escape_delay_ms();  // a bad ESCDELAY is said before any file is created
  if (::isatty(STDIN_FILENO) == 0) {
    throw InputError(
        "standard input is not a terminal; run donut-tui in a terminal, or use "
        "--dump to print a frame as text");
  }
  if (::isatty(STDOUT_FILENO) == 0) {
    throw InputError(
        "standard output is not a terminal; use --dump to write frames to a file "
        "or pipe");
  }
  // A terminal opened one way only (0> /dev/tty, 1< /dev/tty): keys that cannot be read, or a
  // screen that stays blank.
  if ((::fcntl(STDIN_FILENO, F_GETFL) & O_ACCMODE) == O_WRONLY) {
    throw InputError(
        "standard input is a terminal open only for writing (as 0> opens it); "
        "donut-tui reads its keys there: open it for reading");
  }
  if ((::fcntl(STDOUT_FILENO, F_GETFL) & O_ACCMODE) == O_RDONLY) {
    throw InputError(
        "standard output is a terminal open only for reading (as 1< opens it); "
        "donut-tui draws there: open it for writing");
  }
  const char* term = std::getenv("TERM");
  if (term == nullptr || *term == '\0') {
    throw InputError(
        "TERM is not set; set it to your terminal's type (for example "
        "TERM=xterm-256color), or use --dump");
  }
  const std::string name = term;
  if (name == "dumb" || name == "unknown") {
    throw InputError("TERM=" + name +
                     " cannot draw a full-screen picture; use a terminal such "
                     "as xterm-256color, or --dump");
  }
  switch (probe_terminfo(term)) {
    case TerminfoProbe::NoDatabase:
      throw InputError("the terminfo database is missing; install ncurses-base, or use --dump");
    case TerminfoProbe::NameTooLong:
      throw InputError("TERM is " + std::to_string(name.size()) +
                       " characters long, more than any terminal type's name (at most " +
                       std::to_string(kLongestTerminalName) +
                       "); set it to your terminal's type (for example xterm-256color), or "
                       "use --dump");
    case TerminfoProbe::UnknownType:
      throw InputError("TERM=" + name +
                       " is not a terminal type this system knows; set TERM "
                       "to one it does (for example xterm-256color), or use --dump");
    case TerminfoProbe::Hardcopy:
      throw InputError("TERM=" + name +
                       " is a hardcopy (printing) terminal, which cannot show a full-screen "
                       "picture; use a video terminal, or --dump");
    case TerminfoProbe::CannotMoveCursor:
      throw InputError("TERM=" + name + " cannot move the cursor; use a full terminal, or --dump");
    case TerminfoProbe::Usable: break;
  }
}

}  // namespace donut::view
