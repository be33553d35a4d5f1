"""The reliability suite's view of the shared harness (tests/harness/tmux_harness.py): its
settings and the checks only this suite makes.

Only the Python standard library; run with Debian's /usr/bin/python3. Every tmux command goes
to a private server (-L <unique socket>, -f /dev/null, its own TMUX_TMPDIR) that is killed when
the test ends, together with whatever is left in the pane's session. Waits poll for what they
expect until a generous deadline (the harness's PATIENCE), and no case holds the program to a
wall-clock limit; DONUT_REL_TIMEOUT_SCALE=3 stretches the deadlines on a very slow machine;
DONUT_REL_SEED=N replays the random choices of a failed run; DONUT_REL_TMUX names the tmux.
"""

import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "harness"))
import tmux_harness as harness  # noqa: E402
from tmux_harness import (AFTER_MARKER, PATIENCE, STATUS_START, TestFailure,  # noqa: E402
                          TestSkipped, alive, check, message_problems, read_file, rss_kib,
                          run_cases)

# What the suite's scripts import from here: the harness's pieces, and this suite's own.
__all__ = ["PATIENCE", "STATUS_START", "TestFailure", "TestSkipped", "alive", "check", "read_file", "rss_kib", "run_cases",
           "SUITE", "SCALE", "seed", "wait_until", "donut_problems", "run_in_pty",
           "BASH_SIGNAL_REPORT", "Tmux", "refusal_problems", "compile_terminfo"]

SUITE = harness.Suite("rel", scale_variable="DONUT_REL_TIMEOUT_SCALE",
                      tmux_variable="DONUT_REL_TMUX", seed_variable="DONUT_REL_SEED",
                      command_timeout=20, start_timeout=5.0, min_height=0)
SCALE = SUITE.scale
seed = SUITE.seed
wait_until = SUITE.wait_until
donut_problems = SUITE.donut_problems
run_in_pty = SUITE.run_in_pty

# What bash (the wrapper) itself prints when its child dies of a signal.
BASH_SIGNAL_REPORT = re.compile(r"(line \d+: +\d+ .*\"\$@\"|^(Terminated|Hangup|Quit|Aborted|"
                                r"Segmentation fault|Floating point exception|Bus error|"
                                r"Interrupt|Killed)( \(core dumped\))?$)")


class Tmux(harness.Tmux):
    """A private tmux server with one session, "rel", of one pane."""

    def __init__(self, name, binary):
        super().__init__(SUITE, name, binary)

    def restore_problems(self, expected_rc, flags_before, rc_timeout=5.0, allowed=None,
                         contents=True):
        """Everything that differs from before the program ran: exit status, stty modes, pane
        flags, the normal screen's contents (`allowed`: a regex for the program's own lines;
        bash's report of a signal may stand there too), attributes left on.

        contents=False skips the normal screen's contents: after the pane's width changed on the
        alternate screen, tmux 3.3a itself shows alternate-screen text on the normal screen once
        the alternate screen is left (a shell script doing smcup, a resize, rmcup shows the same),
        so they say nothing about the program."""
        rc, screen, problems = self.exit_problems(
            expected_rc, flags_before, rc_timeout, contents,
            may_remain=lambda row: BASH_SIGNAL_REPORT.search(row)
            or (allowed and re.search(allowed, row)))
        styled = [line for line in self.capture(escapes=True) if AFTER_MARKER in line]
        if styled and "\x1b[" in styled[0]:
            problems.append("text after the exit is drawn with attributes left on: %r" % styled[0])
        return rc, screen, problems


def refusal_problems(result, limit_seconds=None, want_rc=None):
    """A clean refusal: non-zero exit (or want_rc), exactly one stderr line starting
    "donut-tui: ", nothing on stdout (no escape bytes either), the tty modes untouched. How fast
    it refuses is not judged here (bench/run measures speed): `limit_seconds` is accepted for
    the callers that name one and ignored; a program that never exits fails at run_in_pty's
    generous deadline."""
    del limit_seconds
    problems = []
    if result["timed_out"]:
        return ["did not exit in %.0f s (killed)" % result["timeout"]]
    if want_rc is not None and result["rc"] != want_rc:
        problems.append("exit status %d, want %d" % (result["rc"], want_rc))
    if result["rc"] == 0:
        problems.append("exit status 0, want non-zero")
    if result["rc"] < 0:
        problems.append("killed by signal %d" % -result["rc"])
    problems += message_problems(result["err"])
    if result["out"]:
        problems.append("%d bytes on stdout: %r" % (len(result["out"]), result["out"][:120]))
    if result["modes_before"] != result["modes_after"]:
        problems.append("the tty modes changed")
    return problems


def compile_terminfo(directory, source):
    """Compiles the terminfo entries in `source` (text) with tic into `directory`, for
    TERMINFO=directory."""
    path = os.path.join(directory, "entries.src")
    with open(path, "w") as handle:
        handle.write(source)
    subprocess.run(["tic", "-o", directory, path], check=True, timeout=20,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
