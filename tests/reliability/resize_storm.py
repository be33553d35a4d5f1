#!/usr/bin/python3
"""Resize storms: donut-tui survives many resizes in quick succession, from 1x1 to 400x150, and
ends with the right picture; tiny sizes show the "too small" message and q still quits.

Usage: resize_storm.py BINARY CASE[,CASE...]|all|list
DONUT_REL_SEED=N replays the random sizes of a failed run (the seed is printed on failure).

The donut does not spin (--rates 0,0,0), so the picture at the end must equal
`donut-tui --dump --size WxH` with the same options, cell for cell.
"""

import os
import random
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rel_lib import (PATIENCE, SUITE, STATUS_START, Tmux, TestFailure, alive,  # noqa: E402
                     check, run_cases, seed)

# Monochrome: the picture is compared with --dump's, which is plain.
ARGS = ["--rates", "0,0,0", "--angles", "0.9,0.3,0.4", "--colour", "off"]
EXTREMES = [(1, 1), (400, 150), (1, 150), (400, 1), (2, 2), (12, 5), (11, 5), (12, 4), (399, 149)]
TOO_SMALL_TEXT = set("too small") | set("q quits") | {" "}


def too_small_rows(width, height):
    """What the too-small screen holds: "too small" and "q quits" centred, as much as fits."""
    rows = [" " * width for _ in range(height)]
    middle = max(0, height // 2 - 1)
    for row, text in ((middle, "too small"), (middle + 1, "q quits")):
        if row < height:
            shown = text[:width]
            column = max(0, (width - len(shown)) // 2)
            rows[row] = (" " * column + shown).ljust(width)[:width]
    return rows


def too_small_problems(screen, width, height):
    """Differences from the too-small screen. The bottom-right cell may stay blank (curses
    cannot always write it without scrolling), and so may a 1-column screen, where the message
    cannot be read anyway; but nothing else may be there."""
    if (screen.width, screen.height) != (width, height):
        return ["the pane is %dx%d" % (screen.width, screen.height)]
    expected = too_small_rows(width, height)
    problems = []
    for r, (got, want) in enumerate(zip(screen.rows, expected)):
        for c, (g, w) in enumerate(zip(got, want)):
            if g != w and not (g == " " and ((r, c) == (height - 1, width - 1) or width == 1)):
                problems.append("cell %d,%d is %r, want %r" % (r, c, g, w))
    return problems


def attribute_problems(t):
    """The too-small screen has no attributes: capture-pane -e shows no SGR sequence."""
    styled = [line for line in t.capture(escapes=True) if "\x1b[" in line]
    return ["drawn with attributes: %r" % line for line in styled]


def wait_picture(t, binary, width, height, context, args=ARGS, timeout=5.0):
    expected = SUITE.dump(binary, width, height, args)
    status = ("PAUSED  " if "--paused" in args else "") + STATUS_START
    try:
        screen = t.wait_screen(lambda s: (s.width, s.height) == (width, height)
                               and s.picture() == expected.picture()
                               and s.last_row.startswith(status), timeout,
                               "the %dx%d picture, the same as --dump --size %dx%d"
                               % (width, height, width, height))
    except TestFailure as failure:
        raise TestFailure("%s %s\n--- expected ---\n%s" % (failure, context, expected.text()))
    return screen


def storm(binary, name, sizes_for, final_sizes, paced, args=ARGS):
    """Runs the program, sends the sizes from sizes_for(rng) and checks each final size."""
    run_seed = seed()
    rng = random.Random(run_seed)
    sizes = sizes_for(rng)
    context = "(DONUT_REL_SEED=%d reproduces)" % run_seed
    with Tmux(name, binary) as t:
        before = t.start_wrapped(args, 80, 24)
        t.wait_donut()
        pid = t.program_pid()
        if paced:
            for width, height in sizes:
                t.resize(width, height)
                time.sleep(rng.choice((0, 0, 0.005, 0.02, 0.05)))
        else:
            t.resize_burst(sizes)
        check(alive(pid) and not t.has_exited(), "donut-tui died in the storm of %d resizes %s"
              % (len(sizes), context))
        for width, height in final_sizes:
            t.resize(width, height)
            if width < 12 or height < 5:
                t.wait_screen(lambda s: (s.width, s.height) == (width, height)
                              and not too_small_problems(s, width, height), 5.0,
                              "'too small' at %dx%d %s" % (width, height, context))
            else:
                wait_picture(t, binary, width, height, context, args)
            check(alive(pid), "donut-tui died at %dx%d %s" % (width, height, context))
        t.type("q")
        rc, screen, problems = t.restore_problems(0, before, contents=False)
        check(not problems, "after the storm and q:\n  " + "\n  ".join(problems), screen)
        print("%s: %d resizes survived, then %s, then q (seed %d)"
              % (name, len(sizes), ", ".join("%dx%d" % s for s in final_sizes), run_seed))


def random_sizes(count):
    def sizes(rng):
        chosen = list(EXTREMES)
        while len(chosen) < count:
            chosen.append(rng.choice([(rng.randint(1, 400), rng.randint(1, 150)),
                                      (rng.randint(1, 14), rng.randint(1, 6)),
                                      (rng.randint(300, 400), rng.randint(100, 150))]))
        rng.shuffle(chosen)
        return chosen
    return sizes


def case_burst(binary):
    """300 resizes as fast as tmux can send them, then the big picture, a tiny one, q."""
    storm(binary, "burst", random_sizes(300), [(400, 150), (5, 2), (100, 30)], paced=False)


def case_paced(binary):
    """120 resizes 0 to 50 ms apart, so some land mid-frame, then the correct picture."""
    storm(binary, "paced", random_sizes(120), [(137, 41), (5, 2), (400, 150)], paced=True)


def case_paused_burst(binary):
    """The same burst while paused, where the program sleeps until something happens."""
    storm(binary, "pausedburst", random_sizes(200), [(400, 150), (3, 3), (90, 28)], paced=False,
          args=ARGS + ["--paused"])


def case_tiny(binary):
    """Every tiny size shows the message and nothing else (no other characters, no attributes),
    and q quits while at 1x1."""
    tiny = [(1, 1), (2, 1), (1, 2), (1, 3), (2, 2), (3, 3), (8, 2), (9, 1), (9, 2), (11, 4),
            (11, 5), (12, 4), (40, 4), (11, 40), (1, 150), (400, 1), (1, 1)]
    with Tmux("tiny", binary) as t:
        before = t.start_wrapped(ARGS, 80, 24)
        t.wait_donut()
        pid = t.program_pid()
        problems = []
        for width, height in tiny:
            t.resize(width, height)
            # Wait for the message as it must be, exactly, without attributes (at 1 column only
            # its corner may be missing); a screen that never gets there fails at the deadline
            # and is reported with what was there.
            try:
                screen = t.wait_screen(lambda s: not too_small_problems(s, width, height)
                                       and not attribute_problems(t), PATIENCE,
                                       "'too small' exactly at %dx%d" % (width, height))
            except TestFailure:
                screen = t.capture()
            found = too_small_problems(screen, width, height) + attribute_problems(t)
            if found:
                problems.append("at %dx%d: %s\n%s" % (width, height, "; ".join(found),
                                                      screen.text()))
        t.resize(12, 5)  # the smallest picture: something other than the message
        t.wait_screen(lambda s: (s.width, s.height) == (12, 5) and not s.contains("too"), 5.0,
                      "a picture at 12x5")
        t.resize(1, 1)
        t.wait_screen(lambda s: (s.width, s.height) == (1, 1), 5.0, "the pane at 1x1")
        time.sleep(0.2)
        check(alive(pid), "donut-tui died at the tiny sizes")
        t.type("q")
        rc, screen, after = t.restore_problems(0, before, contents=False)
        check(not after, "after q at 1x1:\n  " + "\n  ".join(after), screen)
        check(not problems, "%d of %d tiny sizes are drawn wrong:\n%s"
              % (len(problems), len(tiny), "\n".join(problems)))
        print("tiny: %d tiny sizes show the message, q at 1x1 exits 0" % len(tiny))


def case_start_tiny(binary):
    """Started in a 1x1 pane: the message, then the right picture once the pane grows."""
    with Tmux("starttiny", binary) as t:
        before = t.start_wrapped(ARGS, 1, 1)
        t.wait_screen(lambda s: (s.width, s.height) == (1, 1), 5.0, "the pane at 1x1")
        t.resize(3, 2)
        t.wait_screen(lambda s: not too_small_problems(s, 3, 2), 5.0, "'too small' at 3x2")
        t.resize(100, 30)
        wait_picture(t, binary, 100, 30, "(started at 1x1)")
        t.keys("Escape")
        rc, screen, problems = t.restore_problems(0, before, contents=False)
        check(not problems, "after Esc:\n  " + "\n  ".join(problems), screen)


def case_help_storm(binary):
    """Resizes with the help box open, which has its own size arithmetic."""
    with Tmux("helpstorm", binary) as t:
        before = t.start_wrapped(ARGS, 80, 24)
        t.wait_donut()
        pid = t.program_pid()
        t.type("?")
        t.wait_screen(lambda s: s.contains("donut-tui keys"), 3.0, "the help box")
        rng = random.Random(seed())
        t.resize_burst(EXTREMES + [(rng.randint(1, 60), rng.randint(1, 30)) for _ in range(100)],
                       per_command=None)
        t.resize(120, 40)
        t.wait_screen(lambda s: s.width == 120 and s.contains("donut-tui keys"), 5.0,
                      "the help box at 120x40")
        check(alive(pid), "donut-tui died resizing with the help open")
        t.keys("Escape")
        wait_picture(t, binary, 120, 40, "(after the help)")
        t.keys("Escape")
        rc, screen, problems = t.restore_problems(0, before, contents=False)
        check(not problems, "after Esc, Esc:\n  " + "\n  ".join(problems), screen)


CASES = {
    "burst": case_burst,
    "paced": case_paced,
    "paused_burst": case_paused_burst,
    "tiny": case_tiny,
    "start_tiny": case_start_tiny,
    "help_storm": case_help_storm,
}

if __name__ == "__main__":
    sys.exit(run_cases(CASES, sys.argv, __doc__))
