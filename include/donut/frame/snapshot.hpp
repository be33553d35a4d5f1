// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <ctime>
#include <filesystem>
#include <string>

#include "donut/colour/palette.hpp"
#include "donut/frame/cell_frame.hpp"
#include "donut/scene/render_mode.hpp"

namespace donut {

// What saving a snapshot did: the status line's answer, and the file written (empty when none).
struct SnapshotSaved {
  std::string notice;  // "saved donut-20260512-143005.txt and .png", or "cannot save: <reason>"
  std::filesystem::path text_file;
};

// Saves `frame` (drawn in `mode`) into `directory` as donut-YYYYmmdd-HHMMSS.txt (the local time
// `when`), as --dump writes it; with a palette on (an index into colour_palettes()) the same name
// .ans, as --dump --colour writes it; and the same name .png, the picture as drawn (picture_of in
// picture.hpp). A name already taken gets -1, -2, ... added; nothing is overwritten, and nothing
// is left behind when a file cannot be written in full.
SnapshotSaved save_snapshot(const CellFrame& frame, RenderMode mode, std::size_t palette,
                            ColourDepth depth, const std::filesystem::path& directory,
                            std::time_t when);

}  // namespace donut
