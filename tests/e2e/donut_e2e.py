#!/usr/bin/python3
"""End-to-end tests for donut-tui: the real binary in a private tmux server or a pty.

Usage: donut_e2e.py BINARY SCENARIO     run one scenario (exit 0 = pass, 1 = fail)
       donut_e2e.py BINARY all          run every scenario in turn
       donut_e2e.py BINARY list         print the scenario names

Only the Python standard library, pexpect and pyte (Debian's python3-pexpect, python3-pyte).
Every tmux command goes to a private server (-L <unique socket>, -f /dev/null, its own
TMUX_TMPDIR) that is killed when the scenario ends, so scenarios can run in parallel and never
touch a user's tmux. Screens are polled with a deadline rather than read after fixed sleeps; the
only fixed waits are the ones a property needs ("stays still for 0.5 s").
"""

import contextlib
import os
import random
import re
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import traceback

CLASSIC_GLYPHS = set(".,-~:;=!*#$@")
BINARY = None  # set in main()
# Stretches every wait for a screen or a process (not the fixed "stays still" intervals), for a
# very slow or loaded machine: DONUT_E2E_TIMEOUT_SCALE=3.
SCALE = float(os.environ.get("DONUT_E2E_TIMEOUT_SCALE", "1"))
TMUX = os.environ.get("DONUT_E2E_TMUX", "tmux")  # CTest passes the tmux it found


class TestFailure(Exception):
    pass


def check(condition, message, screen=None):
    if not condition:
        if screen is not None:
            message += "\n--- screen ---\n" + screen.text() + "\n--------------"
        raise TestFailure(message)


# ---------------------------------------------------------------------------------------------
# Screens


class Screen:
    """A captured grid: rows padded to the full width."""

    def __init__(self, rows, width):
        self.width = width
        self.rows = [row.ljust(width)[:width] for row in rows]
        self.height = len(self.rows)

    def __eq__(self, other):
        return isinstance(other, Screen) and self.rows == other.rows

    def __ne__(self, other):
        return not self == other

    def text(self):
        return "\n".join("%2d|%s|" % (i, row) for i, row in enumerate(self.rows))

    @property
    def last_row(self):
        return self.rows[-1].rstrip() if self.rows else ""

    def picture(self, status_row=True):
        """The rows the donut may use: all but the last when a status line is expected."""
        return self.rows[:-1] if status_row else self.rows

    def contains(self, text):
        return any(text in row for row in self.rows)


def nonblank_cells(rows):
    return [(r, c, ch) for r, row in enumerate(rows) for c, ch in enumerate(row) if ch != " "]


def bounding_rows(rows):
    used = [r for r, row in enumerate(rows) if row.strip()]
    return (used[0], used[-1]) if used else None


def donut_problems(screen, status_row=True, glyphs=CLASSIC_GLYPHS, min_fill=0.10,
                   min_height=0.75):
    """What is wrong with the donut picture on `screen`; empty when it looks right.

    The picture is the grid without the status row. It must have at least `min_fill` of its
    cells non-blank, use only `glyphs`, keep a blank margin (row 0, the first and the last
    column), and its bounding box must span at least `min_height` of all the rows.
    """
    problems = []
    rows = screen.picture(status_row)
    cells = nonblank_cells(rows)
    total = screen.width * screen.height
    if len(cells) < min_fill * total:
        problems.append("only %d non-blank cells of %d (want at least %d%%)"
                        % (len(cells), total, round(min_fill * 100)))
    strange = sorted({ch for _, _, ch in cells if ch not in glyphs})
    if strange:
        problems.append("glyphs outside the ramp %r: %r" % ("".join(sorted(glyphs)),
                                                             "".join(strange)))
    if rows and rows[0].strip():
        problems.append("row 0 is not blank")
    left = [r for r, row in enumerate(rows) if row[:1].strip()]
    if left:
        problems.append("column 0 is not blank in rows %s" % left)
    right = [r for r, row in enumerate(rows) if row[-1:].strip()]
    if right:
        problems.append("the last column is not blank in rows %s" % right)
    box = bounding_rows(rows)
    if min_height and box:
        spanned = box[1] - box[0] + 1
        if spanned < min_height * screen.height:
            problems.append("the picture spans rows %d..%d, %d of %d rows (want >= %d%%)"
                            % (box[0], box[1], spanned, screen.height, round(min_height * 100)))
    return problems


STATUS_START = "x "  # the status line starts with the x (alpha) rate, after PAUSED if paused
STATUS_RE = re.compile(
    r"x (?P<alpha>-?\d+\.\d\d) y (?P<beta>-?\d+\.\d\d) z (?P<gamma>-?\d+\.\d\d) rad/s"
    r"(?:  R (?P<R>\d+\.\d\d))?"
    r"(?:  (?P<theta>\d+)x(?P<phi>\d+)(?: x(?P<density>\d+\.\d\d))?)?"
    r"(?:  (?P<projection>persp|ortho))?"
    r"(?:  ramp (?P<ramp>\S+))?")


def parse_status(line):
    match = STATUS_RE.search(line)
    if not match:
        return None
    fields = match.groupdict()
    fields["paused"] = line.startswith("PAUSED")
    return fields


# ---------------------------------------------------------------------------------------------
# Processes


def children_of(pid):
    kids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as stat:
                fields = stat.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            kids.append(int(entry))
    return kids


def process_state(pid):
    """The /proc state letter (R, S, T, Z, ...) or None when the process is gone."""
    try:
        with open("/proc/%d/stat" % pid) as stat:
            return stat.read().rsplit(")", 1)[1].split()[0]
    except OSError:
        return None


def stat_fields(pid):
    """/proc/PID/stat after the command: state, ppid, pgrp, session, ...; None when gone."""
    try:
        with open("/proc/%d/stat" % pid) as stat:
            return stat.read().rsplit(")", 1)[1].split()
    except OSError:
        return None


def session_of(pid):
    fields = stat_fields(pid)
    return int(fields[3]) if fields else None


def session_members(sid):
    return [int(entry) for entry in os.listdir("/proc")
            if entry.isdigit() and session_of(int(entry)) == sid]


def cpu_ticks(pid):
    fields = stat_fields(pid)
    return int(fields[11]) + int(fields[12]) if fields else 0


def command_of(pid):
    try:
        with open("/proc/%d/cmdline" % pid, "rb") as cmdline:
            return cmdline.read().replace(b"\0", b" ").decode(errors="replace").strip()
    except OSError:
        return "?"


def wait_gone(pids, timeout):
    """Waits until none of pids is alive (zombies count as gone); returns the survivors."""
    deadline = time.monotonic() + timeout
    while True:
        alive = [pid for pid in pids if process_state(pid) not in (None, "Z")]
        if not alive or time.monotonic() > deadline:
            return alive
        time.sleep(0.05)


def is_binary(pid):
    try:
        return os.path.samefile("/proc/%d/exe" % pid, BINARY)
    except OSError:
        return False


def wait_until(predicate, timeout, what, interval=0.05):
    deadline = time.monotonic() + timeout * SCALE
    while True:
        value = predicate()
        if value:
            return value
        if time.monotonic() > deadline:
            raise TestFailure("timed out after %.1f s waiting for %s" % (timeout, what))
        time.sleep(interval)


def read_file(path):
    try:
        with open(path) as handle:
            return handle.read()
    except OSError:
        return None


# ---------------------------------------------------------------------------------------------
# tmux


WRAPPER = r'''
dir=$1; shift
trap : INT TERM
echo E2E-MARKER-BEFORE-START
stty -g > "$dir/before"
"$@"
rc=$?
stty -g > "$dir/after"
echo "$rc" > "$dir/rc.tmp" && mv "$dir/rc.tmp" "$dir/rc"
echo E2E-WRAPPER-DONE
exec sleep 300
'''


class Tmux:
    """A private tmux server holding one session, "e2e", with one pane."""

    def __init__(self, name):
        self.dir = tempfile.mkdtemp(prefix="donut-e2e-")
        self.socket = "e2e-%s-%d-%s" % (name, os.getpid(), os.urandom(3).hex())
        self.env = dict(os.environ, TMUX_TMPDIR=self.dir)
        self.env.pop("TMUX", None)
        self.env.pop("TMUX_PANE", None)
        self.env.setdefault("TERM", "xterm-256color")  # for the tmux client, not the pane
        self.started = False
        self.wrapped = False
        self.sessions = set()  # the pane processes' session ids
        self.members = set()   # every process seen in those sessions

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        # End donut-tui the ordinary way first: closing the terminal alone does not always end
        # it (see the hangup scenario). Whatever still outlives the terminal is killed, so no
        # test leaves a process behind.
        if self.started:
            self.remember_members()
            programs = [pid for pid in self.members if is_binary(pid)]
            for pid in programs:
                if process_state(pid) not in (None, "Z"):
                    os.kill(pid, signal.SIGTERM)
            wait_gone(programs, 2.0)
        self.kill_server()
        survivors = wait_gone(self.members, 1.0)
        for pid in survivors:
            if session_of(pid) in self.sessions:
                os.kill(pid, signal.SIGKILL)
        if survivors:
            print("note: %s outlived the terminal; killed with SIGKILL"
                  % ", ".join("%d (%s)" % (pid, command_of(pid)) for pid in survivors))
        shutil.rmtree(self.dir, ignore_errors=True)
        return False

    def kill_server(self):
        """Closes the terminal: kills the tmux server and with it every pane's pty."""
        if not self.started:
            return
        self.remember_members()
        subprocess.run([TMUX, "-L", self.socket, "-f", "/dev/null", "kill-server"],
                       env=self.env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                       timeout=10)
        self.started = False

    def remember_members(self):
        """Each pane's process leads a session; remembers everything in those sessions."""
        panes = self.tmux("list-panes", "-a", "-F", "#{pane_pid}", check_rc=False).split()
        self.sessions |= {int(pid) for pid in panes if pid.isdigit()}
        self.members |= {pid for sid in self.sessions for pid in session_members(sid)}

    def tmux(self, *args, check_rc=True):
        result = subprocess.run([TMUX, "-L", self.socket, "-f", "/dev/null", *args],
                                env=self.env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                text=True, timeout=10)
        if check_rc and result.returncode != 0:
            raise TestFailure("tmux %s failed: %s" % (" ".join(args), result.stderr.strip()))
        return result.stdout

    def start(self, argv, width, height, env=None):
        extra = []
        for key, value in (env or {}).items():
            extra += ["-e", "%s=%s" % (key, value)]
        self.tmux("new-session", "-d", "-s", "e2e", "-x", str(width), "-y", str(height),
                  *extra, *argv, ";", "set-option", "-g", "remain-on-exit", "on")
        self.started = True

    def start_program(self, args, width=80, height=24):
        """Runs BINARY args inside the wrapper shell, which records rc and stty modes."""
        self.start(["bash", "--norc", "--noprofile", "-c", WRAPPER, "wrapper", self.dir,
                    BINARY, *args], width, height)
        self.wrapped = True

    # -- looking

    def display(self, fmt):
        return self.tmux("display-message", "-p", "-t", "e2e", fmt).rstrip("\n")

    def capture(self):
        # One tmux call for the size and the contents, so they belong together.
        out = self.tmux("display-message", "-p", "-t", "e2e", "#{pane_width} #{pane_height}",
                        ";", "capture-pane", "-p", "-t", "e2e")
        size, _, text = out.partition("\n")
        width, height = (int(n) for n in size.split())
        lines = text.split("\n")
        if lines and lines[-1] == "":
            lines.pop()
        lines = (lines + [""] * height)[:height]
        return Screen(lines, width)

    def wait_screen(self, predicate, timeout, what):
        """Polls captures until predicate(screen) is true; returns that screen."""
        deadline = time.monotonic() + timeout * SCALE
        while True:
            screen = self.capture()
            if predicate(screen):
                return screen
            if time.monotonic() > deadline:
                raise TestFailure("timed out after %.1f s waiting for %s\n--- last screen ---\n%s"
                                  % (timeout, what, screen.text()))
            time.sleep(0.05)

    def wait_donut(self, timeout=3.0, status_row=True, **kwargs):
        return self.wait_screen(lambda s: not donut_problems(s, status_row, **kwargs), timeout,
                                "a donut with a margin")

    def wait_status(self, predicate, timeout=2.0, what="a status line"):
        def ok(screen):
            status = parse_status(screen.last_row)
            return status is not None and predicate(status)
        screen = self.wait_screen(ok, timeout, what)
        return screen, parse_status(screen.last_row)

    def pane_pid(self):
        return int(self.display("#{pane_pid}"))

    def program_pid(self, timeout=3.0):
        """The pid of the donut-tui process in the pane (the pane itself or a child of it)."""
        def find():
            top = self.pane_pid()
            if is_binary(top):
                return top
            for kid in children_of(top):
                if is_binary(kid):
                    return kid
            return None
        return wait_until(find, timeout, "the donut-tui process")

    # -- typing

    def keys(self, *names):
        """tmux key names: Tab, BTab, Escape, C-c, Up, Enter, ..."""
        self.tmux("send-keys", "-t", "e2e", *names)

    def type(self, text):
        self.tmux("send-keys", "-t", "e2e", "-l", text)

    def resize(self, width, height):
        self.tmux("resize-window", "-t", "e2e", "-x", str(width), "-y", str(height))

    # -- the wrapper's records

    def exit_code(self, timeout=5.0):
        assert self.wrapped
        text = wait_until(lambda: read_file(os.path.join(self.dir, "rc")), timeout,
                          "donut-tui to exit (the wrapper's rc file)")
        return int(text.strip())

    def has_exited(self):
        return os.path.exists(os.path.join(self.dir, "rc"))

    def check_restored(self, expected_rc, how, wrapper_lines=()):
        """After the program ended: exit code, tty modes, normal screen, visible cursor.

        wrapper_lines: other lines the wrapper shell itself may print (bash reports a child
        killed by SIGTERM with "Terminated").
        """
        rc = self.exit_code()
        width, height = (int(n) for n in self.display("#{pane_width} #{pane_height}").split())
        if width < 40 or height < 10:
            self.resize(80, 24)  # tmux reflows the wrapped lines and pulls them back in view
        screen = self.wait_screen(lambda s: s.contains("E2E-WRAPPER-DONE"), 3.0,
                                  "the wrapper to finish")
        before = read_file(os.path.join(self.dir, "before"))
        after = read_file(os.path.join(self.dir, "after"))
        alternate = self.display("#{alternate_on}")
        cursor = self.display("#{cursor_flag}")
        problems = []
        if rc != expected_rc:
            problems.append("exit code %d after %s, want %d" % (rc, how, expected_rc))
        if before != after:
            problems.append("tty modes changed: stty -g before %r, after %r"
                            % ((before or "").strip(), (after or "").strip()))
        if alternate != "0":
            problems.append("still on the alternate screen (alternate_on=%s)" % alternate)
        if cursor != "1":
            problems.append("the cursor is still hidden (cursor_flag=%s)" % cursor)
        if not screen.contains("E2E-MARKER-BEFORE-START"):
            problems.append("the wrapper's output from before the program is gone: the normal "
                            "screen was not given back")
        leftovers = [r for r, row in enumerate(screen.rows)
                     if row.strip() and "E2E-" not in row and row.strip() not in wrapper_lines]
        if leftovers:
            problems.append("the normal screen has other text in rows %s" % leftovers)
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
    """(name, glyphs) pairs from --list-ramps: name, glyphs, source per line."""
    out = subprocess.run([BINARY, "--list-ramps"], stdout=subprocess.PIPE, text=True,
                         timeout=10, check=True).stdout
    return [tuple(line.split()[:2]) for line in out.splitlines() if line.strip()]


def ramp_names():
    return [name for name, _ in list_ramps()]


def all_ramp_glyphs():
    return set("".join(glyphs for _, glyphs in list_ramps()))


@scenario("launch")
def launch():
    with Tmux("launch") as t:
        t.start_program([], 80, 24)
        started = time.monotonic()
        screen = t.wait_donut(timeout=2.0)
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
        t.start_program([], 80, 24)
        first = t.wait_donut(min_height=0)
        time.sleep(0.3)
        second = t.capture()
        check(first.picture() != second.picture(), "two captures 0.3 s apart are identical",
              second)
        check(not donut_problems(second, min_height=0),
              "second frame: %s" % donut_problems(second, min_height=0), second)


def picture_moves(t, within=2.0):
    """True when the picture changes within `within` seconds."""
    first = t.capture().picture()
    deadline = time.monotonic() + within
    while time.monotonic() < deadline:
        time.sleep(0.1)
        if t.capture().picture() != first:
            return True
    return False


@scenario("pause")
def pause():
    with Tmux("pause") as t:
        t.start_program([], 80, 24)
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
        t.start_program(["--paused"], 80, 24)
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
        t.start_program(["--paused"], 100, 30)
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
        t.start_program(["--paused", "--ramp", path], 100, 30)
        letters = set("abcdefghijkl")
        screen = t.wait_donut(glyphs=letters)
        check(parse_status(screen.last_row)["ramp"] == "e2e-letters",
              "--ramp FILE did not start with that ramp", screen)
        other = tab_cycle(t, names)
        t.keys("Tab")
        screen, status = t.wait_status(lambda s: s["ramp"] == other, what="Tab again")
        problems = donut_problems(screen, glyphs=CLASSIC_GLYPHS) if other == "classic" else []
        check(not problems, "after Tab to classic: %s" % problems, screen)


@scenario("help")
def help_box():
    with Tmux("help") as t:
        t.start_program([], 100, 30)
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
        time.sleep(0.5)
        check(not t.has_exited(), "Esc with the help shown quit the program")
        screen = t.capture()
        check(not donut_problems(screen, min_height=0),
              "after Esc closed the help: %s" % donut_problems(screen, min_height=0), screen)
        check(picture_moves(t), "after Esc closed the help the donut does not move", screen)
        t.keys("Escape")
        t.check_restored(0, "Esc without the help")


@scenario("hud")
def hud():
    with Tmux("hud") as t:
        t.start_program(["--paused"], 100, 30)
        t.wait_status(lambda s: True, what="the status line")
        t.type("i")
        hidden = t.wait_screen(lambda s: s.last_row == "", 2.0, "'i' to hide the status line")
        check(not donut_problems(hidden, status_row=False),
              "without status line: %s" % donut_problems(hidden, status_row=False), hidden)
        t.type("i")
        t.wait_status(lambda s: s["paused"], what="'i' to show the status line again")
    with Tmux("nohud") as t:
        t.start_program(["--no-hud", "--paused"], 100, 30)
        screen = t.wait_donut(status_row=False)
        time.sleep(0.3)
        screen = t.capture()
        check(screen.last_row == "", "--no-hud shows a last row %r" % screen.last_row, screen)
        check(not screen.contains("rad/s"), "--no-hud shows the status text", screen)
        t.type("i")
        t.wait_status(lambda s: True, what="'i' to show the status line under --no-hud")


@scenario("resize")
def resize():
    with Tmux("resize") as t:
        t.start_program(["--rates", "0,0,0"], 80, 24)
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


def dump(args, width, height):
    out = subprocess.run([BINARY, "--dump", "--size", "%dx%d" % (width, height), *args],
                         stdout=subprocess.PIPE, text=True, timeout=10, check=True).stdout
    return Screen(out.split("\n")[:height], width)


@scenario("resize_storm")
def resize_storm():
    seed = int(os.environ.get("DONUT_E2E_SEED", random.randrange(1 << 30)))
    rng = random.Random(seed)
    sizes = [(rng.randint(1, 250), rng.randint(1, 80)) for _ in range(30)]
    args = ["--rates", "0,0,0"]
    with Tmux("storm") as t:
        t.start_program(args, 80, 24)
        t.wait_donut()
        pid = t.program_pid()
        for width, height in sizes:
            t.resize(width, height)
        t.resize(100, 30)
        expected = dump(args, 100, 30)
        context = "(seed %d, DONUT_E2E_SEED=%d reproduces; sizes %s)" % (seed, seed, sizes)
        state = process_state(pid)
        check(state not in (None, "Z") and not t.has_exited(),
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
        check(process_state(pid) not in (None, "Z"), "donut-tui died after the storm")


def quit_test(name, action, expected_rc):
    with Tmux(name) as t:
        t.start_program([], 80, 24)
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
        survivors = wait_gone(pids, 3.0)
        ticks = {pid: cpu_ticks(pid) for pid in survivors}
        time.sleep(1.0)
        problems = []
        for t, args, pid in zip(terminals, variants, pids):
            if pid in survivors:
                busy = (cpu_ticks(pid) - ticks[pid]) / os.sysconf("SC_CLK_TCK")
                problems.append("donut-tui %s (pid %d) is still running 3 s after its terminal "
                                "closed (state %s, %.0f%% CPU over 1 s)"
                                % (" ".join(args) or "(spinning)", pid,
                                   (stat_fields(pid) or ["gone"])[0], busy * 100))
                if session_of(pid) in t.sessions:
                    os.kill(pid, signal.SIGKILL)  # seen enough; do not let it spin on
        check(not problems, "%d of %d:\n  %s" % (len(problems), len(pids), "\n  ".join(problems)))


@scenario("suspend")
def suspend():
    def at_prompt(screen):
        text = [row.rstrip() for row in screen.rows if row.strip()]
        return bool(text) and text[-1] == "e2e$" and not screen.contains("rad/s")

    def prompt_back(screen):
        return at_prompt(screen) and screen.contains("Stopped")

    with Tmux("suspend") as t:
        t.start(["bash", "--norc", "--noprofile", "-i"], 80, 24,
                env={"PS1": "e2e$ ", "HISTFILE": "/dev/null"})
        t.wait_screen(lambda s: s.last_row == "" and s.rows[0].startswith("e2e$"), 5.0,
                      "the shell prompt")
        before = os.path.join(t.dir, "before")
        t.type("stty -g > %s; %s" % (before, BINARY))
        t.keys("Enter")
        t.wait_donut(min_height=0)
        pid = t.program_pid()
        check(t.display("#{alternate_on}") == "1", "not on the alternate screen while running")

        t.keys("C-z")
        screen = t.wait_screen(prompt_back, 3.0, "Ctrl-Z to give the prompt back")
        check(process_state(pid) == "T", "donut-tui is not stopped (state %s)"
              % process_state(pid), screen)
        check(t.display("#{alternate_on}") == "0", "stopped, but still on the alternate screen",
              screen)
        check(t.display("#{cursor_flag}") == "1", "stopped, but the cursor is hidden", screen)
        stopped = os.path.join(t.dir, "stopped")
        t.type("stty -g > %s" % stopped)
        t.keys("Enter")
        wait_until(lambda: (read_file(stopped) or "").endswith("\n"), 3.0, "stty in the shell")
        check(read_file(stopped) == read_file(before), "tty modes at the prompt differ: %r vs %r"
              % (read_file(stopped), read_file(before)))

        t.type("fg")
        t.keys("Enter")
        resumed = t.wait_donut(min_height=0)
        check(resumed.last_row.startswith(STATUS_START), "resumed without the status line", resumed)
        check(t.display("#{alternate_on}") == "1", "resumed, but not on the alternate screen")
        check(t.display("#{cursor_flag}") == "0", "resumed, but the cursor is visible")
        check(picture_moves(t), "after fg the donut does not spin", t.capture())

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
        t.start_program(["--paused"], 140, 40)
        start_screen, start = t.wait_status(
            lambda s: s["ramp"] and s["projection"] and s["theta"] and s["R"],
            what="the full status line at 140 columns")
        t.wait_donut()
        start_screen = t.capture()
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
                lambda s: all(s[k] == v for k, v in expected.items()), 2.0,
                "%r: %s" % (key, {k: v for k, v in expected.items() if state.get(k) != v}))
            state = now
            return screen

        def plus(field, delta):
            return lambda s: {field: "%.2f" % (float(s[field]) + delta)}

        press("X", plus("alpha", 0.2))
        press("x", plus("alpha", -0.2))
        press("x", plus("alpha", -0.2))
        press("Y", plus("beta", 0.2))
        press("y", plus("beta", -0.2))
        press("Z", plus("gamma", 0.2))
        press("z", plus("gamma", -0.2))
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
        state = down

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

        t.keys("C-l")
        for _ in range(5):
            time.sleep(0.1)
            now = t.capture()
            check(now == previous, "Ctrl-L changed the picture", now)


# ---------------------------------------------------------------------------------------------
# Refusals: no tmux, a pty where a terminal is wanted.


def run_refusing(stdin_tty, stdout_tty, term, what):
    """Runs BINARY with the given stdin/stdout and TERM; checks it refuses cleanly."""
    env = dict(os.environ)
    if term is None:
        env.pop("TERM", None)
    else:
        env["TERM"] = term
    master, slave = os.openpty()
    out_path = tempfile.mktemp(prefix="donut-e2e-out-")
    try:
        stdin = slave if stdin_tty else subprocess.DEVNULL
        stdout = slave if stdout_tty else open(out_path, "wb")
        try:
            child = subprocess.Popen([BINARY], stdin=stdin, stdout=stdout,
                                     stderr=subprocess.PIPE, env=env, start_new_session=True)
        finally:
            if not stdout_tty:
                stdout.close()
        os.close(slave)
        slave = None
        output = b""
        deadline = time.monotonic() + 5 * SCALE
        while True:
            ready, _, _ = select.select([master], [], [], 0.1)
            if ready:
                try:
                    chunk = os.read(master, 65536)
                except OSError:
                    chunk = b""
                if not chunk and child.poll() is not None:
                    break
                output += chunk
            elif child.poll() is not None:
                break
            if time.monotonic() > deadline:
                child.kill()
                child.wait()
                raise TestFailure("%s: donut-tui did not exit within 5 s" % what)
        err = child.stderr.read().decode("utf-8", "replace")
        child.stderr.close()
        rc = child.wait()
        if not stdout_tty:
            with open(out_path, "rb") as handle:
                output += handle.read()
    finally:
        os.close(master)
        if slave is not None:
            os.close(slave)
        if os.path.exists(out_path):
            os.unlink(out_path)
    problems = []
    if rc == 0:
        problems.append("exit code 0, want non-zero")
    lines = err.splitlines()
    if len(lines) != 1 or not err.endswith("\n"):
        problems.append("stderr has %d lines, want exactly one: %r" % (len(lines), err))
    elif not lines[0].startswith("donut-tui: "):
        problems.append("stderr does not start with 'donut-tui: ': %r" % err)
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
        deadline = time.monotonic() + timeout * SCALE
        while True:
            self.pump(quiet=0.05, limit=0.2)
            screen = self.grab()
            if predicate(screen):
                return screen
            if time.monotonic() > deadline:
                raise TestFailure("pyte: timed out waiting for %s\n%s" % (what, screen.text()))

    def quit(self):
        self.child.send("q")
        self.child.expect(self.pexpect.EOF, timeout=5)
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
        expected = dump(args, 80, 24)
        check(second.picture() == expected.picture(),
              "--paused grid differs from --dump --size 80x24 --paused\n--- dump ---\n"
              + expected.text(), second)
        rc = session.quit()
        check(rc == 0, "q exited %r" % rc)
    finally:
        session.close()


# ---------------------------------------------------------------------------------------------


def main(argv):
    global BINARY
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    BINARY = os.path.abspath(argv[1])
    if argv[2] == "list":
        print("\n".join(SCENARIOS))
        return 0
    names = list(SCENARIOS) if argv[2] == "all" else [argv[2]]
    unknown = [n for n in names if n not in SCENARIOS]
    if unknown:
        print("unknown scenario %s; known: %s" % (unknown, ", ".join(SCENARIOS)),
              file=sys.stderr)
        return 2
    failed = []
    for name in names:
        started = time.monotonic()
        try:
            SCENARIOS[name]()
        except TestFailure as failure:
            print("FAIL %s (%.1f s): %s" % (name, time.monotonic() - started, failure))
            failed.append(name)
        except Exception:
            print("ERROR %s:\n%s" % (name, traceback.format_exc()))
            failed.append(name)
        else:
            print("PASS %s (%.1f s)" % (name, time.monotonic() - started))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
