// SPDX-License-Identifier: MIT
#pragma once

#include "donut/frame/cell_frame.hpp"
#include "donut/ramps/ramp.hpp"
#include "donut/render/grid_rasterizer.hpp"
#include "donut/render/raster.hpp"
#include "donut/render/rasterizer.hpp"
#include "donut/render/triangle_rasterizer.hpp"
#include "donut/scene/model.hpp"

namespace donut {

// The whole picture path, shared by the terminal view, --dump and --benchmark:
// model -> raster (transform, depth test, lighting) -> cells (the mode's composer).
class FrameRenderer {
 public:
  const Raster& rasterize(const Model& model);
  // `colour`: the frame will be shown in colour; `backgrounds`: with background colours too (see
  // CompositionStyle).
  const CellFrame& render(const Model& model, const LuminanceRamp& ramp, bool colour = false,
                          bool backgrounds = true);

  const Raster& raster() const { return raster_; }
  const CellFrame& frame() const { return frame_; }

 private:
  Rasterizer rasterizer_;
  GridRasterizer grid_rasterizer_;
  TriangleRasterizer triangles_;  // for a model's mesh
  Raster raster_;
  CellFrame frame_;
};

}  // namespace donut
