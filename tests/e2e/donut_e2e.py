#!/usr/bin/python3
"""End-to-end tests for donut-tui: the real binary in a private tmux server or a pty.

Usage: donut_e2e.py BINARY SCENARIO     run one scenario (exit 0 = pass, 1 = fail)
       donut_e2e.py BINARY all          run every scenario in turn
       donut_e2e.py BINARY list         print the scenario names

Only the Python standard library, pexpect and pyte (Debian's python3-pexpect, python3-pyte).
The tmux servers, screens, waits and processes come from the harness both test suites share,
tests/harness/tmux_harness.py: every tmux command goes to a private server (-L <unique
socket>, -f /dev/null, its own TMUX_TMPDIR) that is killed when the scenario ends, so scenarios
can run in parallel and never touch a user's tmux. Screens are polled for what is expected, with a
generous deadline (harness.PATIENCE), rather than read after fixed sleeps; the only fixed waits
are the ones a property needs ("stays still for 0.5 s"). No scenario holds the program to a
wall-clock limit: how fast it is belongs to bench/run. DONUT_E2E_TIMEOUT_SCALE=3 stretches the
waits on a very slow or loaded machine;
DONUT_E2E_SEED=N replays the random sizes of resize_storm; DONUT_E2E_TMUX names the tmux.
"""

import contextlib
import fcntl
import glob
import json
import math
import os
import random
import re
import select
import signal
import struct
import subprocess
import sys
import tempfile
import termios
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "harness"))
import tmux_harness as harness  # noqa: E402
from tmux_harness import (CLASSIC_GLYPHS, STATUS_START, Screen, TestFailure,  # noqa: E402
                          alive, bounding_rows, check, cpu_ticks, message_problems,
                          nonblank_cells, parse_status, process_state, read_file, run_cases,
                          session_of, stat_fields, wait_gone)

BINARY = None  # set in main()
# The e2e suite's settings: DONUT_E2E_TIMEOUT_SCALE stretches every wait for a screen or a
# process (not the fixed "stays still" intervals); every donut must span 3/4 of the rows unless
# a check says otherwise.
SUITE = harness.Suite("e2e", scale_variable="DONUT_E2E_TIMEOUT_SCALE",
                      tmux_variable="DONUT_E2E_TMUX", seed_variable="DONUT_E2E_SEED",
                      command_timeout=10, start_timeout=3.0, min_height=0.75)
wait_until = SUITE.wait_until
donut_problems = SUITE.donut_problems


class Tmux(harness.Tmux):
    """A private tmux server holding one session, "e2e", with one pane."""

    def __init__(self, name):
        super().__init__(SUITE, name, BINARY)

    def wait_status(self, predicate, timeout=2.0, what="a status line"):
        def ok(screen):
            status = parse_status(screen.last_row)
            return status is not None and predicate(status)
        screen = self.wait_screen(ok, timeout, what)
        return screen, parse_status(screen.last_row)

    def check_restored(self, expected_rc, how, wrapper_lines=()):
        """After the program ended: exit code, tty modes, normal screen, visible cursor.

        wrapper_lines: other lines the wrapper shell itself may print (bash reports a child
        killed by SIGTERM with "Terminated").
        """
        rc, screen, problems = self.exit_problems(expected_rc,
                                                  may_remain=lambda row: row in wrapper_lines)
        alternate = self.display("#{alternate_on}")
        cursor = self.display("#{cursor_flag}")
        if alternate != "0":
            problems.append("still on the alternate screen (alternate_on=%s)" % alternate)
        if cursor != "1":
            problems.append("the cursor is still hidden (cursor_flag=%s)" % cursor)
        check(not problems, "after %s:\n  " % how + "\n  ".join(problems), screen)


# ---------------------------------------------------------------------------------------------
# Scenarios


SCENARIOS = {}


def scenario(name):
    def register(function):
        SCENARIOS[name] = function
        return function
    return register


def list_ramps():
    """(name, glyphs) pairs from --list-ramps."""
    return SUITE.list_ramps(BINARY)


def ramp_names():
    return [name for name, _ in list_ramps()]


def all_ramp_glyphs():
    return set("".join(glyphs for _, glyphs in list_ramps()))


@scenario("launch")
def launch():
    with Tmux("launch") as t:
        t.start_wrapped([], 80, 24)
        started = time.monotonic()
        screen = t.wait_donut()
        elapsed = time.monotonic() - started
        check(screen.width == 80 and screen.height == 24,
              "pane is %dx%d, want 80x24" % (screen.width, screen.height))
        check(screen.last_row.startswith(STATUS_START),
              "the last row should be the status line starting with 'x ', got %r"
              % screen.last_row, screen)
        check(t.display("#{alternate_on}") == "1", "the program is not on the alternate screen")
        check(t.display("#{cursor_flag}") == "0", "the cursor is visible while the donut runs")
        print("donut after %.2f s, %d cells" % (elapsed, len(nonblank_cells(screen.picture()))))


@scenario("spins")
def spins():
    with Tmux("spins") as t:
        t.start_wrapped([], 80, 24)
        first = t.wait_donut(min_height=0)
        second = t.wait_screen(lambda s: s.picture() != first.picture(), harness.PATIENCE,
                               "the picture to change")
        check(not donut_problems(second, min_height=0),
              "second frame: %s" % donut_problems(second, min_height=0), second)


def picture_moves(t, within=2.0):
    """True when the picture changes within `within` seconds (at least harness.PATIENCE,
    scaled): returns as soon as it does."""
    first = t.capture().picture()
    deadline = time.monotonic() + harness.patient(within) * SUITE.scale
    while time.monotonic() < deadline:
        time.sleep(0.1)
        if t.capture().picture() != first:
            return True
    return False


@scenario("pause")
def pause():
    with Tmux("pause") as t:
        t.start_wrapped([], 80, 24)
        t.wait_donut(min_height=0)
        t.type(" ")
        t.wait_status(lambda s: s["paused"], what="PAUSED in the status line")
        time.sleep(0.3)
        first = t.capture()
        time.sleep(0.5)
        second = t.capture()
        check(first == second, "paused, but two captures 0.5 s apart differ:\n" + first.text(),
              second)
        check(second.last_row.startswith("PAUSED"), "status line lacks PAUSED: %r"
              % second.last_row, second)
        t.type(" ")
        screen, _ = t.wait_status(lambda s: not s["paused"], what="PAUSED to go away")
        check("PAUSED" not in screen.last_row, "PAUSED still shown", screen)
        check(picture_moves(t), "after the second space the picture does not move",
              t.capture())


@scenario("step")
def step():
    with Tmux("step") as t:
        t.start_wrapped(["--paused"], 80, 24)
        before = t.wait_donut()
        time.sleep(0.3)
        check(t.capture() == before, "--paused: the picture moves", t.capture())
        t.type(".")
        stepped = settled_change(t, before, "'.' to change the picture")
        check(stepped.last_row.startswith("PAUSED"), "'.' unpaused the program", stepped)
        time.sleep(0.5)
        later = t.capture()
        check(later == stepped, "after one '.' the picture keeps changing:\n" + stepped.text(),
              later)
        t.type(".")
        again = settled_change(t, later, "a second '.' to change the picture")
        time.sleep(0.5)
        check(t.capture() == again, "after the second '.' the picture keeps changing",
              t.capture())


def tab_cycle(t, names):
    screen, status = t.wait_status(lambda s: s["ramp"], what="'ramp NAME' in the status line")
    first_name = status["ramp"]
    first_picture = screen.picture()
    t.keys("Tab")
    try:
        screen2, status2 = t.wait_status(lambda s: s["ramp"] and s["ramp"] != first_name,
                                         what="Tab to change the ramp name")
    except TestFailure as failure:
        raise TestFailure("Tab did not change the ramp (%r; --list-ramps: %s)\n%s"
                          % (first_name, ", ".join(names), failure))
    check(status2["ramp"] in names, "ramp %r after Tab is not one of --list-ramps %s"
          % (status2["ramp"], names), screen2)
    check(screen2.picture() != first_picture, "Tab changed the name but not the glyphs", screen2)
    t.keys("BTab")
    screen3, status3 = t.wait_status(lambda s: s["ramp"] == first_name,
                                     what="Shift-Tab to go back to ramp %r" % first_name)
    check(screen3.picture() == first_picture,
          "after Tab, Shift-Tab the picture is not the first one again", screen3)
    return status2["ramp"]


@scenario("tab_ramps")
def tab_ramps():
    names = ramp_names()
    check(len(names) >= 2, "need at least two ramps to test Tab; --list-ramps shows only %s"
          % (names or "none"))
    with Tmux("tab") as t:
        t.start_wrapped(["--paused"], 100, 30)
        t.wait_donut(glyphs=all_ramp_glyphs())
        tab_cycle(t, names)


@scenario("tab_ramp_file")
def tab_ramp_file():
    """Tab with a second ramp given as a file, independent of the ramps that ship."""
    with Tmux("tabfile") as t:
        path = os.path.join(t.dir, "e2e-letters.ramp")
        with open(path, "w") as ramp:
            ramp.write("name = e2e-letters\nglyphs = abcdefghijkl\n")
        names = ramp_names() + ["e2e-letters"]
        t.start_wrapped(["--paused", "--ramp", path], 100, 30)
        letters = set("abcdefghijkl")
        screen = t.wait_donut(glyphs=letters)
        check(parse_status(screen.last_row)["ramp"] == "e2e-letters",
              "--ramp FILE did not start with that ramp", screen)
        other = tab_cycle(t, names)
        t.keys("Tab")
        screen, status = t.wait_status(lambda s: s["ramp"] == other, what="Tab again")
        problems = donut_problems(screen, glyphs=CLASSIC_GLYPHS) if other == "classic" else []
        check(not problems, "after Tab to classic: %s" % problems, screen)


@scenario("skipped_ramps")
def skipped_ramps():
    """A copy of the binary beside a ramp directory with bad files (a FIFO, a duplicate name, a
    wide glyph) starts with the rest; Tab goes round the built-in classic and the good files
    only, which are what --list-ramps lists, and it names the skipped ones."""
    with Tmux("skipped") as t:
        ramps = os.path.join(t.dir, "tree", "assets", "ramps")
        os.makedirs(ramps)
        files = {"good.ramp": "glyphs = abcd\n", "one.ramp": "name = same\nglyphs = .1\n",
                 "two.ramp": "name = same\nglyphs = .2\n", "wide.ramp": "glyphs = .\u6f22#\n"}
        for name, text in files.items():
            with open(os.path.join(ramps, name), "w", encoding="utf-8") as ramp:
                ramp.write(text)
        os.mkfifo(os.path.join(ramps, "pipe.ramp"))
        t.binary = os.path.join(t.dir, "tree", "donut-tui")
        subprocess.run(["cp", BINARY, t.binary], check=True)
        listing = subprocess.run([t.binary, "--list-ramps"], stdout=subprocess.PIPE,
                                 encoding="utf-8", timeout=10, check=True).stdout
        skipped = [line for line in listing.splitlines() if line.startswith("skipped: ")]
        check(len(skipped) == 3 and all(any(name in line for line in skipped)
                                        for name in ("pipe.ramp", "two.ramp", "wide.ramp")),
              "--list-ramps does not name the three skipped files:\n" + listing)
        names = SUITE.list_ramps(t.binary)
        check([name for name, _ in names] == ["classic", "good", "same"],
              "--list-ramps lists %r" % names)
        t.start_wrapped(["--paused"], 100, 30)
        t.wait_donut()
        seen = []
        for _ in range(4):
            _, status = t.wait_status(lambda s: s["ramp"] and s["ramp"] not in seen[-1:],
                                      what="the next ramp after %r" % seen)
            seen.append(status["ramp"])
            t.keys("Tab")
        check(seen == ["classic", "good", "same", "classic"],
              "Tab went round %r, not classic, good, same" % seen)


@scenario("help")
def help_box():
    with Tmux("help") as t:
        t.start_wrapped([], 100, 30)
        t.wait_donut(min_height=0)
        t.type("?")
        screen = t.wait_screen(lambda s: s.contains("donut-tui keys"), 2.0,
                               "the help box titled 'donut-tui keys'")
        for text in ("pause or resume", "quit"):
            check(screen.contains(text), "the help does not list %r" % text, screen)
        t.type("?")
        t.wait_screen(lambda s: not s.contains("donut-tui keys") and not s.contains("pause or"),
                      2.0, "'?' to hide the help")
        t.type("?")
        t.wait_screen(lambda s: s.contains("donut-tui keys"), 2.0, "the help again")
        t.keys("Escape")
        t.wait_screen(lambda s: not s.contains("donut-tui keys"), 2.0,
                      "Esc to close the help")
        t.round_trip("Esc")
        check(not t.has_exited(), "Esc with the help shown quit the program")
        screen = t.capture()
        check(not donut_problems(screen, min_height=0),
              "after Esc closed the help: %s" % donut_problems(screen, min_height=0), screen)
        check(picture_moves(t), "after Esc closed the help the donut does not move", screen)
        t.keys("Escape")
        t.check_restored(0, "Esc without the help")


@scenario("escape_then_key")
def escape_then_key():
    """Esc and another key sent at once (one tmux command, one write): both count, whether the
    other key is a sequence curses knows (Shift-Tab, ESC [ Z) or a second Esc."""
    names = ramp_names()
    with Tmux("escape_then_key") as t:
        t.start_wrapped(["--paused"], 100, 30)
        t.wait_status(lambda s: s["ramp"] == names[0], what="the first ramp")
        t.type("?")
        t.wait_screen(lambda s: s.contains("donut-tui keys"), 2.0, "the help")
        t.keys("Escape", "BTab")
        t.wait_screen(lambda s: not s.contains("donut-tui keys")
                      and (parse_status(s.last_row) or {}).get("ramp") == names[-1], 2.0,
                      "Esc to close the help and Shift-Tab to go to the last ramp, %r" % names[-1])
        t.type("?")
        t.wait_screen(lambda s: s.contains("donut-tui keys"), 2.0, "the help again")
        t.keys("Escape", "Escape")
        t.check_restored(0, "Esc Esc with the help open (the first closes it, the second quits)")


@scenario("hud")
def hud():
    with Tmux("hud") as t:
        t.start_wrapped(["--paused"], 100, 30)
        t.wait_status(lambda s: True, what="the status line")
        t.type("i")
        hidden = t.wait_screen(lambda s: s.last_row == "", 2.0, "'i' to hide the status line")
        check(not donut_problems(hidden, status_row=False),
              "without status line: %s" % donut_problems(hidden, status_row=False), hidden)
        t.type("i")
        t.wait_status(lambda s: s["paused"], what="'i' to show the status line again")
    with Tmux("nohud") as t:
        t.start_wrapped(["--no-hud", "--paused"], 100, 30)
        screen = t.wait_donut(status_row=False)
        time.sleep(0.3)
        screen = t.capture()
        check(screen.last_row == "", "--no-hud shows a last row %r" % screen.last_row, screen)
        check(not screen.contains("? help"), "--no-hud shows the status text", screen)
        t.type("i")
        t.wait_status(lambda s: True, what="'i' to show the status line under --no-hud")


@scenario("look_key")
def look_key():
    """v wears the next look, V the one before: the status line names it (and shows its mode)
    until a setting changes."""
    with Tmux("look_key") as t:
        t.start_wrapped(["--paused"], 160, 40)
        t.wait_status(lambda s: True, what="the status line")
        t.type("v")
        t.wait_screen(lambda s: "look classic" in s.last_row and " text " in s.last_row, 2.0,
                      "'v' to wear classic, the first look")
        t.type("v")
        t.wait_screen(lambda s: "look glacier" in s.last_row and "quadrant" in s.last_row, 2.0,
                      "'v' again to wear glacier")
        t.type("V")
        t.wait_screen(lambda s: "look classic" in s.last_row, 2.0, "'V' back to classic")
        t.type("l")
        t.wait_screen(lambda s: "look" not in s.last_row, 2.0,
                      "another light: classic no longer named")


def styled_cells(line):
    """(glyph, foreground, intensity, background) per cell of a line captured with escapes
    (tmux capture -e).

    foreground and background: None for the terminal's own, 0-255 otherwise (30-37 and 90-97
    as 0-15), or (red, green, blue) for direct colour; intensity: False, True (bold) or "dim"."""
    cells, colours, bold, at = [], [None, None], False, 0  # colours: foreground, background
    while at < len(line):
        if line.startswith("\x1b[", at):
            end = line.index("m", at)
            codes = [int(c) if c else 0 for c in line[at + 2:end].split(";")]
            at = end + 1
            while codes:
                code = codes.pop(0)
                bright = 8 if code >= 90 else 0
                layer, kind = divmod(code - (90 if bright else 30), 10)  # 30-39 fg, 40-49 bg
                if code == 0:
                    colours, bold = [None, None], False
                elif code in (1, 2, 22):
                    bold = {1: True, 2: "dim", 22: False}[code]
                elif layer not in (0, 1) or (bright and kind > 7):
                    continue
                elif kind <= 7:
                    colours[layer] = kind + bright
                elif kind == 9:
                    colours[layer] = None
                elif kind == 8 and codes[:1] in ([5], [2]):
                    # 5;N: a colour number; 2;R;G;B: direct colour.
                    colours[layer] = codes[1] if codes[0] == 5 else tuple(codes[1:4])
                    del codes[:2 if codes[0] == 5 else 4]
            continue
        cells.append((line[at], colours[0], bold, colours[1]))
        at += 1
    return cells


def picture_cells(lines):
    """The styled cells of a capture's picture (the last row is the status line)."""
    return [cell for line in lines[:-1] for cell in styled_cells(line)]


def uncoloured(lines):
    return all(foreground is None and background is None
               for _, foreground, _, background in picture_cells(lines))


def colour_problems(lines, brightness):
    """What is wrong with the colours of a picture: every glyph coloured, on the terminal's
    own background, by a colour whose `brightness` (a number, or None for a colour that must not
    appear) rises with the glyph's place on the classic ramp, using at least three colours. At
    256 colours a shade is dithered between two neighbouring colours, so neighbouring glyphs may
    share one: the dimmest and the brightest colour of a glyph each rise."""
    ramp = ".,-~:;=!*#$@"
    seen = {}
    for glyph, foreground, intensity, background in picture_cells(lines):
        if background is not None:
            return ["%r drawn on background %s" % (glyph, background)]
        if glyph == " ":
            continue
        level = brightness(foreground, intensity)
        if level is None:
            return ["%r drawn in colour %s %s" % (glyph, foreground, intensity)]
        seen.setdefault(ramp.index(glyph), set()).add(level)
    if len({level for levels in seen.values() for level in levels}) < 3:
        return ["fewer than three colours: %s" % seen]
    ranks = sorted(seen)
    return ["glyph %r is brighter than %r but has a dimmer colour (%s vs %s)"
            % (ramp[b], ramp[a], seen[b], seen[a])
            for a, b in zip(ranks, ranks[1:])
            if min(seen[b]) < min(seen[a]) or max(seen[b]) < max(seen[a])]


def luma(red, green, blue):
    return 0.2126 * red + 0.7152 * green + 0.0722 * blue  # Rec. 709 weights


def xterm_luma(foreground, intensity):
    """The luma of xterm colour 16-255, None for anything else."""
    if not isinstance(foreground, int) or not 16 <= foreground <= 255 or intensity:
        return None
    if foreground >= 232:
        return luma(*[8 + 10 * (foreground - 232)] * 3)
    steps = [0, 95, 135, 175, 215, 255]
    cube = foreground - 16
    return luma(steps[cube // 36], steps[cube // 6 % 6], steps[cube % 6])


def direct_amber(foreground, intensity):
    """The luma of a direct (24-bit) colour that is warm (red >= green >= blue, as amber is),
    None for anything else."""
    if not isinstance(foreground, tuple) or intensity:
        return None
    red, green, blue = foreground
    return luma(red, green, blue) if red >= green >= blue and red > blue else None


def direct_cool(foreground, intensity):
    """The luma of a direct colour that is cool (blue and green at least red, as ice is), None
    for anything else."""
    if not isinstance(foreground, tuple) or intensity:
        return None
    red, green, blue = foreground
    return luma(red, green, blue) if blue >= red and green >= red and blue > red else None


# Test terminals: direct colour as ncurses-term's xterm-direct256 has it (below 256 a colour
# number is a palette index, above it 0xRRGGBB), and one with only 8 colour pairs.
TEST_TERMINFO = r"""donut-direct|xterm with direct colour,
	colors#0x1000000, pairs#0x10000, RGB,
	setaf=\E[%?%p1%{256}%<%t38;5;%p1%d%e38\:2\:\:%p1%{65536}%/%d\:%p1%{256}%/%{255}%&%d\:%p1%{255}%&%d%;m,
	setab=\E[%?%p1%{256}%<%t48;5;%p1%d%e48\:2\:\:%p1%{65536}%/%d\:%p1%{256}%/%{255}%&%d\:%p1%{255}%&%d%;m,
	use=xterm-256color,
donut-8pairs|screen with 8 colour pairs,
	pairs#8, use=screen,
donut-256-8pairs|xterm-256color with 8 colour pairs,
	pairs#8, use=xterm-256color,
"""


def eight_colour_gray(foreground, intensity):
    """Dim, normal and bold white: the 8-colour grays that show on any dark background."""
    return {(7, "dim"): 0, (7, False): 1, (7, True): 2}.get((foreground, intensity))


def eight_colour_hues(lines, hues):
    """Problems when a picture in 8 colours uses colours outside `hues` (by number)."""
    used = {foreground for glyph, foreground, _, _ in picture_cells(lines) if glyph != " "}
    return [] if used and used <= set(hues) else ["colours %s, not within %s" % (used, hues)]


def press_c_for(t, name):
    """Presses c and waits for the status line to name palette `name`; returns the capture
    with its escapes."""
    t.type("c")
    t.wait_status(lambda s: s["colour"] == name, what="'c' to reach " + name)
    return t.capture(escapes=True)


@scenario("idle_after_key")
def idle_after_key():
    """Paused, a key that changes a setting shows it for 3 s; afterwards the program must sleep
    again, also with the status line hidden and in a terminal too small to draw in."""
    for name, args, size, keys in (("no_hud", ["--paused", "--no-hud"], (100, 30), ["c"]),
                                   ("too_small", ["--paused"], (100, 30), ["o"])):
        with Tmux("idle_" + name) as t:
            t.start_wrapped(args, *size)
            t.wait_donut(status_row="--no-hud" not in args)
            pid = t.program_pid()
            for key in keys:
                t.type(key)
            if name == "too_small":
                t.resize(10, 4)
            time.sleep(3.5)  # the featured field's 3 s, and a little more
            before = cpu_ticks(pid)
            time.sleep(1.0)
            busy = (cpu_ticks(pid) - before) / os.sysconf("SC_CLK_TCK")
            check(busy < 0.05, "%s: paused, but %.0f%% CPU over 1 s after the key's 3 s"
                  % (name, busy * 100), t.capture())


def answered(t, keys, predicate, what, limit=None):
    """Types `keys` and waits for a status line for which predicate(status) is true; returns
    the seconds that took, to print. `limit` is not held against the program (how fast it answers
    is for bench/run): the wait fails only at the harness's generous deadline."""
    del limit  # kept so that callers that name one still run
    sent = time.monotonic()
    t.type(keys)
    t.wait_status(predicate, harness.PATIENCE, what)
    return time.monotonic() - sent


def frame_times(path):
    with open(path) as log:
        return [float(line) for line in log if line.strip()]


# How long a changed setting stays featured on the status line (the program's own 3 s).
FEATURED_SECONDS = 3.0


@scenario("resume_after_key")
def resume_after_key():
    """Paused, a key that features a setting for 3 s (o), then space: the donut resumes at once,
    not when the 3 s are over, and the keys after it show at once too. Also with the help open.
    Judged on the program's own clock (--frame-log): the frames of the resumed spin start less
    than the featured 3 s after the frame that answered 'o'."""
    for name, opening in (("plain", ""), ("help", "?")):
        with Tmux("resume_" + name) as t:
            log = os.path.join(t.dir, "frames")
            t.start_wrapped(["--paused", "--frame-log", log], 100, 30)
            t.wait_status(lambda s: s["paused"], what="PAUSED")
            if opening:
                t.type(opening)
                t.wait_screen(lambda s: s.contains("donut-tui keys"), harness.PATIENCE,
                              "the help")
            t.type("o")
            t.wait_status(lambda s: s["projection"] == "ortho", what="'o' to show ortho")
            answered(t, " ", lambda s: not s["paused"], "space after 'o' (%s)" % name)
            answered(t, "XXX", lambda s: s["alpha"] == "1.80", "X X X after resuming (%s)" % name)
            if not opening:
                check(picture_moves(t), "resumed, but the picture does not move", t.capture())
            t.type("q")
            check(t.exit_code() == 0, "q after resuming: exit %d" % t.exit_code())
            times = frame_times(log)
            # The spin: the frames at the end, 1/30 s apart (well under half a second each).
            gaps = [b - a for a, b in zip(times, times[1:])]
            spin = len(gaps)
            while spin > 0 and gaps[spin - 1] < 0.5:
                spin -= 1
            check(spin <= len(gaps) - 3, "%s: no spin after space: frames at %s"
                  % (name, times[:40]))
            waited = gaps[spin - 1] if spin > 0 else 0.0  # no pause at all before the spin
            check(waited < FEATURED_SECONDS,
                  "%s: the spin began %.2f s after the frame before it, as if space had waited "
                  "for the featured 3 s to pass" % (name, waited))
            print("%s: the spin began %.2f s after the frame answering 'o'" % (name, waited))


def right_after_a_frame(t, timeout=3.0):
    """Waits for the picture to change: a frame has just been drawn."""
    first = t.capture().picture()
    t.wait_screen(lambda s: s.picture() != first, timeout, "the next frame")


def extra_frames(times, period):
    """How many frames in `times` came between the paced ones, `period` apart."""
    paced = math.floor((times[-1] - times[0]) / period + 0.5) + 1
    return len(times) - paced


@scenario("low_fps_keys")
def low_fps_keys():
    """At --fps 1 a key or a resize is drawn at once, not at the next frame: each adds a frame
    between the paced ones (the frame log has more frames than one a second); so too with every
    rate 0, when only keys draw."""
    with Tmux("lowfps") as t:
        log = os.path.join(t.dir, "frames")
        t.start_wrapped(["--fps", "1", "--frame-log", log], 100, 30)
        t.wait_donut(min_height=0)
        answers = 0
        for key, projection in (("o", "ortho"), ("o", "persp"), ("o", "ortho")):
            right_after_a_frame(t)
            answered(t, key, lambda s, p=projection: s["projection"] == p,
                     "'%s' (%s) at 1 fps" % (key, projection))
            answers += 1
        right_after_a_frame(t)
        t.resize(120, 36)
        t.wait_screen(lambda s: s.width == 120 and s.height == 36
                      and s.last_row.startswith(STATUS_START)
                      and not donut_problems(s, min_height=0), harness.PATIENCE,
                      "the picture redrawn for 120x36 with its status line")
        answers += 1
        right_after_a_frame(t)
        t.type("q")
        check(t.exit_code() == 0, "q at 1 fps: exit %d" % t.exit_code())
        times = frame_times(log)
        extra = extra_frames(times, 1.0)
        # A key that comes just as a paced frame is due is answered by that frame: one may merge.
        check(extra >= answers - 1, "at 1 fps %d frames over %.1f s: %d between the paced ones, "
              "want one for each of the %d keys and resizes: they waited for the next frame"
              % (len(times), times[-1] - times[0], extra, answers))
        print("1 fps: %d frames over %.1f s, %d drawn for keys and the resize"
              % (len(times), times[-1] - times[0], extra))
    with Tmux("lowfps_still") as t:
        t.start_wrapped(["--fps", "1", "--rates", "0,0,0"], 100, 30)
        t.wait_donut(min_height=0)
        elapsed = answered(t, "o", lambda s: s["projection"] == "ortho",
                           "'o' at 1 fps with every rate 0")
        print("1 fps, rates 0: 'o' shown after %.0f ms" % (elapsed * 1000))


@scenario("still_sleeps")
def still_sleeps():
    """Nothing moving costs nothing: with every rate 0 (key 0, rates stepped back to 0, or
    --rates 0,0,0) no frame is drawn until a key, as when paused: the frame log has a gap of
    the whole wait, and the program uses no CPU meanwhile."""
    zero = lambda s: (s["alpha"], s["beta"], s["gamma"]) == ("0.00", "0.00", "0.00")  # noqa: E731
    for name, args, keys in (("key_0", [], "0"), ("stepped", ["--rates", "0,0,0.6"], "zzz"),
                             ("rates_0", ["--rates", "0,0,0"], "")):
        with Tmux("still_" + name) as t:
            log = os.path.join(t.dir, "frames")
            t.start_wrapped(["--frame-log", log, *args], 100, 30)
            t.wait_donut(min_height=0)
            pid = t.program_pid()
            t.type(keys)
            t.wait_status(zero, what="every rate 0.00")
            time.sleep(0.5)
            before = cpu_ticks(pid)
            time.sleep(2.0)
            busy = (cpu_ticks(pid) - before) / os.sysconf("SC_CLK_TCK")
            t.type("i")
            t.wait_screen(lambda s: s.last_row == "", 2.0, "'i' to hide the status line")
            t.type("q")
            t.check_restored(0, "q")
            times = frame_times(log)
            gaps = [b - a for a, b in zip(times, times[1:])]
            longest = max(gaps, default=0.0)
            check(longest >= 2.0, "%s: every rate 0, but frames were drawn while nothing moved "
                  "(%d frames, the longest gap %.3f s, want one of the 2.5 s waited)"
                  % (name, len(times), longest))
            check(busy < 0.05, "%s: every rate 0, but %.0f%% CPU over 2 s" % (name, busy * 100))
            print("%s: %d frames, the longest gap %.2f s, %.0f%% CPU while still"
                  % (name, len(times), longest, busy * 100))


@scenario("tall_terminal")
def tall_terminal():
    """A terminal taller than the largest frame (1000 rows): drawn in its top 1000 rows (what
    curses is told, so that it allocates no more), the status line on the last of them, the
    rows below blank."""
    with Tmux("tall") as t:
        t.start_wrapped(["--paused"], 60, 1100)
        screen = t.wait_screen(lambda s: s.height == 1100 and "PAUSED" in s.rows[999], 5.0,
                               "PAUSED on row 1000 of 60x1100")
        others = [r + 1 for r, row in enumerate(screen.rows) if "PAUSED" in row and r != 999]
        check(not others, "the status line is also on rows %s" % others, screen)
        below = [r + 1 for r, row in enumerate(screen.rows[1000:], 1000) if row.strip()]
        check(not below, "rows below the 1000 drawn in are not blank: %s" % below[:5], screen)


@scenario("colour")
def colour():
    """Colour by default where the terminal has 256 colours and NO_COLOR is unset (in fire);
    plain with NO_COLOR, with 8 colours or with --colour off; c steps through the palettes."""
    for prefix, args, why in ((["TERM=screen-256color", "NO_COLOR=1"], [], "NO_COLOR is set"),
                              (["TERM=screen"], [], "the terminal has 8 colours"),
                              (["TERM=screen-256color"], ["--colour", "off"], "--colour off")):
        with Tmux("plain") as t:
            t.start_wrapped(["--paused"] + args, 100, 30, prefix=prefix)
            t.wait_donut()
            plain = t.capture(escapes=True)
            check(uncoloured(plain), "%s, but the picture is coloured:\n%s"
                  % (why, "\n".join(plain)))
    with Tmux("colour") as t:
        t.start_wrapped(["--paused"], 100, 30, prefix=["TERM=screen-256color"])
        t.wait_donut()
        lines = t.capture(escapes=True)
        check(not uncoloured(lines) and not colour_problems(lines, xterm_luma),
              "256 colours and no NO_COLOR: the picture should be in fire: %s\n%s"
              % (colour_problems(lines, xterm_luma), "\n".join(lines)))
        for names in (("green",), ("ansi",), ("off",), ("gray", "amber", "ice", "fire")):
            for name in names:
                lines = press_c_for(t, name)
                if name == "ansi":
                    # The terminal's own colours: numbers 0-15 alone.
                    used = {colour for _, foreground, _, background in picture_cells(lines)
                            for colour in (foreground, background) if colour is not None}
                    check(used and all(isinstance(c, int) and c < 16 for c in used),
                          "ansi takes colours %s, not the terminal's 0-15" % used)
                    continue
                if name == "off":
                    t.wait_status(lambda s: s["colour"] is None, 5.0,
                                  "'colour off' to go after a while")
                    lines = t.capture(escapes=True)
                    check(uncoloured(lines), "colour off, but the picture is coloured:\n"
                          + "\n".join(lines))
                    continue
                problems = colour_problems(lines, xterm_luma)
                check(not problems, "%s in 256 colours: %s\n%s"
                      % (name, problems, "\n".join(lines)))
    # 120 columns and more show the colour in the status line also when no key just changed it.
    with Tmux("colour8") as t:
        t.start_wrapped(["--paused", "--colour", "gray"], 140, 30, prefix=["TERM=screen"])
        t.wait_status(lambda s: s["colour"] == "gray", what="--colour gray in the status line")
        lines = t.capture(escapes=True)
        problems = colour_problems(lines, eight_colour_gray)
        check(not problems, "gray in 8 colours: %s\n%s" % (problems, "\n".join(lines)))
        # Amber is red and yellow, ice blue and cyan, each up to white at its palest.
        for name, hues in (("amber", (1, 3, 7)), ("ice", (4, 6, 7))):
            lines = press_c_for(t, name)
            problems = eight_colour_hues(lines, hues)
            check(not problems, "%s in 8 colours: %s\n%s" % (name, problems, "\n".join(lines)))
        # A block mode in 8 colours takes no background colours: they cannot be dimmed, and a
        # background would outshine the glyph in front of it.
        t.type("m")
        t.wait_status(lambda s: s["mode"] == "half", what="m to half in 8 colours")
        lines = t.capture(escapes=True)
        backgrounds = {bg for _, _, _, bg in picture_cells(lines) if bg is not None}
        check(not backgrounds and not uncoloured(lines),
              "half mode in 8 colours: backgrounds %s\n%s" % (backgrounds, "\n".join(lines)))
        t.type("q")
        t.check_restored(0, "q with colour on")
    with tempfile.TemporaryDirectory(prefix="donut-terminfo-") as terminfo:
        source = os.path.join(terminfo, "test.src")
        with open(source, "w") as f:
            f.write(TEST_TERMINFO)
        subprocess.run(["tic", "-x", "-o", terminfo, source], check=True)
        colour_test_terminals(terminfo)


def colour_test_terminals(terminfo):
    """Direct colour and a terminal short of colour pairs, from the entries in `terminfo`."""
    for term, args, checks in (
            ("donut-direct", ["--colour", "amber"], [("amber", direct_amber), ("ice", direct_cool)]),
            ("donut-8pairs", ["--colour", "amber"], [("amber", None), ("ice", None)])):
        with Tmux("colour_" + term) as t:
            t.start_wrapped(["--paused", *args], 140, 30,
                            prefix=["TERMINFO=" + terminfo, "TERM=" + term])
            for name, brightness in checks:
                if name != args[1]:
                    t.type("c")
                t.wait_status(lambda s, name=name: s["colour"] == name, what="colour " + name)
                screen = t.capture()
                lines = t.capture(escapes=True)
                if brightness:
                    problems = colour_problems(lines, brightness)
                else:
                    # 8 pairs: the palette in use gets them, and in text mode each of its 4
                    # colours needs one pair.
                    problems = ["not coloured"] if uncoloured(lines) else []
                    if screen.contains("levels)") or screen.contains("no colours"):
                        problems.append("the status line says the palette is cut short")
                check(not problems, "%s with TERM=%s: %s\n%s"
                      % (name, term, problems, "\n".join(lines)))
    # In 256 colours a block mode needs a pair per foreground and background level: 7 pairs
    # hold two levels (2 x 3), and the status line says so.
    with Tmux("colour_256_8pairs") as t:
        t.start_wrapped(["--paused", "--colour", "ice", "--mode", "half"], 140, 30,
                        prefix=["TERMINFO=" + terminfo, "TERM=donut-256-8pairs"])
        screen = t.wait_screen(lambda s: s.contains("colour ice (2 levels)"), 3.0,
                               "'colour ice (2 levels)' in half mode with 8 pairs")
        lines = t.capture(escapes=True)
        check(not uncoloured(lines), "half mode with 8 pairs: plain", screen)
        pairs = {(fg, bg) for glyph, fg, _, bg in picture_cells(lines) if glyph != " "}
        check(len(pairs) <= 7, "%d colour pairs in use, the terminal has 7: %s"
              % (len(pairs), sorted(map(str, pairs))), screen)


# The glyphs each mode draws with (and the blank).
MODE_GLYPHS = {
    "text": CLASSIC_GLYPHS,
    "half": set("\u2580\u2584\u2588"),
    "quadrant": {chr(c) for c in range(0x2596, 0x25A0)} | set("\u2580\u2584\u258c\u2590\u2588"),
    "sextant": {chr(c) for c in range(0x1FB00, 0x1FB3C)} | set("\u258c\u2590\u2588"),
    "braille": {chr(c) for c in range(0x2801, 0x2900)},
}
MODE_ORDER = ["text", "half", "quadrant", "sextant", "braille"]


def reverse_video_spaces(lines):
    """The spaces drawn in reverse video in a capture's picture (tmux capture -e): the
    monochrome block modes draw a cell whose pixels are all drawn so (see Cell's kReversed)."""
    count = 0
    for line in lines[:-1]:
        reverse, at = False, 0
        while at < len(line):
            if line.startswith("\x1b[", at):
                end = line.index("m", at)
                for code in [int(c) if c else 0 for c in line[at + 2:end].split(";")]:
                    reverse = {0: False, 7: True, 27: False}.get(code, reverse)
                at = end + 1
                continue
            count += 1 if reverse and line[at] == " " else 0
            at += 1
    return count


def mode_problems(screen, mode, lines=None, plain_lines=None):
    """What is wrong with a picture in `mode`: glyphs of another mode, or too few cells. With
    `lines` (the same screen captured with escapes, in colour) a space on a background colour is
    a drawn cell too: the colour block modes draw a cell of one colour so, and their glyphs are
    then fewer (half mode in colour draws with the lower half block alone). With `plain_lines`
    (the same, without colour) so is a space in reverse video."""
    cells = nonblank_cells(screen.picture())
    strange = sorted({ch for _, _, ch in cells if ch not in MODE_GLYPHS[mode]})
    problems = ["%s: glyphs of no %s cell: %r" % (mode, mode, "".join(strange))] if strange else []
    drawn = len(cells)
    if lines is not None:
        drawn += sum(1 for glyph, _, _, background in picture_cells(lines)
                     if glyph == " " and background is not None)
    if plain_lines is not None:
        drawn += reverse_video_spaces(plain_lines)
    if drawn < 0.10 * screen.width * screen.height:
        problems.append("%s: only %d cells drawn" % (mode, drawn))
    fewest = 1 if lines is not None else min(4, len(MODE_GLYPHS[mode]))
    if len({ch for _, _, ch in cells}) < fewest:
        problems.append("%s: too few different glyphs" % mode)
    return problems


@scenario("modes")
def modes():
    """m goes through the modes and M back, each drawn with its own glyphs (with and without
    colour); --mode starts in one; 24-bit colour where COLORTERM announces it."""
    with Tmux("modes") as t:
        t.start_wrapped(["--paused", "--angles", "0.9,0.3,0.4", "--colour", "off"], 100, 30)
        t.wait_donut()
        for colour in (False, True):
            if colour:
                t.type("c")
                t.wait_status(lambda s: s["colour"] == "gray", what="c to gray")
            for mode in MODE_ORDER[1:] + MODE_ORDER[:1]:
                t.type("m")
                screen, _ = t.wait_status(lambda s, m=mode: s["mode"] == m, 3.0, "m to " + mode)
                screen = t.wait_screen(
                    lambda s, m=mode, c=colour: not mode_problems(
                        s, m, *((t.capture(escapes=True), None) if c
                                else (None, t.capture(escapes=True)))), 3.0,
                    "the %s glyphs" % mode)
                lines = t.capture(escapes=True)
                check(uncoloured(lines) != colour, "%s: coloured is %s, want %s"
                      % (mode, not uncoloured(lines), colour), screen)
        t.type("M")
        screen, _ = t.wait_status(lambda s: s["mode"] == "braille", 3.0, "M back to braille")
        check(not mode_problems(t.wait_screen(lambda s: not mode_problems(s, "braille"), 3.0,
                                              "braille glyphs"), "braille"), "M", screen)
        t.type("q")
        t.check_restored(0, "q in braille")
    for mode in MODE_ORDER:
        with Tmux("mode_" + mode) as t:
            t.start_wrapped(["--paused", "--mode", mode, "--colour", "off"], 80, 24)
            t.wait_status(lambda s, m=mode: s["mode"] == m, 3.0, "--mode " + mode)
            screen = t.wait_screen(
                lambda s, m=mode: not mode_problems(s, m, None, t.capture(escapes=True)), 3.0,
                "--mode %s glyphs" % mode)
            t.type("q")
            t.check_restored(0, "q in " + mode)
    # TERM says 256 colours, COLORTERM says 24-bit: the picture comes in 24-bit colour.
    with Tmux("truecolor") as t:
        t.start_wrapped(["--paused", "--mode", "braille", "--colour", "ice"], 140, 30,
                        prefix=["TERM=tmux-256color", "COLORTERM=truecolor"])
        t.wait_status(lambda s: s["colour"] == "ice", what="ice")
        lines = t.capture(escapes=True)
        direct = {fg for _, fg, _, _ in picture_cells(lines) if isinstance(fg, tuple)}
        indexed = {fg for _, fg, _, _ in picture_cells(lines) if isinstance(fg, int)}
        check(len(direct) >= 8 and not indexed,
              "under COLORTERM=truecolor: %d direct colours, %d numbered ones"
              % (len(direct), len(indexed)), t.capture())
        check(any("38;2;" in line for line in lines), "no 38;2; sequence in the capture")
        check(not t.capture().contains("no direct-colour terminfo"),
              "24-bit colour shown, yet the status line says it fell back", t.capture())
        t.type("q")
        t.check_restored(0, "q with 24-bit colour")
        print("modes: each drawn with its glyphs; %d 24-bit colours under COLORTERM" % len(direct))


# A 256-colour terminal type with no direct-colour entry of its name anywhere (no
# donut-nodirect-direct), whether or not ncurses-term is installed.
NO_DIRECT_TERMINFO = r"""donut-nodirect-256color|xterm-256color under another name,
	use=xterm-256color,
"""


@scenario("direct_colour_missing")
def direct_colour_missing():
    """COLORTERM=truecolor where TERM has no direct-colour terminfo entry: the picture in 256
    colours, and the status line says so and why."""
    with tempfile.TemporaryDirectory(prefix="donut-terminfo-") as terminfo:
        source = os.path.join(terminfo, "test.src")
        with open(source, "w") as f:
            f.write(NO_DIRECT_TERMINFO)
        subprocess.run(["tic", "-x", "-o", terminfo, source], check=True)
        with Tmux("direct_colour_missing") as t:
            t.start_wrapped(["--paused", "--colour", "ice"], 200, 30,
                            prefix=["TERMINFO=" + terminfo, "TERMINFO_DIRS=" + terminfo,
                                    "TERM=donut-nodirect-256color", "COLORTERM=truecolor"])
            screen = t.wait_screen(
                lambda s: s.contains("colour ice (256: no direct-colour terminfo)"), 30.0,
                "'colour ice (256: no direct-colour terminfo)' in the status line")
            lines = t.capture(escapes=True)
            direct = {fg for _, fg, _, _ in picture_cells(lines) if isinstance(fg, tuple)}
            indexed = {fg for _, fg, _, _ in picture_cells(lines) if isinstance(fg, int)}
            check(indexed and not direct, "fell back to 256 colours, yet %d direct colours and "
                  "%d numbered ones" % (len(direct), len(indexed)), screen)
            t.type("q")
            t.check_restored(0, "q after the fallback")


@scenario("screen_matches_dump")
def screen_matches_dump():
    """Only the cells that change are written, yet nothing stale stays: after the help opens,
    turns a page and closes, after m through every mode and c through every palette back to the
    start, and after Ctrl-L, the paused picture is --dump's of the same options."""
    args = ["--paused", "--angles", "0.9,0.3,0.4", "--colour", "off"]  # --dump's is plain
    with Tmux("matches_dump") as t:
        t.start_wrapped(args, 100, 20)  # the help in two pages
        expected = SUITE.dump(BINARY, 100, 20, args)

        def matches(what):
            try:
                t.wait_screen(lambda s: s.picture() == expected.picture(), 3.0,
                              "the --dump picture " + what)
            except TestFailure as failure:
                raise TestFailure("%s\n--- expected ---\n%s" % (failure, expected.text()))

        matches("at the start")
        for keys, what in ((["?", "?", "?"], "after the help's pages"),
                           (["m"] * 5, "after m through every mode"),
                           (["c"] * 7, "after c through every palette"),  # off, 5 and ansi
                           (["C-l"], "after Ctrl-L"),
                           (["?", "Escape"], "after Esc closed the help")):
            for key in keys:
                t.keys(key)
                time.sleep(0.05)
            matches(what)
        t.type("q")
        t.check_restored(0, "q")


@scenario("resize")
def resize():
    with Tmux("resize") as t:
        t.start_wrapped(["--rates", "0,0,0"], 80, 24)
        t.wait_donut()
        t.resize(10, 4)
        t.wait_screen(lambda s: s.width == 10 and s.contains("too small"), 2.0,
                      "'too small' at 10x4")
        t.resize(200, 60)
        screen = t.wait_donut()
        check(screen.width == 200 and screen.height == 60, "pane is not 200x60", screen)
        t.resize(10, 4)
        t.wait_screen(lambda s: s.width == 10 and s.contains("too small"), 2.0,
                      "'too small' at 10x4 again")
        t.type("q")
        t.check_restored(0, "q while 'too small'")


@scenario("resize_storm")
def resize_storm():
    seed = SUITE.seed()
    rng = random.Random(seed)
    sizes = [(rng.randint(1, 250), rng.randint(1, 80)) for _ in range(30)]
    args = ["--rates", "0,0,0"]
    with Tmux("storm") as t:
        t.start_wrapped(args, 80, 24)
        t.wait_donut()
        pid = t.program_pid()
        for width, height in sizes:
            t.resize(width, height)
        t.resize(100, 30)
        expected = SUITE.dump(BINARY, 100, 30, args)
        context = "(seed %d, DONUT_E2E_SEED=%d reproduces; sizes %s)" % (seed, seed, sizes)
        check(alive(pid) and not t.has_exited(),
              "donut-tui died in the resize storm %s" % context)
        try:
            screen = t.wait_screen(lambda s: s.width == 100 and s.picture() == expected.picture(),
                                   3.0, "the 100x30 picture (the same as --dump --size 100x30)")
        except TestFailure as failure:
            raise TestFailure("%s %s\n--- expected ---\n%s" % (failure, context, expected.text()))
        check(not donut_problems(screen), "after the storm: %s %s"
              % (donut_problems(screen), context), screen)
        check(screen.last_row.startswith(STATUS_START), "no status line after the storm", screen)
        time.sleep(0.2)
        check(alive(pid), "donut-tui died after the storm")


def quit_test(name, action, expected_rc):
    with Tmux(name) as t:
        t.start_wrapped([], 80, 24)
        t.wait_donut(min_height=0)
        check(t.display("#{alternate_on}") == "1", "not on the alternate screen while running")
        if action == "TERM":
            os.kill(t.program_pid(), signal.SIGTERM)
        else:
            t.keys(action)
        t.check_restored(expected_rc, {"q": "q", "Escape": "Esc", "C-c": "Ctrl-C",
                                       "TERM": "kill -TERM"}[action],
                         wrapper_lines=("Terminated",) if action == "TERM" else ())


scenario("quit_q")(lambda: quit_test("q", "q", 0))
scenario("quit_esc")(lambda: quit_test("esc", "Escape", 0))
scenario("quit_ctrl_c")(lambda: quit_test("ctrlc", "C-c", 128 + signal.SIGINT))
scenario("quit_sigterm")(lambda: quit_test("term", "TERM", 128 + signal.SIGTERM))


@scenario("hangup")
def hangup():
    """The terminal goes away (window closed, ssh dropped): donut-tui must end, not linger.

    Whether it lingers can depend on which wakes it first, the hangup or SIGHUP, so four
    terminals (two spinning, two paused) are closed at once and every one must end.
    """
    variants = [[], ["--paused"], [], ["--paused"]]
    with contextlib.ExitStack() as stack:
        terminals = [stack.enter_context(Tmux("hangup%d" % i)) for i in range(len(variants))]
        for t, args in zip(terminals, variants):
            t.start([BINARY, "--fps", "30", *args], 80, 24)  # the program is the pane process
        pids = []
        for t in terminals:
            t.wait_donut(min_height=0)
            pids.append(t.program_pid())
        for t in terminals:
            t.kill_server()
        survivors = wait_gone(pids, harness.PATIENCE * SUITE.scale)
        ticks = {pid: cpu_ticks(pid) for pid in survivors}
        time.sleep(1.0)
        problems = []
        for t, args, pid in zip(terminals, variants, pids):
            if pid in survivors:
                busy = (cpu_ticks(pid) - ticks[pid]) / os.sysconf("SC_CLK_TCK")
                problems.append("donut-tui %s (pid %d) is still running %.0f s after its "
                                "terminal closed (state %s, %.0f%% CPU over 1 s)"
                                % (" ".join(args) or "(spinning)", pid,
                                   harness.PATIENCE * SUITE.scale,
                                   (stat_fields(pid) or ["gone"])[0], busy * 100))
                if session_of(pid) in t.sessions:
                    os.kill(pid, signal.SIGKILL)  # seen enough; do not let it spin on
        check(not problems, "%d of %d:\n  %s" % (len(problems), len(pids), "\n  ".join(problems)))


@scenario("suspend")
def suspend():
    def at_prompt(screen):
        text = [row.rstrip() for row in screen.rows if row.strip()]
        return bool(text) and text[-1] == "e2e$" and not screen.contains("? help")

    def prompt_back(screen):
        return at_prompt(screen) and screen.contains("Stopped")

    with Tmux("suspend") as t:
        t.start(["bash", "--norc", "--noprofile", "-i"], 80, 24,
                env={"PS1": "e2e$ ", "HISTFILE": "/dev/null"})
        t.wait_screen(lambda s: s.last_row == "" and s.rows[0].startswith("e2e$"), 5.0,
                      "the shell prompt")
        before = os.path.join(t.dir, "before")
        # Bracketed paste (which tmux has no flag for) is read from the pane's output.
        output = os.path.join(t.dir, "output")
        t.tmux("pipe-pane", "-O", "-t", t.session, "cat > '%s'" % output)

        def printed():
            with open(output, "rb") as handle:
                return handle.read()
        t.type("stty -g > %s; %s --colour gray" % (before, BINARY))
        t.keys("Enter")
        t.wait_donut(min_height=0)
        pid = t.program_pid()
        check(t.display("#{alternate_on}") == "1", "not on the alternate screen while running")

        SUITE.wait_until(lambda: b"\x1b[?2004h" in printed(), 5.0, "bracketed paste on")
        at_stop = len(printed())
        t.keys("C-z")
        screen = t.wait_screen(prompt_back, 3.0, "Ctrl-Z to give the prompt back")
        SUITE.wait_until(lambda: b"Stopped" in printed()[at_stop:], 5.0, "'Stopped' in the output")
        stopping = printed()[at_stop:]
        check(0 <= stopping.find(b"\x1b[?2004l") < stopping.find(b"Stopped"),
              "stopped, but bracketed paste was not switched off: %r" % stopping[-300:], screen)
        check(process_state(pid) == "T", "donut-tui is not stopped (state %s)"
              % process_state(pid), screen)
        check(t.display("#{alternate_on}") == "0", "stopped, but still on the alternate screen",
              screen)
        check(t.display("#{cursor_flag}") == "1", "stopped, but the cursor is hidden", screen)
        check(mouse_flags(t) == MOUSE_OFF, "stopped, but the mouse is still reported: %s"
              % mouse_flags(t), screen)
        stopped = os.path.join(t.dir, "stopped")
        t.type("stty -g > %s" % stopped)
        t.keys("Enter")
        wait_until(lambda: (read_file(stopped) or "").endswith("\n"), 3.0, "stty in the shell")
        check(read_file(stopped) == read_file(before), "tty modes at the prompt differ: %r vs %r"
              % (read_file(stopped), read_file(before)))

        at_fg = len(printed())
        t.type("fg")
        t.keys("Enter")
        resumed = t.wait_donut(min_height=0)
        SUITE.wait_until(lambda: printed()[at_fg:].rfind(b"\x1b[?2004h")
                         > printed()[at_fg:].rfind(b"\x1b[?2004l"), 5.0,
                         "bracketed paste on again after fg")
        check(resumed.last_row.startswith(STATUS_START), "resumed without the status line", resumed)
        check(t.display("#{alternate_on}") == "1", "resumed, but not on the alternate screen")
        check(t.display("#{cursor_flag}") == "0", "resumed, but the cursor is visible")
        check(mouse_flags(t) == MOUSE_ON, "resumed, but the mouse is not reported: %s"
              % mouse_flags(t))
        check(picture_moves(t), "after fg the donut does not spin", t.capture())
        lines = t.capture(escapes=True)
        problems = colour_problems(lines, xterm_luma)
        check(not problems, "after fg the colours are wrong (TERM=%s): %s\n%s"
              % (t.display("#{client_termname}"), problems, "\n".join(lines)))

        # The terminal changes size while the program is stopped: fg must use the new size.
        t.keys("C-z")
        t.wait_screen(prompt_back, 3.0, "the second Ctrl-Z to give the prompt back")
        t.resize(120, 40)
        t.type("fg")
        t.keys("Enter")
        resized = t.wait_screen(lambda s: s.width == 120 and not donut_problems(s, min_height=0)
                                and s.last_row.startswith(STATUS_START), 3.0,
                                "fg after a resize to redraw at 120x40")
        check(not donut_problems(resized),
              "after fg the picture is not fitted to 120x40: the program kept the old size: %s"
              % donut_problems(resized), resized)

        t.type("q")
        t.wait_screen(at_prompt, 3.0, "q to give the prompt back")
        t.type("echo rc=$?")
        t.keys("Enter")
        t.wait_screen(lambda s: s.contains("rc=0"), 3.0, "'rc=0' (q exits 0 after fg)")
        check(t.display("#{alternate_on}") == "0", "after q still on the alternate screen")
        check(t.display("#{cursor_flag}") == "1", "after q the cursor is hidden")
        check(mouse_flags(t) == MOUSE_OFF, "after q the mouse is still reported")


def settled_change(t, before, what, timeout=2.0):
    """Waits for a picture that differs from `before` and stays the same over two captures."""
    last = [None]

    def changed_and_still(screen):
        still = last[0] is not None and screen == last[0]
        last[0] = screen
        return still and screen.picture() != before.picture()
    return t.wait_screen(changed_and_still, timeout, what)


@scenario("keys")
def keys():
    with Tmux("keys") as t:
        t.start_wrapped(["--paused"], 160, 40)
        def settled(status):
            """A density of 1 is shown only just after a key changed it."""
            return dict(status, density=status["density"] or "1.00")

        start_screen, start = t.wait_status(
            lambda s: s["ramp"] and s["projection"] and s["theta"] and s["R"],
            what="the full status line at 160 columns")
        t.wait_donut()
        start_screen = t.capture()
        start = settled(start)
        state = dict(start)

        # The fields each key must leave alone unless it means to change them. The sample
        # counts are left out: in auto mode they follow R and the projection.
        steady = ("alpha", "beta", "gamma", "R", "density", "projection", "ramp",
                  "paused")

        def press(key, change, literal=True):
            nonlocal state
            expected = {k: state[k] for k in steady}
            expected.update(change(state))
            if literal:
                t.type(key)
            else:
                t.keys(key)
            screen, now = t.wait_status(
                lambda s: all(settled(s)[k] == v for k, v in expected.items()), 2.0,
                "%r: %s" % (key, {k: v for k, v in expected.items() if state.get(k) != v}))
            state = settled(now)
            return screen

        def plus(field, delta):
            return lambda s: {field: "%.2f" % (float(s[field]) + delta)}

        def rate_step(field, direction):
            """A rate key goes to the next multiple of 0.2 that way (0.35 -> 0.4 or 0.2)."""
            def change(s):
                steps = float(s[field]) / 0.2
                to = (math.floor(steps + 1e-9) + 1 if direction > 0
                      else math.ceil(steps - 1e-9) - 1)
                return {field: "%.2f" % (to * 0.2 + 0.0)}
            return change

        # From the default 0.35, y twice comes to exactly 0 (the issue: 0.15, -0.05, never 0).
        check(state["beta"] == "0.35", "beta starts at %s, not 0.35" % state["beta"])
        press("y", lambda s: {"beta": "0.20"})
        press("y", lambda s: {"beta": "0.00"})
        press("X", rate_step("alpha", 1))
        press("x", rate_step("alpha", -1))
        press("x", rate_step("alpha", -1))
        press("Y", rate_step("beta", 1))
        press("y", rate_step("beta", -1))
        press("y", rate_step("beta", -1))
        press("Z", rate_step("gamma", 1))
        press("z", rate_step("gamma", -1))
        press("0", lambda s: {"alpha": "0.00", "beta": "0.00", "gamma": "0.00"})
        press("+", plus("R", 0.25))
        press("=", plus("R", 0.25))
        press("-", plus("R", -0.25))

        counts = (int(state["theta"]), int(state["phi"]))
        t.type("]")
        _, up = t.wait_status(lambda s: (int(s["theta"]), int(s["phi"])) != counts, 2.0,
                              "']' to change the sample counts")
        more = (int(up["theta"]), int(up["phi"]))
        check(more[0] >= counts[0] and more[1] >= counts[1] and more != counts,
              "']' did not raise the sample counts: %s -> %s" % (counts, more))
        t.type("[")
        _, down = t.wait_status(lambda s: (int(s["theta"]), int(s["phi"])) != more, 2.0,
                                "'[' to change the sample counts")
        fewer = (int(down["theta"]), int(down["phi"]))
        check(fewer[0] <= more[0] and fewer[1] <= more[1] and fewer != more,
              "'[' did not lower the sample counts: %s -> %s" % (more, fewer))
        state = settled(down)

        before = t.capture()
        press("o", lambda s: {"projection": "ortho"})
        settled_change(t, before, "'o' to change the picture")
        press("o", lambda s: {"projection": "persp"})

        press("r", lambda s: {k: start[k] for k in start})
        t.wait_screen(lambda s: s == start_screen, 2.0,
                      "'r' to bring back the start picture and status line")

        previous = t.capture()
        for arrow in ("Up", "Down", "Left", "Right"):
            t.keys(arrow)
            screen = settled_change(t, previous, "%s to change the paused picture" % arrow)
            check(screen.last_row.startswith("PAUSED"), "%s unpaused the program" % arrow, screen)
            check(not donut_problems(screen, min_height=0), "after %s: %s"
                  % (arrow, donut_problems(screen, min_height=0)), screen)
            previous = screen

        # Ctrl-L: dirt written to the pane's terminal behind the program's back stays there
        # (curses sends only the cells it believes changed) until Ctrl-L repaints it all.
        dirt = "DIRT BEHIND THE PROGRAM'S BACK"
        with open(t.display("#{pane_tty}"), "wb", buffering=0) as tty:
            tty.write(b"\x1b[2J\x1b[3;5H" + dirt.encode())
        t.wait_screen(lambda s: s.contains(dirt), 2.0, "the dirt on the screen")
        time.sleep(0.5)
        dirty = t.capture()
        check(dirty.contains(dirt) and dirty.picture() != previous.picture(),
              "the dirt went away before Ctrl-L: the check below could not fail", dirty)
        t.keys("C-l")
        repaired = t.wait_screen(lambda s: s.picture() == previous.picture(), 2.0,
                                 "Ctrl-L to repaint the picture as it was")
        check(not repaired.contains(dirt) and parse_status(repaired.last_row) is not None
              and repaired.last_row.startswith("PAUSED"),
              "after Ctrl-L the dirt or a broken status line is left", repaired)


# ---------------------------------------------------------------------------------------------
# Issue 8: the status line, the help box, numbers under another locale, benchmark progress


STATUS_LABELS = {"rates": r"x ", "R": r"R ", "ramp": r"ramp ", "projection": r"(?:persp|ortho)",
                 "light": r"light ", "density": r"density ", "colour": r"colour ",
                 "samples": r"samples ", "help": r"\? help"}


def status_columns(row):
    """Where each field starts on a status row (not stripped): label -> column. A measured rate
    below the target ("27/30 fps", on a busy machine) is wider than its slot and pushes the
    fields after it along while it lasts, as documented: the columns are given as they would be
    without that push, so that a loaded machine does not read as fields that move."""
    columns = {}
    for name, label in STATUS_LABELS.items():
        match = re.search(r"(?:^| )(%s)" % label, row)
        if match:
            columns[name] = match.start(1)
    lagging = re.match(r"(\d+)/(\d+) fps", row)
    if lagging:
        push = len(lagging.group(0)) - max(6, len(lagging.group(2)) + 4)
        columns = {name: column - push if name != "help" and column > 0 else column
                   for name, column in columns.items()}
    paused = row.find("PAUSED")
    if paused >= 0:
        columns["PAUSED"] = paused
    return columns


def same_places(before, after, what, screen):
    """Every field on both rows starts in the same column."""
    moved = {name: (column, after[name]) for name, column in before.items()
             if name in after and after[name] != column}
    check(not moved, "%s moved fields (column before, after): %s" % (what, moved), screen)


def status_row(t):
    screen = t.capture()
    return screen, screen.rows[-1]


def paused_emphasis(line):
    """The SGR parameters in force on the P of PAUSED and on the first cell after it, from a
    row captured with escapes."""
    at = line.find("PAUSED")
    check(at >= 0, "no PAUSED in %r" % line)
    before = re.findall(r"\x1b\[([0-9;]*)m", line[:at])
    between = re.findall(r"\x1b\[([0-9;]*)m", line[at:at + 6 + 40])
    on = set(";".join(before).split(";"))
    return on, between


@scenario("status_places")
def status_places():
    """PAUSED stands out; pausing, colour, rates, R and the light move no other field; no
    '? help' while the help is open (issue 8, item 16)."""
    with Tmux("places") as t:
        t.start_wrapped(["--paused", "--colour", "off"], 140, 30)
        t.wait_status(lambda s: s["paused"] and s["ramp"], what="PAUSED and the fields")
        line = t.capture(escapes=True)[-1]
        on, after = paused_emphasis(line)
        check("7" in on or "1" in on, "PAUSED is neither reverse nor bold: %r" % line)
        check(any(set(params.split(";")) & {"0", "", "27", "22"} for params in after),
              "the emphasis does not end after PAUSED: %r" % line)
        screen, row = status_row(t)
        start = status_columns(row)
        check(start.get("PAUSED") == 0 and "help" in start, "fields missing: %r" % row, screen)

        def step(keys, predicate, what):
            nonlocal row
            before = status_columns(row)
            for key in keys:
                t.type(key)
            screen, _ = t.wait_status(predicate, what=what)
            time.sleep(0.1)
            screen, row = status_row(t)
            same_places(before, status_columns(row), what, screen)

        step(" ", lambda s: not s["paused"], "space (resume)")
        check(not t.capture(escapes=True)[-1].lstrip().startswith("\x1b[7m"),
              "reverse video left on while running", t.capture())
        step("c", lambda s: s["colour"] == "gray", "c (colour on)")
        step("xxxxxxxx", lambda s: s["alpha"] == "-0.40", "x eight times (1.20 to -0.40)")
        step("++", lambda s: s["R"] == "2.50", "+ twice")
        step("l", lambda s: s["light"] == "above", "l (light above)")
        step("]", lambda s: s["density"] == "1.25", "] (density 1.25)")
        step(" ", lambda s: s["paused"], "space (pause)")
        before = status_columns(row)
        t.type("?")
        screen = t.wait_screen(lambda s: s.contains("donut-tui keys"), 2.0, "the help")
        time.sleep(0.1)
        screen, row = status_row(t)
        check("? help" not in row, "'? help' shown while the help is open: %r" % row, screen)
        shown = status_columns(row)
        check("help" not in shown, "the help hint is on the line", screen)
        same_places({k: v for k, v in before.items() if k != "help"}, shown, "? (help open)",
                    screen)
        t.type("?")
        t.wait_screen(lambda s: not s.contains("donut-tui keys") and "? help" in s.last_row,
                      2.0, "? to close the help and bring the hint back")
    with Tmux("places80") as t:
        # At 80 columns too: pausing and resuming move nothing.
        t.start_wrapped([], 80, 24)
        t.wait_status(lambda s: not s["paused"] and s["ramp"], what="the status line")
        screen, row = status_row(t)
        running = status_columns(row)
        t.type(" ")
        screen, _ = t.wait_status(lambda s: s["paused"], what="PAUSED")
        screen, row = status_row(t)
        same_places(running, status_columns(row), "space at 80 columns", screen)


def key_list():
    """(keys, description) for every row of the key table, from --help."""
    out = subprocess.run([BINARY, "--help"], stdout=subprocess.PIPE, text=True, check=True,
                         timeout=10).stdout
    listing = out.split("Keys while it runs", 1)[1].splitlines()[1:]
    return [tuple(re.split(r"  +", line.strip(), maxsplit=1)) for line in listing if line.strip()]


def help_box_page(screen):
    """(text lines inside the box, footer text) of the help box on `screen`, or None."""
    top = next((r for r, row in enumerate(screen.rows) if "donut-tui keys" in row), None)
    if top is None:
        return None
    left = screen.rows[top].index("\u250c")
    right = screen.rows[top].index("\u2510")
    bottom = next(r for r in range(top + 1, screen.height) if screen.rows[r][left] == "\u2514")
    lines = [screen.rows[r][left + 1:right].strip() for r in range(top + 1, bottom)]
    footer = screen.rows[bottom][left + 1:right].strip("\u2500 ")
    return lines, footer


@scenario("help_pages")
def help_pages():
    """At 30x8 the help comes in pages: '?' turns them and closes after the last, the footer
    says which page and what '?' does, and every entry can be read whole (issue 8, item 17)."""
    entries = key_list()
    check(len(entries) >= 15, "--help lists only %d keys" % len(entries))
    with Tmux("help_pages") as t:
        t.start_wrapped(["--paused"], 30, 8)
        t.wait_screen(lambda s: s.last_row.startswith("PAUSED"), 3.0, "PAUSED")
        t.type("?")
        screen = t.wait_screen(lambda s: help_box_page(s) is not None, 2.0, "the help box")
        text, pages = [], None
        page = 1
        while True:
            screen = t.wait_screen(
                lambda s: help_box_page(s) and re.search(r"\b%d/\d+" % page, help_box_page(s)[1]),
                2.0, "page %d of the help" % page)
            lines, footer = help_box_page(screen)
            found = re.search(r"(\d+)/(\d+)", footer)
            pages = int(found.group(2))
            last = page == pages
            check(("closes" in footer) if last else ("next" in footer),
                  "page %d of %d: the footer %r does not say what ? does" % (page, pages, footer),
                  screen)
            check(not any("..." in line for line in lines), "a cut entry on page %d" % page,
                  screen)
            text += lines
            if page == 2:
                # Every other key still works while the help is open.
                t.type("+")
                screen = t.wait_screen(lambda s: "R 2.25" in s.last_row, 2.0,
                                       "+ to answer R 2.25 with the help open")
                check(help_box_page(screen) is not None, "+ closed the help", screen)
            if last:
                break
            t.type("?")
            page += 1
        check(pages > 1, "at 30x8 the help fits one page?", screen)
        t.type("?")
        t.wait_screen(lambda s: help_box_page(s) is None, 2.0, "? after the last page to close")
        joined = " ".join(" ".join(text).split())
        for keys, description in entries:
            entry = " ".join((keys + " " + description).split())
            check(entry in joined, "the pages lack the entry %r:\n%s" % (entry, joined))
        # Esc closes on any page, and the program goes on.
        t.type("??")
        t.wait_screen(lambda s: help_box_page(s) and "2/" in help_box_page(s)[1], 2.0, "page 2")
        t.keys("Escape")
        t.wait_screen(lambda s: help_box_page(s) is None, 2.0, "Esc to close on page 2")
        t.round_trip("Esc")
        check(not t.has_exited(), "Esc on page 2 quit the program")
    with Tmux("help_one_page") as t:
        t.start_wrapped(["--paused"], 100, 30)
        t.wait_status(lambda s: s["paused"], what="PAUSED")
        t.type("?")
        screen = t.wait_screen(lambda s: help_box_page(s) is not None, 2.0, "the help box")
        lines, footer = help_box_page(screen)
        check(not re.search(r"\d/\d", footer) and "closes" in footer, "one page, footer %r" % footer,
              screen)
        check(len([line for line in lines if line]) == len(entries),
              "100x30 shows %d lines for %d keys" % (len(lines), len(entries)), screen)
        t.type("?")
        t.wait_screen(lambda s: help_box_page(s) is None, 2.0, "? to close the one page")


def build_german_locale(directory):
    """LOCPATH for a de_DE.UTF-8 locale built into `directory`, or None (and why)."""
    if not os.path.exists("/usr/share/i18n/locales/de_DE"):
        return None, "no /usr/share/i18n/locales/de_DE (Debian package locales)"
    built = subprocess.run(["localedef", "-i", "de_DE", "-f", "UTF-8",
                            os.path.join(directory, "de_DE.UTF-8")],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if built.returncode not in (0, 1):  # 1: warnings only
        return None, "localedef failed: " + built.stdout.strip()[:200]
    env = dict(os.environ, LOCPATH=directory, LC_ALL="de_DE.UTF-8")
    probe = subprocess.run(["/usr/bin/printf", "%.1f", "2.5"], stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, text=True, env=env)
    if probe.stdout != "2,5":
        return None, "the built locale does not take (printf gave %r)" % probe.stdout
    return directory, ""


SKIPPED = 77  # CTest's SKIP_RETURN_CODE for this suite


@scenario("locale_numbers")
def locale_numbers():
    """Under a locale that writes 2,5 every number donut-tui prints has a dot, as it reads them
    (issue 8, item 7); the ramps still get the user's UTF-8 characters."""
    with tempfile.TemporaryDirectory(prefix="donut-locale-") as directory:
        locpath, why = build_german_locale(directory)
        if locpath is None:
            print("SKIP locale_numbers: cannot build a de_DE.UTF-8 locale: " + why)
            sys.exit(SKIPPED)
        env = dict(os.environ, LOCPATH=locpath, LC_ALL="de_DE.UTF-8")
        comma_number = re.compile(r"\d,\d")
        bench = subprocess.run([BINARY, "--benchmark", "5"], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True, env=env, timeout=30)
        check(bench.returncode == 0, "--benchmark: exit %d, %s" % (bench.returncode, bench.stderr))
        check(re.search(r"median \d+\.\d{3} ms, p99 \d+\.\d{3} ms per frame, peak RSS \d+\.\d "
                        r"MiB", bench.stdout) and not comma_number.search(bench.stdout),
              "--benchmark under de_DE: %r" % bench.stdout)
        for value, ok in (("1.5", True), ("1,5", False)):
            run = subprocess.run([BINARY, "--dump", "--radius", value], stdout=subprocess.PIPE,
                                 stderr=subprocess.PIPE, text=True, env=env, timeout=10)
            check((run.returncode == 0) == ok, "--radius %s: exit %d %s"
                  % (value, run.returncode, run.stderr))
        ramp = os.path.join(directory, "shades.ramp")
        with open(ramp, "w", encoding="utf-8") as f:
            f.write("glyphs = \u2591\u2592\u2593\u2588\n")
        log = os.path.join(directory, "frames.log")
        with Tmux("locale") as t:
            t.start_wrapped(["--frame-log", log, "--ramp", ramp], 100, 30,
                            prefix=["LOCPATH=" + locpath, "LC_ALL=de_DE.UTF-8"])
            screen, status = t.wait_status(lambda s: s["R"] and s["ramp"] == "shades",
                                           what="the status line under de_DE")
            check(status["R"] == "2.00" and status["alpha"] == "1.20"
                  and not comma_number.search(screen.last_row),
                  "the status line under de_DE: %r" % screen.last_row, screen)
            check(set("\u2591\u2592\u2593\u2588") & screen.characters(),
                  "the UTF-8 ramp is not drawn under de_DE.UTF-8", screen)
            # Five pictures seen: at least five frames in the log.
            pictures = set()
            wait_until(lambda: pictures.add(tuple(t.capture().picture())) or len(pictures) >= 5,
                       harness.PATIENCE, "five frames under de_DE")
            t.type("q")
            t.check_restored(0, "q under de_DE")
        times = read_file(log).split()
        check(len(times) >= 5, "only %d frames logged" % len(times))
        bad = [line for line in times if not re.fullmatch(r"\d+\.\d{6}", line)]
        check(not bad, "--frame-log lines not written with a dot: %r" % bad[:3])


# More 1000x1000 frames than any machine draws in a couple of minutes: a benchmark that a signal
# ends, never its last frame.
ENDLESS_BENCHMARK = 1000000


def benchmark_seconds(figures):
    """How long a benchmark took, by its own figures line (frames / fps)."""
    found = re.search(r"(\d+) frames?: (\d+) fps", figures)
    return int(found.group(1)) / max(int(found.group(2)), 1) if found else 0.0


def read_pty(master, until=None, seconds=60.0):
    """What arrives on a pty's master side until `until` (bytes) has, or the other side closes,
    or `seconds` pass."""
    got = b""
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline and (until is None or until not in got):
        if not select.select([master], [], [], 0.2)[0]:
            continue
        try:
            chunk = os.read(master, 4096)
        except OSError:  # the child closed the pty's last other end
            break
        if not chunk:
            break
        got += chunk
    return got


@contextlib.contextmanager
def benchmark_on_pty(argv, preexec_fn=None, columns=None):
    """Runs argv with stderr on a pty (`columns` wide, if given); yields (child, master). Kills
    the child if it is left."""
    master, slave = os.openpty()
    if columns:
        fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, columns, 0, 0))
    child = None
    try:
        child = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=slave,
                                 stdin=subprocess.DEVNULL, preexec_fn=preexec_fn)
        os.close(slave)
        slave = None
        yield child, master
    finally:
        if slave is not None:
            os.close(slave)
        if child is not None and child.poll() is None:
            child.kill()
            child.wait()
        os.close(master)


@scenario("benchmark_progress")
def benchmark_progress():
    """A benchmark of more than a couple of seconds shows its progress on a terminal, in one
    line that the figures replace, and says nothing on stderr when it is not a terminal (issue 8,
    item 13)."""
    # Not sized from a probe: from a few frames up, four times as many until a run lasts the
    # 3 s it takes to show the line twice by its own clock.
    frames = 100
    while True:
        argv = [BINARY, "--benchmark", str(frames), "--size", "1000x1000"]
        with benchmark_on_pty(argv) as (child, master):
            shown = read_pty(master)
            out = child.stdout.read().decode()
            child.wait(timeout=600)
        check(child.returncode == 0, "exit %d" % child.returncode)
        if benchmark_seconds(out) >= 3.0 or frames >= ENDLESS_BENCHMARK:
            break
        frames *= 4
    text = shown.decode("utf-8", "replace")
    reports = re.findall(r"\rdonut-tui benchmark: frame (\d+) of %d \(\d+%%\), about [^\r]* left"
                         % frames, text)
    check(len(reports) >= 2, "%d frames (%.1f s): no progress on the terminal: %r"
          % (frames, benchmark_seconds(out), text[:300]))
    check([int(n) for n in reports] == sorted(int(n) for n in reports),
          "the frame count goes back: %s" % reports)
    check("\n" not in text, "progress took more than one line: %r" % text[:300])
    check(re.search(r"\r +\r$", text), "the progress line is not wiped at the end: %r"
          % text[-200:])
    check(out.count("\n") == 1 and out.startswith("donut-tui benchmark: 1000x1000, "),
          "the figures: %r" % out)
    piped = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=600)
    check(piped.returncode == 0 and piped.stderr == b"",
          "stderr piped: exit %d, %r" % (piped.returncode, piped.stderr[:200]))


@scenario("benchmark_interrupted")
def benchmark_interrupted():
    """Ctrl-C (SIGINT), SIGTERM or SIGUSR1 during a long benchmark wipes its progress line,
    prints no figures and ends the program by that signal, as it would have ended without the
    line; a signal ignored when it started (nohup's SIGHUP) stays ignored."""
    argv = [BINARY, "--benchmark", str(ENDLESS_BENCHMARK), "--size", "1000x1000"]
    patience = harness.PATIENCE * SUITE.scale

    def ignore_hangups():
        signal.signal(signal.SIGHUP, signal.SIG_IGN)

    for ending, ignored in ((signal.SIGINT, None), (signal.SIGTERM, None),
                            (signal.SIGUSR1, None), (signal.SIGINT, signal.SIGHUP)):
        name = signal.Signals(ending).name
        with benchmark_on_pty(argv, ignore_hangups if ignored else None) as (child, master):
            shown = read_pty(master, until=b"left", seconds=patience)
            check(b"left" in shown, "%s: no progress line after %.0f s: %r"
                  % (name, patience, shown[:300]))
            if ignored:
                child.send_signal(ignored)
                shown += read_pty(master, seconds=1.0)
                check(child.poll() is None, "an ignored SIGHUP ended the benchmark (exit %r)"
                      % child.returncode)
            child.send_signal(ending)
            shown += read_pty(master, seconds=patience)
            check(child.wait(timeout=patience) == -ending,
                  "%s: exit %r, want the signal" % (name, child.returncode))
            out = child.stdout.read().decode()
        text = shown.decode("utf-8", "replace")
        check(re.search(r"\r +\r$", text), "%s: the progress line is left on the terminal: %r"
              % (name, text[-200:]))
        check(out == "", "%s: figures printed: %r" % (name, out))
    # The wipe covers the terminal's row but its last column (a ^C echoed after the line).
    with benchmark_on_pty(argv, columns=100) as (child, master):
        shown = read_pty(master, until=b"left", seconds=patience)
        child.send_signal(signal.SIGINT)
        shown += read_pty(master, seconds=patience)
        child.wait(timeout=patience)
    check(shown.endswith(b"\r" + b" " * 99 + b"\r"),
          "at 100 columns the wipe is not 99 spaces: %r" % shown[-120:])
    # A terminal whose output is stopped (Ctrl-S) holds the line's write up: SIGTERM still ends
    # the program at once, as it would without the line.
    with benchmark_on_pty(argv) as (child, master):
        check(b"left" in read_pty(master, until=b"left", seconds=patience), "no progress line")
        os.write(master, b"\x13")  # Ctrl-S, as typed
        try:
            time.sleep(1.0)  # a write or more held up
            child.send_signal(signal.SIGTERM)
            try:
                rc = child.wait(timeout=patience)
            except subprocess.TimeoutExpired:
                rc = None
        finally:
            os.write(master, b"\x11")  # Ctrl-Q
        check(rc == -signal.SIGTERM, "SIGTERM with the output stopped: exit %r after %.0f s"
              % (rc, patience))


# ---------------------------------------------------------------------------------------------
# Refusals: no tmux, a pty where a terminal is wanted.


def run_refusing(stdin_tty, stdout_tty, term, what):
    """Runs BINARY with the given stdin/stdout and TERM; checks it refuses cleanly."""
    env = dict(os.environ)
    if term is None:
        env.pop("TERM", None)
    else:
        env["TERM"] = term
    result = SUITE.run_in_pty([BINARY], env, stdin_tty, stdout_tty, timeout=5.0)
    if result["timed_out"]:
        raise TestFailure("%s: donut-tui did not exit in %.0f s" % (what, result["timeout"]))
    rc, err, output = result["rc"], result["err"], result["out"]
    problems = []
    if rc == 0:
        problems.append("exit code 0, want non-zero")
    problems += message_problems(err)
    if b"\x1b" in output:
        problems.append("escape bytes on stdout: %r" % output[:200])
    check(not problems, "%s:\n  %s" % (what, "\n  ".join(problems)))
    print("%s: rc %d, %s" % (what, rc, err.strip()))


scenario("refuse_stdin_not_tty")(
    lambda: run_refusing(False, True, "xterm-256color", "stdin is /dev/null"))
scenario("refuse_stdout_not_tty")(
    lambda: run_refusing(True, False, "xterm-256color", "stdout is a file"))
scenario("refuse_term_dumb")(lambda: run_refusing(True, True, "dumb", "TERM=dumb"))
scenario("refuse_term_unset")(lambda: run_refusing(True, True, None, "TERM unset"))
scenario("refuse_term_unknown")(
    lambda: run_refusing(True, True, "no-such-terminal", "TERM=no-such-terminal"))


# ---------------------------------------------------------------------------------------------
# Recording (--record) and snapshots (S)


def cast_lines(path):
    """The header and the events of an asciicast v2 file: every line must be JSON."""
    with open(path, encoding="utf-8") as cast:
        lines = cast.read().split("\n")
    check(lines and lines[-1] == "", "the recording %s does not end in a newline" % path)
    try:
        decoded = [json.loads(line) for line in lines[:-1]]
    except ValueError as error:
        raise TestFailure("a line of %s is not JSON: %s" % (path, error))
    check(decoded, "the recording %s is empty" % path)
    return decoded[0], decoded[1:]


def event_problems(events):
    problems = []
    last = 0.0
    for event in events:
        if not (isinstance(event, list) and len(event) == 3 and event[1] in ("o", "r")
                and isinstance(event[0], (int, float)) and isinstance(event[2], str)):
            problems.append("not an event: %r" % (event,))
        elif event[0] < last:
            problems.append("time goes back: %r after %.6f" % (event, last))
        else:
            last = event[0]
    return problems


def environment_of(pid):
    with open("/proc/%d/environ" % pid, "rb") as environ:
        pairs = [item.split(b"=", 1) for item in environ.read().split(b"\0") if b"=" in item]
    return {key.decode(): value.decode(errors="replace") for key, value in pairs}


def settled(t, what, quiet=0.4, timeout=3.0):
    """The pane with its escapes once it has not changed for `quiet` seconds."""
    deadline = time.monotonic() + SUITE.scale * harness.patient(timeout)
    last = t.capture(escapes=True)
    while time.monotonic() < deadline:
        time.sleep(quiet)
        now = t.capture(escapes=True)
        if now == last:
            return now
        last = now
    raise TestFailure("the pane kept changing: " + what)


@scenario("record")
def record():
    """--record FILE.cast: a header with the terminal's size at the start and TERM, "o" events in
    time order, an "r" event for a resize; cut off by SIGKILL it is valid line by line up to its
    last event, and `asciinema cat` replays it into a pane of the last size to exactly what tmux
    showed at the end, colours included."""
    with Tmux("record") as t:
        path = os.path.join(t.dir, "session.cast")
        t.start_wrapped(["--record", path, "--colour", "ice"], 80, 24)
        t.wait_donut()
        pid = t.program_pid()
        term = environment_of(pid).get("TERM")
        t.type("m")
        t.resize(90, 26)
        t.wait_screen(lambda s: s.width == 90 and parse_status(s.last_row) is not None
                      and "half" in s.last_row, 3.0, "the half mode at 90x26")
        t.type(" ")
        t.wait_status(lambda s: s["paused"], what="PAUSED")
        shown = settled(t, "the paused donut at 90x26")
        os.kill(pid, signal.SIGKILL)
        wait_gone([pid], harness.PATIENCE * SUITE.scale)
        header, events = cast_lines(path)
        replayed = replay_screen(path, 90, 26, shown)
    check(header.get("version") == 2 and header.get("width") == 80 and header.get("height") == 24,
          "the header is %r, want version 2, 80x24" % header)
    check(isinstance(header.get("timestamp"), int)
          and abs(header["timestamp"] - time.time()) < 600, "timestamp %r" % header)
    check(term and header.get("env", {}).get("TERM") == term,
          "the header's TERM is %r, the program's %r" % (header.get("env"), term))
    problems = event_problems(events)
    check(not problems, "events: " + "; ".join(problems[:5]))
    resizes = [event[2] for event in events if event[1] == "r"]
    check(resizes == ["90x26"], "resize events %r, want ['90x26']" % resizes)
    check(replayed == shown, "asciinema cat ends on another screen:\n--- tmux showed ---\n%s\n"
          "--- the replay ---\n%s" % ("\n".join(shown), "\n".join(replayed)))


def replay_screen(path, width, height, expected):
    """What `asciinema cat path` leaves in a fresh pane (tmux gives it the terminal it needs),
    once it is `expected` or has stopped changing."""
    with Tmux("replay") as replay:
        replay.start(["sh", "-c", 'asciinema cat "$0"; sleep 60', path], width, height)
        with contextlib.suppress(TestFailure):
            SUITE.wait_until(lambda: replay.capture(escapes=True) == expected, 5.0,
                             "the replay to show what tmux showed")
        return settled(replay, "the replay")


@scenario("record_bytes")
def record_bytes():
    """Through a pty: the recording holds exactly the bytes the terminal got, in order, from
    the first to the last (the restore at the end included), but the switches of its input
    modes (mouse and focus reports, bracketed paste), and the run ends with status 0."""
    import pexpect
    with tempfile.TemporaryDirectory(prefix="donut-e2e-record-") as directory:
        path = os.path.join(directory, "session.cast")
        env = dict(os.environ, TERM="xterm-256color", LC_ALL="C.UTF-8")
        env.pop("COLORTERM", None)
        got = []
        child = pexpect.spawn(BINARY, ["--record", path, "--paused", "--mode", "braille",
                                       "--colour", "off"],
                              dimensions=(24, 80), env=env)
        try:
            def read_until(text):
                deadline = time.monotonic() + SUITE.scale * harness.PATIENCE
                while text not in b"".join(got) and time.monotonic() < deadline:
                    with contextlib.suppress(pexpect.TIMEOUT):
                        got.append(child.read_nonblocking(65536, timeout=0.1))
                check(text in b"".join(got), "no %r from the program" % text)
            read_until(b"PAUSED")
            child.send("c")
            read_until(b"colour gray")
            child.send("q")
            with contextlib.suppress(pexpect.EOF, pexpect.TIMEOUT):
                while True:
                    got.append(child.read_nonblocking(65536,
                                                      timeout=SUITE.scale * harness.PATIENCE))
            child.close()
            check(child.exitstatus == 0, "exit status %r" % child.exitstatus)
        finally:
            if child.isalive():
                child.terminate(force=True)
        header, events = cast_lines(path)
    check((header["width"], header["height"], header["env"]["TERM"]) == (80, 24, "xterm-256color"),
          "header %r" % header)
    recorded = "".join(event[2] for event in events if event[1] == "o").encode("utf-8")
    check(b"\x1b[?1002h" in b"".join(got), "the terminal was not sent the mouse on")
    sent = re.sub(rb"\x1b\[\?(?:9|100[0-6]|101[56]|2004)[hl]", b"", b"".join(got))
    check(recorded == sent, "the recording (%d bytes) is not what the terminal got (%d bytes); "
          "they part at byte %d" % (len(recorded), len(sent),
                                    next((i for i, (a, b) in enumerate(zip(recorded, sent))
                                          if a != b), min(len(recorded), len(sent)))))
    check(b"\x1b[?1049l" in sent[-100:], "the terminal did not get the restore at the end")


SNAPSHOT_NAME = re.compile(r"saved (donut-\d{8}-\d{6}(?:-\d+)?\.txt)(, \.ans)? and \.png")


def read_bytes(path):
    with open(path, "rb") as handle:
        return handle.read()


def dump_bytes(args, env=None):
    return subprocess.run([BINARY, "--dump", "--size", "80x24", *args], stdout=subprocess.PIPE,
                          timeout=10, check=True, env=env).stdout


@scenario("snapshot")
def snapshot():
    """S saves the frame on the screen in the working directory: donut-YYYYmmdd-HHMMSS.txt,
    byte for byte what --dump writes for the same options and size, and with colour on the same
    name .ans, what --dump --colour writes; the status line says the name; a second S in the
    same second adds -1; a directory that cannot take the file is said in the status line."""
    args = ["--paused", "--angles", "0.9,0.3,0.4", "--mode", "quadrant"]
    env = dict(os.environ, LC_ALL="C.UTF-8")
    env.pop("COLORTERM", None)
    with Tmux("snapshot") as t:
        where = os.path.join(t.dir, "snapshots")
        os.mkdir(where)
        # Monochrome: the picture is compared with --dump's plain text.
        t.start_wrapped(args, 80, 24,
                        prefix=["-C", where, "-u", "COLORTERM", "LC_ALL=C.UTF-8", "NO_COLOR=1"])
        t.wait_donut(glyphs=MODE_GLYPHS["quadrant"])
        t.type("S")
        screen = t.wait_screen(lambda s: SNAPSHOT_NAME.search(s.last_row), 3.0,
                               "'saved donut-...txt' in the status line")
        name = SNAPSHOT_NAME.search(screen.last_row).group(1)
        check(not SNAPSHOT_NAME.search(screen.last_row).group(2), "an .ans without colour",
              screen)
        png = name[:-len(".txt")] + ".png"
        check(sorted(os.listdir(where)) == sorted([name, png]), "saved %r, the directory holds %r"
              % (name, os.listdir(where)))
        check(read_bytes(os.path.join(where, png)).startswith(b"\x89PNG\r\n\x1a\n"),
              "%s is not a PNG" % png)
        expected = dump_bytes(args, env)
        check(read_bytes(os.path.join(where, name)) == expected,
              "%s is not what --dump writes for the same frame:\n%s" % (name, expected.decode()))

        t.type("c")  # gray
        t.wait_status(lambda s: s["colour"] == "gray", what="colour gray")
        for _ in range(2):
            t.type("S")
        SUITE.wait_until(lambda: len(glob.glob(os.path.join(where, "*.ans"))) == 2, 3.0,
                         "two .ans files after S twice")
        coloured = dump_bytes(args + ["--colour", "gray"], env)
        texts = sorted(glob.glob(os.path.join(where, "donut-*.txt")))
        check(len(texts) == 3, "want 3 snapshots, have %r" % texts)
        for text in [path for path in texts if os.path.basename(path) != name]:
            stem = text[:-len(".txt")]
            check(read_bytes(stem + ".ans") == coloured,
                  "%s.ans is not what --dump --colour gray writes" % stem)
            plain = re.sub(rb"\x1b\[[0-9;]*m", b"", coloured)
            check(read_bytes(text) == plain, "%s is not the .ans without its colour" % text)
        stems = [os.path.basename(text)[:-len(".txt")] for text in texts]
        check(len(set(stems)) == 3, "names repeat: %r" % stems)
        # The working directory taken away: said in the status line, and the run goes on.
        for old in glob.glob(os.path.join(where, "*")):
            os.remove(old)
        os.rmdir(where)
        t.type("S")
        screen = t.wait_screen(lambda s: "cannot save in the working directory: " in s.last_row,
                               3.0, "'cannot save in the working directory: ...' in the status line")
        check("No such file or directory" in screen.last_row, "the reason is not said", screen)
        t.type("q")
        rc, screen, problems = t.exit_problems(0)
        check(not problems, "after q: " + "; ".join(problems), screen)


def newest_snapshot(where, count):
    """The path of the newest of `count` .txt snapshots in `where`, once there are that many."""
    SUITE.wait_until(lambda: len(glob.glob(os.path.join(where, "donut-*.txt"))) == count, 5.0,
                     "%d snapshot(s) in %s" % (count, where))
    return max(glob.glob(os.path.join(where, "donut-*.txt")), key=os.path.getmtime)


@scenario("paste")
def paste():
    """A paste (tmux paste-buffer -p, bracketed as the program asked) is no keystrokes: 2500
    pasted S write no file, a pasted q does not quit, and the keys after it count (issue 16,
    item 8)."""
    with Tmux("paste") as t:
        where = os.path.join(t.dir, "snapshots")
        os.mkdir(where)
        t.start_wrapped(["--paused"], 80, 24, prefix=["-C", where])
        t.wait_status(lambda s: s["R"] == "2.00", what="R 2.00")
        t.tmux("set-buffer", "-b", "pasted", "S" * 2500 + "mq+\x1b[A")
        t.tmux("paste-buffer", "-p", "-b", "pasted", "-t", t.session)
        t.type("+")
        screen = t.wait_status(lambda s: s["R"] == "2.25", 5.0,
                               "+ typed after the paste to make R 2.25")[0]
        check(t.program_pid() is not None, "the pasted q quit", screen)
        check(os.listdir(where) == [], "the paste saved %r" % os.listdir(where), screen)
        check(parse_status(screen.last_row)["mode"] in (None, "text"),
              "the pasted m changed the mode", screen)
        t.type("q")
        t.check_restored(0, "q after a paste")


@scenario("burst_snapshot")
def burst_snapshot():
    """S in the same write as a key that changes a setting (m S, c S, Tab S) saves the picture
    of the new setting, as --dump writes it: the keys apply in order (issue 16, item 15)."""
    args = ["--paused", "--angles", "0.9,0.3,0.4", "--mode", "text"]
    env = dict(os.environ, LC_ALL="C.UTF-8")
    env.pop("COLORTERM", None)
    names = ramp_names()
    with Tmux("burst") as t:
        where = os.path.join(t.dir, "snapshots")
        os.mkdir(where)
        # Monochrome: the picture is compared with --dump's plain text.
        t.start_wrapped(args, 80, 24,
                        prefix=["-C", where, "-u", "COLORTERM", "LC_ALL=C.UTF-8", "NO_COLOR=1"])
        t.wait_donut()
        t.type("mS")
        saved = newest_snapshot(where, 1)
        check(read_bytes(saved) == dump_bytes(args + ["--mode", "half"], env),
              "m S saved another picture than --dump --mode half")
        t.type("cS")
        saved = newest_snapshot(where, 2)
        coloured = dump_bytes(args + ["--mode", "half", "--colour", "gray"], env)
        check(read_bytes(saved[:-len(".txt")] + ".ans") == coloured,
              "c S saved another picture than --dump --colour gray")
        t.type("\tS")
        saved = newest_snapshot(where, 3)
        check(read_bytes(saved[:-len(".txt")] + ".ans")
              == dump_bytes(args + ["--mode", "half", "--colour", "gray", "--ramp", names[1]], env),
              "Tab S saved another picture than --dump --ramp %s" % names[1])
        t.type("q")
        t.check_restored(0, "q after the snapshots")


@scenario("snapshot_answers")
def snapshot_answers():
    """S on the too-small screen says it cannot save (issue 16, item 16); in 8 colours a
    block mode's snapshot is still --dump --colour's picture, background colours and all."""
    args = ["--paused", "--angles", "0.9,0.3,0.4", "--mode", "quadrant", "--colour", "gray"]
    env = dict(os.environ, LC_ALL="C.UTF-8")
    env.pop("COLORTERM", None)
    with Tmux("snapanswers") as t:
        where = os.path.join(t.dir, "snapshots")
        os.mkdir(where)
        t.start_wrapped(args, 80, 24, prefix=["-C", where, "-u", "COLORTERM", "LC_ALL=C.UTF-8",
                                              "TERM=screen"])
        t.wait_donut(glyphs=MODE_GLYPHS["quadrant"])
        t.type("S")
        saved = newest_snapshot(where, 1)
        expected = dump_bytes(args, env)
        check(re.search(rb"\x1b\[[0-9;]*48;", expected), "--dump has no background colours")
        check(read_bytes(saved[:-len(".txt")] + ".ans") == expected,
              "in 8 colours the .ans is not what --dump --colour gray writes")
        t.resize(60, 4)
        t.wait_screen(lambda s: s.contains("too small"), 5.0, "the too-small screen")
        t.type("S")
        screen = t.wait_screen(lambda s: s.contains("cannot save: the screen is too small"), 3.0,
                               "S on the too-small screen to say it cannot save")
        t.resize(10, 3)
        t.type("S")
        t.wait_screen(lambda s: s.width == 10 and s.contains("not saved"), 3.0,
                      "S at 10x3 to say 'not saved'")
        check(len(glob.glob(os.path.join(where, "donut-*.txt"))) == 1, "too small, but saved",
              screen)
        t.type("q")
        t.check_restored(0, "q on the too-small screen")


@scenario("speed_digits")
def speed_digits():
    """The digits set the speed of every rate (issue 19): --speed 3 shows "speed 3", 9 shows
    "speed 9" with the rates as they were, 5 (the rates as set) shows while featured; a bad
    --speed is one line naming the option and its range, exit 2."""
    with Tmux("speeddigits") as t:
        t.start_wrapped(["--speed", "3"], 100, 30)
        t.wait_status(lambda s: s["speed"] == "3", harness.PATIENCE, "--speed 3 shown")
        t.type("9")
        screen, status = t.wait_status(lambda s: s["speed"] == "9", harness.PATIENCE,
                                       "9 to show speed 9")
        check(status["alpha"] == "1.20", "9 changed the rate about x: %r" % status["alpha"],
              screen)
        t.type("5")
        t.wait_status(lambda s: s["speed"] == "5", harness.PATIENCE,
                      "5 to show speed 5 while featured")
        t.wait_status(lambda s: s["speed"] is None, harness.PATIENCE,
                      "speed 5 to leave the line after a while")
        t.type("q")
        check(t.exit_code() == 0, "q: exit %d" % t.exit_code())
    bad = subprocess.run([BINARY, "--speed", "bad"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, timeout=30)
    check(bad.returncode == 2 and bad.stdout == "" and bad.stderr.count("\n") == 1
          and bad.stderr.startswith("donut-tui: ") and "--speed" in bad.stderr,
          "--speed bad: exit %d, %r" % (bad.returncode, bad.stderr))


@scenario("tour")
def tour():
    """--tour 3 in the interactive run moves on to the tour's next stop (the sphere, braille,
    upper-left) after 3 s and on again after that (issue 19). Wide enough for the light beside
    the longest shape's field."""
    with Tmux("tour") as t:
        t.start_wrapped(["--tour", "3"], 140, 30)
        t.wait_status(lambda s: s["mode"] == "text", harness.PATIENCE, "text at the start")
        t.wait_screen(lambda s: " sphere " in s.last_row, harness.PATIENCE, "the sphere next")
        t.wait_status(lambda s: s["mode"] == "braille" and s["light"] == "upper-left",
                      harness.PATIENCE, "the tour's braille stop")
        t.wait_status(lambda s: s["mode"] == "text" and s["light"] == "above",
                      harness.PATIENCE, "the tour's next stop")
        t.type("q")
        check(t.exit_code() == 0, "q: exit %d" % t.exit_code())


@scenario("model_shape")
def model_shape():
    """--model is one more row of the shape cycle: the run starts on it, named by its file's
    base name, n goes on to the torus and N back to it; with every rate at 0 a change of shape
    still runs to its end, the torus whole as --dump draws it (issue 19)."""
    gem = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "assets",
                       "models", "gem.obj")
    with Tmux("modelshape") as t:
        t.start_wrapped(["--model", gem, "--rates", "0,0,0"], 80, 24)
        t.wait_screen(lambda s: " gem.obj " in s.last_row, harness.PATIENCE, "gem.obj named")
        t.type("n")
        torus = SUITE.dump(BINARY, 80, 24, ["--rates", "0,0,0"]).picture()
        t.wait_screen(lambda s: " R 2.00 " in s.last_row and s.picture() == torus,
                      harness.PATIENCE, "n: the torus, whole, though nothing turns")
        t.type("N")
        t.wait_screen(lambda s: " gem.obj " in s.last_row, harness.PATIENCE, "N: gem.obj again")
        t.type("q")
        check(t.exit_code() == 0, "q: exit %d" % t.exit_code())


@scenario("small_answers")
def small_answers():
    """Keys that cannot do what they say answer why: ? at 12x5 (85 pages before), m at 40
    columns in a non-UTF-8 locale (a short notice), Tab with only non-ASCII ramps besides
    classic in a non-UTF-8 locale (issue 16, item 20); 0 makes the status line say still."""
    with Tmux("smallanswers") as t:
        ramps = os.path.join(t.dir, "tree", "assets", "ramps")
        os.makedirs(ramps)
        with open(os.path.join(ramps, "blocks.ramp"), "w", encoding="utf-8") as ramp:
            ramp.write("glyphs = .\u2591\u2592\u2593\u2588\n")
        t.binary = os.path.join(t.dir, "tree", "donut-tui")
        subprocess.run(["cp", BINARY, t.binary], check=True)
        t.start_wrapped(["--paused"], 40, 12, prefix=["-u", "LANG", "LC_ALL=C"])
        t.wait_donut(min_height=0)
        t.keys("Tab")
        t.wait_screen(lambda s: "ramps need UTF-8" in s.last_row, 3.0,
                      "Tab to say the other ramps need UTF-8")
        t.type("m")
        t.wait_screen(lambda s: "modes need UTF-8" in s.last_row, 3.0,
                      "m at 40 columns to say the modes need UTF-8")
        t.type(" 0")
        t.wait_screen(lambda s: s.rows[-1].startswith("still"), 8.0,
                      "'still' after 0 (once the notice has gone), not a frame rate")
        t.resize(12, 5)
        t.wait_screen(lambda s: s.width == 12 and not s.contains("too small"), 5.0, "12x5")
        t.type("?")
        screen = t.wait_screen(lambda s: "too small" in s.last_row, 3.0,
                               "? at 12x5 to say the help does not fit")
        check(not screen.contains("donut-tui keys") and not screen.contains("\u250c"),
              "a help box at 12x5", screen)
        t.resize(40, 12)
        t.wait_screen(lambda s: s.width == 40 and s.rows[-1].startswith("still"), 5.0, "40x12")
        t.type("?")
        t.wait_screen(lambda s: s.contains("donut-tui keys"), 3.0, "the help at 40x12")
        t.keys("Escape")
        t.keys("Escape")
        t.check_restored(0, "Esc, Esc")


# ---------------------------------------------------------------------------------------------
# pyte: the exact grid through a pty


class PyteSession:
    def __init__(self, args, rows=24, columns=80):
        import pexpect
        import pyte
        self.pexpect = pexpect
        self.screen = pyte.Screen(columns, rows)
        self.stream = pyte.ByteStream(self.screen)
        env = dict(os.environ, TERM="xterm-256color")
        self.child = pexpect.spawn(BINARY, args, dimensions=(rows, columns), env=env)

    def pump(self, quiet=0.15, limit=3.0):
        """Feeds output to pyte until none arrives for `quiet` seconds (or `limit` passes)."""
        deadline = time.monotonic() + limit
        while time.monotonic() < deadline:
            try:
                self.stream.feed(self.child.read_nonblocking(65536, timeout=quiet))
            except self.pexpect.TIMEOUT:
                return
            except self.pexpect.EOF:
                return

    def grab(self):
        return Screen(list(self.screen.display), self.screen.columns)

    def wait(self, predicate, timeout, what):
        def grab():
            self.pump(quiet=0.05, limit=0.2)
            return self.grab()
        return SUITE.wait_for_screen(grab, predicate, timeout, what + " (pyte)", interval=0)

    def quit(self):
        self.child.send("q")
        self.child.expect(self.pexpect.EOF, timeout=harness.PATIENCE * SUITE.scale)
        self.child.close()
        return self.child.exitstatus

    def close(self):
        if self.child.isalive():
            self.child.terminate(force=True)


@scenario("pyte_grid")
def pyte_grid():
    def grid_ok(screen, paused):
        return (not donut_problems(screen) and not screen.rows[22].strip() and
                screen.last_row.startswith("PAUSED  " + STATUS_START if paused else STATUS_START))

    session = PyteSession([])
    try:
        screen = session.wait(lambda s: grid_ok(s, False), 3.0, "a donut on the 80x24 grid")
        check((screen.width, screen.height) == (80, 24), "grid is %dx%d"
              % (screen.width, screen.height))
        check(not screen.rows[0].strip() and not screen.rows[22].strip(),
              "rows 0 and 22 must be blank", screen)
        check(session.screen.cursor.hidden, "the cursor is not hidden while running", screen)
        box = bounding_rows(screen.picture())
        cells = nonblank_cells(screen.picture())
        middle = (min(c for _, c, _ in cells) + max(c for _, c, _ in cells)) / 2
        check(abs(middle - 39.5) <= 2, "the donut is not centred across 80 columns "
              "(columns centre %.1f)" % middle, screen)
        check(box[1] <= 21, "the donut reaches row %d, want a blank row 22" % box[1], screen)
        rc = session.quit()
        check(rc == 0, "q exited %r" % rc)
    finally:
        session.close()

    args = ["--paused"]
    session = PyteSession(args)
    try:
        first = session.wait(lambda s: grid_ok(s, True), 3.0, "a paused donut on the grid")
        time.sleep(0.5)
        session.pump()
        second = session.grab()
        check(first == second, "--paused: two screens 0.5 s apart differ\n" + first.text(),
              second)
        expected = SUITE.dump(BINARY, 80, 24, args)
        check(second.picture() == expected.picture(),
              "--paused grid differs from --dump --size 80x24 --paused\n--- dump ---\n"
              + expected.text(), second)
        rc = session.quit()
        check(rc == 0, "q exited %r" % rc)
    finally:
        session.close()


# ---------------------------------------------------------------------------------------------
# Issue 10: the mouse, what a terminal sends by itself, the screensaver


# What a terminal sends unasked or in reply; before the input was decoded whole, the X10 report
# quit (Esc, space, q) and the OSC 11 reply stopped the rotation (its '0').
TERMINAL_REPLIES = ("\x1b[M q!", "\x1b]11;rgb:0000/0000/0000\x1b\\", "\x1b[I\x1b[O",
                    "\x1b[?64;1;2;6;22c", "\x1bP>|tmux 3.3a\x1b\\", "\x1b[" + "1;" * 30 + "m",
                    "\x1b[<35;10;5M")
MOUSE_ON = {"mouse_any_flag": "1", "mouse_button_flag": "1", "mouse_sgr_flag": "1"}
MOUSE_OFF = dict.fromkeys(MOUSE_ON, "0")


def mouse_flags(t):
    return dict(zip(MOUSE_ON, t.display(" ".join("#{%s}" % f for f in MOUSE_ON)).split(" ")))


def sgr(button, column, row, release=False):
    """An SGR mouse report for the cell at (column, row), counted from 0."""
    return "\x1b[<%d;%d;%d%s" % (button, column + 1, row + 1, "m" if release else "M")


def differing_cells(a, b):
    return sum(x != y for row_a, row_b in zip(a.picture(), b.picture()) for x, y in zip(row_a, row_b))


@scenario("mouse")
def mouse():
    """The terminal reports the mouse while donut-tui runs (button events, SGR form) and no longer
    after q; a left drag turns the paused donut and a drag back brings it back; the wheel steps R,
    in SGR and X10 form; a right-button drag does nothing."""
    with Tmux("mouse") as t:
        t.start_wrapped(["--paused"], 100, 30)
        start_screen, start = t.wait_status(lambda s: s["R"] == "2.00", what="R 2.00")
        t.wait_donut()
        start_screen = t.capture()
        check(mouse_flags(t) == MOUSE_ON, "mouse reporting is not on while running: %s"
              % mouse_flags(t))
        t.type(sgr(2, 50, 15) + sgr(34, 56, 15) + sgr(2, 56, 15, release=True))
        check(t.round_trip("a right-button drag") == start_screen,
              "a right-button drag changed the picture", t.capture())
        t.type(sgr(0, 50, 15) + sgr(32, 53, 15) + sgr(32, 56, 16))
        dragged = settled_change(t, start_screen, "a left drag to turn the paused donut")
        check(differing_cells(dragged, start_screen) > 50,
              "a drag of 6 columns and a row barely changed the picture", dragged)
        status = parse_status(dragged.last_row)
        check(status and status["paused"] and status["alpha"] == start["alpha"]
              and status["R"] == "2.00", "the drag changed the status line", dragged)
        check(not donut_problems(dragged, min_height=0), "after the drag: %s"
              % donut_problems(dragged, min_height=0), dragged)
        t.type(sgr(32, 53, 15) + sgr(32, 50, 15) + sgr(0, 50, 15, release=True))
        back = t.wait_screen(lambda s: differing_cells(s, start_screen) <= 3, 2.0,
                             "a drag back to bring back the start picture")
        check(back.last_row == start_screen.last_row, "after the drag back", back)
        t.type(sgr(64, 50, 15))
        t.wait_status(lambda s: s["R"] == "2.25", what="the wheel up to make R 2.25")
        t.type(sgr(65, 50, 15) + sgr(65, 50, 15))
        t.wait_status(lambda s: s["R"] == "1.75", what="the wheel down twice to make R 1.75")
        t.type("\x1b[M`!!")  # X10: button 64, the wheel up, at the top-left cell
        t.wait_status(lambda s: s["R"] == "2.00", what="an X10 wheel report to make R 2.00")
        t.type("q")
        t.check_restored(0, "q after using the mouse")
        check(mouse_flags(t) == MOUSE_OFF, "after q the mouse is still reported: %s"
              % mouse_flags(t))


@scenario("no_mouse")
def no_mouse():
    """--no-mouse asks for no mouse reports, and reports that come all the same do nothing."""
    with Tmux("no_mouse") as t:
        t.start_wrapped(["--paused", "--no-mouse"], 100, 30)
        t.wait_status(lambda s: s["R"] == "2.00", what="R 2.00")
        start_screen = t.wait_donut()
        check(mouse_flags(t) == MOUSE_OFF, "--no-mouse, but the mouse is reported: %s"
              % mouse_flags(t))
        t.type(sgr(0, 50, 15) + sgr(32, 56, 18) + sgr(0, 56, 18, release=True) + sgr(64, 5, 5)
               + "\x1b[M`!!")
        after = t.round_trip("the mouse reports")
        check(not t.has_exited(), "mouse reports ended the program")
        check(after == start_screen, "with --no-mouse a drag or the wheel changed the "
              "picture", t.capture())
        t.type("q")
        t.check_restored(0, "q with --no-mouse")


@scenario("terminal_replies")
def terminal_replies():
    """Replies and reports, sent all at once as a terminal would, are no keys: the paused donut
    and its status line stay as they were, with the mouse on and off; a key afterwards acts."""
    for args in ([], ["--no-mouse"]):
        with Tmux("replies") as t:
            t.start_wrapped(["--paused", *args], 100, 30)
            t.wait_status(lambda s: True, what="the status line")
            start_screen = t.wait_donut()
            t.type("".join(TERMINAL_REPLIES))
            after = t.round_trip("the replies")
            check(not t.has_exited(), "the replies ended the program (%s)" % " ".join(args))
            check(after == start_screen, "the replies changed the screen (%s)"
                  % " ".join(args), t.capture())
            t.type("i")
            t.wait_screen(lambda s: s.last_row == "", 2.0, "'i' after the replies")
            t.type("q")
            t.check_restored(0, "q after the replies")


@scenario("split_report")
def split_report():
    """A mouse report split by a pause longer than the 200 ms the program waits for a
    sequence's end (ESC [ < 64 ; 40 ; then 12M) is still no keys: the M does not switch the
    mode, the 1 and the 2 do nothing, and the report it completes is the wheel stepping R
    (issue 16, item 7). An X10 report split so (ESC [ M and a space, then q!) does not quit.
    A head whose tail has not come 2 s later is forgotten: the + typed then is the key."""
    with Tmux("splitreport") as t:
        t.start_wrapped(["--paused", "--mode", "text"], 100, 30)
        t.wait_status(lambda s: s["R"] == "2.00" and s["mode"] == "text", what="R 2.00, text")
        # As hex: tmux takes an argument's trailing ';' for the end of its command.
        t.tmux("send-keys", "-t", t.session, "-H", *("%02x" % ord(c) for c in "\x1b[<64;40;"))
        time.sleep(0.6)  # past the 200 ms: the program drops the start, as a slow link makes it
        t.type("12M")
        screen, status = t.wait_status(lambda s: s["R"] == "2.25", 3.0,
                                       "the completed wheel report to make R 2.25")
        check(status["mode"] == "text", "the tail's M switched the mode", screen)
        t.type("\x1b[M ")
        time.sleep(0.6)
        t.type("q!")
        t.type("+")
        t.wait_status(lambda s: s["R"] == "2.50", 3.0, "+ after the split X10 report")
        check(not t.has_exited(), "the split X10 report's q quit")
        # A head whose tail never comes is forgotten after 2 s of no input: a + typed later (a
        # byte that would continue it) is the key.
        t.tmux("send-keys", "-t", t.session, "-H", *("%02x" % ord(c) for c in "\x1b[1;"))
        time.sleep(3.5)  # past the 2 s, with room for a late read of the head
        t.type("+")
        t.wait_status(lambda s: s["R"] == "2.75", 3.0, "+ typed 2 s after a stalled head")
        t.type("q")
        t.check_restored(0, "q after the split reports")


@scenario("screensaver")
def screensaver():
    """-s: the donut alone, spinning, with mouse reporting on; replies, focus and motion reports
    and a resize do not end it, and the resize redraws it at the new size; a key ends it with
    exit status 0, the terminal as it was."""
    with Tmux("screensaver") as t:
        t.start_wrapped(["-s"], 100, 30)
        screen = t.wait_donut()
        check(screen.last_row == "", "the screensaver shows a status line", screen)
        check(picture_moves(t), "the screensaver does not spin", t.capture())
        check(mouse_flags(t) == MOUSE_ON, "no mouse reports in the screensaver: %s"
              % mouse_flags(t))
        # Not the X10 press, which is a click: its motion report instead.
        replies = [reply for reply in TERMINAL_REPLIES if reply != "\x1b[M q!"] + ["\x1b[MC!!"]
        t.type("".join(replies) + sgr(32, 20, 10) + sgr(0, 20, 10, release=True))
        time.sleep(0.5)
        check(not t.has_exited(), "a reply or report ended the screensaver", t.capture())
        t.resize(80, 24)
        resized = t.wait_screen(lambda s: s.width == 80 and not donut_problems(s), 3.0,
                                "the screensaver redrawn at 80x24")
        check(resized.last_row == "", "after the resize a status line shows", resized)
        time.sleep(0.5)
        check(not t.has_exited(), "a resize ended the screensaver")
        check(picture_moves(t), "after the resize the screensaver does not spin", t.capture())
        t.type("h")  # the help key, like any other
        t.check_restored(0, "a key in the screensaver")
        check(mouse_flags(t) == MOUSE_OFF, "after the screensaver the mouse is still reported")
    # From rates of 0 the wander gets it going (slowly: within a few seconds).
    with Tmux("screensaver_still") as t:
        t.start_wrapped(["-s", "--rates", "0,0,0"], 100, 30)
        t.wait_donut()
        check(picture_moves(t, within=4.0), "from --rates 0,0,0 the screensaver stays still",
              t.capture())
        t.type("q")
        t.check_restored(0, "q in the screensaver")


@scenario("screensaver_quits")
def screensaver_quits():
    """Any key or a click ends the screensaver with exit status 0: Esc, an arrow, F5, Alt+x,
    a left or right click, the wheel."""
    ways = [("keys", "Escape"), ("keys", "Up"), ("keys", "F5"), ("keys", "M-x"),
            ("type", sgr(0, 30, 10)), ("type", sgr(2, 5, 5)), ("type", sgr(65, 5, 5))]
    for how, what in ways:
        with Tmux("saver_quits") as t:
            t.start_wrapped(["--screensaver"], 80, 24)
            t.wait_donut(min_height=0)
            if how == "keys":
                t.keys(what)
            else:
                t.type(what)
            t.check_restored(0, "%r in the screensaver" % what)


# ---------------------------------------------------------------------------------------------


def main(argv):
    global BINARY
    if len(argv) == 3:
        BINARY = os.path.abspath(argv[1])
    return run_cases({name: lambda _binary, run=run: run() for name, run in SCENARIOS.items()},
                     argv, __doc__)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
