// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "donut/ramps/ramp.hpp"
#include "donut/text/input_error.hpp"
#include "error_of.hpp"
#include "temp_dir.hpp"

namespace donut {
namespace {

namespace fs = std::filesystem;

using testing::TempDir;

using testing::error_of;

std::string parse_error(const std::string& text) {
  return error_of([&] { parse_ramp(text, "fallback", "test.ramp"); });
}

TEST(Ramp, ParsesNameAndGlyphsDimmestFirst) {
  const LuminanceRamp ramp = parse_ramp("# a comment\n\nname = dots\nglyphs = .:o@\n", "x", "f");
  EXPECT_EQ(ramp.name(), "dots");
  EXPECT_EQ(ramp.joined(), ".:o@");
  EXPECT_EQ(ramp.size(), 4U);
  EXPECT_TRUE(ramp.ascii_only());
  EXPECT_EQ(ramp.source(), "f");
}

TEST(Ramp, NameDefaultsToTheFileStem) {
  EXPECT_EQ(parse_ramp("glyphs = .:\n", "stem", "f").name(), "stem");
}

TEST(Ramp, AcceptsCrlfAndAByteOrderMark) {
  const LuminanceRamp ramp = parse_ramp("\xEF\xBB\xBFname = crlf\r\nglyphs = .-#\r\n", "x", "f");
  EXPECT_EQ(ramp.name(), "crlf");
  EXPECT_EQ(ramp.joined(), ".-#");
}

TEST(Ramp, KeepsUtf8GlyphsWhole) {
  const LuminanceRamp ramp = parse_ramp("glyphs = ░▒▓█\n", "blocks", "f");
  ASSERT_EQ(ramp.size(), 4U);
  EXPECT_EQ(ramp.glyphs()[0], "░");
  EXPECT_EQ(ramp.glyphs()[3], "█");
  EXPECT_FALSE(ramp.ascii_only());
}

TEST(Ramp, MapsIlluminationEvenlyOntoTheGlyphs) {
  const LuminanceRamp ramp("r", {"a", "b", "c", "d"}, "f");
  EXPECT_EQ(ramp.glyph_for(-1.0F), "a");  // facing away from the light: dimmest, still drawn
  EXPECT_EQ(ramp.glyph_for(0.0F), "a");
  EXPECT_EQ(ramp.glyph_for(0.24F), "a");
  EXPECT_EQ(ramp.glyph_for(0.26F), "b");
  EXPECT_EQ(ramp.glyph_for(0.51F), "c");
  EXPECT_EQ(ramp.glyph_for(0.99F), "d");
  EXPECT_EQ(ramp.glyph_for(1.0F), "d");
  EXPECT_EQ(ramp.glyph_for(1.5F), "d");
  EXPECT_EQ(ramp.level_for(std::numeric_limits<float>::quiet_NaN()), 0U);
  EXPECT_EQ(ramp.level_for(std::numeric_limits<float>::infinity()), 3U);
  EXPECT_EQ(ramp.level_for(3e38F), 3U);
}

TEST(Ramp, RefusesBadText) {
  EXPECT_NE(parse_error("").find("no 'glyphs"), std::string::npos);
  EXPECT_NE(parse_error("# only a comment\n").find("no 'glyphs"), std::string::npos);
  EXPECT_NE(parse_error("glyphs = .\xff#\n").find("line 1: invalid UTF-8 (byte 0xff)"),
            std::string::npos);
  EXPECT_NE(parse_error("name = a\nglyphs = \xC0\xAF\n").find("line 2: invalid UTF-8"),
            std::string::npos);
  EXPECT_NE(parse_error("glyphs = .\x01#\n").find("control character 0x01"), std::string::npos);
  EXPECT_NE(parse_error("glyphs = .\x1b[31m#\n").find("control character 0x1b"), std::string::npos);
  EXPECT_NE(parse_error("glyphs = .\x7f#\n").find("control character 0x7f"), std::string::npos);
  EXPECT_NE(parse_error("glyphs = .\xC2\x9B#\n").find("control character 0x9b"), std::string::npos);
  EXPECT_NE(parse_error("glyphs = . #\n").find("spaces"), std::string::npos);
  EXPECT_NE(parse_error("glyphs = #\n").find("2 to 256 glyphs, got 1"), std::string::npos);
  EXPECT_NE(parse_error("glyphs = " + std::string(300, '#') + "\n").find("got 300"),
            std::string::npos);
  EXPECT_NE(parse_error("colour = red\n").find("unknown key 'colour'"), std::string::npos);
  EXPECT_NE(parse_error("just glyphs\n").find("expected 'name = ...'"), std::string::npos);
  EXPECT_NE(parse_error("name = Bad Name\nglyphs = .#\n").find("name 'Bad Name'"),
            std::string::npos);
  EXPECT_NE(parse_error("glyphs = .#\n").find(""), std::string::npos);  // "fallback" is a fine name
  // Every message names the file and fits on one line.
  for (const std::string& text :
       {std::string(""), std::string("glyphs = .\x01#"), std::string("x")}) {
    const std::string message = parse_error(text);
    EXPECT_NE(message.find("test.ramp"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(Ramp, RefusesBadFiles) {
  const TempDir dir;
  const auto load_error = [](const fs::path& path) {
    return error_of([&] { load_ramp_file(path); });
  };
  EXPECT_NE(load_error(dir.path() / "missing.ramp").find("No such file"), std::string::npos);
  EXPECT_NE(load_error(dir.path()).find("is a directory"), std::string::npos);
  EXPECT_NE(load_error(dir.write("empty.ramp", "")).find("no 'glyphs"), std::string::npos);
  EXPECT_NE(load_error("/dev/null").find("not a regular file"), std::string::npos);
  EXPECT_NE(load_error(dir.write("big.ramp", std::string(kMaxRampFileBytes + 1, '#')))
                .find("larger than 64 KiB"),
            std::string::npos);
  EXPECT_NE(load_error(dir.write("bad.ramp", "glyphs = .\xfe#\n")).find("invalid UTF-8"),
            std::string::npos);
  // Reading /proc/self/mem at offset 0 fails with EIO, even for root.
  EXPECT_NE(load_error("/proc/self/mem").find("cannot be read"), std::string::npos);
  const fs::path fifo = dir.path() / "pipe.ramp";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(load_error(fifo).find("not a regular file"), std::string::npos);
  if (::geteuid() != 0) {  // root reads through permissions
    const fs::path locked = dir.write("locked.ramp", "glyphs = .#\n");
    fs::permissions(locked, fs::perms::none);
    EXPECT_NE(load_error(locked).find("Permission denied"), std::string::npos);
  }
}

TEST(Ramp, LoadsAFileWithItsStemAsDefaultName) {
  const TempDir dir;
  const LuminanceRamp ramp = load_ramp_file(dir.write("mine.ramp", "glyphs = .oO\n"));
  EXPECT_EQ(ramp.name(), "mine");
  EXPECT_EQ(ramp.source(), (dir.path() / "mine.ramp").string());
}

TEST(RampLibrary, AddReplacesByName) {
  RampLibrary library({LuminanceRamp("a", {".", "a"}, "1"), LuminanceRamp("b", {".", "b"}, "2")});
  EXPECT_EQ(library.add(LuminanceRamp("b", {".", "B"}, "3")), 1U);
  EXPECT_EQ(library[1].joined(), ".B");
  EXPECT_EQ(library.add(LuminanceRamp("c", {".", "c"}, "4")), 2U);
  EXPECT_EQ(library.size(), 3U);
}

}  // namespace
}  // namespace donut

namespace donut {
namespace {

TEST(Ramp, RefusesGlyphsThatAreNotOneCellWide) {
  // Wide ones are named and shown: CJK, the emoji donut, a rocket, a ringed planet, a watch, a
  // hot drink (wide symbols among narrow ones).
  for (const auto& [glyph, code] :
       {std::pair{"\xe6\xbc\xa2", "U+6F22"}, std::pair{"\xf0\x9f\x8d\xa9", "U+1F369"},
        std::pair{"\xf0\x9f\x9a\x80", "U+1F680"}, std::pair{"\xf0\x9f\xaa\x90", "U+1FA90"},
        std::pair{"\xe2\x8c\x9a", "U+231A"}, std::pair{"\xe2\x98\x95", "U+2615"}}) {
    const std::string message = parse_error(std::string("glyphs = .") + glyph + "#\n");
    EXPECT_NE(
        message.find(std::string("glyph ") + code + " '" + glyph + "' takes two terminal cells"),
        std::string::npos)
        << message;
  }
  // Zero-width ones are only named, so that the message stays readable: a combining acute, a
  // Devanagari mark, a zero-width joiner, a right-to-left override.
  for (const auto& [glyph, code] :
       {std::pair{"\xcc\x81", "U+0301"}, std::pair{"\xe0\xa4\x81", "U+0901"},
        std::pair{"\xe2\x80\x8d", "U+200D"}, std::pair{"\xe2\x80\xae", "U+202E"}}) {
    const std::string message = parse_error(std::string("glyphs = .") + glyph + "#\n");
    EXPECT_NE(message.find(std::string("glyph ") + code + " takes no terminal cell"),
              std::string::npos)
        << code << ": " << message;
    EXPECT_EQ(message.find(glyph), std::string::npos) << code << " shown raw";
  }
  EXPECT_EQ(parse_ramp("glyphs = \xc2\xb7\xe2\x96\x91\xe2\x96\x88\n", "ok", "t").size(), 3U);
  // Narrow symbols next to those wide ones stay accepted: box drawing, arrows, Greek.
  EXPECT_EQ(parse_ramp("glyphs = \xe2\x94\x80\xe2\x86\x90\xce\xb1\xe2\x97\x8f\n", "ok", "t").size(),
            4U);
}

TEST(Ramp, RefusesAKeyGivenTwice) {
  EXPECT_NE(parse_error("glyphs = .#\nname = a\nglyphs = .o\n")
                .find("line 3: 'glyphs' is given twice (first on line 1)"),
            std::string::npos);
  EXPECT_NE(parse_error("name = a\nname = b\nglyphs = .o\n").find("'name' is given twice"),
            std::string::npos);
}

TEST(Ramp, SaysWhatToDoWithATabOrAnInlineComment) {
  EXPECT_NE(parse_error("glyphs = .o\t#\n").find("spaces or tabs"), std::string::npos);
  EXPECT_NE(parse_error("glyphs = .o# # brighter\n").find("comment must start its own line"),
            std::string::npos);
}

}  // namespace
}  // namespace donut

namespace donut {
namespace {

// The UTF-8 encoding of one code point (the tests name glyphs by code point).
std::string utf8(unsigned code) {
  const auto byte = [](unsigned value) { return static_cast<char>(value); };
  if (code < 0x80U) {
    return {byte(code)};
  }
  if (code < 0x800U) {
    return {byte(0xC0U | (code >> 6U)), byte(0x80U | (code & 0x3FU))};
  }
  if (code < 0x10000U) {
    return {byte(0xE0U | (code >> 12U)), byte(0x80U | ((code >> 6U) & 0x3FU)),
            byte(0x80U | (code & 0x3FU))};
  }
  return {byte(0xF0U | (code >> 18U)), byte(0x80U | ((code >> 12U) & 0x3FU)),
          byte(0x80U | ((code >> 6U) & 0x3FU)), byte(0x80U | (code & 0x3FU))};
}

std::string code_name(unsigned code) {
  char name[16];
  std::snprintf(name, sizeof name, "U+%04X", code);
  return name;
}

std::string glyph_error(unsigned code) {
  return parse_error("glyphs = ." + utf8(code) + "#\n");
}

TEST(Ramp, RefusesEverySpaceSeparatorByName) {
  // Unicode's Zs besides U+0020: glibc counts the three no-break ones (U+00A0, U+2007, U+202F)
  // as graphic, the rest as spaces; U+3000 is wide as well. Then the line and paragraph
  // separators.
  for (const unsigned code :
       {0xA0U, 0x1680U, 0x2000U, 0x2001U, 0x2002U, 0x2003U, 0x2004U, 0x2005U, 0x2006U, 0x2007U,
        0x2008U, 0x2009U, 0x200AU, 0x202FU, 0x205FU, 0x3000U, 0x2028U, 0x2029U}) {
    const std::string message = glyph_error(code);
    EXPECT_NE(message.find("line 1: glyph " + code_name(code) + " is a space"), std::string::npos)
        << code_name(code) << ": " << message;
    EXPECT_EQ(message.find(utf8(code)), std::string::npos) << code_name(code) << " shown raw";
  }
}

TEST(Ramp, RefusesTheSoftHyphenAndPrivateUseByName) {
  EXPECT_NE(glyph_error(0xADU).find("line 1: glyph U+00AD is a soft hyphen"), std::string::npos)
      << glyph_error(0xADU);
  // The first and last of each private-use area, and one inside (a powerline arrow).
  for (const unsigned code :
       {0xE000U, 0xE0B0U, 0xF8FFU, 0xF0000U, 0xFFFFDU, 0x100000U, 0x10FFFDU}) {
    const std::string message = glyph_error(code);
    EXPECT_NE(message.find("line 1: glyph " + code_name(code) + " is a private-use character"),
              std::string::npos)
        << code_name(code) << ": " << message;
    EXPECT_EQ(message.find(utf8(code)), std::string::npos) << code_name(code) << " shown raw";
  }
  // Just outside the areas: refused for what they are (wide, unassigned, not characters); and
  // the soft hyphen's neighbours are accepted.
  for (const unsigned code : {0xF900U, 0xEFFFFU, 0xFFFFEU, 0x10FFFEU, 0x10FFFFU}) {
    const std::string message = glyph_error(code);
    EXPECT_NE(message.find("glyph " + code_name(code)), std::string::npos) << message;
    EXPECT_NE(message.find("terminal cell"), std::string::npos) << message;
  }
  EXPECT_EQ(parse_ramp("glyphs = " + utf8(0xACU) + utf8(0xAEU) + "\n", "ok", "t").size(), 2U);
}

}  // namespace
}  // namespace donut
