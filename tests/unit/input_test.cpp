// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <chrono>
#include <ostream>
#include <string>
#include <vector>

#include "donut/input/input.hpp"

namespace donut {

// How GoogleTest prints the events: in namespace donut, where it looks for them, and static, for
// this test alone.
static std::ostream& operator<<(std::ostream& out, const KeyPress& key) {
  return out << "key " << key.code;
}
static std::ostream& operator<<(std::ostream& out, const MouseReport& report) {
  return out << "mouse motion " << static_cast<int>(report.motion) << " button "
             << static_cast<int>(report.button) << " at " << report.column << "," << report.row;
}
static std::ostream& operator<<(std::ostream& out, const Resize&) {
  return out << "resize";
}
static std::ostream& operator<<(std::ostream& out, const ModeReport& report) {
  return out << "mode " << report.mode << " setting " << report.setting;
}

namespace {

using Events = std::vector<InputEvent>;

Events decode(InputDecoder& decoder, std::string_view bytes) {
  Events events;
  for (const char byte : bytes) {
    decoder.feed(static_cast<unsigned char>(byte));
    while (const auto event = decoder.take()) {
      events.push_back(*event);
    }
  }
  return events;
}

Events decode(std::string_view bytes) {
  InputDecoder decoder;
  Events events = decode(decoder, bytes);
  EXPECT_EQ(decoder.pending(), InputDecoder::Pending::Nothing) << "after " << bytes;
  return events;
}

Events keys(std::initializer_list<KeyCode> codes) {
  Events events;
  for (const KeyCode code : codes) {
    events.emplace_back(KeyPress{code});
  }
  return events;
}

MouseReport mouse(MouseMotion motion, MouseButton button, int column, int row) {
  return {motion, button, column, row};
}

TEST(InputDecoder, CharactersAreTheirCodePoints) {
  EXPECT_EQ(decode("q?\t \x0c"), keys({'q', '?', key::kTab, ' ', key::kCtrlL}));
  EXPECT_EQ(decode("\xc3\xa9\xe2\x82\xac\xf0\x9f\x8d\xa9"), keys({0xE9, 0x20AC, 0x1F369}));
  // Overlong forms (of 'q'), a stray continuation byte, a character cut short: no character.
  EXPECT_EQ(decode("\xc1\xb1\xe0\x81\xb1\x80"), Events{});
  EXPECT_EQ(decode("\xc3q"), keys({'q'}));
  // Without UTF-8 a byte is a character.
  InputDecoder latin1({}, false);
  EXPECT_EQ(decode(latin1, "\xe9q"), keys({0xE9, 'q'}));
}

TEST(InputDecoder, ALoneEscIsEscOnceTheInputGoesQuiet) {
  InputDecoder decoder;
  EXPECT_EQ(decode(decoder, "\x1b"), Events{});
  EXPECT_EQ(decoder.pending(), InputDecoder::Pending::Escape);
  decoder.expire();
  EXPECT_EQ(decoder.take(), InputEvent{KeyPress{key::kEscape}});
  EXPECT_EQ(decoder.pending(), InputDecoder::Pending::Nothing);
  // Esc twice at once is two Escs; Esc and a sequence is Esc and its key.
  EXPECT_EQ(decode(decoder, "\x1b\x1b"), keys({key::kEscape}));
  decoder.expire();
  EXPECT_EQ(decoder.take(), InputEvent{KeyPress{key::kEscape}});
  EXPECT_EQ(decode("\x1b\x1b[Z"), keys({key::kEscape, key::kBackTab}));
  EXPECT_EQ(decode("\x1b\x1bOA"), keys({key::kEscape, key::kUp}));
}

TEST(InputDecoder, CursorKeysShiftTabAndF1InEveryForm) {
  // Normal and keypad transmit mode, as xterm, tmux and the linux console send them.
  EXPECT_EQ(decode("\x1b[A\x1b[B\x1b[C\x1b[D"),
            keys({key::kUp, key::kDown, key::kRight, key::kLeft}));
  EXPECT_EQ(decode("\x1bOA\x1bOB\x1bOC\x1bOD"),
            keys({key::kUp, key::kDown, key::kRight, key::kLeft}));
  EXPECT_EQ(decode("\x1b[Z"), keys({key::kBackTab}));
  EXPECT_EQ(decode("\x1bOP\x1b[11~\x1b[[A"), keys({key::kF1, key::kF1, key::kF1}));
  // Keys no binding has: modified cursor keys, F5, Alt+x, the keypad, linux's F2.
  EXPECT_EQ(decode("\x1b[1;5A\x1b[15~\x1bx\x1bOM\x1b[[B\x1b[1;2R"),
            keys({key::kOther, key::kOther, key::kOther, key::kOther, key::kOther, key::kOther}));
  // 8-bit introducers: CSI as one byte, or as U+009B in UTF-8.
  InputDecoder eight_bit({}, false);
  EXPECT_EQ(decode(eight_bit,
                   "\x9b"
                   "A\x8f"
                   "B"),
            keys({key::kUp, key::kDown}));
  EXPECT_EQ(decode("\xc2\x9b"
                   "C"),
            keys({key::kRight}));
}

TEST(InputDecoder, TheTerminalsOwnKeySequencesComeFirst) {
  // A VT52-like terminal: Up is ESC A, F1 ESC [ 11 ~ is kept, a key sent as Ctrl-H stays Ctrl-H.
  InputDecoder decoder({{"\x1b"
                         "A",
                         key::kUp},
                        {"\x1b[M", key::kF1},
                        {"\x08", key::kLeft}});
  EXPECT_EQ(decode(decoder,
                   "\x1b"
                   "A\x08\x1b[11~"),
            keys({key::kUp, 0x08, key::kF1}));
  EXPECT_EQ(decode("\x1b"
                   "A"),
            keys({key::kOther}))
      << "Alt+A without that terminal";
  // A mouse report wins over a key named ESC [ M (the ansi entry's F1).
  EXPECT_EQ(decode(decoder, "\x1b[M !!"),
            Events{mouse(MouseMotion::Press, MouseButton::Left, 0, 0)});
}

TEST(InputDecoder, MouseReportsInX10AndSgrForm) {
  // The issue's X10 report: ESC [ M, then a space (a left press), q (column 81) and ! (row 1).
  EXPECT_EQ(decode("\x1b[M q!"), Events{mouse(MouseMotion::Press, MouseButton::Left, 80, 0)});
  EXPECT_EQ(decode("\x1b[M#!!"), Events{mouse(MouseMotion::Release, MouseButton::None, 0, 0)});
  EXPECT_EQ(decode("\x1b[M@*%"), Events{mouse(MouseMotion::Move, MouseButton::Left, 9, 4)});
  EXPECT_EQ(decode("\x1b[M`!!\x1b[Ma!!"),
            (Events{mouse(MouseMotion::Press, MouseButton::WheelUp, 0, 0),
                    mouse(MouseMotion::Press, MouseButton::WheelDown, 0, 0)}));
  EXPECT_EQ(decode("\x1b[<0;10;5M\x1b[<32;12;6M\x1b[<0;12;6m"),
            (Events{mouse(MouseMotion::Press, MouseButton::Left, 9, 4),
                    mouse(MouseMotion::Move, MouseButton::Left, 11, 5),
                    mouse(MouseMotion::Release, MouseButton::Left, 11, 5)}));
  EXPECT_EQ(decode("\x1b[<2;300;200M\x1b[<1;1;1M\x1b[<35;7;8M"),
            (Events{mouse(MouseMotion::Press, MouseButton::Right, 299, 199),
                    mouse(MouseMotion::Press, MouseButton::Middle, 0, 0),
                    mouse(MouseMotion::Move, MouseButton::None, 6, 7)}));
  EXPECT_EQ(decode("\x1b[<64;5;5M\x1b[<65;5;5M\x1b[<66;5;5M\x1b[<128;5;5M\x1b[<20;5;5M"),
            (Events{mouse(MouseMotion::Press, MouseButton::WheelUp, 4, 4),
                    mouse(MouseMotion::Press, MouseButton::WheelDown, 4, 4),
                    mouse(MouseMotion::Press, MouseButton::Other, 4, 4),
                    mouse(MouseMotion::Press, MouseButton::Other, 4, 4),
                    mouse(MouseMotion::Press, MouseButton::Left, 4, 4)}))
      << "sideways, button 8 and a ctrl-shift-click";
  // Broken reports are no keys either.
  EXPECT_EQ(decode("\x1b[<0;;5M\x1b[<0;1M\x1b[<0;1;1;1M\x1b[<0;0;1M\x1b[<0;1;999999M"), Events{});
}

// Sequences a terminal sends unasked or in reply, each of which must read as nothing at all.
const std::vector<std::string> kReplies = {
    "\x1b]11;rgb:0000/0000/0000\x1b\\",         // OSC 11, the background colour, ended by ST
    "\x1b]11;rgb:ffff/ffff/ffff\x07",           // ... and by BEL
    "\x1b]52;c;cXVpdA==\x07",                   // a clipboard report
    "\x1bP1$r0m\x1b\\",                         // DCS: a DECRQSS reply
    "\x1bP>|tmux 3.3a\x1b\\",                   // DCS: XTVERSION
    "\x1b_Gi=1;OK\x1b\\",                       // APC: kitty's graphics reply
    "\x1b^private\x1b\\",                       // PM
    "\x1bXstart of string\x1b\\",               // SOS
    "\x1b[?64;1;2;6;22c",                       // primary device attributes
    "\x1b[>41;354;0c",                          // secondary device attributes
    "\x1b[12;40R",                              // a cursor position report
    "\x1b[0n",                                  // a status report
    "\x1b[I",                                   // focus in
    "\x1b[O",                                   // focus out
    "\x1b[?2026;2$y",                           // a mode report
    "\x1b[?1u",                                 // kitty's keyboard flags
    "\x1b[8;24;80t",                            // the window size
    "\x1b[" + std::string(60, '1') + "~",       // a CSI of 63 bytes
    "\x1b[" + std::string(40, ';') + "q",       // another, past any buffer
    "\x1b]" + std::string(5000, 'x') + "\x07",  // a long OSC
    "\x1b[M q!",                                // mouse reports: an X10 press
    "\x1b[<35;10;5M",                           // an SGR move
    "\x1b[<0;10;5m",                            // an SGR release
};

TEST(InputDecoder, RepliesAndReportsAreNeverKeys) {
  for (const std::string& reply : kReplies) {
    InputDecoder decoder;
    const Events events = decode(decoder, "a" + reply + "b");
    Events want = keys({'a'});
    // Mouse and mode reports are events of their own, never keys.
    for (const InputEvent& event : decode(reply)) {
      EXPECT_TRUE(std::holds_alternative<MouseReport>(event) ||
                  std::holds_alternative<ModeReport>(event))
          << reply;
      want.push_back(event);
    }
    want.emplace_back(KeyPress{'b'});
    EXPECT_EQ(events, want) << "around " << reply.substr(0, 60);
    EXPECT_EQ(decoder.pending(), InputDecoder::Pending::Nothing);
  }
}

TEST(InputDecoder, AModeReportSaysTheModeAndItsSetting) {
  EXPECT_EQ(decode("q\x1b[?2026;2$yq"),
            (Events{KeyPress{'q'}, ModeReport{2026, 2}, KeyPress{'q'}}));
  EXPECT_EQ(decode("\x1b[?2026;0$y"), (Events{ModeReport{2026, 0}}));
  // Not DECRPM: the ANSI mode form, no setting, no number; swallowed all the same.
  for (const std::string_view other :
       {"\x1b[2026;1$y", "\x1b[?2026$y", "\x1b[?;1$y", "\x1b[?1;$y"}) {
    EXPECT_EQ(decode(other), Events{}) << other;
  }
}

TEST(InputDecoder, TheIssuesExamplesQuitNothing) {
  // ESC [ M followed by a space, q and ! is a mouse press, not Esc, space, q (quit) and !.
  for (const Events& events : {decode("\x1b[M q!"), decode("\x1b]11;rgb:0000/0000/0000\x1b\\")}) {
    for (const InputEvent& event : events) {
      EXPECT_FALSE(std::holds_alternative<KeyPress>(event));
    }
  }
}

TEST(InputDecoder, ASequenceCutShortIsDroppedWhenTheInputGoesQuiet) {
  InputDecoder decoder;
  for (const std::string_view start :
       {"\x1b[12;", "\x1b]11;rgb:00", "\x1bP1$", "\x1bO2", "\x1b[<0;1", "\xe2\x82"}) {
    EXPECT_EQ(decode(decoder, start), Events{}) << start;
    EXPECT_EQ(decoder.pending(), InputDecoder::Pending::Sequence) << start;
    decoder.expire();
    EXPECT_EQ(decoder.take(), std::nullopt) << start;
    EXPECT_EQ(decode(decoder, "q"), keys({'q'})) << "after " << start;
  }
  // Nothing but the introducer: Alt+[, Alt+O and Alt+] are keys (no binding has them).
  for (const std::string_view alt : {"\x1b[", "\x1bO", "\x1b]", "\x1bP"}) {
    EXPECT_EQ(decode(decoder, alt), Events{});
    decoder.expire();
    EXPECT_EQ(decoder.take(), InputEvent{KeyPress{key::kOther}}) << alt;
  }
}

// Feeds `first`, lets the input go quiet (as the terminal does after 200 ms), then feeds `later`.
Events split_by_a_stall(InputDecoder& decoder, std::string_view first, std::string_view later) {
  Events events = decode(decoder, first);
  decoder.expire();
  while (const auto event = decoder.take()) {
    events.push_back(*event);
  }
  const InputDecoder::Pending pending = decoder.pending();
  EXPECT_TRUE(pending == InputDecoder::Pending::Nothing ||
              pending == InputDecoder::Pending::Stalled)
      << "waits after " << first;
  const Events rest = decode(decoder, later);
  events.insert(events.end(), rest.begin(), rest.end());
  return events;
}

TEST(InputDecoder, TheTailOfAStalledReportIsNeverKeys) {
  const MouseReport wheel = mouse(MouseMotion::Press, MouseButton::WheelUp, 39, 11);
  // The issue's report: ESC [ < 64 ; 40 ; then, past the wait, 12M (M would switch the mode).
  for (const std::string_view first :
       {"\x1b[<64;40;", "\x1b[<64;40;12", "\x1b[<", "\x1b[<64", "\x1b[<64;4"}) {
    const std::string whole = "\x1b[<64;40;12M";
    InputDecoder decoder;
    EXPECT_EQ(split_by_a_stall(decoder, first, whole.substr(first.size()) + "q"),
              (Events{wheel, KeyPress{'q'}}))
        << first;
  }
  // Split twice.
  InputDecoder twice;
  EXPECT_EQ(split_by_a_stall(twice, "\x1b[<64;", "40"), Events{});
  EXPECT_EQ(split_by_a_stall(twice, "", ";12M"), Events{wheel});
  // X10: ESC [ M and a space, then q and ! (q would quit).
  InputDecoder x10;
  EXPECT_EQ(split_by_a_stall(x10, "\x1b[M ", "q!q"),
            (Events{mouse(MouseMotion::Press, MouseButton::Left, 80, 0), KeyPress{'q'}}));
  // Other sequences: a modified key, a cursor report, SS3's modified F1.
  InputDecoder csi;
  EXPECT_EQ(split_by_a_stall(csi, "\x1b[1;", "5A"), keys({key::kOther}));
  EXPECT_EQ(split_by_a_stall(csi, "\x1b[12;", "40R"), Events{});
  EXPECT_EQ(split_by_a_stall(csi, "\x1bO", "2P"), keys({key::kOther, '2', 'P'}))
      << "Alt+O, then keys";
  EXPECT_EQ(split_by_a_stall(csi, "\x1bO2", "3P"), keys({key::kOther}));
}

TEST(InputDecoder, WhatDoesNotContinueAStalledSequenceIsReadAsItIs) {
  // A letter at once, an Esc, a control key: the tail never came.
  InputDecoder decoder;
  EXPECT_EQ(split_by_a_stall(decoder, "\x1b[<64;40;", "q"), keys({'q'}));
  EXPECT_EQ(split_by_a_stall(decoder, "\x1b[<64;40;", "M"), keys({'M'})) << "no report: a key";
  EXPECT_EQ(split_by_a_stall(decoder, "\x1b[<64;40;12", "x"), keys({'x'}));
  EXPECT_EQ(split_by_a_stall(decoder, "\x1b[12;", "m"), keys({'m'}));
  EXPECT_EQ(split_by_a_stall(decoder, "\x1b[12;", "\t"), keys({key::kTab}));
  EXPECT_EQ(split_by_a_stall(decoder, "\x1b[12;", "\x1b[A"), keys({key::kUp}));
  EXPECT_EQ(split_by_a_stall(decoder, "\x1b[", "q"), keys({key::kOther, 'q'})) << "Alt+[, q";
  // A lone Esc is still Esc, whatever follows it later.
  EXPECT_EQ(split_by_a_stall(decoder, "\x1b", "1"), keys({key::kEscape, '1'}));
}

TEST(InputDecoder, AfterAltBracketKeysComeBackOnceTheStallIsForgotten) {
  // ESC [ alone may be Alt+[ (an unknown key) or a report split right after its introducer: its
  // tail within the bound is no keys (an X10 report's M would switch the mode), and once the
  // stall is forgotten (the caller's second expire(), 2 s on) keys are keys again: the space and
  // the q typed after it are not swallowed for ever.
  InputDecoder decoder;
  const Events expected{KeyPress{key::kOther}, mouse(MouseMotion::Press, MouseButton::Left, 0, 0)};
  EXPECT_EQ(split_by_a_stall(decoder, "\x1b[", "M !!"), expected);
  EXPECT_EQ(decode(decoder, "\x1b["), Events{});
  decoder.expire();
  EXPECT_EQ(decoder.take(), std::optional<InputEvent>(KeyPress{key::kOther}));
  decoder.expire();
  EXPECT_EQ(decoder.pending(), InputDecoder::Pending::Nothing);
  EXPECT_EQ(decode(decoder, " q"), keys({' ', 'q'}));
  EXPECT_EQ(decode(decoder, "\x1b["), Events{});
  decoder.expire();
  decoder.take();
  decoder.expire();
  EXPECT_EQ(decode(decoder, "0+"), keys({'0', '+'}));
}

TEST(InputDecoder, AStallIsForgottenWhenItExpiresAgain) {
  // The SGR head ESC [ < 64 ; 40 ; and, past the bound (the caller's second expire()), 0: the key
  // that stops the rotation, not the report's tail; and the q after it quits.
  InputDecoder decoder;
  EXPECT_EQ(decode(decoder, "\x1b[<64;40;"), Events{});
  decoder.expire();
  EXPECT_EQ(decoder.pending(), InputDecoder::Pending::Stalled);
  decoder.expire();
  EXPECT_EQ(decoder.take(), std::nullopt);
  EXPECT_EQ(decoder.pending(), InputDecoder::Pending::Nothing);
  EXPECT_EQ(decode(decoder, "0q"), keys({'0', 'q'}));
  // Within the bound the tail is still swallowed, and makes its report.
  EXPECT_EQ(split_by_a_stall(decoder, "\x1b[<64;40;", "12M"),
            Events{mouse(MouseMotion::Press, MouseButton::WheelUp, 39, 11)});
  // Another CSI's head: a space after the bound is the space key.
  EXPECT_EQ(decode(decoder, "\x1b[1;"), Events{});
  decoder.expire();
  decoder.expire();
  EXPECT_EQ(decode(decoder, " q"), keys({' ', 'q'}));
}

TEST(InputDecoder, APasteIsNoKeys) {
  // 2500 pasted S would save 5000 files; the keys around the paste count.
  EXPECT_EQ(decode("a\x1b[200~" + std::string(2500, 'S') + "\x1b[201~b"), keys({'a', 'b'}));
  // Whatever the paste holds: escape sequences, a lone Esc, part of the end marker, UTF-8.
  EXPECT_EQ(decode("\x1b[200~q\x1b[A\x1b\x1b[201\x1b[20q\xc3\xa9\x1b[201~"
                   "\x1b[B"),
            keys({key::kDown}));
  // Split anywhere (even in the markers), and with the input quiet in between.
  const std::string paste = "x\x1b[200~SSS\nq\x1b[201~y";
  for (std::size_t cut = 1; cut < paste.size(); ++cut) {
    InputDecoder decoder;
    Events events = decode(decoder, paste.substr(0, cut));
    const Events rest = decode(decoder, paste.substr(cut));
    events.insert(events.end(), rest.begin(), rest.end());
    EXPECT_EQ(events, keys({'x', 'y'})) << "cut at " << cut;
  }
  // The start marker split by a stall is still one.
  InputDecoder stalled;
  EXPECT_EQ(split_by_a_stall(stalled, "\x1b[20", "0~SSS\x1b[201~q"), keys({'q'}));
}

TEST(InputDecoder, APasteWhoseEndNeverComesEndsWhenTheInputGoesQuiet) {
  InputDecoder decoder;
  EXPECT_EQ(decode(decoder, "\x1b[200~SSSq"), Events{});
  EXPECT_EQ(decoder.pending(), InputDecoder::Pending::Paste);
  decoder.expire();
  EXPECT_EQ(decoder.take(), std::nullopt) << "nothing of the paste";
  EXPECT_EQ(decoder.pending(), InputDecoder::Pending::Nothing);
  EXPECT_EQ(decode(decoder, "q\x1b[201~"), keys({'q', key::kOther}))
      << "keys count again; a stray end marker is a key no binding has";
}

TEST(InputDecoder, APasteWhoseEndNeverComesEndsAfterTheLongestPasteHoweverSteadyTheInput) {
  // Keys typed every second never let the input go quiet for the 2 s that end a paste.
  InputDecoder decoder;
  const InputDecoder::Clock::time_point start{};
  const auto at = [start](int seconds) { return start + std::chrono::seconds(seconds); };
  for (const char byte : std::string_view("\x1b[200~")) {
    decoder.feed(static_cast<unsigned char>(byte), at(0));
  }
  int second = 1;
  for (; std::chrono::seconds(second) < InputDecoder::kLongestUnterminatedPaste; ++second) {
    decoder.feed('q', at(second));
    EXPECT_EQ(decoder.take(), std::nullopt) << "still the paste at " << second << " s";
  }
  decoder.feed('q', at(second));
  EXPECT_EQ(decoder.take(), InputEvent{KeyPress{'q'}}) << "the paste is over at " << second << " s";
  EXPECT_EQ(decoder.pending(), InputDecoder::Pending::Nothing);
  // A paste that does end, however long it takes, is still no keys, and the next starts anew.
  for (const char byte : std::string_view("\x1b[200~S\x1b[201~\x1b[200~")) {
    decoder.feed(static_cast<unsigned char>(byte), at(100));
  }
  decoder.feed('q', at(105));
  EXPECT_EQ(decoder.take(), std::nullopt) << "a new paste, 5 s old";
}

TEST(InputDecoder, ANewEscapeBreaksASequenceOff) {
  // A CSI or a string broken off by a new ESC: the new sequence counts, the old one is gone.
  EXPECT_EQ(decode("\x1b[12\x1b[A"), keys({key::kUp}));
  EXPECT_EQ(decode("\x1b]11;rgb\x1bOB"), keys({key::kDown}));
  EXPECT_EQ(decode("\x1b[1\x18q"), keys({'q'})) << "CAN cancels";
}

}  // namespace
}  // namespace donut
