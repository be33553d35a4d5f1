// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <string_view>

namespace donut {

// Bytes in the UTF-8 character that `lead` starts: 1 to 4, or 0 when no character starts with it
// (a continuation byte, C0, C1, F5 to FF).
std::size_t utf8_length(unsigned char lead);

// Whether `byte` is a continuation byte (10xxxxxx), which starts no character.
inline bool utf8_continuation(unsigned char byte) {
  return (byte & 0xC0U) == 0x80U;
}

// The UTF-8 character at text[i]: its length in bytes and its code point; length 0 when the bytes
// there are not one (cut short, a missing continuation byte, an overlong form, a surrogate, past
// U+10FFFF), and then `bad` is the offset of the first byte at fault.
struct Utf8Character {
  std::size_t length = 0;
  char32_t code_point = 0;
  std::size_t bad = 0;
};
Utf8Character utf8_character_at(std::string_view text, std::size_t i);

// The C0 controls, DEL and the C1 controls.
bool is_control(char32_t code);

}  // namespace donut
