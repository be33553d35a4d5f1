// SPDX-License-Identifier: MIT
// libFuzzer target: the whole picture path with whatever the command line and the keys allow.
//
// Input: a command line (one argument per line, as in options_fuzz) up to the first NUL byte,
// then one byte per event: a binding from the key table (with a drag of a few cells, for the
// mouse's), a resize (to any size from 0x0 to 96x48, the too-small sizes included), or a time
// step. Each accepted command line is rendered, and
// again after every few events. Checks: no crash or sanitizer report, the frame is exactly the
// viewport's size, every cell is blank or a glyph of the ramp, and the model stays within the
// limits the keys promise.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "donut/frame/frame_renderer.hpp"
#include "donut/input/keys.hpp"
#include "donut/options/options.hpp"
#include "donut/ramps/ramp.hpp"
#include "donut/scene/model.hpp"
#include "donut/scene/sampling.hpp"
#include "fuzz_args.hpp"
#include "fuzz_check.hpp"

namespace {

constexpr std::size_t kMaxEvents = 48;
constexpr int kMaxSide = 96;

const std::vector<donut::LuminanceRamp>& ramps() {
  static const std::vector<donut::LuminanceRamp> library = {
      {"classic", {".", ",", "-", "~", ":", ";", "=", "!", "*", "#", "$", "@"}, "fuzz"},
      {"shades", {"\u2591", "\u2592", "\u2593", "\u2588"}, "fuzz"},
      {"two", {".", "@"}, "fuzz"},
  };
  return library;
}

std::vector<donut::Trigger> all_triggers() {
  std::vector<donut::Trigger> triggers;
  for (const donut::KeyCommand& command : donut::key_table()) {
    for (const donut::KeyBinding& binding : command.bindings) {
      triggers.push_back(binding.trigger);
    }
  }
  return triggers;
}

void check_frame(const donut::CellFrame& frame, const donut::Model& model,
                 const donut::LuminanceRamp& ramp) {
  const donut::ModeSpec& mode = donut::mode_spec(model.state().mode);
  const donut::RasterGeometry viewport = model.viewport();
  DONUT_FUZZ_CHECK(frame.width() * mode.pixels_wide == viewport.width &&
                   frame.height() * mode.pixels_tall == viewport.height);
  for (int y = 0; y < frame.height(); ++y) {
    for (int x = 0; x < frame.width(); ++x) {
      const donut::Cell& cell = frame.at(x, y);
      if (cell.glyph == U' ' || mode.mode != donut::RenderMode::Text) {
        continue;
      }
      bool known = false;
      for (std::size_t level = 0; level < ramp.size(); ++level) {
        known = known || ramp.code_point_for(static_cast<float>(level) /
                                             static_cast<float>(ramp.size())) == cell.glyph;
      }
      DONUT_FUZZ_CHECK(known);
    }
  }
}

void check_model(const donut::Model& model) {
  const donut::DonutState& state = model.state();
  for (double rate : {state.rates.alpha, state.rates.beta, state.rates.gamma}) {
    DONUT_FUZZ_CHECK(std::isfinite(rate) && std::abs(rate) <= donut::kMaxRate + 1e-9);
  }
  for (double angle : {state.angles.alpha, state.angles.beta, state.angles.gamma}) {
    DONUT_FUZZ_CHECK(angle >= 0.0 && angle < donut::kTwoPi);
  }
  DONUT_FUZZ_CHECK(state.major_radius >= donut::kMinMajorRadius - 1e-9 &&
                   state.major_radius <= donut::kMaxMajorRadius + 1e-9);
  DONUT_FUZZ_CHECK(state.density >= donut::kMinDensity && state.density <= donut::kMaxDensity);
  DONUT_FUZZ_CHECK(state.ramp < ramps().size());
  DONUT_FUZZ_CHECK(model.cloud().counts().total() <= donut::kMaxSamples);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const auto split = input.find('\0');
  const std::string_view command_line = input.substr(0, split);
  const std::string_view events =
      split == std::string_view::npos ? std::string_view() : input.substr(split + 1);

  const auto parsed = donut::parse_command_line(donut::fuzz::arguments_from(command_line));
  const auto* options = std::get_if<donut::Options>(&parsed);
  if (options == nullptr) {
    return 0;
  }
  // Keep an execution in milliseconds: big explicit sample counts are the renderer benchmark's
  // business, not the fuzzer's.
  if (options->start.samples && options->start.samples->total() > 200'000) {
    return 0;
  }
  donut::DonutState start = options->start;
  start.ramp %= ramps().size();
  donut::Model model(
      start, {std::min(options->width, 80), std::min(options->height, 40), options->cell_aspect},
      options->fps);
  donut::FrameRenderer renderer;
  donut::ViewState view;
  static const std::vector<donut::Trigger> triggers = all_triggers();

  const auto render = [&] {
    check_model(model);
    const donut::LuminanceRamp& ramp = ramps()[model.state().ramp];
    check_frame(renderer.render(model, ramp), model, ramp);
  };
  render();
  std::size_t count = 0;
  for (std::size_t i = 0; i < events.size() && count < kMaxEvents; ++i, ++count) {
    const auto byte = static_cast<unsigned char>(events[i]);
    if (byte < 0x80U) {
      if (const auto action = donut::action_for(triggers[byte % triggers.size()])) {
        // A drag step of up to 3 cells either way, for the trackball.
        const donut::DragStep drag{byte % 7 - 3, byte / 7 % 7 - 3};
        donut::apply(*action, model, view, ramps().size(), drag);
      }
    } else if (byte < 0xC0U && i + 2 < events.size()) {
      const int width = static_cast<unsigned char>(events[i + 1]) % (kMaxSide + 1);
      const int height = static_cast<unsigned char>(events[i + 2]) % (kMaxSide / 2 + 1);
      model.set_screen({width, height, options->cell_aspect});
      i += 2;
    } else {
      model.advance(static_cast<double>(byte - 0xC0U) / 16.0);
    }
    if (count % 4 == 3) {
      render();
    }
  }
  render();
  return 0;
}
