#!/usr/bin/python3
"""donut-tui under valgrind (memcheck): no errors, no leaks.

Usage: valgrind_runs.py BINARY CASE[,CASE...]|all|list
Cases: dump (--dump --frames 100), benchmark (--benchmark 200), interactive (a short session
in a private tmux pane: keys, the help, resizes down to 2x1 and up to 200x60, then q),
one_column (the too-small message in a 1x1 and a 1x2 pane).

valgrind runs with --error-exitcode=1 --leak-check=full and counts definite, indirect and
possible leaks as errors. Memory still reachable at exit (curses' own tables) is not a leak.
"""

import os
import re
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rel_lib import Tmux, check, read_file, run_cases  # noqa: E402

VALGRIND = os.environ.get("DONUT_REL_VALGRIND", "valgrind")


def valgrind_args(log):
    return [VALGRIND, "--error-exitcode=1", "--leak-check=full",
            "--show-leak-kinds=definite,indirect,possible",
            "--errors-for-leak-kinds=definite,indirect,possible", "--log-file=" + log]


def log_problems(log_text, rc):
    problems = []
    if rc is not None and rc != 0:
        problems.append("exit status %d" % rc)
    summary = re.search(r"ERROR SUMMARY: (\d+) errors", log_text or "")
    if not summary:
        problems.append("no ERROR SUMMARY in valgrind's log")
    elif summary.group(1) != "0":
        problems.append("valgrind: %s errors" % summary.group(1))
    for kind in ("definitely lost", "indirectly lost", "possibly lost"):
        match = re.search(kind + r": ([\d,]+) bytes", log_text or "")
        if match and match.group(1) != "0":
            problems.append("%s: %s bytes" % (kind, match.group(1)))
    return problems


def summary_lines(log_text):
    keep = ("total heap usage", "ERROR SUMMARY", "All heap blocks", "definitely lost",
            "still reachable")
    return [re.sub(r"^==\d+== ", "", line).strip() for line in (log_text or "").splitlines()
            if any(k in line for k in keep)]


def headless(args):
    def run(binary):
        with tempfile.TemporaryDirectory(prefix="donut-rel-vg-") as directory:
            log = os.path.join(directory, "valgrind.log")
            done = subprocess.run(valgrind_args(log) + [binary, *args], stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE, timeout=120)
            text = read_file(log)
            problems = log_problems(text, done.returncode)
            if not done.stdout:
                problems.append("no output")
            check(not problems, "valgrind %s: %s\n%s" % (" ".join(args), "; ".join(problems),
                                                         text))
            print("valgrind %s: %s" % (" ".join(args), " | ".join(summary_lines(text))))
    return run


def case_interactive(binary):
    with Tmux("valgrind", binary) as t:
        log = os.path.join(t.dir, "valgrind.log")
        before = t.start_wrapped([], 80, 24, prefix=valgrind_args(log))
        t.wait_donut(timeout=40.0)
        for key in ("?", "x", "Y", "+", "]", "o", "\t", "i", "i", "."):
            t.type(key)
        t.keys("Escape")  # closes the help
        t.keys("BTab", "Up", "Left", "C-l")
        for width, height in ((200, 60), (40, 12), (12, 5), (11, 4), (5, 2), (2, 1), (100, 30)):
            t.resize(width, height)
        t.wait_donut(timeout=40.0, glyphs=set(".,-~:;=!*#$@'\"+<icoxsaeOX%&QoO0"))
        t.type("q")
        rc, screen, problems = t.restore_problems(0, before, rc_timeout=40.0, contents=False)
        text = read_file(log)
        problems += log_problems(text, None)
        check(not problems, "valgrind, interactive: %s\n%s" % ("; ".join(problems), text))
        print("valgrind interactive: %s" % " | ".join(summary_lines(text)))


def case_one_column(binary):
    """The too-small message in a 1-column pane (1x1, 1x2): curses must not read outside its
    own buffers to draw it."""
    with Tmux("valgrind1", binary) as t:
        log = os.path.join(t.dir, "valgrind.log")
        before = t.start_wrapped(["--rates", "0,0,0"], 80, 24, prefix=valgrind_args(log))
        t.wait_donut(timeout=40.0)
        for width, height in ((1, 2), (1, 1), (1, 2), (1, 1)):
            t.resize(width, height)
            t.wait_screen(lambda s: (s.width, s.height) == (width, height), 10.0,
                          "the pane at %dx%d" % (width, height))
            # Time for a frame or two under valgrind (nothing on a 1-cell screen to wait for);
            # too short a wait could only hide the error, never invent one.
            time.sleep(0.5)
        t.resize(100, 30)
        t.wait_donut(timeout=40.0)
        t.type("q")
        rc, screen, problems = t.restore_problems(0, before, rc_timeout=40.0, contents=False)
        text = read_file(log)
        problems += log_problems(text, None)
        first = re.search(r"==\d+== (Invalid .*?)\n==\d+== \n", text or "", re.S)
        check(not problems, "valgrind, 1-column pane: %s\n%s" % (
            "; ".join(problems), first.group(1) if first else text))
        print("valgrind 1-column pane: %s" % " | ".join(summary_lines(text)))


CASES = {
    "dump": headless(["--dump", "--frames", "100"]),
    "benchmark": headless(["--benchmark", "200"]),
    "interactive": case_interactive,
    "one_column": case_one_column,
}

if __name__ == "__main__":
    sys.exit(run_cases(CASES, sys.argv, __doc__))
