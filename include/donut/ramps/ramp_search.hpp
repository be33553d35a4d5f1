// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "donut/ramps/ramp.hpp"

namespace donut {

// Which ramps there are and which one --ramp asks for: answered here and nowhere else.

inline constexpr std::string_view kBuiltInSource = "built in";
inline constexpr std::string_view kBuiltInRampName = "classic";  // the default --ramp too

// donut.c's ramp, built into the binary: a copy of the binary on its own still runs.
const LuminanceRamp& built_in_ramp();

// Throws InputError when an output (`option`, its `path`; none when empty) is one of the
// library's ramp files: --record and --frame-log never overwrite a ramp.
void refuse_overwriting_ramps(const RampLibrary& library, const std::string& option,
                              const std::string& path);

// Whether --ramp's text is written as a file rather than a name: a '/' in it, or the .ramp
// extension. (A name that is no ramp's is also tried as a file.)
bool looks_like_ramp_path(const std::string& text);

// A ramp file of the ramp directory that was left out, and why.
struct SkippedRampFile {
  std::filesystem::path path;
  std::string name;    // the ramp it would have been (its stem, or the name it gives)
  std::string reason;  // one line that names the file
};

struct FoundRamps {
  RampLibrary library;    // classic first, the rest by name
  std::size_t asked = 0;  // the index of the ramp --ramp names
  std::vector<SkippedRampFile> skipped;
};

// Where the ramp directory may be, in order: next to the executable (the build tree), the share
// directory beside its bin directory (an installed copy, wherever the prefix), the configured
// install path. The first that exists is the one read.
std::vector<std::filesystem::path> ramp_search_path(const std::filesystem::path& executable);

// The built-in classic, joined by every *.ramp file of the ramp directory (a file named classic
// replaces it; a file that cannot be read or parsed, or repeats a name, is skipped with its
// reason), and `asked` resolved: a name of those, or else a ramp file, which joins them. Throws
// InputError, naming `origin` (--ramp, or the config file's line), when `asked` is neither, is a
// bad file, or names a skipped one.
FoundRamps find_ramps(const std::string& asked, const std::filesystem::path& executable,
                      const std::string& origin = "--ramp");

// --list-ramps: one line per ramp (name, glyphs, where it came from), then one per skipped file.
// Without a UTF-8 locale (`unicode` false) a ramp with non-ASCII glyphs says that it needs one,
// and shows those glyphs as '?'.
std::string ramp_listing(const FoundRamps& ramps, bool unicode);

// This process's executable, from /proc/self/exe, or `fallback` when that cannot be read.
std::filesystem::path current_executable(const std::filesystem::path& fallback);

}  // namespace donut
