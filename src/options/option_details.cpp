// SPDX-License-Identifier: MIT
#include "donut/options/option_details.hpp"

#include <array>

namespace donut {
namespace {

// In --help's order.
constexpr auto kDetails = std::to_array<OptionDetails>({
    {"--help", "print the options and the keys, and exit"},
    {"--config", "read the settings from FILE instead of the usual config file; FILE must exist"},
    {"--print-config",
     "print the settings (the config file's, then the command line's) as a config file, and exit"},
    {"--rates", "rotation rates about x, y and z in rad/s"},
    {"--angles", "start angles about x, y and z in radians (0,0,0 is face-on)"},
    {"--speed",
     "the speed of every rate, as the digit keys set it: 1 a quarter, 3 half, 5 as the rates say, "
     "7 twice and 9 four times as fast"},
    {"--radius", "the major radius; the tube radius is 1"},
    {"--density", "linear sampling density, times the automatic one"},
    {"--samples",
     "exact sample counts: T around the ring (theta), P around the tube (phi); not with --density"},
    {"--model",
     "draw the triangle mesh in FILE (OBJ, STL, PLY, glTF and the other formats of Open Asset "
     "Import Library), fitted to the screen as the torus is: one more shape, after the others, "
     "that n and N step to and the run starts on unless --shape is given too (see MODEL FILES)"},
    {"--list-ramps", "list the ramps with their glyphs and files, and exit"},
    {"--cell-aspect", "height / width of a terminal cell, so that circles look round"},
    {"--look",
     "a named bundle of the mode, the colour, the light, the ambient, the specular and the ramp; "
     "classic is the seed's picture. The options that set those one by one override it"},
    {"--light", "the direction towards the light, or a preset of the l key by its name"},
    {"--ambient",
     "a fill light from the viewer's side, so that the side the light misses still shows its "
     "shape"},
    {"--specular", "the strength of a specular highlight (Blinn-Phong)"},
    {"--shadows",
     "whether the donut shades itself: where another part of it blocks the light, the ambient fill "
     "alone"},
    {"--projection", "how the donut is projected onto the screen"},
    {"--mode",
     "how finely each cell is drawn: the ramp's glyphs, or blocks or braille of up to 2x4 pixels a "
     "cell (see MODES)"},
    {"--colour",
     "colour the picture by brightness (24-bit where the terminal has it, 256 or 8 colours "
     "otherwise; with --dump, SGR colour sequences); unless a --colour or NO_COLOR says otherwise, "
     "the picture is in fire where the terminal has 256 colours or more (--dump stays plain), and "
     "--colour off gives the monochrome picture"},
    {"--palette",
     "colour the picture by a palette of your own, in place of --colour's: 2 to 16 anchor colours, "
     "dimmest first, joined in OKLCh as the built-in palettes are (in the config file an array, "
     "palette = [\"#201000\", \"#ff8000\", \"#ffffe0\"]); the c key calls it mine"},
    {"--paused", "start paused (--dump and --benchmark move on 1/fps a frame all the same)"},
    {"--no-mouse", "leave the mouse to the terminal (to select text, say): no mouse actions"},
    {"--screensaver",
     "a screensaver: no status line, no help, the rates wander, and any key or click quits (a "
     "resize does not)"},
    {"--tour",
     "move on through a tour of shapes and looks (modes, colours and lights) every SECONDS "
     "seconds, with a transition of a second (with -s or without); --shape or --model keeps the "
     "shape"},
    {"--dump",
     "print one frame and exit: UTF-8 text, exactly H lines of W cells in the --mode asked for, "
     "and with --colour (on the command line: not the config file's) the SGR sequences that colour "
     "it as cat shows it (24-bit when COLORTERM is truecolor or 24bit, else 256 colours); works "
     "with stdout piped"},
    {"--frames", "with --dump: print the Nth frame, N-1 frames (of 1/fps s) after the start"},
    {"--size",
     "with --dump or --benchmark: the frame size, from the smallest terminal that shows a picture"},
    {"--benchmark",
     "render N whole frames headless and print frames per second and the median and "
     "99th-percentile frame time; a run of more than two seconds shows its progress on stderr when "
     "that is a terminal"},
    {"--frame-log",
     "write the time of every frame drawn, in seconds, one per line (to measure pacing); a regular "
     "file, created or emptied (never the config file, the --ramp file or the --record file)"},
    {"--record",
     "record the run to FILE as an asciicast v2 recording (asciinema play FILE replays it): every "
     "byte sent to the terminal but the switches of mouse reports and bracketed paste, and the "
     "resizes; a regular file, created, or replaced once the first frame is drawn (never the "
     "config file or the --ramp file)"},
});

}  // namespace

std::span<const OptionDetails> option_details() {
  return kDetails;
}

std::string_view option_details(std::string_view long_name) {
  for (const OptionDetails& entry : kDetails) {
    if (entry.name == long_name) {
      return entry.text;
    }
  }
  return {};
}

}  // namespace donut
