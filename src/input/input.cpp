// SPDX-License-Identifier: MIT
#include "donut/input/input.hpp"

#include <algorithm>
#include <charconv>
#include <utility>

#include "donut/text/utf8.hpp"

namespace donut {
namespace {

constexpr unsigned char kEscapeByte = 0x1B;
constexpr unsigned char kBell = 0x07;
constexpr unsigned char kCancel = 0x18;  // CAN and SUB abort a sequence (ECMA-48)
constexpr unsigned char kSubstitute = 0x1A;
// Far beyond any terminal's screen: a mouse report with more is not one.
constexpr int kLargestMouseNumber = 100'000;
// Bracketed paste's markers (xterm's mode 2004): the text between them was pasted, not typed.
constexpr std::string_view kPasteStart = "\x1b[200~";
constexpr std::string_view kPasteEnd = "\x1b[201~";

bool is_parameter_or_intermediate(unsigned char byte) {
  return byte >= 0x20 && byte <= 0x3F;
}
bool is_final(unsigned char byte) {
  return byte >= 0x40 && byte <= 0x7E;
}

// The button and motion a report's button code says (xterm's encoding, shared by X10 and SGR):
// the low two bits name the button (3: none, or released in X10), 32 is motion, 64 the wheel,
// 128 the buttons past the wheel; 4, 8 and 16 are the modifiers, not looked at.
MouseReport mouse_report(int code, int column, int row, bool released) {
  MouseReport report;
  report.column = column;
  report.row = row;
  const int low = code & 3;
  if ((code & 128) != 0) {
    report.button = MouseButton::Other;
  } else if ((code & 64) != 0) {
    report.button = low == 0   ? MouseButton::WheelUp
                    : low == 1 ? MouseButton::WheelDown
                               : MouseButton::Other;  // sideways
  } else {
    constexpr std::array kButtons = {MouseButton::Left, MouseButton::Middle, MouseButton::Right,
                                     MouseButton::None};
    report.button = kButtons[static_cast<std::size_t>(low)];
  }
  if ((code & 32) != 0) {
    report.motion = MouseMotion::Move;
  } else if (released || report.button == MouseButton::None) {
    report.motion = MouseMotion::Release;
  } else {
    report.motion = MouseMotion::Press;
  }
  return report;
}

// "b;x;y" of an SGR report, each a whole number; x and y count from 1.
// DECRPM's body, "?2026;2$": the mode and its setting; none for anything else.
std::optional<ModeReport> mode_report(std::string_view body) {
  if (!body.starts_with('?') || !body.ends_with('$')) {
    return std::nullopt;
  }
  const std::string_view numbers = body.substr(1, body.size() - 2);
  const std::size_t separator = numbers.find(';');
  if (separator == std::string_view::npos) {
    return std::nullopt;
  }
  ModeReport report;
  const auto read = [](std::string_view text, int& number) {
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), number);
    return !text.empty() && error == std::errc() && end == text.data() + text.size();
  };
  if (!read(numbers.substr(0, separator), report.mode) ||
      !read(numbers.substr(separator + 1), report.setting)) {
    return std::nullopt;
  }
  return report;
}

std::optional<std::array<int, 3>> sgr_numbers(std::string_view text) {
  std::array<int, 3> numbers{};
  std::size_t index = 0;
  bool digits = false;
  for (const char c : text) {
    if (c == ';') {
      if (!digits || ++index == numbers.size()) {
        return std::nullopt;
      }
      digits = false;
    } else if (c >= '0' && c <= '9') {
      numbers[index] = numbers[index] * 10 + (c - '0');
      digits = true;
      if (numbers[index] > kLargestMouseNumber) {
        return std::nullopt;
      }
    } else {
      return std::nullopt;
    }
  }
  if (!digits || index != 2 || numbers[1] < 1 || numbers[2] < 1) {
    return std::nullopt;
  }
  return numbers;
}

std::optional<KeyCode> cursor_key(char final) {
  switch (final) {
    case 'A': return key::kUp;
    case 'B': return key::kDown;
    case 'C': return key::kRight;
    case 'D': return key::kLeft;
    default: return std::nullopt;
  }
}

}  // namespace

InputDecoder::InputDecoder(std::vector<TerminalKey> terminal_keys, bool utf8)
    : terminal_keys_(std::move(terminal_keys)), utf8_(utf8) {
  // Only keys sent as escape sequences: a terminal whose Left is Ctrl-H keeps Ctrl-H a key.
  std::erase_if(terminal_keys_, [](const TerminalKey& key) {
    return key.sequence.size() < 2 || key.sequence.front() != '\x1b';
  });
}

void InputDecoder::feed(unsigned char byte) {
  switch (state_) {
    case State::Ground: ground(byte); break;
    case State::Utf8:
      if (!utf8_continuation(byte)) {
        reset();  // a character cut short: dropped, and this byte begins anew
        ground(byte);
        break;
      }
      code_point_ = (code_point_ << 6U) | (byte & 0x3FU);
      if (--continuation_bytes_ == 0) {
        reset();
        if (code_point_ >= smallest_code_point_) {  // else an overlong form: no character
          character(code_point_);
        }
      }
      break;
    case State::Escape: escape(byte); break;
    case State::Csi: csi(byte); break;
    case State::Ss3: ss3(byte); break;
    case State::X10Mouse:
      collect(byte);
      if (length_ == 6) {
        x10_mouse();
        reset();
      }
      break;
    case State::LinuxFunction:  // the linux console's F1 to F5: ESC [ [ A to ESC [ [ E
      collect(byte);
      emit(KeyPress{terminal_key().value_or(byte == 'A' ? key::kF1 : key::kOther)});
      reset();
      break;
    case State::String: string(byte); break;
    case State::Paste: paste(byte); break;
    case State::Stalled: stalled(byte); break;
    case State::StringEscape:
      if (byte == '\\') {
        reset();  // ST: the string's end
      } else {
        start_sequence(State::Escape, kEscapeByte);  // an ESC that ends the string and begins anew
        escape(byte);
      }
      break;
  }
}

std::optional<InputEvent> InputDecoder::take() {
  if (queued_ == 0) {
    return std::nullopt;
  }
  const InputEvent event = queue_[queue_start_];
  queue_start_ = (queue_start_ + 1) % queue_.size();
  --queued_;
  return event;
}

void InputDecoder::feed(unsigned char byte, Clock::time_point at) {
  now_ = at;
  if (state_ == State::Paste && at - paste_began_ >= kLongestUnterminatedPaste) {
    reset();  // its end marker lost, and the input never quiet for long: keys count again
  }
  feed(byte);
}

InputDecoder::Pending InputDecoder::pending() const {
  switch (state_) {
    case State::Ground: return Pending::Nothing;
    case State::Stalled: return Pending::Stalled;
    case State::Escape: return Pending::Escape;
    case State::Paste: return Pending::Paste;
    default: return Pending::Sequence;
  }
}

void InputDecoder::expire() {
  switch (state_) {
    case State::Ground: return;
    case State::Stalled: break;  // its tail never came: forgotten
    case State::Escape: emit(KeyPress{key::kEscape}); break;
    case State::Csi:
    case State::Ss3:
    case State::X10Mouse:
      if (length_ == 2) {
        emit(KeyPress{key::kOther});  // Alt+[ or Alt+O: nothing came after the introducer
      }
      if (state_ == State::Ss3 && length_ == 2) {
        break;  // Alt+O and a letter typed later are two keys
      }
      // A mouse report or a key split by a slow link: its tail may come yet (issue 16, item 7).
      stalled_from_ = state_;
      state_ = State::Stalled;
      return;
    case State::String:
    case State::StringEscape:
      if (length_ == 2) {
        emit(KeyPress{key::kOther});  // Alt+], Alt+P, ...
      }
      break;
    case State::Utf8:
    case State::LinuxFunction:
    case State::Paste: break;  // a paste whose end marker was lost: keys count again
  }
  reset();
}

void InputDecoder::ground(unsigned char byte) {
  if (byte == kEscapeByte) {
    start_sequence(State::Escape, byte);
  } else if (byte < 0x80 || !utf8_) {
    character(byte);
  } else if (const std::size_t length = utf8_length(byte); length >= 2) {
    constexpr char32_t kSmallest[] = {0x80, 0x800, 0x10000};  // for 2, 3 and 4 bytes
    continuation_bytes_ = static_cast<int>(length) - 1;
    smallest_code_point_ = kSmallest[length - 2];
    code_point_ = byte & (0x3FU >> static_cast<unsigned>(continuation_bytes_));
    state_ = State::Utf8;
  }
  // Anything else is no UTF-8 character's start: dropped.
}

void InputDecoder::character(char32_t code) {
  // C1 controls (U+0080 to U+009F) start sequences as ESC and a letter do.
  switch (code) {
    case 0x9B: start_sequence(State::Csi, '['); return;
    case 0x8F: start_sequence(State::Ss3, 'O'); return;
    case 0x90:
    case 0x98:
    case 0x9D:
    case 0x9E:
    case 0x9F: start_sequence(State::String, ']'); return;
    default: break;
  }
  const bool not_a_character =
      (code >= 0x80 && code < 0xA0) || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF);
  if (!not_a_character) {
    emit(KeyPress{static_cast<KeyCode>(code)});
  }
}

void InputDecoder::escape(unsigned char byte) {
  switch (byte) {
    case kEscapeByte: emit(KeyPress{key::kEscape}); return;  // Esc twice: the second begins anew
    case '[': state_ = State::Csi; break;
    case 'O': state_ = State::Ss3; break;
    case ']':  // OSC
    case 'P':  // DCS
    case 'X':  // SOS
    case '^':  // PM
    case '_':  // APC
      state_ = State::String;
      break;
    default:  // Alt+key, or a key sent as ESC and one byte (VT52's ESC A)
      collect(byte);
      emit(KeyPress{terminal_key().value_or(key::kOther)});
      reset();
      return;
  }
  collect(byte);
}

void InputDecoder::csi(unsigned char byte) {
  if (length_ == 2 && byte == 'M') {
    state_ = State::X10Mouse;  // ESC [ M and three bytes, whatever they are
    collect(byte);
  } else if (length_ == 2 && byte == '[') {
    state_ = State::LinuxFunction;
    collect(byte);
  } else if (is_parameter_or_intermediate(byte)) {
    collect(byte);
  } else if (is_final(byte)) {
    collect(byte);
    reset();
    complete_csi();  // which may begin a paste
  } else {
    not_in_sequence(byte);
  }
}

void InputDecoder::ss3(unsigned char byte) {
  if (is_parameter_or_intermediate(byte)) {
    collect(byte);  // xterm's old modified keys: ESC O 2 P
  } else if (is_final(byte)) {
    collect(byte);
    complete_ss3();
    reset();
  } else {
    not_in_sequence(byte);
  }
}

void InputDecoder::not_in_sequence(unsigned char byte) {
  if (byte == kEscapeByte) {
    start_sequence(State::Escape, byte);  // the sequence broken off: dropped
  } else if (byte == kCancel || byte == kSubstitute) {
    reset();
  } else if (byte >= 0x80) {
    reset();
    ground(byte);
  }
  // Other control characters inside a sequence are ignored, as terminals do.
}

void InputDecoder::string(unsigned char byte) {
  if (byte == kEscapeByte) {
    state_ = State::StringEscape;
  } else if (byte == kBell || byte == kCancel || byte == kSubstitute) {
    reset();  // BEL ends an OSC (xterm's replies); nothing else ends a string but ST
  } else {
    collect(byte);  // only counted: the string's text is not looked at
  }
}

void InputDecoder::paste(unsigned char byte) {
  if (byte == static_cast<unsigned char>(kPasteEnd[paste_end_matched_])) {
    if (++paste_end_matched_ == kPasteEnd.size()) {
      reset();
    }
  } else {
    paste_end_matched_ = byte == kEscapeByte ? 1 : 0;
  }
}

bool InputDecoder::continues_stalled(unsigned char byte) const {
  const std::string_view sequence = collected();
  switch (stalled_from_) {
    case State::X10Mouse: return byte >= 0x20;  // each of its bytes is 32 and more
    case State::Csi:
      if (sequence.size() > 2 && sequence[2] == '<') {  // an SGR mouse report: b;x;y, then M or m
        if ((byte >= '0' && byte <= '9') || byte == ';') {
          return true;
        }
        return (byte == 'M' || byte == 'm') && sgr_numbers(sequence.substr(3)).has_value();
      }
      if (sequence.size() == 2 && byte == 'M') {
        return true;  // an X10 mouse report split right after its ESC [
      }
      [[fallthrough]];
    case State::Ss3:
      // A letter at once is a key typed after the stall; a parameter byte is the sequence's tail,
      // and so is the letter that then ends it.
      return is_parameter_or_intermediate(byte);
    default: return false;
  }
}

void InputDecoder::stalled(unsigned char byte) {
  if (continues_stalled(byte)) {
    state_ = stalled_from_;  // read on as if nothing had stalled; a new stall waits again
    feed(byte);
  } else {
    reset();  // the tail never came: this byte stands on its own
    ground(byte);
  }
}

void InputDecoder::complete_csi() {
  if (overlong_) {
    return;  // no key or report is that long: a reply
  }
  const std::string_view sequence = collected();
  if (sequence == kPasteStart) {
    state_ = State::Paste;
    paste_end_matched_ = 0;
    paste_began_ = now_;
    return;
  }
  const std::string_view body = sequence.substr(2, sequence.size() - 3);
  const char final = sequence.back();
  if (body.starts_with('<') && (final == 'M' || final == 'm')) {
    if (const auto numbers = sgr_numbers(body.substr(1))) {
      emit(mouse_report((*numbers)[0], (*numbers)[1] - 1, (*numbers)[2] - 1, final == 'm'));
    }
    return;
  }
  if (const auto code = terminal_key()) {
    emit(KeyPress{*code});
    return;
  }
  const bool plain = body.empty() || body == "1";
  if (plain && cursor_key(final)) {
    emit(KeyPress{*cursor_key(final)});
    return;
  }
  if (plain && final == 'Z') {
    emit(KeyPress{key::kBackTab});
    return;
  }
  if (body == "11" && final == '~') {
    emit(KeyPress{key::kF1});  // rxvt's F1
    return;
  }
  if (final == 'y') {
    if (const auto report = mode_report(body)) {
      emit(*report);
      return;
    }
  }
  // Replies and reports carry a private marker (< = > ?) or an intermediate byte; keys end in
  // one of these finals (cursor, Home, End, F1 to F4, Shift-Tab, ~ for the rest, u for kitty's).
  const bool marked = body.find_first_of("<=>? !\"#$%&'()*+,-./") != std::string_view::npos;
  constexpr std::string_view kKeyFinals = "ABCDEFHPQSZ~u";
  if (!marked && (kKeyFinals.find(final) != std::string_view::npos ||
                  (final == 'R' && body.starts_with("1;")))) {  // Shift-F3 and the like
    emit(KeyPress{key::kOther});
  }
  // Everything else (cursor and focus reports, device attributes, mode reports) is a reply.
}

void InputDecoder::complete_ss3() {
  if (overlong_) {
    return;
  }
  if (const auto code = terminal_key()) {
    emit(KeyPress{*code});
    return;
  }
  const std::string_view sequence = collected();
  const char final = sequence.back();
  if (sequence.size() == 3) {
    if (const auto cursor = cursor_key(final)) {
      emit(KeyPress{*cursor});
      return;
    }
    if (final == 'P') {
      emit(KeyPress{key::kF1});
      return;
    }
  }
  emit(KeyPress{key::kOther});  // the keypad's keys, F2 to F4, modified keys
}

void InputDecoder::x10_mouse() {
  // Each of the three bytes is 32 more than its number; the cell's column and row count from 1.
  const std::string_view sequence = collected();
  const auto number = [&sequence](std::size_t at) {
    return static_cast<int>(static_cast<unsigned char>(sequence[at])) - 32;
  };
  if (number(4) >= 1 && number(5) >= 1) {
    emit(mouse_report(number(3), number(4) - 1, number(5) - 1, false));
  }
}

std::optional<KeyCode> InputDecoder::terminal_key() const {
  if (overlong_) {
    return std::nullopt;
  }
  for (const TerminalKey& key : terminal_keys_) {
    if (key.sequence == collected()) {
      return key.code;
    }
  }
  return std::nullopt;
}

void InputDecoder::emit(const InputEvent& event) {
  if (queued_ == queue_.size()) {  // not taken in time: the oldest goes
    queue_start_ = (queue_start_ + 1) % queue_.size();
    --queued_;
  }
  queue_[(queue_start_ + queued_) % queue_.size()] = event;
  ++queued_;
}

void InputDecoder::start_sequence(State state, unsigned char byte) {
  state_ = state;
  length_ = 0;
  overlong_ = false;
  if (state != State::Escape) {
    collect(kEscapeByte);  // a C1 introducer, kept in its 7-bit form
  }
  collect(byte);
}

void InputDecoder::collect(unsigned char byte) {
  if (length_ < sequence_.size()) {
    sequence_[length_++] = static_cast<char>(byte);
  } else {
    overlong_ = true;
  }
}

}  // namespace donut
