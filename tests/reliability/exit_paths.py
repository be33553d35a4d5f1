#!/usr/bin/python3
"""Every way out of donut-tui leaves the terminal as it was, inside tmux.

Usage: exit_paths.py BINARY CASE[,CASE...]|all|list

The fault cases run DONUT_REL_FAULT_BINARY (donut-tui-faults, the build with the fault hook) in
place of BINARY, and are skipped when it is not set; release_ignores_fault checks that BINARY
has no such hook.

Each case starts donut-tui in a wrapper shell in a private tmux pane, records the pane's flags
and `stty -g` before, waits for the donut, ends the program one way (a key, a signal from outside,
a fault injected with DONUT_TUI_FAULT) and checks afterwards: the exit status (0 for q/Esc, 1 for
an uncaught exception, 128+signal for a signal), the same `stty -g`, the same pane flags
(#{alternate_on} 0, #{cursor_flag} 1, keypad, insert, origin, wrap, mouse, scroll region),
bracketed paste switched on while it ran and off again at the end (tmux has no flag for it: the
pane's output, through pipe-pane, says), the normal screen back with the wrapper's earlier line
on it, no attributes left on, and nothing else on the screen but what the case allows (bash's
report of a signal, the program's one error line).
Three cases run the program through sh -c, to give it a stdin open only for writing or a file
size limit for its frame log or recording: exit status 1 and one line. The crash_* cases run on a bare pty and
check the bytes the crash handler writes.
"""

import os
import signal
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rel_lib import (SCALE, Tmux, TestSkipped, check, compile_terminfo,  # noqa: E402
                     run_cases, run_in_pty, wait_until)
from tmux_harness import AFTER_MARKER  # noqa: E402

PASTE_ON = b"\x1b[?2004h"
PASTE_OFF = b"\x1b[?2004l"

# name: (how it ends, expected exit status, extra args, environment, lines it may leave)
#   how: "key:NAME..." (tmux key names, sent in one go), "type:TEXT" (sent as it is, as a terminal
#        sends a mouse report), "kill:SIG" (from outside, at the program's pid), "ignore:SIG"
#        (the same, but the program goes on spinning until q),
#        "fault" (DONUT_TUI_FAULT in the environment makes the first frame fail)
ONE_ERROR_LINE = r"^donut-tui: internal error: fault injected by DONUT_TUI_FAULT$"
CASES = {
    "q": ("key:q", 0, [], {}, None),
    "esc": ("key:Escape", 0, [], {}, None),
    "q_paused": ("key:q", 0, ["--paused"], {}, None),
    "shift_q": ("key:Q", 0, [], {}, None),  # Caps Lock on
    "esc_esc": ("key:Escape Escape", 0, [], {}, None),  # two Esc in one read
    "esc_esc_help": ("key:Escape Escape", 0, [], {}, None),  # the first closes the help
    "ctrl_c": ("key:C-c", 128 + signal.SIGINT, [], {}, None),
    "ctrl_backslash": ("key:C-\\", 128 + signal.SIGQUIT, [], {}, None),
    "sigint": ("kill:SIGINT", 128 + signal.SIGINT, [], {}, None),
    "sigterm": ("kill:SIGTERM", 128 + signal.SIGTERM, [], {}, None),
    "sighup": ("kill:SIGHUP", 128 + signal.SIGHUP, [], {}, None),
    "sigquit": ("kill:SIGQUIT", 128 + signal.SIGQUIT, [], {}, None),
    # The other signals whose default is to end the process end it the same way; SIGPIPE and
    # SIGXFSZ are ignored, so that a write that fails for them is reported as one.
    "sigusr1": ("kill:SIGUSR1", 128 + signal.SIGUSR1, [], {}, None),
    "sigusr2": ("kill:SIGUSR2", 128 + signal.SIGUSR2, [], {}, None),
    "sigalrm": ("kill:SIGALRM", 128 + signal.SIGALRM, [], {}, None),
    "sigvtalrm": ("kill:SIGVTALRM", 128 + signal.SIGVTALRM, [], {}, None),
    "sigxcpu": ("kill:SIGXCPU", 128 + signal.SIGXCPU, ["--paused"], {}, None),
    "sigsys": ("kill:SIGSYS", 128 + signal.SIGSYS, [], {}, None),
    "sigpipe": ("ignore:SIGPIPE", 0, [], {}, None),
    "sigxfsz": ("ignore:SIGXFSZ", 0, [], {}, None),
    "sigterm_paused": ("kill:SIGTERM", 128 + signal.SIGTERM, ["--paused"], {}, None),
    "sighup_paused": ("kill:SIGHUP", 128 + signal.SIGHUP, ["--paused"], {}, None),
    "sigterm_help": ("kill:SIGTERM", 128 + signal.SIGTERM, [], {}, None),
    "exception": ("fault", 1, [], {"DONUT_TUI_FAULT": "exception"}, ONE_ERROR_LINE),
    "fault_segv": ("fault", 128 + signal.SIGSEGV, [], {"DONUT_TUI_FAULT": "segv"}, None),
    "fault_abort": ("fault", 128 + signal.SIGABRT, [], {"DONUT_TUI_FAULT": "abort"}, None),
    "fault_fpe": ("fault", 128 + signal.SIGFPE, [], {"DONUT_TUI_FAULT": "fpe"}, None),
    "fault_bus": ("fault", 128 + signal.SIGBUS, [], {"DONUT_TUI_FAULT": "bus"}, None),
    # donut-tui itself, the program that gets installed, has no fault hook.
    "release_ignores_fault": ("key:q", 0, [], {"DONUT_TUI_FAULT": "segv"}, None),
    "kill_segv": ("kill:SIGSEGV", 128 + signal.SIGSEGV, [], {}, None),
    "kill_abort": ("kill:SIGABRT", 128 + signal.SIGABRT, [], {}, None),
    "kill_fpe": ("kill:SIGFPE", 128 + signal.SIGFPE, [], {}, None),
    "kill_bus": ("kill:SIGBUS", 128 + signal.SIGBUS, [], {}, None),
    "kill_ill": ("kill:SIGILL", 128 + signal.SIGILL, [], {}, None),
    "kill_segv_paused": ("kill:SIGSEGV", 128 + signal.SIGSEGV, ["--paused"], {}, None),
    # The mouse: reported while it runs (but with --no-mouse), off again on every way out.
    "q_no_mouse": ("key:q", 0, ["--no-mouse"], {}, None),
    "q_dragging": ("type:\x1b[<0;10;5M\x1b[<32;12;6Mq", 0, [], {}, None),
    "screensaver_key": ("key:x", 0, ["--screensaver"], {}, None),
    "screensaver_click": ("type:\x1b[<0;10;5M", 0, ["-s"], {}, None),
    "screensaver_sigterm": ("kill:SIGTERM", 128 + signal.SIGTERM, ["-s"], {}, None),
    "screensaver_segv": ("kill:SIGSEGV", 128 + signal.SIGSEGV, ["-s"], {}, None),
    # With --record, curses writes into a pipe standard output is meanwhile: every way
    # out still restores the terminal (the crash handler writes to the terminal itself).
    "q_recording": ("key:q", 0, ["--record", "{dir}/q.cast"], {}, None),
    "sigterm_recording": ("kill:SIGTERM", 128 + signal.SIGTERM, ["--record", "{dir}/t.cast"], {},
                          None),
    "fault_segv_recording": ("fault", 128 + signal.SIGSEGV, ["--record", "{dir}/s.cast"],
                             {"DONUT_TUI_FAULT": "segv"}, None),
}


def fault_binary():
    """donut-tui-faults, from DONUT_REL_FAULT_BINARY (CTest sets it)."""
    path = os.environ.get("DONUT_REL_FAULT_BINARY", "")
    if not os.access(path, os.X_OK):
        raise TestSkipped("no build with the fault hook: set DONUT_REL_FAULT_BINARY to "
                          "build/donut-tui-faults (built with the tests)")
    return os.path.abspath(path)


def record_output(t):
    """From now on the pane's output goes to a file too; returns a function that waits for the
    wrapper's last line and gives back what the pane printed."""
    path = os.path.join(t.dir, "output")
    t.tmux("pipe-pane", "-O", "-t", t.session, "cat > '%s'" % path)

    def read():
        try:
            with open(path, "rb") as output:
                return output.read()
        except OSError:
            return b""

    def printed():
        wait_until(lambda: AFTER_MARKER.encode() in read(), 10 * SCALE,
                   "the wrapper's last line in the pane's output")
        return read()
    return printed


def paste_mode_problems(output):
    """Bracketed paste was switched on, and off again after the last time."""
    on, off = output.rfind(PASTE_ON), output.rfind(PASTE_OFF)
    if on < 0:
        return ["bracketed paste (?2004h) was never switched on"]
    if off < on:
        return ["bracketed paste left on: no ?2004l after the last ?2004h"]
    return []


def exit_case(name):
    how, expected_rc, args, env, allowed = CASES[name]

    def run(binary):
        if how == "fault":
            binary = fault_binary()
        with Tmux("exit-" + name.replace("_", "-"), binary) as t:
            prefix = ["%s=%s" % item for item in env.items()]
            output = []
            before = t.start_wrapped([arg.replace("{dir}", t.dir) for arg in args], 80, 24,
                                     prefix=prefix,
                                     before_go=lambda: output.append(record_output(t)))
            check(before["alternate_on"] == "0" and before["cursor_flag"] == "1",
                  "the pane does not start on the normal screen with a cursor: %s" % before)
            if how == "fault":
                rc, screen, problems = t.restore_problems(expected_rc, before, allowed=allowed)
            else:
                t.wait_donut()
                pid = t.program_pid()
                running = t.pane_flags()
                check(running["alternate_on"] == "1" and running["cursor_flag"] == "0",
                      "while running: not on the alternate screen with the cursor hidden: %s"
                      % running)
                mouse = "0" if "--no-mouse" in args else "1"
                check(running["mouse_any_flag"] == mouse and running["mouse_sgr_flag"] == mouse,
                      "while running: mouse reporting (any, SGR) is not %s: %s" % (mouse, running))
                if name.endswith("_help"):
                    t.type("?")
                    t.wait_screen(lambda s: s.contains("donut-tui keys"), 3.0, "the help box")
                if how.startswith("key:"):
                    t.keys(*how[4:].split())
                elif how.startswith("type:"):
                    t.type(how[5:])
                elif how.startswith("ignore:"):
                    os.kill(pid, getattr(signal, how[7:]))
                    t.round_trip(how[7:])  # the signal came before the keys, and did nothing
                    check(not t.has_exited() and t.program_pid() == pid,
                          "%s ended the program" % how[7:])
                    t.wait_donut()
                    t.keys("q")
                else:
                    os.kill(pid, getattr(signal, how[5:]))
                rc, screen, problems = t.restore_problems(expected_rc, before, allowed=allowed)
            if allowed:
                lines = [row.strip() for row in screen.rows if row.strip().startswith("donut-tui")]
                if len(lines) != 1:
                    problems.append("want exactly one 'donut-tui: ...' line, got %r" % lines)
            problems += paste_mode_problems(output[0]())
            check(not problems, "after %s (%s):\n  %s" % (name, how, "\n  ".join(problems)),
                  screen)
            print("%s: exit status %d, terminal restored" % (name, rc))
    return run


def file_size(path):
    try:
        return os.path.getsize(path)
    except OSError:
        return 0


_sizes = {}


def stopped_growing(path, at_least, still=2.0):
    """True once the file at `path` holds at least `at_least` bytes and has not grown for `still`
    seconds (polled: each call compares with the last)."""
    size, now = file_size(path), time.monotonic()
    last_size, since = _sizes.get(path, (None, now))
    if size != last_size:
        _sizes[path] = (size, now)
        return False
    return size >= at_least and now - since >= still


def wrapped_exit(name, args, shell, key, expected_rc, error_line, settle=0.0, ready=None):
    """donut-tui run through `sh -c shell` (which ends in exec "$0" "$@"), ended by `key`
    `settle` seconds after the donut shows (and, given `ready(directory)`, after that says
    True): exit status expected_rc, exactly one line on the normal screen matching error_line,
    the terminal as before."""
    def run(binary):
        with Tmux("exit-" + name.replace("_", "-"), binary) as t:
            argv = [arg.replace("{dir}", t.dir) for arg in args]
            before = t.start_wrapped(argv, 200, 24, prefix=["sh", "-c", shell])  # one line wide
            t.wait_donut()
            if ready is not None:
                wait_until(lambda: ready(t.dir), 20, "%s to be ready" % name)
            time.sleep(settle)
            t.type(key)
            rc, screen, problems = t.restore_problems(expected_rc, before, allowed=error_line)
            lines = [row.strip() for row in screen.rows if row.strip().startswith("donut-tui")]
            if len(lines) != 1:
                problems.append("want exactly one 'donut-tui: ...' line, got %r" % lines)
            check(not problems, "%s:\n  %s" % (name, "\n  ".join(problems)), screen)
            print("%s: exit status %d, %s" % (name, rc, lines[0]))
    return run


def pty_env(**changes):
    env = dict(os.environ, **changes)
    for variable in ("LINES", "COLUMNS", "ESCDELAY", "TMUX"):
        env.pop(variable, None)
    return env


def crash_output(binary, env):
    """What a crash (DONUT_TUI_FAULT=segv on the first frame) writes to the terminal."""
    del binary  # the fault hook is in donut-tui-faults only
    result = run_in_pty([fault_binary(), "--paused"], pty_env(DONUT_TUI_FAULT="segv", **env))
    check(not result["timed_out"] and result["rc"] == -signal.SIGSEGV,
          "want death by SIGSEGV, got exit status %s%s: %s"
          % (result["rc"], " (killed, too slow)" if result["timed_out"] else "", result["err"]))
    return result["out"]


def case_crash_padding(binary):
    """TERM=vt100, whose sgr0 has padding (\\E[m^O$<2>): the crash handler writes the restore
    bytes without the padding, which would show as text."""
    out = crash_output(binary, {"TERM": "vt100"})
    check(b"$<" not in out, "padding written as text: %r" % out[-200:])
    restore = b"\x1b[m\x0f" + PASTE_OFF + b"\x1b[?1l\x1b>"  # vt100's sgr0 without $<2>, rmkx
    check(out.endswith(restore), "the crash did not end in vt100's restore bytes %r: %r"
          % (restore, out[-200:]))


def case_crash_mouse(binary):
    """TERM=xterm-256color, which reports the mouse: the crash handler switches the mouse
    reports off again (every tracking mode and the SGR form) and bracketed paste, before leaving
    the alternate screen."""
    out = crash_output(binary, {"TERM": "xterm-256color"})
    on = b"\x1b[?1002h\x1b[?1006h"
    off = b"\x1b[?1006l\x1b[?1003l\x1b[?1002l\x1b[?1000l"
    check(on in out, "the mouse was never switched on: %r" % out[:300])
    check(PASTE_ON in out, "bracketed paste was never switched on: %r" % out[:300])
    restore = off + PASTE_OFF + b"\x1b[?1l\x1b>" + b"\x1b[?1049l\x1b[23;0;0t"  # rmkx, rmcup
    check(out.endswith(restore), "the crash did not end in %r: %r" % (restore, out[-200:]))


def case_crash_long_rmcup(binary):
    """A terminal whose rmcup is 2008 bytes long (with padding in it): the crash handler writes
    all of it, no padding, at the end."""
    rmcup = b"\x1b[?47l" + b"\x1b[39m" * 400 + b"\x1b8"
    source = ("rel-longrmcup|vt100 with a 2008-byte rmcup,\n\tsmcup=\\E7\\E[?47h, rmcup=\\E[?47l"
              + "\\E[39m" * 400 + "$<5>\\E8,\n\tuse=vt100,\n")
    with tempfile.TemporaryDirectory(prefix="donut-rel-terminfo-") as directory:
        compile_terminfo(directory, source)
        out = crash_output(binary, {"TERM": "rel-longrmcup", "TERMINFO": directory})
    check(b"$<" not in out, "padding written as text: %r" % out[-200:])
    check(out.endswith(rmcup), "the crash did not end in the whole %d-byte rmcup; the last "
          "bytes: %r" % (len(rmcup), out[-100:]))


WRAPPED = {
    # A frame log that cannot grow (ulimit -f 0, SIGXFSZ ignored): every write fails, EFBIG.
    "frame_log_write_error": wrapped_exit(
        "frame_log_write_error", ["--frame-log", "{dir}/frames"],
        'trap "" XFSZ; ulimit -f 0; exec "$0" "$@"', "q", 1,
        r"^donut-tui: --frame-log '.*/frames': the frame times were not all written: "
        r"File too large$"),
    # A recording that outgrows the file size limit (128 KiB in sh's 512-byte blocks, about a
    # quarter of a second of spinning in colour at 240 fps; the screen itself is never limited:
    # see terminal_output.py's file_limit_screen).
    "record_write_error": wrapped_exit(
        "record_write_error", ["--record", "{dir}/session.cast", "--fps", "240", "--colour", "ice"],
        'trap "" XFSZ; ulimit -f 256; exec "$0" "$@"', "q", 1,
        r"^donut-tui: --record '.*/session.cast': the recording was not all written: "
        r"File too large$",
        # The limit reached (256 of sh's 512-byte blocks, 128 KiB): at the limit the file is cut
        # back to its last whole frame, so its size cannot say when that happened, but it grows
        # no more while the frames keep coming at 240 fps.
        ready=lambda directory: stopped_growing(os.path.join(directory, "session.cast"),
                                                64 * 1024)),
}

if __name__ == "__main__":
    cases = {name: exit_case(name) for name in CASES}
    cases.update(WRAPPED)
    cases.update({"crash_padding": case_crash_padding, "crash_long_rmcup": case_crash_long_rmcup,
                  "crash_mouse": case_crash_mouse})
    sys.exit(run_cases(cases, sys.argv, __doc__))
