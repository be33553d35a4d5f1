// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "donut/install_paths.hpp"
#include "donut/ramps/ramp_search.hpp"
#include "donut/text/input_error.hpp"
#include "error_of.hpp"
#include "temp_dir.hpp"

namespace donut {
namespace {

namespace fs = std::filesystem;

using testing::TempDir;

constexpr std::string_view kClassicGlyphs = ".,-~:;=!*#$@";  // donut.c's

bool installed_here() {
  return fs::is_directory(fs::path(kInstalledDataDir) / "ramps");
}

using testing::error_of;

// A build tree in a temporary directory: bin/donut-tui with bin/assets/ramps/ beside it.
class FakeBuild {
 public:
  FakeBuild() { fs::create_directories(ramps()); }
  fs::path executable() const { return dir_.path() / "bin" / "donut-tui"; }
  fs::path ramps() const { return dir_.path() / "bin" / "assets" / "ramps"; }
  fs::path write(const std::string& name, const std::string& content) const {
    return dir_.write((fs::path("bin") / "assets" / "ramps" / name).string(), content);
  }
  const fs::path& root() const { return dir_.path(); }

 private:
  TempDir dir_;
};

TEST(RampSearch, ABinaryOnItsOwnHasTheBuiltInClassic) {
  if (installed_here()) {
    GTEST_SKIP() << "donut-tui is installed here: its ramps would be found";
  }
  const TempDir dir;
  const fs::path alone = dir.path() / "bin" / "donut-tui";  // no assets/ beside it
  const FoundRamps found = find_ramps("classic", alone);
  ASSERT_EQ(found.library.size(), 1U);
  EXPECT_EQ(found.asked, 0U);
  EXPECT_EQ(found.library[0].joined(), kClassicGlyphs);
  EXPECT_EQ(found.library[0].source(), kBuiltInSource);
  EXPECT_TRUE(found.skipped.empty());
  EXPECT_NE(ramp_listing(found, true).find("classic  .,-~:;=!*#$@  built in\n"), std::string::npos)
      << ramp_listing(found, true);

  // It runs with a ramp file too, which joins the built-in one.
  const fs::path mine = dir.write("mine.ramp", "name = mine\nglyphs = .o@\n");
  const FoundRamps with_file = find_ramps(mine.string(), alone);
  ASSERT_EQ(with_file.library.size(), 2U);
  EXPECT_EQ(with_file.library[with_file.asked].name(), "mine");
}

TEST(RampSearch, TheListingSaysWhichRampsNeedAUtf8Locale) {
  const FakeBuild build;
  build.write("blocks.ramp", "glyphs = \u2591\u2592\u2593\n");
  const FoundRamps found = find_ramps("classic", build.executable());
  const std::string without = ramp_listing(found, false);
  EXPECT_NE(without.find("blocks.ramp  (needs a UTF-8 locale)\n"), std::string::npos) << without;
  EXPECT_NE(without.find("blocks   ???  "), std::string::npos) << without;
  EXPECT_TRUE(std::all_of(without.begin(), without.end(), [](char c) {
    return static_cast<unsigned char>(c) < 0x80;
  })) << without;
  EXPECT_NE(ramp_listing(found, true).find("blocks   \u2591\u2592\u2593  "), std::string::npos)
      << ramp_listing(found, true);
  EXPECT_NE(without.find("  built in\n"), std::string::npos) << without;  // ASCII: no note
  EXPECT_EQ(ramp_listing(found, true).find("needs"), std::string::npos)
      << ramp_listing(found, true);
}

TEST(RampSearch, FilesJoinTheBuiltInClassicFirstTheRestByName) {
  const FakeBuild build;
  build.write("zebra.ramp", "glyphs = .z\n");
  build.write("apple.ramp", "glyphs = .a\n");
  build.write("notes.txt", "not a ramp");
  const FoundRamps found = find_ramps("zebra", build.executable());
  ASSERT_EQ(found.library.size(), 3U);
  EXPECT_EQ(found.library[0].name(), "classic");
  EXPECT_EQ(found.library[0].source(), kBuiltInSource);
  EXPECT_EQ(found.library[1].name(), "apple");
  EXPECT_EQ(found.library[2].name(), "zebra");
  EXPECT_EQ(found.asked, 2U);
  EXPECT_TRUE(found.skipped.empty());
}

TEST(RampSearch, AFileNamedClassicReplacesTheBuiltInOne) {
  const FakeBuild build;
  const fs::path file = build.write("mine.ramp", "name = classic\nglyphs = ab\n");
  const FoundRamps found = find_ramps("classic", build.executable());
  ASSERT_EQ(found.library.size(), 1U);
  EXPECT_EQ(found.library[0].joined(), "ab");
  EXPECT_EQ(found.library[0].source(), file.string());
}

// A duplicate name, a FIFO, a bad glyph: each is skipped with its reason, the rest load.
TEST(RampSearch, BadFilesInTheDirectoryAreSkippedWithTheirReasons) {
  const FakeBuild build;
  build.write("a.ramp", "name = same\nglyphs = .a\n");
  const fs::path duplicate = build.write("b.ramp", "name = same\nglyphs = .b\n");
  const fs::path fifo = build.ramps() / "pipe.ramp";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const fs::path wide = build.write("wide.ramp", "glyphs = .\xe6\xbc\xa2#\n");
  build.write("good.ramp", "glyphs = .g\n");

  const FoundRamps found = find_ramps("classic", build.executable());
  ASSERT_EQ(found.library.size(), 3U);  // classic, good, same
  EXPECT_EQ(found.library[found.library.find("same")].joined(), ".a");
  EXPECT_LT(found.library.find("good"), found.library.size());
  ASSERT_EQ(found.skipped.size(), 3U);
  EXPECT_EQ(found.skipped[0].path, duplicate);
  EXPECT_NE(found.skipped[0].reason.find("is named 'same'"), std::string::npos);
  EXPECT_EQ(found.skipped[1].path, fifo);
  EXPECT_NE(found.skipped[1].reason.find("not a regular file"), std::string::npos);
  EXPECT_EQ(found.skipped[2].path, wide);
  EXPECT_NE(found.skipped[2].reason.find("U+6F22"), std::string::npos);

  const std::string listing = ramp_listing(found, true);
  for (const SkippedRampFile& file : found.skipped) {
    EXPECT_NE(listing.find("skipped: " + file.reason + "\n"), std::string::npos) << listing;
    EXPECT_NE(file.reason.find(file.path.string()), std::string::npos) << file.reason;
    EXPECT_EQ(file.reason.find('\n'), std::string::npos) << file.reason;
  }
}

TEST(RampSearch, AnOutputIsNeverOneOfTheRampFiles) {
  const FakeBuild build;
  const fs::path bold = build.write("bold.ramp", "glyphs = .#\n");
  const FoundRamps found = find_ramps("bold", build.executable());
  const std::string said = error_of([&] {
    refuse_overwriting_ramps(found.library, "--record",
                             (build.ramps() / "." / "bold.ramp").string());
  });
  EXPECT_EQ(said, "--record '" + (build.ramps() / "." / "bold.ramp").string() +
                      "' is the file of ramp 'bold', which it would overwrite; name another file");
  EXPECT_NO_THROW(refuse_overwriting_ramps(found.library, "--frame-log",
                                           (build.root() / "times.log").string()));
  EXPECT_NO_THROW(refuse_overwriting_ramps(found.library, "--record", ""));
  // A ramp file named by --ramp, from outside the ramp directory, is in the library too.
  const TempDir elsewhere;
  const fs::path mine = elsewhere.write("mine.ramp", "name = mine\nglyphs = .:-=+*#%@\n");
  const FoundRamps asked = find_ramps(mine.string(), build.executable());
  EXPECT_NE(error_of([&] {
              refuse_overwriting_ramps(asked.library, "--record", mine.string());
            }).find("' is the file of ramp 'mine', which it would overwrite"),
            std::string::npos);
  EXPECT_EQ(bold, build.ramps() / "bold.ramp");
}

TEST(RampSearch, ABrokenClassicFileLeavesTheBuiltInOne) {
  const FakeBuild build;
  build.write("classic.ramp", "glyphs = .\n");  // one glyph: too few
  const FoundRamps found = find_ramps("classic", build.executable());
  ASSERT_EQ(found.library.size(), 1U);
  EXPECT_EQ(found.library[0].source(), kBuiltInSource);
  ASSERT_EQ(found.skipped.size(), 1U);
  EXPECT_NE(found.skipped[0].reason.find("2 to 256 glyphs"), std::string::npos);
}

TEST(RampSearch, ARampAskedForThatIsBadIsAnError) {
  const FakeBuild build;
  build.write("wide.ramp", "glyphs = .\xe6\xbc\xa2#\n");
  const std::string skipped = error_of([&] { find_ramps("wide", build.executable()); });
  EXPECT_EQ(skipped.rfind("--ramp 'wide': ramp file '", 0), 0U) << skipped;
  EXPECT_NE(skipped.find("U+6F22"), std::string::npos) << skipped;
  // A file skipped for its duplicate name is found by its file name too, and says why.
  build.write("smooth.ramp", "glyphs = .s\n");
  build.write("smooth2.ramp", "name = smooth\nglyphs = .t\n");
  const std::string duplicate = error_of([&] { find_ramps("smooth2", build.executable()); });
  EXPECT_NE(duplicate.find("is named 'smooth', as "), std::string::npos) << duplicate;
  const std::string unknown = error_of([&] { find_ramps("nope", build.executable()); });
  EXPECT_NE(unknown.find("neither a ramp name nor a file"), std::string::npos) << unknown;
  const TempDir elsewhere;
  const fs::path bad = elsewhere.write("bad.ramp", "glyphs = .\x01#\n");
  const std::string file = error_of([&] { find_ramps(bad.string(), build.executable()); });
  EXPECT_NE(file.find("control character 0x01"), std::string::npos) << file;
  const std::string missing = error_of(
      [&] { find_ramps((elsewhere.path() / "missing.ramp").string(), build.executable()); });
  EXPECT_NE(missing.find("No such file"), std::string::npos) << missing;
}

// A file named without a directory or the .ramp extension is a file, with the library or
// without it; a ramp of the library wins over a file of the same name.
TEST(RampSearch, ABareFileNameIsAFileUnlessALibraryRampHasThatName) {
  const TempDir dir;
  dir.write("xy", "name = xy\nglyphs = xy\n");
  dir.write("classic", "name = impostor\nglyphs = ab\n");
  struct BackWhenDone {
    fs::path before = fs::current_path();
    ~BackWhenDone() { fs::current_path(before); }
  } back;
  fs::current_path(dir.path());
  const fs::path built = fs::path(DONUT_BUILD_DIR) / "donut-tui";  // assets/ beside it
  const FoundRamps with_library = find_ramps("xy", built);
  EXPECT_EQ(with_library.library[with_library.asked].name(), "xy");
  const FoundRamps library = find_ramps("classic", built);
  EXPECT_EQ(library.library[library.asked].joined(), kClassicGlyphs);
}

TEST(RampSearch, ShippedRampsAreValidAndEnough) {
  const FoundRamps found = find_ramps("classic", fs::path(DONUT_BUILD_DIR) / "donut-tui");
  EXPECT_TRUE(found.skipped.empty()) << ramp_listing(found, true);
  const RampLibrary& library = found.library;
  ASSERT_GE(library.size(), 5U);
  EXPECT_EQ(library[0].name(), "classic");
  EXPECT_EQ(library[0].source(), kBuiltInSource) << "no file replaces the built-in classic";
  std::size_t ascii = 0;
  for (const LuminanceRamp& ramp : library.ramps()) {
    ascii += ramp.ascii_only() ? 1U : 0U;
    EXPECT_GE(ramp.size(), 4U) << ramp.name();
  }
  EXPECT_GE(ascii, 5U) << "enough for Tab in a locale without Unicode";
  // Two Unicode ramps that users expect: block shades and braille dots.
  for (const char* name : {"shades", "dots"}) {
    const std::size_t index = library.find(name);
    ASSERT_LT(index, library.size()) << name;
    EXPECT_FALSE(library[index].ascii_only()) << name;
  }
  EXPECT_EQ(library[library.find("shades")].joined(), "\u00b7\u2591\u2592\u2593\u2588");
}

}  // namespace
}  // namespace donut
