#include "donut/printable.hpp"

#include <cstdio>

namespace donut {
namespace {

// Characters that show nothing, or turn the text around them (bidirectional controls): quoted
// in a message, they would make it say something other than what was typed.
bool invisible(char32_t c) {
  return c == 0xADU || c == 0x61CU || c == 0x180EU || (c >= 0x200BU && c <= 0x200FU) ||
         (c >= 0x2028U && c <= 0x202EU) || (c >= 0x2060U && c <= 0x206FU) || c == 0xFEFFU ||
         (c >= 0xFFF9U && c <= 0xFFFBU) || (c >= 0xE0000U && c <= 0xE007FU);
}

struct Sequence {
  std::size_t length = 0;  // 0: not well-formed UTF-8, or a control character
  char32_t code_point = 0;
};

// The UTF-8 sequence starting at `text[i]`, if it is well formed (shortest form, no
// surrogates) and not a control character.
Sequence sequence_at(std::string_view text, std::size_t i) {
  const auto lead = static_cast<unsigned char>(text[i]);
  if (lead >= 0x20U && lead < 0x7FU) {
    return {1, lead};
  }
  const std::size_t length = lead >= 0xC2U && lead <= 0xDFU   ? 2
                             : lead >= 0xE0U && lead <= 0xEFU ? 3
                             : lead >= 0xF0U && lead <= 0xF4U ? 4
                                                              : 0;
  if (length == 0 || i + length > text.size()) {
    return {};
  }
  char32_t code_point = lead & (0x7FU >> length);
  for (std::size_t k = 1; k < length; ++k) {
    const auto byte = static_cast<unsigned char>(text[i + k]);
    if ((byte & 0xC0U) != 0x80U) {
      return {};
    }
    code_point = (code_point << 6U) | (byte & 0x3FU);
  }
  const char32_t shortest = length == 2 ? 0x80U : length == 3 ? 0x800U : 0x10000U;
  if (code_point < shortest || (code_point >= 0xD800U && code_point <= 0xDFFFU) ||
      code_point > 0x10FFFFU || code_point <= 0x9FU) {  // U+0080..U+009F: the C1 controls
    return {};
  }
  return {length, code_point};
}

}  // namespace

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  char escaped[16];
  for (std::size_t i = 0; i < text.size();) {
    const Sequence sequence = sequence_at(text, i);
    if (sequence.length == 0) {
      std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned char>(text[i]));
      out += escaped;
      ++i;
      continue;
    }
    if (invisible(sequence.code_point)) {
      std::snprintf(escaped, sizeof escaped, "\\u%04x",
                    static_cast<unsigned int>(sequence.code_point));
      out += escaped;
    } else {
      out.append(text.substr(i, sequence.length));
    }
    i += sequence.length;
  }
  return out;
}

std::string in_quotes(std::string_view text) {
  std::string quoted = "'";
  quoted += printable(text);
  quoted += '\'';
  return quoted;
}

}  // namespace donut
