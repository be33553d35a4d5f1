// SPDX-License-Identifier: MIT
#include "donut/ramps/ramp_search.hpp"

#include <algorithm>
#include <optional>
#include <system_error>
#include <utility>

#include "donut/files/output_file.hpp"
#include "donut/install_paths.hpp"
#include "donut/text/input_error.hpp"
#include "donut/text/printable.hpp"

namespace donut {
namespace {

namespace fs = std::filesystem;

// The first directory of the search path that exists, if any.
std::optional<fs::path> ramp_directory(const fs::path& executable) {
  for (const auto& candidate : ramp_search_path(executable)) {
    std::error_code error;
    if (fs::is_directory(candidate, error)) {
      return candidate;
    }
  }
  return std::nullopt;
}

// The *.ramp files of `directory`, by file name; a directory that cannot be listed is skipped.
std::vector<fs::path> ramp_files_in(const fs::path& directory,
                                    std::vector<SkippedRampFile>& skipped) {
  std::error_code error;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    if (entry.path().extension() == kRampFileExtension) {
      files.push_back(entry.path());
    }
  }
  if (error) {
    skipped.push_back(
        {directory, {}, "cannot list ramps in '" + directory.string() + "': " + error.message()});
    return {};
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Every ramp file of `directory` that loads and has a name of its own; the others skipped.
std::vector<LuminanceRamp> load_ramp_directory(const fs::path& directory,
                                               std::vector<SkippedRampFile>& skipped) {
  std::vector<LuminanceRamp> ramps;
  for (const fs::path& file : ramp_files_in(directory, skipped)) {
    try {
      LuminanceRamp ramp = load_ramp_file(file);
      const auto same = std::find_if(ramps.begin(), ramps.end(), [&ramp](const LuminanceRamp& r) {
        return r.name() == ramp.name();
      });
      if (same != ramps.end()) {
        skipped.push_back({file, ramp.name(),
                           "ramp file '" + file.string() + "' is named '" + ramp.name() +
                               "', as '" + same->source() + "' is; rename one"});
        continue;
      }
      ramps.push_back(std::move(ramp));
    } catch (const InputError& error) {
      skipped.push_back({file, file.stem().string(), error.what()});
    }
  }
  return ramps;
}

// The built-in classic unless a file replaces it, and the files: classic first, then by name.
RampLibrary library_of(std::vector<LuminanceRamp> files) {
  const std::string_view first = built_in_ramp().name();
  if (std::none_of(files.begin(), files.end(),
                   [first](const LuminanceRamp& ramp) { return ramp.name() == first; })) {
    files.push_back(built_in_ramp());
  }
  std::sort(files.begin(), files.end(), [first](const LuminanceRamp& a, const LuminanceRamp& b) {
    return std::make_pair(a.name() != first, a.name()) <
           std::make_pair(b.name() != first, b.name());
  });
  return RampLibrary(std::move(files));
}

// --ramp names a file rather than a ramp of the library (which wins a tie).
bool names_a_file(const std::string& text, const RampLibrary& library) {
  std::error_code error;
  return looks_like_ramp_path(text) ||
         (library.find(text) == library.size() && fs::exists(text, error));
}

}  // namespace

void refuse_overwriting_ramps(const RampLibrary& library, const std::string& option,
                              const std::string& path) {
  if (path.empty()) {
    return;
  }
  for (const LuminanceRamp& ramp : library.ramps()) {
    if (ramp.source() != kBuiltInSource && same_file(path, ramp.source())) {
      throw InputError(option + " " + in_quotes(path) + " is the file of ramp " +
                       in_quotes(ramp.name()) + ", which it would overwrite; name another file");
    }
  }
}

bool looks_like_ramp_path(const std::string& text) {
  return text.find('/') != std::string::npos || fs::path(text).extension() == kRampFileExtension;
}

const LuminanceRamp& built_in_ramp() {
  static const LuminanceRamp ramp(std::string(kBuiltInRampName),
                                  {".", ",", "-", "~", ":", ";", "=", "!", "*", "#", "$", "@"},
                                  std::string(kBuiltInSource));
  return ramp;
}

std::vector<fs::path> ramp_search_path(const fs::path& executable) {
  const fs::path bin = executable.parent_path();
  return {bin / "assets" / "ramps", bin.parent_path() / "share" / "donut-tui" / "ramps",
          fs::path(kInstalledDataDir) / "ramps"};
}

FoundRamps find_ramps(const std::string& asked, const fs::path& executable,
                      const std::string& origin) {
  FoundRamps found;
  const auto directory = ramp_directory(executable);
  found.library = library_of(directory ? load_ramp_directory(*directory, found.skipped)
                                       : std::vector<LuminanceRamp>{});
  if (names_a_file(asked, found.library)) {
    found.asked = found.library.add(load_ramp_file(asked));
    return found;
  }
  found.asked = found.library.find(asked);
  if (found.asked < found.library.size()) {
    return found;
  }
  std::string message = origin + " " + in_quotes(asked);
  const auto skipped = std::find_if(
      found.skipped.begin(), found.skipped.end(),
      [&](const SkippedRampFile& file) { return file.name == asked || file.path.stem() == asked; });
  if (skipped != found.skipped.end()) {
    throw InputError(message.append(": ").append(skipped->reason));
  }
  throw InputError(
      message.append(" is neither a ramp name nor a file; --list-ramps shows the names"));
}

std::string ramp_listing(const FoundRamps& ramps, bool unicode) {
  std::size_t name_width = 0, glyph_width = 0;
  for (const LuminanceRamp& ramp : ramps.library.ramps()) {
    name_width = std::max(name_width, ramp.name().size());
    glyph_width = std::max(glyph_width, ramp.size());
  }
  std::string text;
  for (const LuminanceRamp& ramp : ramps.library.ramps()) {
    std::string line = ramp.name();
    line.resize(name_width + 2, ' ');
    const bool shown = unicode || ramp.ascii_only();
    for (const std::string& glyph : ramp.glyphs()) {
      line += shown || glyph.size() == 1 ? glyph : "?";  // no bytes the locale cannot show
    }
    line.append(glyph_width - ramp.size() + 2, ' ');
    text += line + printable(ramp.source()) + (shown ? "\n" : "  (needs a UTF-8 locale)\n");
  }
  for (const SkippedRampFile& file : ramps.skipped) {
    text += "skipped: " + printable(file.reason) + "\n";
  }
  return text;
}

fs::path current_executable(const fs::path& fallback) {
  std::error_code error;
  auto path = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::absolute(fallback, error) : path;
}

}  // namespace donut
