#!/usr/bin/env python3
"""Braille reads as bright as half blocks: donut-tui in xterm with DejaVu Sans Mono
(scripts/screenshots) in half mode and in braille mode at the same settings and in colour, and the
mean brightness (luma) of the donut's region in each: the cells either picture draws in. Braille's
dots cover about a fifth of a cell; drawn in the cell's shade alone, the picture read at about a
fifth of the half blocks'.

    brightness_check.py SCREENSHOTS_SCRIPT DONUT_TUI [COLOUR]

Exit 77 (skipped) when Xvfb, xterm or ImageMagick is missing."""

import os
import subprocess
import sys
import tempfile

from seams_check import can_shoot, load_ppm

SIZE = (100, 30)
ANGLES = "0.9,0.3,0.4"
# Braille's mean over half blocks' mean: within this of 1.
TOLERANCE = 0.15


def cell_means(width, height, pixels, columns, rows):
    """Each cell's mean luma, row by row, without the status line's row."""
    cell_width, cell_height = width // columns, height // rows
    means = []
    for row in range(rows - 1):
        for column in range(columns):
            total = 0.0
            for y in range(row * cell_height, (row + 1) * cell_height):
                i = 3 * (y * width + column * cell_width)
                for x in range(cell_width):
                    j = i + 3 * x
                    total += 0.2126 * pixels[j] + 0.7152 * pixels[j + 1] + 0.0722 * pixels[j + 2]
            means.append(total / (cell_width * cell_height))
    return means


def main():
    if len(sys.argv) not in (3, 4):
        raise SystemExit(__doc__)
    script, program = sys.argv[1:3]
    colour = sys.argv[3] if len(sys.argv) == 4 else "amber"
    if not can_shoot():
        return 77
    with tempfile.TemporaryDirectory() as folder:
        settings = ["%s:%s:%dx%d:%s" % (mode, colour, SIZE[0], SIZE[1], ANGLES)
                    for mode in ("half", "braille")]
        subprocess.run([script, "--binary", program, folder, *settings], check=True,
                       stdout=subprocess.DEVNULL, timeout=600)
        half, braille = (cell_means(*load_ppm(os.path.join(folder, "%s-%s-%dx%d.png"
                                                           % (mode, colour, *SIZE))), *SIZE)
                         for mode in ("half", "braille"))
    region = [i for i in range(len(half)) if half[i] > 1 or braille[i] > 1]
    if not region:
        print("no donut in the screenshots")
        return 1
    half_mean = sum(half[i] for i in region) / len(region)
    braille_mean = sum(braille[i] for i in region) / len(region)
    ratio = braille_mean / half_mean
    print("%s at %dx%d, over %d cells: half %.1f, braille %.1f, braille / half %.2f (1 +- %.2f)"
          % (colour, SIZE[0], SIZE[1], len(region), half_mean, braille_mean, ratio, TOLERANCE))
    return 0 if abs(ratio - 1) <= TOLERANCE else 1


if __name__ == "__main__":
    sys.exit(main())
