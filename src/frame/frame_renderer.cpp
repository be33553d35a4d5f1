// SPDX-License-Identifier: MIT
#include "donut/frame/frame_renderer.hpp"

#include "donut/frame/mode_drawing.hpp"

namespace donut {

const Raster& FrameRenderer::rasterize(const Model& model) {
  if (raster_.geometry() != model.viewport()) {
    raster_.resize(model.viewport());
  }
  if (const Mesh* mesh = model.mesh()) {
    triangles_.draw(*mesh, bounding_radius(model.state().major_radius), model.angles(),
                    model.scene(), raster_);
    return raster_;
  }
  rasterizer_.draw(model.cloud(), model.angles(), model.scene(), raster_);
  return raster_;
}

const CellFrame& FrameRenderer::render(const Model& model, const LuminanceRamp& ramp, bool colour,
                                       bool backgrounds) {
  mode_drawing(model.state().mode).compose(rasterize(model), {&ramp, colour, backgrounds}, frame_);
  return frame_;
}

}  // namespace donut
