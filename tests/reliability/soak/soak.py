#!/usr/bin/python3
"""Soak runs (minutes each, not part of the normal CTest run).

Usage: soak.py BINARY headless|interactive|all

headless: `donut-tui --benchmark N --size 80x24` (N from DONUT_SOAK_FRAMES, default a million)
  with VmRSS read from /proc/PID/status every second: after the first seconds of warm-up the
  resident memory must stay within DONUT_SOAK_RSS_SLACK_KIB (default 256 KiB) of where it
  settled. Then frame N of --dump must equal the frame drawn directly at the accumulated angles
  (no drift): at most 2 cells may differ, for angles that land exactly on a cell boundary.
interactive: donut-tui in a private tmux pane gets DONUT_SOAK_KEYS random keys (default 10000)
  from the README's key table, in bursts, with a random resize (1x1 to 250x80) after each
  burst. It must be alive at the end, draw a donut at 120x40, and after q leave the tty modes,
  the cursor and the normal screen flags as they were. RSS is sampled after every burst.
DONUT_REL_SEED=N replays the random keys and sizes.
"""

import math
import os
import random
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from rel_lib import (Tmux, TestFailure, alive, check, donut_problems, rss_kib,  # noqa: E402
                     run_cases, seed)

FRAMES = int(os.environ.get("DONUT_SOAK_FRAMES", "1000000"))
KEYS = int(os.environ.get("DONUT_SOAK_KEYS", "10000"))
RSS_SLACK_KIB = int(os.environ.get("DONUT_SOAK_RSS_SLACK_KIB", "256"))
WARM_UP_SAMPLES = 3


def case_headless(binary):
    started = time.monotonic()
    process = subprocess.Popen([binary, "--benchmark", str(FRAMES), "--size", "80x24"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    samples = []
    while process.poll() is None:
        value = rss_kib(process.pid)
        if value is not None:
            samples.append(value)
        time.sleep(1.0)
    out, err = process.communicate()
    seconds = time.monotonic() - started
    check(process.returncode == 0, "--benchmark %d exited %d: %s" % (FRAMES, process.returncode,
                                                                    err))
    print(out.strip())
    check(len(samples) > WARM_UP_SAMPLES, "only %d RSS samples; more frames?" % len(samples))
    settled = samples[WARM_UP_SAMPLES:]
    print("headless: %d frames in %.0f s; VmRSS sampled %d times: min %d KiB, max %d KiB "
          "(after %d s of warm-up: min %d, max %d, spread %d KiB)"
          % (FRAMES, seconds, len(samples), min(samples), max(samples), WARM_UP_SAMPLES,
             min(settled), max(settled), max(settled) - min(settled)))
    check(max(settled) - min(settled) <= RSS_SLACK_KIB,
          "resident memory grew from %d to %d KiB over the run" % (min(settled), max(settled)))

    # No drift: frame N after N-1 steps of 1/30 s equals the frame at the accumulated angles.
    rates = (1.2, 0.35, 0.6)
    elapsed = (FRAMES - 1) / 30.0
    angles = ",".join("%.17g" % math.fmod(rate * elapsed, 2 * math.pi) for rate in rates)
    stepped = subprocess.run([binary, "--dump", "--frames", str(FRAMES)], stdout=subprocess.PIPE,
                             text=True, timeout=600, check=True).stdout
    direct = subprocess.run([binary, "--dump", "--angles", angles], stdout=subprocess.PIPE,
                            text=True, timeout=60, check=True).stdout
    differing = sum(a != b for a, b in zip(stepped, direct)) + abs(len(stepped) - len(direct))
    print("drift: frame %d by steps vs at angles %s: %d cells differ" % (FRAMES, angles,
                                                                       differing))
    check(differing <= 2, "after %d frames the picture drifted: %d cells differ from the one at "
          "the accumulated angles\n--- by steps ---\n%s--- direct ---\n%s"
          % (FRAMES, differing, stepped, direct))


# The README's key table as tmux key names, without the ones that end the run or stop it (q,
# Esc, Ctrl-C, Ctrl-Z). Esc is left out too: typed at tmux speed, Esc followed by "[" and "Z" is
# Shift-Tab to any terminal program, so whether it closed the help could not be known.
KEYS_TABLE = ["Space", "p", ".", "x", "X", "y", "Y", "z", "Z", "0", "-", "+", "=", "[", "]",
              "Tab", "BTab", "o", "Up", "Down", "Left", "Right", "r", "i", "?", "h", "F1", "C-l"]
TOGGLE_HELP = {"?", "h", "F1"}


def case_interactive(binary):
    run_seed = seed()
    rng = random.Random(run_seed)
    context = "(DONUT_REL_SEED=%d reproduces)" % run_seed
    with Tmux("soak", binary) as t:
        before = t.start_wrapped([], 120, 40)
        t.wait_donut()
        pid = t.program_pid()
        help_open = False
        sent = resizes = 0
        rss = [rss_kib(pid)]
        started = time.monotonic()
        while sent < KEYS:
            burst = [rng.choice(KEYS_TABLE) for _ in range(min(rng.randint(5, 40), KEYS - sent))]
            help_open ^= sum(key in TOGGLE_HELP for key in burst) % 2 == 1
            t.keys(*burst)
            sent += len(burst)
            width, height = rng.choice([(rng.randint(1, 250), rng.randint(1, 80)),
                                        (rng.randint(1, 12), rng.randint(1, 5)),
                                        (rng.randint(60, 250), rng.randint(20, 80))])
            t.resize(width, height)
            resizes += 1
            time.sleep(rng.choice((0, 0, 0.01, 0.03)))  # some bursts land mid-frame
            if not alive(pid) or t.has_exited():
                time.sleep(0.2)
                raise TestFailure("donut-tui ended (exit status %s) after %d keys and %d resizes, "
                                  "in or after the burst %s and the resize to %dx%d %s"
                                  % (t.exit_code() if t.has_exited() else "?", sent, resizes,
                                     burst, width, height, context))
            rss.append(rss_kib(pid))
        seconds = time.monotonic() - started
        t.resize(120, 40)
        if help_open:
            t.type("?")
        t.type("r")  # back to the start state (R, density, ramp, rates), paused or not
        screen = t.wait_screen(lambda s: s.width == 120 and not donut_problems(s), 10.0,
                               "the classic donut at 120x40 after the soak and r %s" % context)
        check(alive(pid), "donut-tui died at the end %s" % context)
        t.type("q")
        rc, screen, problems = t.restore_problems(0, before, contents=False)
        check(not problems, "after the soak and q %s:\n  %s" % (context, "\n  ".join(problems)),
              screen)
        print("interactive: %d keys and %d resizes in %.0f s, alive; VmRSS min %d KiB, max %d "
              "KiB; q restored the terminal (seed %d)" % (sent, resizes, seconds, min(rss),
                                                         max(rss), run_seed))


CASES = {"headless": case_headless, "interactive": case_interactive}

if __name__ == "__main__":
    sys.exit(run_cases(CASES, sys.argv, __doc__))
