// SPDX-License-Identifier: MIT
// libFuzzer target: donut::InputDecoder on arbitrary bytes, as a terminal might send them.
//
// Input: the bytes; a NUL byte stands for the input going quiet (expire()). Checks, besides no
// crash or sanitizer report:
// - every key is a Unicode scalar value or one of key::'s codes past Unicode; every mouse report
//   is on a cell (column and row at least 0);
// - after expire() nothing is pending;
// - the same bytes inside an OSC and a DCS string (without the bytes that end or cancel one:
//   ESC, BEL, CAN, SUB, and without NUL, which stands for a pause) read as nothing at all: 'a',
//   the string, 'b' give the keys a and b.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "donut/input/input.hpp"
#include "fuzz_check.hpp"

namespace {

using donut::InputDecoder;
using donut::InputEvent;
using donut::KeyPress;

void check_event(const InputEvent& event) {
  if (const auto* key = std::get_if<KeyPress>(&event)) {
    const bool character =
        key->code >= 0 && key->code <= 0x10FFFF && !(key->code >= 0xD800 && key->code <= 0xDFFF);
    const bool special = key->code >= donut::key::kOther && key->code <= donut::key::kF1;
    DONUT_FUZZ_CHECK(character || special);
  } else if (const auto* report = std::get_if<donut::MouseReport>(&event)) {
    DONUT_FUZZ_CHECK(report->column >= 0 && report->row >= 0);
  }
}

std::vector<InputEvent> decode(InputDecoder& decoder, std::string_view bytes) {
  std::vector<InputEvent> events;
  const auto take_all = [&] {
    while (const auto event = decoder.take()) {
      check_event(*event);
      events.push_back(*event);
    }
  };
  for (const char byte : bytes) {
    if (byte == '\0') {
      decoder.expire();
      const InputDecoder::Pending pending = decoder.pending();
      DONUT_FUZZ_CHECK(pending == InputDecoder::Pending::Nothing ||
                       pending == InputDecoder::Pending::Stalled);
    } else {
      decoder.feed(static_cast<unsigned char>(byte));
    }
    take_all();
  }
  decoder.expire();
  take_all();
  return events;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  for (const bool utf8 : {true, false}) {
    InputDecoder decoder({{"\x1b"
                           "A",
                           donut::key::kUp}},
                         utf8);
    decode(decoder, input);
  }
  std::string body;
  for (const char byte : input) {
    if (byte != '\x1b' && byte != '\x07' && byte != '\x18' && byte != '\x1a' && byte != '\0') {
      body += byte;
    }
  }
  for (const std::string_view introducer : {"\x1b]", "\x1bP"}) {
    InputDecoder decoder;
    const std::vector<InputEvent> events =
        decode(decoder, "a" + std::string(introducer) + body + "\x1b\\b");
    DONUT_FUZZ_CHECK(events.size() == 2 && events[0] == InputEvent{KeyPress{'a'}} &&
                     events[1] == InputEvent{KeyPress{'b'}});
  }
  return 0;
}
