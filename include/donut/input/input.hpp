// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace donut {

// A key press without curses: a character is its code point, other keys are numbered past Unicode.
using KeyCode = int;
namespace key {
inline constexpr KeyCode kTab = '\t';
inline constexpr KeyCode kEscape = 27;
inline constexpr KeyCode kCtrlL = 12;
inline constexpr KeyCode kOther = 0x110000;  // a key no binding names (F5, Alt+x, Ctrl-Up, ...)
inline constexpr KeyCode kUp = 0x110001;
inline constexpr KeyCode kDown = 0x110002;
inline constexpr KeyCode kLeft = 0x110003;
inline constexpr KeyCode kRight = 0x110004;
inline constexpr KeyCode kBackTab = 0x110005;
inline constexpr KeyCode kF1 = 0x110006;
}  // namespace key

struct KeyPress {
  KeyCode code = 0;

  friend constexpr bool operator==(const KeyPress&, const KeyPress&) = default;
};

enum class MouseButton { Left, Middle, Right, WheelUp, WheelDown, None, Other };
enum class MouseMotion { Press, Release, Move };  // Move: with a button held, or none

// A mouse report: what happened at which cell (0-based, from the top-left corner).
struct MouseReport {
  MouseMotion motion = MouseMotion::Press;
  MouseButton button = MouseButton::Left;
  int column = 0;
  int row = 0;

  friend constexpr bool operator==(const MouseReport&, const MouseReport&) = default;
};

struct Resize {
  friend constexpr bool operator==(const Resize&, const Resize&) = default;
};

// The terminal's reply to a DECRQM query (CSI ? mode $ p), DECRPM's CSI ? mode ; setting $ y:
// whether it has the DEC private mode `mode` (setting 1 set, 2 reset, 3 and 4 set and reset for
// good, 0 not known).
struct ModeReport {
  int mode = 0;
  int setting = 0;

  friend constexpr bool operator==(const ModeReport&, const ModeReport&) = default;
};

// What the terminal sends, as the program reads it.
using InputEvent = std::variant<KeyPress, MouseReport, Resize, ModeReport>;

// A key the terminal sends as a sequence of its own (terminfo's kcuu1, kf1, ...).
struct TerminalKey {
  std::string sequence;
  KeyCode code = 0;
};

// Terminal input, byte by byte, into events. Escape sequences are read whole, however long: the
// cursor keys, Shift-Tab and F1 in every form terminals send them (and as `terminal_keys` name
// them), mouse reports (X10 ESC [ M b x y and SGR ESC [ < b ; x ; y M/m), and everything else a
// terminal sends unasked or in reply (other CSI and SS3 sequences, OSC, DCS, APC, PM and SOS
// strings) is swallowed whole, so none of its bytes reads as a key; of the replies, a DEC private
// mode report (DECRPM) comes out as a ModeReport. A key no binding has (Alt+x,
// F5) comes out as key::kOther. A bracketed paste (ESC [ 200 ~ to ESC [ 201 ~) is ignored whole:
// pasted text is no keystrokes. A CSI, SS3 or X10 mouse sequence dropped because the input went
// quiet before its end is remembered (stalled): when the input resumes with bytes that continue
// it, they are read with it, never as keys. What continues it: for an SGR mouse report, digits,
// ';' and an M or m that makes a report of them; for an X10 report, its missing bytes; for another
// CSI or SS3, a parameter or intermediate byte (and then the rest, to the final byte). Any other
// byte (a letter at once, an Esc) ends the wait and is read as it is. A stall is forgotten when
// expire() is called on it (the caller's bound: the input quiet for longer), and ESC [ or ESC O
// alone never stalls: it was read as a key (Alt+[, Alt+O), so what follows is keys too. Nothing is
// allocated after construction.
class InputDecoder {
 public:
  // utf8: the terminal sends UTF-8 (the locale's character set); else one byte is one character.
  explicit InputDecoder(std::vector<TerminalKey> terminal_keys = {}, bool utf8 = true);

  using Clock = std::chrono::steady_clock;
  // The longest a paste whose end marker never comes swallows input, however steadily it comes
  // (keys typed every second would never let it go quiet): from its start marker on.
  static constexpr Clock::duration kLongestUnterminatedPaste = std::chrono::seconds(10);

  void feed(unsigned char byte);
  // The same, with the time the byte came: a paste begun kLongestUnterminatedPaste or more
  // before it is over, and this byte is read as it is.
  void feed(unsigned char byte, Clock::time_point at);
  // The next event completed by the bytes fed so far, oldest first.
  std::optional<InputEvent> take();

  // What an unfinished input waits for: a lone Esc is the Esc key unless more follows within
  // the escape delay; a sequence begun is dropped when the input goes quiet before its end; a
  // paste whose end never comes ends when the input goes quiet for longer; a stalled sequence's
  // tail is awaited until the input has been quiet for longer still.
  enum class Pending { Nothing, Escape, Sequence, Paste, Stalled };
  Pending pending() const;
  // The input went quiet: settles what is pending (a lone Esc, Alt+[ and the like are keys; the
  // start of a longer sequence is dropped, its tail still awaited; an unfinished paste is over; a
  // stalled sequence is forgotten, so that what comes next is read as it is).
  void expire();

 private:
  enum class State {
    Ground,
    Utf8,
    Escape,
    Csi,
    Ss3,
    X10Mouse,
    LinuxFunction,
    String,
    StringEscape,
    Paste,    // inside a bracketed paste: everything up to its end marker is ignored
    Stalled,  // a sequence dropped when the input went quiet: what continues it is read with it
  };

  void ground(unsigned char byte);
  void character(char32_t code);
  void escape(unsigned char byte);
  void csi(unsigned char byte);
  void ss3(unsigned char byte);
  void string(unsigned char byte);
  void paste(unsigned char byte);
  void stalled(unsigned char byte);
  // Whether `byte`, after a stalled sequence, continues it (see the class comment).
  bool continues_stalled(unsigned char byte) const;
  // A byte no CSI or SS3 sequence holds: ESC begins a new sequence, CAN and SUB cancel this one,
  // a byte past ASCII ends it and stands on its own.
  void not_in_sequence(unsigned char byte);
  void complete_csi();
  void complete_ss3();
  void x10_mouse();
  // The sequence collected so far: a terminfo key's code, or empty.
  std::optional<KeyCode> terminal_key() const;
  void emit(const InputEvent& event);
  void start_sequence(State state, unsigned char byte);
  void reset() { state_ = State::Ground; }
  void collect(unsigned char byte);
  std::string_view collected() const { return {sequence_.data(), length_}; }

  std::vector<TerminalKey> terminal_keys_;
  bool utf8_;
  State state_ = State::Ground;
  // The sequence's first bytes; a longer one is still read to its end, and never a key.
  std::array<char, 40> sequence_{};
  std::size_t length_ = 0;
  bool overlong_ = false;
  char32_t code_point_ = 0;
  char32_t smallest_code_point_ = 0;  // below it, the UTF-8 form is overlong
  int continuation_bytes_ = 0;
  State stalled_from_ = State::Ground;  // the stalled sequence's state, to pick up where it was
  std::size_t paste_end_matched_ = 0;   // bytes of the paste's end marker seen so far
  Clock::time_point now_{};             // the time of the byte fed last (feed with a time)
  Clock::time_point paste_began_{};     // when the paste's start marker came
  std::array<InputEvent, 4> queue_{};
  std::size_t queue_start_ = 0;
  std::size_t queued_ = 0;
};

}  // namespace donut
