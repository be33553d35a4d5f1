#!/usr/bin/env python3
"""The whole system's CPU at 30 fps in a real terminal: a program, the xterm it runs in and the
X server (Xvfb) together, from /proc/PID/schedstat (nanoseconds on the CPU), against the naive
ncurses program (bench/naive_curses.cpp) in an identical xterm.

Usage: bench/measure_xterm.py [--display N] [--seconds S] [--rounds R] [--naive PROGRAM]
                              [--json FILE] BUILD_DIR [CONFIG...]

Each configuration runs in its own xterm (DejaVu Sans Mono 11 pt, as scripts/screenshots has
it, TERM=xterm-256color, COLORTERM=truecolor) on the private Xvfb display N (default 35); one
xterm at a time, so that the X server's CPU in a window is that xterm's. In each round every
configuration and the naive program run once, the order turned every round; each run warms up
for 3 s and is then read over S seconds (default 10). Prints, per configuration, the median over
the rounds of program + xterm + Xvfb as a percentage of one core, its parts, and its ratio to
the naive program's whole system in the same round; as JSON with --json FILE too.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

CONFIGS = {
    "half-24bit": ["--mode", "half", "--colour", "amber", "--no-hud"],
    "text-colour": ["--mode", "text", "--colour", "amber", "--no-hud"],
}


def schedstat(pid):
    try:
        with open("/proc/%d/schedstat" % pid) as f:
            return int(f.read().split()[0])
    except OSError:
        return None


def tree_ns(pid):
    """CPU nanoseconds of pid and of its descendants still running."""
    total = schedstat(pid) or 0
    try:
        with open("/proc/%d/task/%d/children" % (pid, pid)) as f:
            children = [int(c) for c in f.read().split()]
    except OSError:
        children = []
    return total, sum(tree_ns(child)[0] + tree_ns(child)[1] for child in children)


def start_xvfb(display):
    if os.path.exists("/tmp/.X11-unix/X%d" % display):
        sys.exit("measure_xterm: display :%d is taken" % display)
    xvfb = subprocess.Popen(["Xvfb", ":%d" % display, "-screen", "0", "2400x1600x24",
                             "-nolisten", "tcp", "-noreset"], stderr=subprocess.DEVNULL)
    for _ in range(200):
        if os.path.exists("/tmp/.X11-unix/X%d" % display):
            time.sleep(0.5)
            return xvfb
        time.sleep(0.1)
    xvfb.kill()
    sys.exit("measure_xterm: Xvfb did not start on :%d" % display)


def run_one(display, size, command, seconds, xvfb_pid):
    env = {k: v for k, v in os.environ.items() if k not in ("COLUMNS", "LINES", "COLORTERM")}
    env.update({"LC_ALL": "C.UTF-8", "DISPLAY": ":%d" % display,
                "XDG_CONFIG_HOME": tempfile.gettempdir() + "/measure-xterm-no-config"})
    xterm = subprocess.Popen(
        ["xterm", "-u8", "-fa", "DejaVu Sans Mono", "-fs", "11", "-bg", "black", "-fg", "white",
         "-b", "0", "+sb", "-geometry", size + "+0+0", "-xrm", "XTerm*termName: xterm-256color",
         "-e", "env", "COLORTERM=truecolor"] + command, env=env, stderr=subprocess.DEVNULL)
    try:
        time.sleep(3.0)
        x0, p0 = tree_ns(xterm.pid)
        s0 = schedstat(xvfb_pid)
        time.sleep(seconds)
        x1, p1 = tree_ns(xterm.pid)
        s1 = schedstat(xvfb_pid)
    finally:
        xterm.terminate()
        xterm.wait()
    percent = lambda a, b: 100.0 * (b - a) / 1e9 / seconds
    parts = {"program": percent(p0, p1), "xterm": percent(x0, x1), "xvfb": percent(s0, s1)}
    parts["whole"] = parts["program"] + parts["xterm"] + parts["xvfb"]
    return parts


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build")
    parser.add_argument("--display", type=int, default=35)
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--size", default="100x30")
    parser.add_argument("--json")
    parser.add_argument("--naive", help="the naive program (default BUILD/bench/donut_naive_curses)")
    parser.add_argument("configs", nargs="*", default=list(CONFIGS))
    args = parser.parse_args()
    programs = {name: [os.path.join(args.build, "donut-tui")] + CONFIGS[name]
                for name in args.configs}
    programs["naive"] = [args.naive or os.path.join(args.build, "bench", "donut_naive_curses")]
    xvfb = start_xvfb(args.display)
    results = {name: [] for name in programs}
    try:
        names = list(programs)
        for round_number in range(args.rounds):
            order = names if round_number % 2 == 0 else names[::-1]
            for name in order:
                results[name].append(run_one(args.display, args.size, programs[name],
                                             args.seconds, xvfb.pid))
    finally:
        xvfb.terminate()
        xvfb.wait()
    summary = {}
    for name, runs in results.items():
        ratios = [run["whole"] / naive["whole"] for run, naive in zip(runs, results["naive"])]
        summary[name] = {key: statistics.median(run[key] for run in runs)
                         for key in ("whole", "program", "xterm", "xvfb")}
        summary[name]["ratio"] = statistics.median(ratios)
        summary[name]["ratios"] = ratios
        print("%-12s whole %6.2f%% (program %5.2f%%, xterm %5.2f%%, Xvfb %5.2f%%) = %.2fx the "
              "naive program's (rounds: %s)"
              % (name, summary[name]["whole"], summary[name]["program"], summary[name]["xterm"],
                 summary[name]["xvfb"], summary[name]["ratio"],
                 ", ".join("%.2f" % r for r in ratios)))
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"size": args.size, "seconds": args.seconds, "runs": results,
                       "summary": summary}, f, indent=1)


if __name__ == "__main__":
    main()
