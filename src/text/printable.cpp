// SPDX-License-Identifier: MIT
#include "donut/text/printable.hpp"

#include <cstdio>
#include <string>

#include "donut/text/utf8.hpp"

namespace donut {
namespace {

// A value longer than this is quoted by its first and last bytes only, so that a message stays a
// line a person reads.
constexpr std::size_t kLongestQuoted = 200;
constexpr std::size_t kQuotedHead = 120;
constexpr std::size_t kQuotedTail = 60;

// Characters that show nothing, or turn the text around them (bidirectional controls): quoted
// in a message, they would make it say something other than what was typed.
bool invisible(char32_t c) {
  return c == 0xADU || c == 0x61CU || c == 0x180EU || (c >= 0x200BU && c <= 0x200FU) ||
         (c >= 0x2028U && c <= 0x202EU) || (c >= 0x2060U && c <= 0x206FU) || c == 0xFEFFU ||
         (c >= 0xFFF9U && c <= 0xFFFBU) || (c >= 0xE0000U && c <= 0xE007FU);
}

}  // namespace

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  char escaped[16];
  for (std::size_t i = 0; i < text.size();) {
    const Utf8Character character = utf8_character_at(text, i);
    if (character.length == 0 || is_control(character.code_point)) {
      std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned char>(text[i]));
      out += escaped;
      ++i;
      continue;
    }
    if (invisible(character.code_point)) {
      std::snprintf(escaped, sizeof escaped, "\\u%04x",
                    static_cast<unsigned int>(character.code_point));
      out += escaped;
    } else {
      out.append(text.substr(i, character.length));
    }
    i += character.length;
  }
  return out;
}

std::string in_quotes(std::string_view text) {
  std::string quoted = "'";
  if (text.size() <= kLongestQuoted) {
    quoted += printable(text);
    quoted += '\'';
    return quoted;
  }
  // Its start and its end, each cut at a character's edge: a continuation byte is none, but at
  // most three in a row belong to a character (more are not UTF-8, shown byte by byte).
  const auto continues = [&](std::size_t i) {
    return utf8_continuation(static_cast<unsigned char>(text[i]));
  };
  std::size_t head = kQuotedHead;
  while (head > kQuotedHead - 3 && continues(head)) {
    --head;
  }
  std::size_t tail = text.size() - kQuotedTail;
  while (tail < text.size() - kQuotedTail + 3 && continues(tail)) {
    ++tail;
  }
  quoted += printable(text.substr(0, head));
  quoted += "...";
  quoted += printable(text.substr(tail));
  quoted += "' (";
  quoted += std::to_string(text.size());
  quoted += " bytes)";
  return quoted;
}

}  // namespace donut
