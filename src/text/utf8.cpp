// SPDX-License-Identifier: MIT
#include "donut/text/utf8.hpp"

namespace donut {

std::size_t utf8_length(unsigned char lead) {
  return lead < 0x80U                     ? 1
         : lead >= 0xC2U && lead <= 0xDFU ? 2
         : lead >= 0xE0U && lead <= 0xEFU ? 3
         : lead >= 0xF0U && lead <= 0xF4U ? 4
                                          : 0;
}

Utf8Character utf8_character_at(std::string_view text, std::size_t i) {
  const auto lead = static_cast<unsigned char>(text[i]);
  const std::size_t length = utf8_length(lead);
  if (length == 0 || i + length > text.size()) {
    return {0, 0, i};
  }
  char32_t code = length == 1 ? lead : lead & (0x7FU >> length);
  for (std::size_t k = 1; k < length; ++k) {
    const auto next = static_cast<unsigned char>(text[i + k]);
    if (!utf8_continuation(next)) {
      return {0, 0, i + k};
    }
    code = (code << 6U) | (next & 0x3FU);
  }
  const bool overlong = (length == 3 && code < 0x800U) || (length == 4 && code < 0x10000U);
  const bool surrogate = code >= 0xD800U && code <= 0xDFFFU;
  if (overlong || surrogate || code > 0x10FFFFU) {
    return {0, 0, i};
  }
  return {length, code, 0};
}

bool is_control(char32_t code) {
  return code < 0x20U || (code >= 0x7FU && code <= 0x9FU);
}

}  // namespace donut
