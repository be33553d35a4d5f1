#include "donut/frame_renderer.hpp"

namespace donut {

const Raster& FrameRenderer::rasterize(const Model& model) {
  if (raster_.geometry() != model.viewport()) {
    raster_.resize(model.viewport());
  }
  rasterizer_.draw(model.cloud(), model.angles(), {model.mapping(), model.state().toward_light},
                   raster_);
  return raster_;
}

const TextFrame& FrameRenderer::render(const Model& model, const LuminanceRamp& ramp) {
  compose_text(rasterize(model), ramp, frame_);
  return frame_;
}

}  // namespace donut
