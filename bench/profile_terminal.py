#!/usr/bin/python3
"""Where donut-tui's time goes at 30 fps: the picture against the terminal side, per frame.

Runs donut-tui under valgrind --tool=callgrind in an 80x24 pane of a private tmux server, lets it
warm up, zeroes the counts, counts for a while, dumps them and quits. Then splits the
instructions of the window (callgrind_annotate --inclusive) per frame drawn:

  picture          FrameRenderer::render: transform, depth test, lighting, glyphs
  status line      compose_status_line, and writing it into curses (waddnstr)
  frame to curses  draw_frame less the status line and doupdate: put_row (setcchar per cell,
                   wadd_wchnstr), wnoutrefresh (the naive program: clear, mvaddch, wnoutrefresh)
  doupdate         curses comparing its screens and writing the changes (the write() included)
  the rest         the loop: waiting (ppoll, the user side), input, Model::advance, the frame rate

Instructions, not time: the kernel's side of write() and ppoll is not seen (doc/performance.md gives
what perf saw of it). Needs valgrind, tmux and /usr/bin/python3.

  bench/profile_terminal.py build/donut-tui [--seconds 20] [-- donut-tui options...]
  bench/profile_terminal.py build/bench/donut_naive_curses   # the same split of the naive one
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from measure_terminal import LOCALE, Terminal  # noqa: E402

PARTS = [
    ("picture", ["donut::FrameRenderer::render("]),
    ("status line", ["donut::compose_status_line(", ":waddnstr "]),
    ("frame to curses", ["donut::view::Screen::draw("]),  # less doupdate and waddnstr
    ("doupdate", [":doupdate_sp "]),
]
# What the terminal side is made of, for the details.
DETAILS = [":wadd_wchnstr ", ":setcchar ", ":wnoutrefresh ", ":wcwidth ", ":_nc_tiparm ",
           ":__sprintf_chk ", ":_nc_flush_sp ", "donut::compose_text(", ":waddch ", ":wclear ",
           ":wmove "]


def inclusive_costs(dump):
    """Function name -> inclusive instructions, from callgrind_annotate."""
    text = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", dump],
                          capture_output=True, text=True, check=True).stdout
    costs = {}
    for line in text.splitlines():
        m = re.match(r"^\s*([\d,]+) \(\s*[\d.]+%\)\s+(.*)$", line)
        if m:
            costs[m.group(2)] = int(m.group(1).replace(",", ""))
    return costs


def cost_of(costs, marker):
    return sum(cost for name, cost in costs.items() if marker in name and "PROGRAM" not in name)


def calls_to(dump, function):
    """How many times `function` (a prefix of its demangled name) was called in the dump."""
    ids, total, wanted = {}, 0, False
    with open(dump) as f:
        for line in f:
            m = re.match(r"^c?fn=\((\d+)\)(?: (.*))?$", line.rstrip("\n"))
            if m:
                if m.group(2):
                    ids[m.group(1)] = m.group(2)
                wanted = line.startswith("cfn=") and ids.get(m.group(1), "").startswith(function)
                continue
            if wanted and line.startswith("calls="):
                total += int(line.split()[0][len("calls="):])
                wanted = False
    return total


def valgrind_libexec():
    for directory in ("/usr/libexec/valgrind", "/usr/lib/x86_64-linux-gnu/valgrind",
                      "/usr/lib/valgrind"):
        if os.path.exists(os.path.join(directory, "callgrind-amd64-linux")):
            return directory
    raise RuntimeError("callgrind-amd64-linux not found (Debian: valgrind)")


def profile(binary, args, seconds, tmux):
    work = tempfile.mkdtemp(prefix="donut-profile-")
    dump_base = os.path.join(work, "callgrind.out")
    try:
        with Terminal("profile", tmux) as terminal:
            capture = os.path.join(work, "capture")
            valgrind = shutil.which("valgrind")
            # valgrind runs the program inside its tool's process.
            tool = os.path.join(valgrind_libexec(), "callgrind-amd64-linux")
            terminal.start([valgrind, "--tool=callgrind", "--callgrind-out-file=" + dump_base,
                            binary, *args], 80, 24, capture, ["env", "LC_ALL=" + LOCALE],
                           exe=tool)
            time.sleep(6.0)  # warm-up under valgrind: start-up, first frames
            control = ["callgrind_control"]
            subprocess.run(control + ["-z", str(terminal.pid)], check=True,
                           stdout=subprocess.DEVNULL)
            time.sleep(seconds)
            subprocess.run(control + ["-d", str(terminal.pid)], check=True,
                           stdout=subprocess.DEVNULL)
            terminal.quit(capture)
        dump = dump_base + ".1"
        costs = inclusive_costs(dump)
        frames = calls_to(dump, "donut::FrameRenderer::render(")
        total = next(cost for name, cost in costs.items() if "PROGRAM TOTALS" in name)
        return costs, frames, total
    finally:
        shutil.rmtree(work, ignore_errors=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("binary")
    parser.add_argument("--seconds", type=float, default=20.0)
    parser.add_argument("--tmux", default=shutil.which("tmux") or "tmux")
    own, args = sys.argv[1:], []
    if "--" in own:
        own, args = own[:own.index("--")], own[own.index("--") + 1:]
    options = parser.parse_args(own)
    costs, frames, total = profile(os.path.realpath(options.binary), args, options.seconds,
                                   options.tmux)
    picture = cost_of(costs, PARTS[0][1][0])
    status = sum(cost_of(costs, marker) for marker in PARTS[1][1])
    doupdate = cost_of(costs, PARTS[3][1][0])
    draw_frame = cost_of(costs, PARTS[2][1][0])
    if draw_frame > 0:
        to_curses = draw_frame - doupdate - cost_of(costs, ":waddnstr ")
    else:  # the naive program: clear, mvaddch per covered cell, and refresh's wnoutrefresh
        to_curses = sum(cost_of(costs, marker) for marker in (":wclear ", ":waddch ", ":wmove ",
                                                                ":wnoutrefresh "))
    rest = total - picture - status - to_curses - doupdate
    print("%s %s, 80x24, %.0f s under callgrind: %d frames, %.0f instructions per frame"
          % (os.path.basename(options.binary), " ".join(args), options.seconds, frames, total / max(1, frames)))
    for label, cost in (("picture", picture), ("status line", status),
                        ("frame to curses", to_curses), ("doupdate", doupdate),
                        ("the rest", rest)):
        print("  %-16s %9.0f per frame  %5.1f%%"
              % (label, cost / max(1, frames), 100 * cost / total))
    print("  inside:")
    for marker in DETAILS:
        cost = cost_of(costs, marker)
        print("    %-22s %9.0f per frame  %5.1f%%" % (marker.strip(": ("), cost / max(1, frames),
                                                    100 * cost / total))


if __name__ == "__main__":
    main()
