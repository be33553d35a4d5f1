// SPDX-License-Identifier: MIT
#pragma once

#include <string_view>

#include "donut/frame/cell_frame.hpp"
#include "donut/frame/composers.hpp"
#include "donut/render/raster.hpp"
#include "donut/scene/render_mode.hpp"

namespace donut {

using Composer = void (*)(const Raster&, const CompositionStyle&, CellFrame&);

// How a mode (a row of render_modes()) turns its pixels into cells: the frame layer's half of the
// mode table, one row per mode in the same order.
struct ModeDrawing {
  RenderMode mode;
  Composer compose;
  std::string_view glyphs;  // what it draws with, for the help and the README
  // Whether a cell carries two colours (a glyph and its background): where it does not, the view
  // asks for no background pairs, which would leave fewer levels on terminals short of pairs.
  bool two_colours;
};

const ModeDrawing& mode_drawing(RenderMode mode);

}  // namespace donut
