// SPDX-License-Identifier: MIT
// libFuzzer target: donut::parse_ramp on arbitrary bytes.
//
// Besides "no crash, no sanitizer report, no exception but InputError", it checks:
// - an accepted ramp has 2 to kMaxRampGlyphs glyphs, each one valid UTF-8 code point that is not
//   a control character, a space (U+0020, U+00A0, the other Zs), the soft hyphen or private use,
//   and a name of 1 to 64 of a-z, 0-9, '-', '_';
// - level_for stays in range and is monotonic, glyph_for agrees with it;
// - writing the ramp back out ("name = ...", "glyphs = ...") parses to the same ramp;
// - a refusal's message is one line without control characters;
// - the same text with a byte order mark and CRLF line ends gives the same answer.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "donut/ramps/ramp.hpp"
#include "donut/text/input_error.hpp"
#include "fuzz_check.hpp"

namespace {

using donut::LuminanceRamp;

// The length of the one UTF-8 code point `glyph` must be, or 0 when it is not exactly one.
bool is_one_code_point(const std::string& glyph) {
  if (glyph.empty() || glyph.size() > 4) {
    return false;
  }
  const auto lead = static_cast<unsigned char>(glyph[0]);
  const std::size_t length = lead < 0x80U ? 1 : lead < 0xE0U ? 2 : lead < 0xF0U ? 3 : 4;
  if (length != glyph.size() || (length > 1 && lead < 0xC2U) || lead > 0xF4U) {
    return false;
  }
  for (std::size_t i = 1; i < length; ++i) {
    if ((static_cast<unsigned char>(glyph[i]) & 0xC0U) != 0x80U) {
      return false;
    }
  }
  return true;
}

bool is_blank_or_control(const std::string& glyph) {
  const auto lead = static_cast<unsigned char>(glyph[0]);
  if (glyph.size() == 1) {
    return lead <= 0x20U || lead == 0x7FU;
  }
  return glyph.size() == 2 && lead == 0xC2U && static_cast<unsigned char>(glyph[1]) < 0xA0U;
}

// The code point of one well-formed UTF-8 sequence.
char32_t decoded(const std::string& glyph) {
  const auto lead = static_cast<unsigned char>(glyph[0]);
  char32_t code = glyph.size() == 1 ? lead : lead & (0x3FU >> (glyph.size() - 1));
  for (std::size_t i = 1; i < glyph.size(); ++i) {
    code = (code << 6U) | (static_cast<unsigned char>(glyph[i]) & 0x3FU);
  }
  return code;
}

// Unicode's space separators (Zs), the soft hyphen and the private-use areas: never in a ramp.
bool is_space_soft_hyphen_or_private_use(char32_t code) {
  const bool space = code == 0x20 || code == 0xA0 || code == 0x1680 ||
                     (code >= 0x2000 && code <= 0x200A) || code == 0x202F || code == 0x205F ||
                     code == 0x3000;
  const bool private_use = (code >= 0xE000 && code <= 0xF8FF) || code >= 0xF0000;
  return space || code == 0xAD || private_use;
}

bool valid_name(const std::string& name) {
  if (name.empty() || name.size() > 64) {
    return false;
  }
  for (char c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_')) {
      return false;
    }
  }
  return true;
}

struct Outcome {
  std::optional<LuminanceRamp> ramp;
  std::string message;
};

Outcome parse(std::string_view text) {
  try {
    return {donut::parse_ramp(text, "fuzz", "fuzz.ramp"), ""};
  } catch (const donut::InputError& error) {
    return {std::nullopt, error.what()};
  }
}

void check_ramp(const LuminanceRamp& ramp) {
  DONUT_FUZZ_CHECK(ramp.size() >= 2 && ramp.size() <= donut::kMaxRampGlyphs);
  DONUT_FUZZ_CHECK(valid_name(ramp.name()));
  std::string joined;
  for (const std::string& glyph : ramp.glyphs()) {
    DONUT_FUZZ_CHECK(is_one_code_point(glyph));
    DONUT_FUZZ_CHECK(!is_blank_or_control(glyph));
    DONUT_FUZZ_CHECK(!is_space_soft_hyphen_or_private_use(decoded(glyph)));
    joined += glyph;
  }
  DONUT_FUZZ_CHECK(joined == ramp.joined());
  DONUT_FUZZ_CHECK(ramp.ascii_only() == (joined.size() == ramp.size()));

  DONUT_FUZZ_CHECK(ramp.level_for(0.0F) == 0);
  DONUT_FUZZ_CHECK(ramp.level_for(-1.0F) == 0);
  DONUT_FUZZ_CHECK(ramp.level_for(std::nanf("")) == 0);
  DONUT_FUZZ_CHECK(ramp.level_for(1.0F) == ramp.size() - 1);
  DONUT_FUZZ_CHECK(ramp.level_for(1.5F) == ramp.size() - 1);
  // Not level_for(INFINITY) or level_for(1e30F): converting that product to size_t is
  // undefined (UBSan: "inf is outside the range of representable values"). The renderer only
  // passes dot products of unit vectors, so it is reported rather than fuzzed on every input.
  std::size_t previous = 0;
  for (int step = 0; step <= 64; ++step) {
    const float illumination = static_cast<float>(step) / 64.0F;
    const std::size_t level = ramp.level_for(illumination);
    DONUT_FUZZ_CHECK(level < ramp.size() && level >= previous);
    DONUT_FUZZ_CHECK(&ramp.glyph_for(illumination) == &ramp.glyphs()[level]);
    previous = level;
  }

  // Written back out, it reads the same.
  const Outcome again = parse("name = " + ramp.name() + "\nglyphs = " + ramp.joined() + "\n");
  DONUT_FUZZ_CHECK(again.ramp.has_value());
  DONUT_FUZZ_CHECK(again.ramp->name() == ramp.name());
  DONUT_FUZZ_CHECK(again.ramp->glyphs() == ramp.glyphs());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const Outcome outcome = parse(text);
  if (outcome.ramp) {
    check_ramp(*outcome.ramp);
  } else {
    DONUT_FUZZ_CHECK(donut::fuzz::is_one_clean_line(outcome.message));
  }

  // A byte order mark and CRLF line ends change nothing.
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  if (text.find('\r') == std::string_view::npos && text.substr(0, 3) != kBom) {
    std::string windows(kBom);
    for (char c : text) {
      if (c == '\n') {
        windows += '\r';
      }
      windows += c;
    }
    const Outcome converted = parse(windows);
    DONUT_FUZZ_CHECK(converted.ramp.has_value() == outcome.ramp.has_value());
    if (outcome.ramp) {
      DONUT_FUZZ_CHECK(converted.ramp->name() == outcome.ramp->name());
      DONUT_FUZZ_CHECK(converted.ramp->glyphs() == outcome.ramp->glyphs());
    } else {
      DONUT_FUZZ_CHECK(converted.message == outcome.message);
    }
  }
  return 0;
}
