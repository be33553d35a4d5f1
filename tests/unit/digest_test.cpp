// SPDX-License-Identifier: MIT
// The pictures do not change by accident: a digest of a few --dump frames per mode. The text
// mode's are those of the program before sub-cell modes came (the frames were compared byte for
// byte); the other modes' pictures are checked by their properties in modes_test.cpp. A change
// that alters a picture on purpose updates these, and says why: the colour cases changed when
// the colour block modes put a cell's top row in its background (no seams in xterm) and the
// palettes came to be interpolated in OKLCh; the monochrome block modes' when the 4x4 Bayer
// dither gave way to blue noise (its grain finer, with no checkers or bricks); colour braille's
// when its dots were lifted onto a background to read as bright as half blocks; the colour cases
// (256 colours) again when the levels came to be dithered between the two nearest xterm colours.

#include <gtest/gtest.h>

#include <clocale>
#include <cstdint>
#include <sstream>
#include <string>

#include "donut/app/headless.hpp"
#include "donut/colour/palette.hpp"

namespace donut {
namespace {

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char byte : text) {
    hash ^= static_cast<unsigned char>(byte);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

struct Case {
  RenderMode mode;
  int width, height, frames;
  double radius;
  const char* palette;
  std::uint64_t digest;
};

std::uint64_t digest_of(const Case& c) {
  const LuminanceRamp classic("classic",
                              {".", ",", "-", "~", ":", ";", "=", "!", "*", "#", "$", "@"}, "t");
  Options options;
  options.run = kRunDump;
  options.width = c.width;
  options.height = c.height;
  options.frames = c.frames;
  options.start.major_radius = c.radius;
  options.start.mode = c.mode;
  options.start.palette = find_palette(c.palette);
  std::ostringstream out;
  run_dump(options, RampLibrary({classic}), out);
  return fnv1a(out.str());
}

TEST(Digest, FramesOfEveryModeAreAsTheyWere) {
  const std::string previous = std::setlocale(LC_CTYPE, nullptr);
  std::setlocale(LC_CTYPE, "C.UTF-8");
  const Case cases[] = {
      {RenderMode::Text, 80, 24, 1, 2.0, "off", 0xdb7d6c39b7ff04e5ULL},
      {RenderMode::Text, 80, 24, 45, 2.0, "off", 0xc24b658ba75fdaebULL},
      {RenderMode::Text, 200, 60, 100, 3.0, "off", 0x221b63d5c561821ULL},
      {RenderMode::Half, 80, 24, 45, 2.0, "off", 0x43e5791e62fac11ULL},
      {RenderMode::Half, 80, 24, 45, 2.0, "amber", 0x85538ab4a295e33bULL},
      {RenderMode::Quadrant, 80, 24, 45, 2.0, "off", 0xff38dcc14d9b621cULL},
      {RenderMode::Quadrant, 120, 40, 200, 1.5, "gray", 0x85b226442692a9f7ULL},
      {RenderMode::Sextant, 80, 24, 45, 2.0, "off", 0xe233ba6c4a2b2510ULL},
      {RenderMode::Sextant, 80, 24, 45, 2.0, "ice", 0xece89c9c3c56544bULL},
      {RenderMode::Braille, 80, 24, 45, 2.0, "off", 0x785755e261c6685bULL},
      {RenderMode::Braille, 200, 60, 300, 4.0, "ice", 0xc7796bc6aa1add06ULL},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(digest_of(c), c.digest)
        << mode_spec(c.mode).name << " " << c.width << "x" << c.height << " frame " << c.frames
        << " R " << c.radius << " " << c.palette << ": 0x" << std::hex << digest_of(c);
  }
  std::setlocale(LC_CTYPE, previous.c_str());
}

}  // namespace
}  // namespace donut
