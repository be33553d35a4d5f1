#!/usr/bin/env python3
"""Seams in a real terminal: donut-tui in xterm with DejaVu Sans Mono (scripts/screenshots), in a
block mode, in colour or without (COLOUR off: the dither), and a count of the dark lines one pixel
tall at the cells' top and bottom edges inside the donut (a pixel much darker than the pixels
straight above and below it, both lit). The block glyphs of that font leave a cell's top pixel row
out; drawn carelessly, the terminal's background shows there as a dark line across the donut.

    seams_check.py SCREENSHOTS_SCRIPT DONUT_TUI MODE [COLOUR]

Exit 77 (skipped) when Xvfb, xterm or ImageMagick is missing."""

import os
import shutil
import subprocess
import sys
import tempfile

SIZE = (100, 30)
ANGLES = "0.9,0.3,0.4"
# More than this many seam pixels fails: the screenshots before the fix had about 1500 in half
# mode at 100x30; a handful may stay where the donut's outline cuts a cell's top row.
MOST_SEAM_PIXELS = 40
# Without colour a cell has two colours, and the row the font leaves out takes one of them. Before
# the fix: about 4500 in half and quadrant modes and 1200 in sextant mode (DejaVu has no sextants:
# xterm takes them from another font). Where a two-pixel top row had a drawn pair beside an
# undrawn pair (a pixel and the one above it) a dark dash stayed whichever way, scattered with the
# dither's grain: about 670 in quadrant mode; the top pixels trade places there now. What is left
# is single pixels at the corners of the glyphs, whose edges the font blends (a 9-pixel cell
# splits at 4.5): about 105, 300 and 16 in half, quadrant and sextant modes.
MOST_SEAM_PIXELS_MONOCHROME = 360


def load_ppm(path):
    """The picture at `path` as (width, height, RGB bytes), through ImageMagick."""
    data = subprocess.run(["convert", path, "ppm:-"], capture_output=True, check=True).stdout
    magic, width, height, depth, pixels = data.split(maxsplit=4)
    if magic != b"P6" or depth != b"255":
        raise SystemExit("unexpected PPM from convert: %r %r" % (magic, depth))
    return int(width), int(height), pixels


def can_shoot():
    """Whether the screenshots can be taken here; says what is missing when not."""
    missing = [tool for tool in ("Xvfb", "xterm", "import", "convert") if not shutil.which(tool)]
    if missing or not os.path.exists("/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf"):
        print("SKIPPED: needs xvfb, xterm, imagemagick and fonts-dejavu-core (missing: %s)"
              % (", ".join(missing) or "DejaVu Sans Mono"))
        return False
    return True


def seam_pixels(width, height, pixels, columns, rows):
    """The dark one-pixel lines at cell edges inside the donut: (count, rows of them per edge)."""
    if width % columns or height % rows:
        raise SystemExit("the screenshot is %dx%d, not a whole number of %dx%d cells"
                         % (width, height, columns, rows))
    cell_height = height // rows

    def luma(x, y):
        i = 3 * (y * width + x)
        return 0.2126 * pixels[i] + 0.7152 * pixels[i + 1] + 0.0722 * pixels[i + 2]

    count = 0
    # The picture's rows, without the status line's.
    for y in range(1, (rows - 1) * cell_height - 1):
        if y % cell_height not in (0, cell_height - 1):
            continue
        for x in range(width):
            around = min(luma(x, y - 1), luma(x, y + 1))
            if around > 40 and luma(x, y) < 0.6 * around:
                count += 1
    return count


def main():
    if len(sys.argv) not in (4, 5):
        raise SystemExit(__doc__)
    script, program, mode = sys.argv[1:4]
    colour = sys.argv[4] if len(sys.argv) == 5 else "amber"
    if not can_shoot():
        return 77
    with tempfile.TemporaryDirectory() as folder:
        setting = "%s:%s:%dx%d:%s" % (mode, colour, SIZE[0], SIZE[1], ANGLES)
        subprocess.run([script, "--binary", program, folder, setting], check=True,
                       stdout=subprocess.DEVNULL, timeout=600)
        width, height, pixels = load_ppm(os.path.join(folder, "%s-%s-%dx%d.png"
                                                      % (mode, colour, SIZE[0], SIZE[1])))
        count = seam_pixels(width, height, pixels, *SIZE)
    most = MOST_SEAM_PIXELS_MONOCHROME if colour == "off" else MOST_SEAM_PIXELS
    print("%s %s at %dx%d: %d seam pixels (at most %d)"
          % (mode, colour, SIZE[0], SIZE[1], count, most))
    return 0 if count <= most else 1


if __name__ == "__main__":
    sys.exit(main())
