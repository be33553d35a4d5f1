// SPDX-License-Identifier: MIT
#include "donut/ramps/ramp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <locale.h>
#include <wchar.h>
#include <wctype.h>

#include "donut/files/text_file.hpp"
#include "donut/text/input_error.hpp"
#include "donut/text/printable.hpp"
#include "donut/text/utf8.hpp"

namespace donut {
namespace {

std::string hex_byte(unsigned char byte) {
  constexpr std::string_view digits = "0123456789abcdef";
  return std::string("0x") + digits[byte >> 4U] + digits[byte & 0xFU];
}

// Splits UTF-8 into one string per code point, or returns the offending byte's offset.
std::optional<std::size_t> split_code_points(std::string_view text, std::vector<std::string>& out) {
  for (std::size_t i = 0; i < text.size();) {
    const Utf8Character character = utf8_character_at(text, i);
    if (character.length == 0) {
      return character.bad;
    }
    out.emplace_back(text.substr(i, character.length));
    i += character.length;
  }
  return std::nullopt;
}

// The code point of one UTF-8 encoded character (already checked by split_code_points).
char32_t code_point(std::string_view glyph) {
  return utf8_character_at(glyph, 0).code_point;
}

// What the C library says of a code point, read under C.UTF-8 whatever the program's locale, so
// that every mode (--dump too) agrees with the terminal.
struct CharacterFacts {
  int width;   // terminal cells; -1 when it is not printable
  bool space;  // a space or line separator (iswspace)
};

// The facts about `code`, or nullopt when this system has no C.UTF-8 locale to read them from.
std::optional<CharacterFacts> character_facts(char32_t code) {
  static const locale_t utf8 = newlocale(LC_CTYPE_MASK, "C.UTF-8", locale_t{});
  if (utf8 == locale_t{}) {
    return std::nullopt;
  }
  const auto wide = static_cast<wchar_t>(code);
  const locale_t previous = uselocale(utf8);
  const CharacterFacts facts{::wcwidth(wide), ::iswspace(static_cast<wint_t>(wide)) != 0};
  uselocale(previous);
  return facts;
}

// glibc counts the no-break spaces as graphic characters, not as spaces.
bool is_no_break_space(char32_t code) {
  return code == 0xA0 || code == 0x2007 || code == 0x202F;
}

// The private-use areas: glibc gives them one cell, terminals and fonts anything from 0 to 2.
bool is_private_use(char32_t code) {
  return (code >= 0xE000 && code <= 0xF8FF) || (code >= 0xF0000 && code <= 0xFFFFD) ||
         (code >= 0x100000 && code <= 0x10FFFD);
}

constexpr char32_t kSoftHyphen = 0xAD;

std::string code_point_name(char32_t code) {
  char name[16];
  std::snprintf(name, sizeof name, "U+%04X", static_cast<unsigned>(code));
  return name;
}

// Why a non-ASCII glyph cannot be in a ramp, or nullopt when it can. A glyph must take exactly one
// terminal cell and show something: not blank, not wide (East Asian, emoji), not zero width
// (combining marks, format characters), not drawn at different widths by different terminals.
// Only a wide glyph is shown: a zero-width or direction character would garble the message.
std::optional<std::string> glyph_problem(const std::string& glyph) {
  const char32_t code = code_point(glyph);
  const std::string name = "glyph " + code_point_name(code);
  const std::string use_single_width = "; use single-width characters";
  if (code == kSoftHyphen) {
    return name +
           " is a soft hyphen, which terminals draw at different widths; use another "
           "character";
  }
  if (is_private_use(code)) {
    return name +
           " is a private-use character, which terminals draw at different widths; use another "
           "character";
  }
  const std::optional<CharacterFacts> facts = character_facts(code);
  if (!facts) {
    return "cannot check how wide non-ASCII glyphs are: this system has no C.UTF-8 locale; use "
           "an ASCII ramp";
  }
  if (facts->space || is_no_break_space(code)) {
    return name + " is a space (blank is the background); use visible characters";
  }
  if (facts->width == 2) {
    return name + " '" + glyph + "' takes two terminal cells" + use_single_width;
  }
  if (facts->width != 1) {
    return name +
           " takes no terminal cell of its own (a combining, format or invisible character)" +
           use_single_width;
  }
  return std::nullopt;
}

bool valid_name(std::string_view name) {
  return !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
  });
}

}  // namespace

LuminanceRamp::LuminanceRamp(std::string name, std::vector<std::string> glyphs, std::string source)
    : name_(std::move(name)), glyphs_(std::move(glyphs)), source_(std::move(source)) {
  if (glyphs_.empty()) {
    throw std::invalid_argument("a ramp needs glyphs");
  }
  code_points_.reserve(glyphs_.size());
  for (const std::string& glyph : glyphs_) {
    code_points_.push_back(code_point(glyph));
  }
}

bool LuminanceRamp::ascii_only() const {
  return std::all_of(glyphs_.begin(), glyphs_.end(),
                     [](const std::string& glyph) { return glyph.size() == 1; });
}

std::string LuminanceRamp::joined() const {
  std::string text;
  for (const std::string& glyph : glyphs_) {
    text += glyph;
  }
  return text;
}

namespace {

// A ramp file's line checked: UTF-8, without control characters but tab. `at` starts messages.
void check_ramp_line(std::string_view line, const std::string& at) {
  std::vector<std::string> characters;
  if (const auto bad = split_code_points(line, characters)) {
    throw InputError(at + "invalid UTF-8 (byte " +
                     hex_byte(static_cast<unsigned char>(line[*bad])) +
                     "); save the file as UTF-8");
  }
  for (const std::string& character : characters) {
    if (is_control(code_point(character)) && character != "\t") {
      throw InputError(at + "control character " +
                       hex_byte(static_cast<unsigned char>(character.back())) +
                       " is not allowed; remove it");
    }
  }
}

// The glyphs of a `glyphs = ...` line's `value`, checked.
std::vector<std::string> ramp_glyphs(std::string_view value, const std::string& at) {
  std::vector<std::string> list;
  split_code_points(value, list);
  if (std::any_of(list.begin(), list.end(),
                  [](const std::string& glyph) { return glyph == " " || glyph == "\t"; })) {
    throw InputError(at +
                     "glyphs must not include spaces or tabs (blank is the background; "
                     "a comment must start its own line)");
  }
  for (const std::string& glyph : list) {
    // ASCII is fine: its controls, space and tab are refused above.
    if (const auto problem = glyph.size() > 1 ? glyph_problem(glyph) : std::nullopt) {
      throw InputError(at + *problem);
    }
  }
  if (list.size() < 2 || list.size() > kMaxRampGlyphs) {
    throw InputError(at + "a ramp needs 2 to " + std::to_string(kMaxRampGlyphs) + " glyphs, got " +
                     std::to_string(list.size()));
  }
  return list;
}

}  // namespace

LuminanceRamp parse_ramp(std::string_view text, const std::string& default_name,
                         const std::string& source) {
  const std::string where = "ramp file " + in_quotes(source);
  std::string name = default_name;
  std::optional<std::vector<std::string>> glyphs;
  std::size_t line_number = 0;
  std::size_t name_line = 0;
  std::size_t glyphs_line = 0;
  for (const std::string_view line : text_lines(text)) {
    ++line_number;
    const std::string at = where + ", line " + std::to_string(line_number) + ": ";

    check_ramp_line(line, at);
    const std::string_view content = trimmed(line);
    if (content.empty() || content.front() == '#') {
      continue;
    }
    const auto equals = content.find('=');
    if (equals == std::string_view::npos) {
      throw InputError(at + "expected 'name = ...' or 'glyphs = ...', got " + in_quotes(content));
    }
    const std::string_view key = trimmed(content.substr(0, equals));
    const std::string_view value = trimmed(content.substr(equals + 1));
    const auto once = [&at, &key, line_number](std::size_t& seen) {
      if (seen != 0) {
        throw InputError(at + in_quotes(key) + " is given twice (first on line " +
                         std::to_string(seen) + "); keep one");
      }
      seen = line_number;
    };
    if (key == "name") {
      once(name_line);
      if (!valid_name(value)) {
        throw InputError(at + "name " + in_quotes(value) +
                         " must be 1 to 64 of a-z, 0-9, '-' and '_'");
      }
      name = value;
    } else if (key == "glyphs") {
      once(glyphs_line);
      glyphs = ramp_glyphs(value, at);
    } else {
      throw InputError(at + "unknown key " + in_quotes(key) + " (expected name or glyphs)");
    }
  }
  if (!glyphs) {
    throw InputError(where + " has no 'glyphs = ...' line, dimmest glyph first");
  }
  if (!valid_name(name)) {
    throw InputError(where + " needs a 'name = ...' line (1 to 64 of a-z, 0-9, '-' and '_')");
  }
  return {name, std::move(*glyphs), source};
}

LuminanceRamp load_ramp_file(const std::filesystem::path& path) {
  const std::string text = read_small_file(path, kMaxRampFileBytes, "ramp file");
  return parse_ramp(text, path.stem().string(), path.string());
}

RampLibrary::RampLibrary(std::vector<LuminanceRamp> ramps) : ramps_(std::move(ramps)) {}

std::size_t RampLibrary::find(std::string_view name) const {
  const auto found = std::find_if(ramps_.begin(), ramps_.end(), [name](const LuminanceRamp& ramp) {
    return ramp.name() == name;
  });
  return static_cast<std::size_t>(found - ramps_.begin());
}

std::size_t RampLibrary::add(LuminanceRamp ramp) {
  const std::size_t index = find(ramp.name());
  if (index < ramps_.size()) {
    ramps_[index] = std::move(ramp);
    return index;
  }
  ramps_.push_back(std::move(ramp));
  return ramps_.size() - 1;
}

}  // namespace donut
