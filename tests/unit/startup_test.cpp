#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "donut/input_error.hpp"
#include "donut/install_paths.hpp"
#include "donut/options.hpp"
#include "donut/startup.hpp"
#include "temp_dir.hpp"

namespace donut {
namespace {

namespace fs = std::filesystem;

using testing::TempDir;

bool installed_here() {
  return fs::is_directory(fs::path(kInstalledDataDir) / "ramps");
}

TEST(Startup, ABinaryWithoutItsRampsRunsWithARampFileOrSaysWhatIsMissing) {
  if (installed_here()) {
    GTEST_SKIP() << "donut-tui is installed here: its ramps would be found";
  }
  const TempDir dir;
  const fs::path alone = dir.path() / "bin" / "donut-tui";  // no assets/ beside it
  Options options;
  options.ramp = dir.write("mine.ramp", "name = mine\nglyphs = .o@\n").string();
  const RampLibrary ramps = load_ramps(options, alone);
  ASSERT_EQ(ramps.size(), 1U);
  EXPECT_EQ(ramps[options.start.ramp].name(), "mine");

  Options by_name;  // --ramp classic, the default: needs the library
  try {
    load_ramps(by_name, alone);
    ADD_FAILURE() << "found ramps that are not there";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("cannot find the ramp files"), std::string::npos) << message;
    EXPECT_NE(message.find("--ramp FILE"), std::string::npos) << message;
  }
}

// A file named without a directory or the .ramp extension is a file, with the library or
// without it; a ramp of the library wins over a file of the same name.
TEST(Startup, ABareFileNameIsAFileUnlessALibraryRampHasThatName) {
  const TempDir dir;
  dir.write("xy", "name = xy\nglyphs = xy\n");
  dir.write("classic", "name = impostor\nglyphs = ab\n");
  struct BackWhenDone {
    fs::path before = fs::current_path();
    ~BackWhenDone() { fs::current_path(before); }
  } back;
  fs::current_path(dir.path());
  const fs::path built = fs::path(DONUT_BUILD_DIR) / "donut-tui";  // assets/ beside it
  Options bare;
  bare.ramp = "xy";
  const RampLibrary with_library = load_ramps(bare, built);
  EXPECT_EQ(with_library[bare.start.ramp].name(), "xy");
  Options named;
  named.ramp = "classic";
  const RampLibrary library = load_ramps(named, built);
  EXPECT_EQ(library[named.start.ramp].joined(), ".,-~:;=!*#$@");
  if (!installed_here()) {
    Options alone;
    alone.ramp = "xy";
    const RampLibrary just_the_file = load_ramps(alone, dir.path() / "bin" / "donut-tui");
    EXPECT_EQ(just_the_file[alone.start.ramp].name(), "xy");
  }
}

}  // namespace
}  // namespace donut
