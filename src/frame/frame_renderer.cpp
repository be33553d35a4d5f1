// SPDX-License-Identifier: MIT
#include "donut/frame/frame_renderer.hpp"

#include "donut/frame/mode_drawing.hpp"

namespace donut {

const Raster& FrameRenderer::rasterize(const Model& model) {
  if (raster_.geometry() != model.viewport()) {
    raster_.resize(model.viewport());
  }
  const ShapeLayers drawing = model.layers();
  // The torus's rasterizer clears the raster itself; the grid and mesh rasterizers draw over it.
  if (drawing.layers[0].cloud == nullptr) {
    raster_.clear();
  }
  for (int k = 0; k < drawing.count; ++k) {
    const ShapeLayer& layer = drawing.layers[static_cast<std::size_t>(k)];
    if (layer.cloud != nullptr) {
      rasterizer_.draw(*layer.cloud, model.angles(), layer.scene, raster_);
    } else if (layer.mesh != nullptr) {
      triangles_.draw(*layer.mesh, kMeshDrawnRadius, model.angles(), layer.scene, raster_);
    } else {
      grid_rasterizer_.draw(*layer.grid, layer.cull_back_faces, model.angles(), layer.scene,
                            raster_);
    }
  }
  return raster_;
}

const CellFrame& FrameRenderer::render(const Model& model, const LuminanceRamp& ramp, bool colour,
                                       bool backgrounds) {
  mode_drawing(model.state().mode).compose(rasterize(model), {&ramp, colour, backgrounds}, frame_);
  return frame_;
}

}  // namespace donut
