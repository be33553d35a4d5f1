#pragma once

#include "donut/model.hpp"
#include "donut/ramp.hpp"
#include "donut/raster.hpp"
#include "donut/rasterizer.hpp"
#include "donut/text_frame.hpp"

namespace donut {

// The whole picture path, shared by the terminal view, --dump and --benchmark:
// model -> raster (transform, depth test, lighting) -> text frame (glyphs).
class FrameRenderer {
 public:
  const Raster& rasterize(const Model& model);
  const TextFrame& render(const Model& model, const LuminanceRamp& ramp);

  const Raster& raster() const { return raster_; }
  const TextFrame& frame() const { return frame_; }

 private:
  Rasterizer rasterizer_;
  Raster raster_;
  TextFrame frame_;
};

}  // namespace donut
