#!/usr/bin/python3
"""The config file against the real binary: in tmux, where it is about the terminal, and on
the command line for --print-config.

Usage: config_e2e.py BINARY CASE[,CASE...]|all|list
Cases: interactive (the file's settings in the status line, the command line over them, q
restores the terminal), no_color (NO_COLOR turns the file's colour off, not the command
line's), bad_file (a bad line is refused before the terminal is touched: one line naming the
file and the line, exit 2), print_config (--print-config written to the config file reads back
as the same settings and the same --dump; the file's colour not in --dump's text), print_config_over_itself (--print-config added to the
config file it reads is refused; > makes it), ramp_next_to_it (a relative ramp path in the file is
next to the file, wherever donut-tui is started).

Each case writes its config file in a fresh directory and points XDG_CONFIG_HOME at it.
DONUT_E2E_TIMEOUT_SCALE=3 stretches the waits on a loaded machine.
"""

import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "harness"))
import tmux_harness as harness  # noqa: E402
from tmux_harness import check, parse_status, run_cases  # noqa: E402

SUITE = harness.Suite("config", scale_variable="DONUT_E2E_TIMEOUT_SCALE",
                      tmux_variable="DONUT_E2E_TMUX", seed_variable="DONUT_E2E_SEED",
                      command_timeout=10, start_timeout=3.0, min_height=0.75)


class Tmux(harness.Tmux):
    def wait_status(self, predicate, what, timeout=2.0):
        def ok(screen):
            status = parse_status(screen.last_row)
            return status is not None and predicate(status)
        screen = self.wait_screen(ok, timeout, what)
        return parse_status(screen.last_row)

    def quit_restored(self, how):
        self.type("q")
        rc, screen, problems = self.exit_problems(0)
        check(not problems and rc == 0, "after q (%s): rc %s, %s" % (how, rc, problems), screen)


def config_home(directory, text):
    """Writes `text` as DIRECTORY/donut-tui/config.toml; returns that file's path."""
    os.makedirs(os.path.join(directory, "donut-tui"), exist_ok=True)
    path = os.path.join(directory, "donut-tui", "config.toml")
    with open(path, "w") as handle:
        handle.write(text)
    return path


def environment(directory, **extra):
    env = {k: v for k, v in os.environ.items() if k not in ("NO_COLOR", "XDG_CONFIG_HOME")}
    env.update(XDG_CONFIG_HOME=directory, LC_ALL="C.UTF-8", **extra)
    return env


def case_interactive(binary):
    with tempfile.TemporaryDirectory(prefix="donut-config-") as directory:
        config_home(directory, 'radius = 3\nmode = "half"\ncolour = "amber"\nlight = "above"\n'
                               "paused = true\n")
        prefix = ["-u", "NO_COLOR", "XDG_CONFIG_HOME=" + directory, "LC_ALL=C.UTF-8",
                  "TERM=tmux-256color"]
        with Tmux(SUITE, "config_file", binary) as t:
            t.start_wrapped([], 140, 30, prefix=prefix)
            t.wait_status(lambda s: s["paused"] and s["R"] == "3.00" and s["mode"] == "half"
                          and s["colour"] == "amber" and s["light"] == "above",
                          "the config file's settings (PAUSED, R 3.00, half, amber, light above)")
            # r goes back to the start: the file's settings, not the built-in ones.
            t.type("+m")
            t.wait_status(lambda s: s["R"] == "3.25" and s["mode"] == "quadrant", "+ and m")
            t.type("r")
            t.wait_status(lambda s: s["R"] == "3.00" and s["mode"] == "half",
                          "r back to the config file's R and mode")
            t.quit_restored("the config file's settings")
        with Tmux(SUITE, "config_override", binary) as t:
            t.start_wrapped(["--radius", "2", "--mode", "text", "--paused=false", "--colour", "ice"],
                            140, 30, prefix=prefix)
            status = t.wait_status(lambda s: not s["paused"] and s["R"] == "2.00"
                                   and s["mode"] == "text" and s["colour"] == "ice",
                                   "the command line over the file (spinning, R 2.00, text, ice)")
            check(status["light"] == "above", "the file's light, which the command line left "
                  "alone, is gone: %s" % status)
            t.quit_restored("the command line over the file")


# An SGR sequence that sets a foreground colour (not 39, the terminal's own).
FOREGROUND = re.compile(r"\x1b\[(?:[0-9]*;)*(?:3[0-7]|38;[25];|9[0-7])[;m]")


def case_no_color(binary):
    with tempfile.TemporaryDirectory(prefix="donut-config-") as directory:
        config_home(directory, 'colour = "ice"\npaused = true\n')
        prefix = ["XDG_CONFIG_HOME=" + directory, "TERM=tmux-256color", "NO_COLOR=1"]
        with Tmux(SUITE, "no_color_file", binary) as t:
            t.start_wrapped([], 140, 30, prefix=prefix)
            t.wait_status(lambda s: s["paused"], "the status line")
            t.wait_donut()
            status = parse_status(t.capture().last_row)
            check(status["colour"] is None, "NO_COLOR=1, yet the file's colour is on: %s" % status)
            styled = [line for line in t.capture(escapes=True) if FOREGROUND.search(line)]
            check(not styled, "NO_COLOR=1, yet the picture is coloured:\n" + "\n".join(styled))
            t.quit_restored("NO_COLOR with a colour in the file")
        with Tmux(SUITE, "no_color_option", binary) as t:
            t.start_wrapped(["--colour", "amber"], 140, 30, prefix=prefix)
            t.wait_status(lambda s: s["colour"] == "amber",
                          "--colour amber on the command line despite NO_COLOR")
            t.quit_restored("NO_COLOR with --colour")


def case_bad_file(binary):
    with tempfile.TemporaryDirectory(prefix="donut-config-") as directory:
        path = config_home(directory, "# fine\nradius = 3\nradus = 4\n")
        with Tmux(SUITE, "bad_file", binary) as t:
            flags = t.start_wrapped([], 220, 30, prefix=["XDG_CONFIG_HOME=" + directory])
            expected = ("donut-tui: config file '%s', line 3: unknown key 'radus'; did you mean "
                        "radius?" % path)
            rc, screen, problems = t.exit_problems(
                2, flags, may_remain=lambda row: row and expected.startswith(row[:60]))
            check(rc == 2 and not problems, "a bad config file: rc %s, %s" % (rc, problems), screen)
            check(any(expected[:60] in row for row in screen.rows),
                  "the message naming the file and the line is missing", screen)
    # The message whole, on a pty: one line, nothing on stdout, the terminal's modes kept.
    with tempfile.TemporaryDirectory(prefix="donut-config-") as directory:
        path = config_home(directory, "radius = 0\n")
        result = SUITE.run_in_pty([binary], environment(directory, TERM="xterm-256color"))
        problems = harness.message_problems(result["err"])
        check(result["rc"] == 2 and not problems and result["modes_before"] ==
              result["modes_after"] and not result["out"],
              "refused: rc %s, %r, %s" % (result["rc"], result["err"], problems))
        check(result["err"] == "donut-tui: config file '%s', line 1: radius 0 is out of range; "
              "use 1 to 10\n" % path, "the message: %r" % result["err"])


def run(binary, args, env):
    done = subprocess.run([binary, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          env=env, timeout=SUITE.command_timeout * SUITE.scale)
    check(done.returncode == 0, "%s: exit %d, %r" % (" ".join(args), done.returncode, done.stderr))
    return done.stdout.decode()


def case_print_config(binary):
    settings = ["--rates=-1,7,0.25", "--angles", "0.9,0.3,0.4", "--radius", "3.50", "--samples",
                "200x100", "--ramp", "smooth", "--fps", "25", "--cell-aspect", "2.2", "--light",
                "1e-3,2,-3", "--ambient", ".5", "--specular", "0.25", "--projection",
                "orthographic", "--mode", "quadrant", "--colour", "ice", "--no-hud", "--paused"]
    with tempfile.TemporaryDirectory(prefix="donut-config-") as directory:
        env = environment(directory)
        # --no-mouse is the interactive run's: in the file, but not for --dump.
        printed = run(binary, [*settings, "--no-mouse", "--print-config"], env)
        check("\nno-mouse = true\n" in printed, "--no-mouse not printed:\n" + printed)
        config_home(directory, printed)
        again = run(binary, ["--print-config"], env)
        check(again == printed, "--print-config of its own output differs:\n%s\n---\n%s"
              % (printed, again))
        dump = ["--dump", "--size", "60x20", "--frames", "3"]
        # --dump colours only when its command line asks, whatever the file says.
        plain = run(binary, dump, env)
        check("\x1b" not in plain, "--dump with colour in the config file wrote SGR codes")
        from_file = run(binary, [*dump, "--colour", "ice"], env)
        no_file = environment(os.path.join(directory, "nothing-here"))
        from_line = run(binary, [*dump, *settings], no_file)
        check(from_file == from_line, "--dump from the config file differs from the same options "
              "on the command line:\n%s\n---\n%s" % (from_file, from_line))
        check(from_file != run(binary, dump, no_file),
              "the settings do not change the frame: this test would not see them lost")


def case_print_config_over_itself(binary):
    """--print-config >> the config file it reads (a second set of keys) is refused with one line
    saying how instead, and adds nothing; with > (which empties it first, as when the README's
    recipe makes the file) it writes the settings."""
    with tempfile.TemporaryDirectory(prefix="donut-config-") as directory:
        env = environment(directory)
        path = config_home(directory, "radius = 4\n")
        with open(path, "a") as out:
            done = subprocess.run([binary, "--colour", "ice", "--print-config"], stdout=out,
                                  stderr=subprocess.PIPE, env=env,
                                  timeout=SUITE.command_timeout * SUITE.scale)
        err = done.stderr.decode()
        check(done.returncode == 2 and err.count("\n") == 1 and "config file" in err
              and path in err and "another file" in err,
              ">>: exit %d, %r" % (done.returncode, err))
        with open(path) as written:
            check(written.read() == "radius = 4\n", ">>: the file changed")
        with open(path, "w") as out:
            done = subprocess.run([binary, "--colour", "ice", "--print-config"], stdout=out,
                                  stderr=subprocess.PIPE, env=env,
                                  timeout=SUITE.command_timeout * SUITE.scale)
        check(done.returncode == 0, ">: exit %d, %r" % (done.returncode, done.stderr))
        with open(path) as written:
            check('\ncolour = "ice"\n' in written.read(), ">: the settings were not written")


def case_ramp_next_to_it(binary):
    with tempfile.TemporaryDirectory(prefix="donut-config-") as directory:
        config_home(directory, 'ramp = "mine.ramp"\n')
        ramp = os.path.join(directory, "donut-tui", "mine.ramp")
        with open(ramp, "w") as handle:
            handle.write("glyphs = .:oO@\n")
        listing = run(binary, ["--list-ramps"], environment(directory))
        check(ramp in listing, "--list-ramps does not list %s:\n%s" % (ramp, listing))
        frame = run(binary, ["--dump", "--size", "40x12"], environment(directory))
        used = set(frame) - set(" \n")
        check(used and used <= set(".:oO@"), "--dump does not draw with the file's ramp: %r"
              % "".join(sorted(used)))


CASES = {
    "interactive": case_interactive,
    "no_color": case_no_color,
    "bad_file": case_bad_file,
    "print_config": case_print_config,
    "print_config_over_itself": case_print_config_over_itself,
    "ramp_next_to_it": case_ramp_next_to_it,
}

if __name__ == "__main__":
    sys.exit(run_cases(CASES, sys.argv, __doc__))
