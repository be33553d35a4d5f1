// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace donut {

// A luminance ramp: glyphs from dimmest to brightest. Each glyph is one UTF-8 encoded code point.
class LuminanceRamp {
 public:
  LuminanceRamp(std::string name, std::vector<std::string> glyphs, std::string source);

  const std::string& name() const { return name_; }
  const std::vector<std::string>& glyphs() const { return glyphs_; }
  // Where it came from: a file path, or kBuiltInSource.
  const std::string& source() const { return source_; }
  std::size_t size() const { return glyphs_.size(); }
  bool ascii_only() const;
  std::string joined() const;

  // [0, 1] spread evenly over the ramp; anything lit at or below 0 gets the dimmest glyph.
  std::size_t level_for(float illumination) const {
    if (!(illumination > 0.0F)) {
      return 0;
    }
    if (illumination >= 1.0F) {
      return glyphs_.size() - 1;
    }
    const auto level = static_cast<std::size_t>(illumination * static_cast<float>(glyphs_.size()));
    return level < glyphs_.size() ? level : glyphs_.size() - 1;
  }
  const std::string& glyph_for(float illumination) const {
    return glyphs_[level_for(illumination)];
  }
  char32_t code_point_for(float illumination) const {
    return code_points_[level_for(illumination)];
  }

 private:
  std::string name_;
  std::vector<std::string> glyphs_;
  std::vector<char32_t> code_points_;  // the glyphs decoded, for the cell frame
  std::string source_;
};

inline constexpr std::size_t kMaxRampFileBytes = std::size_t{64} * 1024;
inline constexpr std::size_t kMaxRampGlyphs = 256;
inline constexpr std::string_view kRampFileExtension = ".ramp";

// Parses a ramp file's text:
//   # comment
//   name = classic
//   glyphs = .,-~:;=!*#$@
// `name` defaults to `default_name`; a UTF-8 byte order mark and CRLF line ends are accepted.
// Throws InputError with `source` and the line in the message.
LuminanceRamp parse_ramp(std::string_view text, const std::string& default_name,
                         const std::string& source);

// Reads and parses a ramp file; its stem is the default name.
LuminanceRamp load_ramp_file(const std::filesystem::path& path);

// Ramps in the order Tab steps through them (see ramp_search.hpp for where they come from).
class RampLibrary {
 public:
  RampLibrary() = default;
  explicit RampLibrary(std::vector<LuminanceRamp> ramps);

  const std::vector<LuminanceRamp>& ramps() const { return ramps_; }
  std::size_t size() const { return ramps_.size(); }
  const LuminanceRamp& operator[](std::size_t index) const { return ramps_[index]; }
  // The index of the ramp called `name`, or size() when there is none.
  std::size_t find(std::string_view name) const;
  // Adds a ramp, replacing one of the same name; returns its index.
  std::size_t add(LuminanceRamp ramp);

 private:
  std::vector<LuminanceRamp> ramps_;
};

}  // namespace donut
