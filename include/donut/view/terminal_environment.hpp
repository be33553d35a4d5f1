// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace donut::view {

// The terminal as the session finds it, before curses starts: whether it can be used at all,
// the terminfo entry curses is to start with, the escape delay, the size LINES and COLUMNS ask
// for, and the descriptor flags another program may have left on it.

// Refuses, with an InputError saying what to do, when stdin/stdout are not terminals, TERM
// cannot drive a full-screen program or ESCDELAY is not a number of milliseconds. Runs before
// anything touches the terminal or creates a file.
void check_terminal_usable();

// Terminals announce 24-bit colour in COLORTERM while TERM stays xterm-256color or
// tmux-256color, whose entries say 256: then curses is started with the direct-colour entry of
// the same terminal (tmux-direct, xterm-direct, kitty-direct for xterm-kitty, ... from Debian's
// ncurses-term) where there is one. Otherwise (an empty name) TERM as it is, and `direct_missing`
// when COLORTERM asked for 24-bit colour that no entry here gives; a terminal whose entry has no
// colours at all is never given some.
struct TerminalType {
  std::string name;
  bool direct_missing = false;
};
TerminalType terminal_type();

// How long a lone Esc waits for the rest of a sequence, in ms: ESCDELAY, checked (ncurses quietly
// takes a whole second for a value it cannot read, and reads 010 as octal), or 25 when it is
// unset or empty.
int escape_delay_ms();

// The whole number in the environment variable `name`, 0 when it holds none above 0.
int positive_environment_number(const char* name);

// Standard input and the terminal's output in blocking mode: another program may have left the
// terminal O_NONBLOCK (its open file, flags and all, is shared), and curses' writes would then
// fail. take() notes the flags as they are (unless it holds them already: a stop from outside
// never gave them back) and clears O_NONBLOCK; put_back() restores them, once. Constructed, it
// takes standard output's; destroyed, it puts them back.
class BlockingTerminal {
 public:
  BlockingTerminal();
  BlockingTerminal(const BlockingTerminal&) = delete;
  BlockingTerminal& operator=(const BlockingTerminal&) = delete;
  ~BlockingTerminal();

  void take(int output_fd);
  void put_back(int output_fd);
  int input_flags() const { return input_flags_; }
  int output_flags() const { return output_flags_; }

 private:
  int input_flags_ = -1;  // -1: not known, left alone
  int output_flags_ = -1;
  bool taken_ = false;  // between take() and put_back()
};

}  // namespace donut::view
