// SPDX-License-Identifier: MIT
#include "donut/frame/snapshot.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <optional>
#include <string_view>

#include "donut/colour/palette.hpp"
#include "donut/files/png.hpp"
#include "donut/files/unique_fd.hpp"
#include "donut/files/write_all.hpp"
#include "donut/frame/ansi_frame.hpp"
#include "donut/frame/picture.hpp"
#include "donut/text/printable.hpp"

namespace donut {
namespace {

namespace fs = std::filesystem;

// donut-1, donut-2, ... after donut itself: enough for a key held down for a while.
constexpr int kMostSuffixes = 1000;

// Creates `path`, which must not exist yet, holding `text`; returns 0 or the errno that stopped
// it (EEXIST when the name is taken), having removed what it made.
int write_new_file(const fs::path& path, std::string_view text) {
  UniqueFd file(::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOCTTY | O_CLOEXEC, 0666));
  if (!file.valid()) {
    return errno;
  }
  int error = write_all(file.get(), text);
  if (file.reset() != 0 && error == 0) {
    error = errno;
  }
  if (error != 0) {
    ::unlink(path.c_str());
  }
  return error;
}

std::string stem_at(std::time_t when) {
  std::tm local{};
  ::localtime_r(&when, &local);
  std::array<char, 32> stem{};
  std::strftime(stem.data(), stem.size(), "donut-%Y%m%d-%H%M%S", &local);
  return stem.data();
}

}  // namespace

SnapshotSaved save_snapshot(const CellFrame& frame, RenderMode mode, std::size_t palette,
                            ColourDepth depth, const fs::path& directory, std::time_t when) {
  const std::string stem = stem_at(when);
  const std::string text = frame.to_text();
  const std::optional<std::string> coloured =
      palette == kPaletteOff ? std::nullopt : std::optional(to_ansi(frame, palette, depth));
  const std::string png = encode_png(picture_of(frame, mode, palette));
  if (png.empty()) {
    return {"cannot save: the picture could not be made into a PNG", {}};
  }
  for (int suffix = 0; suffix <= kMostSuffixes; ++suffix) {
    const std::string name = suffix == 0 ? stem : stem + "-" + std::to_string(suffix);
    const fs::path text_file = directory / (name + ".txt");
    const fs::path ansi_file = directory / (name + ".ans");
    int error = write_new_file(text_file, text);
    if (error == 0 && coloured) {
      error = write_new_file(ansi_file, *coloured);
      if (error != 0) {
        ::unlink(text_file.c_str());
      }
    }
    if (error == 0) {
      error = write_new_file(directory / (name + ".png"), png);
      if (error != 0) {
        ::unlink(text_file.c_str());
        if (coloured) {
          ::unlink(ansi_file.c_str());
        }
      }
    }
    if (error == EEXIST) {
      continue;
    }
    if (error != 0) {
      const std::string where =
          directory == "." ? "the working directory" : in_quotes(directory.string());
      return {"cannot save in " + where + ": " + std::strerror(error), {}};
    }
    return {"saved " + name + ".txt" + (coloured ? ", .ans" : "") + " and .png", text_file};
  }
  return {"cannot save: every name for " + stem + " is taken", {}};
}

}  // namespace donut
