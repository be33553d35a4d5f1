#!/usr/bin/python3
"""Checks the block and braille glyph tables against the Unicode character names.

Usage: glyph_names.py [EMULATOR...] GLYPH_TABLE_BINARY

The binary prints "MODE WIDE TALL PATTERN HEX" lines, where bit r * WIDE + c of PATTERN is the
pixel in row r (from the top) and column c (from the left). Each code point's name, from
Python's unicodedata, says which pixels it fills: "QUADRANT UPPER LEFT AND LOWER RIGHT",
"BLOCK SEXTANT-1245" (sextants numbered 1-2 / 3-4 / 5-6 by row), "BRAILLE PATTERN DOTS-1237"
(dots 1-2-3-7 down the left column, 4-5-6-8 down the right), "UPPER HALF BLOCK" and so on.
"""

import subprocess
import sys
import unicodedata

BRAILLE_DOT = {1: (0, 0), 2: (1, 0), 3: (2, 0), 4: (0, 1), 5: (1, 1), 6: (2, 1), 7: (3, 0),
               8: (3, 1)}
QUADRANT = {"UPPER LEFT": (0, 0), "UPPER RIGHT": (0, 1), "LOWER LEFT": (1, 0),
            "LOWER RIGHT": (1, 1)}


def cells_named(name, wide, tall):
    """The (row, column) pixels a character of this name fills in a wide x tall cell."""
    every = {(r, c) for r in range(tall) for c in range(wide)}
    if name == "SPACE":
        return set()
    if name == "FULL BLOCK":
        return every
    halves = {"UPPER HALF BLOCK": lambda r, c: r < tall / 2,
              "LOWER HALF BLOCK": lambda r, c: r >= tall / 2,
              "LEFT HALF BLOCK": lambda r, c: c < wide / 2,
              "RIGHT HALF BLOCK": lambda r, c: c >= wide / 2}
    if name in halves:
        return {cell for cell in every if halves[name](*cell)}
    if name.startswith("QUADRANT "):
        return {QUADRANT[part] for part in name[len("QUADRANT "):].split(" AND ")}
    if name.startswith("BLOCK SEXTANT-"):
        return {divmod(int(digit) - 1, 2) for digit in name[len("BLOCK SEXTANT-"):]}
    if name.startswith("BRAILLE PATTERN DOTS-"):
        return {BRAILLE_DOT[int(digit)] for digit in name[len("BRAILLE PATTERN DOTS-"):]}
    raise ValueError("a name this check does not know: " + name)


def main():
    table = subprocess.run(sys.argv[1:], check=True, capture_output=True, text=True).stdout
    problems, checked = [], 0
    for line in table.splitlines():
        mode, wide, tall, pattern, code = line.split()
        wide, tall, pattern, code = int(wide), int(tall), int(pattern), int(code, 16)
        wanted = {(bit // wide, bit % wide) for bit in range(wide * tall) if pattern >> bit & 1}
        name = unicodedata.name(chr(code), "?")
        try:
            got = cells_named(name, wide, tall)
        except (ValueError, KeyError) as error:
            problems.append("%s pattern %d: U+%04X %s" % (mode, pattern, code, error))
            continue
        if got != wanted:
            problems.append("%s pattern %d: U+%04X is %s" % (mode, pattern, code, name))
        checked += 1
    counts = {"half": 4, "quadrant": 16, "sextant": 64, "braille": 256}
    for mode, count in counts.items():
        seen = sum(1 for line in table.splitlines() if line.split()[0] == mode)
        if seen != count:
            problems.append("%s: %d patterns, expected %d" % (mode, seen, count))
    if problems:
        print("\n".join(problems[:40]))
        return 1
    print("%d patterns match their Unicode names" % checked)
    return 0


if __name__ == "__main__":
    sys.exit(main())
