// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>
#include <png.h>

#include <cstdint>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "donut/colour/palette.hpp"
#include "donut/files/png.hpp"
#include "donut/frame/composers.hpp"
#include "donut/frame/frame_renderer.hpp"
#include "donut/frame/picture.hpp"
#include "donut/frame/snapshot.hpp"
#include "donut/ramps/ramp_search.hpp"
#include "donut/scene/model.hpp"
#include "temp_dir.hpp"

namespace donut {
namespace {

namespace fs = std::filesystem;

// The PNG in `bytes` read back by libpng as 8-bit RGB, or an empty image.
RgbImage decoded(const std::string& bytes) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()) == 0) {
    return {};
  }
  image.format = PNG_FORMAT_RGB;
  RgbImage out{static_cast<int>(image.width), static_cast<int>(image.height), {}};
  out.pixels.resize(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, out.pixels.data(), 0, nullptr) == 0) {
    return {};
  }
  return out;
}

int pixel_at(const RgbImage& image, int x, int y) {
  const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                             static_cast<std::size_t>(x));
  return image.pixels[i] << 16 | image.pixels[i + 1] << 8 | image.pixels[i + 2];
}

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Png, ReadsBackAsTheImageItWasMadeFrom) {
  RgbImage image{3, 2, {}};
  for (int i = 0; i < 18; ++i) {
    image.pixels.push_back(static_cast<std::uint8_t>(i * 14));
  }
  const std::string png = encode_png(image);
  ASSERT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
  const RgbImage back = decoded(png);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.pixels, image.pixels);
  EXPECT_TRUE(encode_png(RgbImage{}).empty()) << "nothing to encode";
  EXPECT_TRUE(encode_png(RgbImage{2, 2, {1, 2, 3}}).empty()) << "too few bytes";
}

// A drawn frame of 40x12 cells in `mode` and `palette`.
struct Drawn {
  Model model;
  FrameRenderer renderer;
  const CellFrame& frame;
  Drawn(RenderMode mode, std::size_t palette)
      : model(start(mode, palette), {40, 12, 2.0}),
        frame(renderer.render(model, built_in_ramp(), palette != kPaletteOff)) {}
  static DonutState start(RenderMode mode, std::size_t palette) {
    DonutState state;
    state.mode = mode;
    state.palette = palette;
    state.paused = true;
    state.angles = {0.9, 0.3, 0.4};
    return state;
  }
};

// What the picture shows for a pixel of `cell`, drawn by its glyph or not, through `levels`
// (none: no palette), worked out from the Cell's documentation.
int wanted_colour(const Cell& cell, bool drawn, RenderMode mode,
                  const std::vector<PaletteColour>& levels) {
  const auto colour = [&levels](std::int16_t shade) {
    return levels[palette_level(static_cast<std::uint8_t>(shade), levels.size())].value;
  };
  if (levels.empty()) {
    if (!drawn) {
      return 0;
    }
    return mode == RenderMode::Text ? cell.foreground * 0x010101 : 0xFFFFFF;
  }
  if (!drawn) {
    return cell.background >= 0 ? colour(cell.background) : 0;
  }
  // No foreground on a background: reverse video, the glyph in the terminal's background.
  return cell.foreground >= 0 ? colour(cell.foreground) : 0;
}

TEST(Png, TheSnapshotsPictureIsTheFrameInItsColours) {
  const testing::TempDir dir;
  const std::size_t amber = find_palette("amber");
  const std::vector<PaletteColour> amber_levels =
      palette_colours(colour_palettes()[amber], ColourDepth::Direct);
  for (const RenderMode mode : {RenderMode::Text, RenderMode::Half, RenderMode::Braille}) {
    for (const std::size_t palette : {kPaletteOff, amber}) {
      const Drawn drawn(mode, palette);
      const std::vector<PaletteColour> levels =
          palette == kPaletteOff ? std::vector<PaletteColour>{} : amber_levels;
      const std::time_t when =
          1'700'000'000 + static_cast<int>(mode) * 10 + static_cast<std::time_t>(palette);
      const SnapshotSaved saved =
          save_snapshot(drawn.frame, mode, palette, ColourDepth::Indexed, dir.path(), when);
      fs::path png_file = saved.text_file;
      png_file.replace_extension(".png");
      const RgbImage picture = decoded(contents(png_file));
      ASSERT_EQ(picture.width, 40 * kPictureCellWidth);
      ASSERT_EQ(picture.height, 12 * kPictureCellHeight);
      const ModeSpec& spec = mode_spec(mode);
      const int wide = kPictureCellWidth / spec.pixels_wide;
      const int tall = kPictureCellHeight / spec.pixels_tall;
      int checked = 0;
      for (int y = 0; y < 12; ++y) {
        for (int x = 0; x < 40; ++x) {
          const Cell& cell = drawn.frame.at(x, y);
          // The middle of each of the mode's pixels in the cell.
          for (int r = 0; r < spec.pixels_tall; ++r) {
            for (int c = 0; c < spec.pixels_wide; ++c) {
              const auto bit = static_cast<unsigned>(r * spec.pixels_wide + c);
              const bool drawn_pixel = (pixels_drawn(cell.glyph, mode) >> bit & 1U) != 0;
              const int px = x * kPictureCellWidth + c * wide + wide / 2;
              const int py = y * kPictureCellHeight + r * tall + tall / 2;
              EXPECT_EQ(pixel_at(picture, px, py), wanted_colour(cell, drawn_pixel, mode, levels))
                  << static_cast<int>(mode) << " " << palette << " at cell " << x << "," << y;
              checked += drawn_pixel ? 1 : 0;
            }
          }
        }
      }
      EXPECT_GT(checked, 20) << static_cast<int>(mode) << " " << palette;
    }
  }
}

}  // namespace
}  // namespace donut
