"""The harness both test suites run the real donut-tui with: tests/e2e and tests/reliability.

Only the Python standard library (the e2e suite adds pexpect and pyte for its own pty
scenario); run with Debian's /usr/bin/python3.

- Suite: what differs between the suites (names, environment knobs) and every wait made with
  those settings: polling for the thing expected, never a fixed sleep, until a generous deadline
  (at least PATIENCE seconds, whatever timeout a caller names), stretched by the suite's timeout
  scale. A test judges behaviour, not speed: no deadline here is a limit on how fast the program
  is, only on how long a test waits for something that may never come.
- Tmux: a private tmux server (-L <unique socket>, -f /dev/null, its own TMUX_TMPDIR) with one
  session of one pane, killed when the test ends together with whatever is left in the pane's
  session; capture, keys, resizes, pane flags, and a wrapper shell that records `stty -g` and
  the exit status around the program.
- Screen and donut_problems: a captured grid and what a donut picture on it must look like.
- /proc helpers, a bare pty for programs that must refuse to start, and the case runner.
"""

import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import traceback


class TestFailure(Exception):
    pass


# The least a wait for something expected (a screen, a process, an exit) lasts before the test
# fails, in seconds: on two cores shared with builds, a second can pass between two frames. A
# wait returns as soon as what it waits for comes, so passing tests take no longer for it.
PATIENCE = 30.0


def patient(timeout):
    """A wait's deadline in seconds: `timeout`, but at least PATIENCE."""
    return max(timeout, PATIENCE)


# The exit status of a case that cannot run here; CTest's SKIP_RETURN_CODE for these tests.
SKIPPED = 77


class TestSkipped(Exception):
    """The case needs something this machine does not have (tmux, a build with faults)."""


def check(condition, message, screen=None):
    if not condition:
        if screen is not None:
            message += "\n--- screen ---\n" + screen.text() + "\n--------------"
        raise TestFailure(message)


def read_file(path):
    try:
        with open(path) as handle:
            return handle.read()
    except OSError:
        return None


# ---------------------------------------------------------------------------------------------
# Screens


CLASSIC_GLYPHS = set(".,-~:;=!*#$@")
# The status line starts with the x (alpha) rate, after PAUSED (paused) or the frame rate
# (spinning; "still" when every rate is 0), which share the first slot; Screen.last_row leaves
# the frame rate out.
STATUS_START = "x "
FRAME_RATE_RE = re.compile(r"^(?:\d+(?:/\d+)? fps|still) +")
# The status line's fields, each found on its own: they sit in fixed slots (numbers padded),
# and blank slots leave gaps.
RATE = r"(?:-?\d+\.\d\d|[-+]max)"
STATUS_RATES_RE = re.compile(r"x +(?P<alpha>%s) y +(?P<beta>%s) z +(?P<gamma>%s)"
                             % (RATE, RATE, RATE))
STATUS_FIELD_RES = [re.compile(pattern) for pattern in (
    r"(?:^| )R +(?P<R>\d+\.\d\d|min|max)(?= |$)",
    r"(?:^| )samples (?P<theta>\d+)x(?P<phi>\d+)",
    r"(?:^| )density (?P<density>\d+\.\d\d\d?)",
    r"(?:^| )(?P<projection>persp|ortho)(?= |$)",
    r"(?:^| )light (?P<light>\S+)",
    r"(?:^| )ramp (?P<ramp>\S+)",
    r"(?:^| )colour (?P<colour>\S+)",
    r"(?:^| )speed (?P<speed>\d)(?= |$)",
    r"^(?P<fps>\d+(?:/\d+)?) fps ",
    r"(?:^| )(?P<mode>text|half|quadrant|sextant|braille)(?= |$)")]


class Screen:
    """A captured grid: rows padded to the full width."""

    def __init__(self, rows, width):
        self.width = width
        self.rows = [row.ljust(width)[:width] for row in rows]
        self.height = len(self.rows)

    def __eq__(self, other):
        return isinstance(other, Screen) and self.rows == other.rows

    def text(self):
        return "\n".join("%3d|%s|" % (i, row) for i, row in enumerate(self.rows))

    @property
    def last_row(self):
        """The bottom row without the blanks around it and without the frame rate that starts
        the status line while the donut spins (in the slot PAUSED takes when paused)."""
        return FRAME_RATE_RE.sub("", self.rows[-1].strip()) if self.rows else ""

    def picture(self, status_row=True):
        """The rows the donut may use: all but the last when a status line is expected."""
        return self.rows[:-1] if status_row else self.rows

    def contains(self, text):
        return any(text in row for row in self.rows)

    def characters(self):
        return {ch for row in self.rows for ch in row}


def parse_status(line):
    """The fields of a status line (alpha, beta, gamma, R, theta, phi, density, projection,
    light, ramp, colour, paused; None for a field not shown), or None when `line` is not one."""
    match = STATUS_RATES_RE.search(line)
    if not match:
        return None
    fields = match.groupdict()
    for pattern in STATUS_FIELD_RES:
        found = pattern.search(line)
        fields.update(found.groupdict() if found else dict.fromkeys(pattern.groupindex))
    fields["paused"] = line.strip().startswith("PAUSED")
    return fields


def nonblank_cells(rows):
    return [(r, c, ch) for r, row in enumerate(rows) for c, ch in enumerate(row) if ch != " "]


def bounding_rows(rows):
    used = [r for r, row in enumerate(rows) if row.strip()]
    return (used[0], used[-1]) if used else None


def donut_problems(screen, status_row=True, glyphs=CLASSIC_GLYPHS, min_fill=0.10, min_height=0):
    """What is wrong with the donut picture on `screen`; empty when it looks right.

    The picture is the grid without the status row. It must have at least `min_fill` of its
    cells non-blank, use only `glyphs`, keep a blank margin (row 0, the first and the last
    column), and its bounding box must span at least `min_height` of all the rows (0: any).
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


def message_problems(err):
    """How stderr differs from one line starting "donut-tui: " (empty when it is one)."""
    lines = err.splitlines()
    if len(lines) != 1 or not err.endswith("\n"):
        return ["stderr has %d lines, want exactly one: %r" % (len(lines), err[:500])]
    if not lines[0].startswith("donut-tui: "):
        return ["stderr does not start with 'donut-tui: ': %r" % err]
    return []


# ---------------------------------------------------------------------------------------------
# Processes (from /proc)


def stat_fields(pid):
    """/proc/PID/stat after the command name: state, ppid, pgrp, session, ...; None if gone."""
    try:
        with open("/proc/%d/stat" % pid) as stat:
            return stat.read().rsplit(")", 1)[1].split()
    except OSError:
        return None


def process_state(pid):
    """The /proc state letter (R, S, T, Z, ...) or None when the process is gone."""
    fields = stat_fields(pid)
    return fields[0] if fields else None


def alive(pid):
    return process_state(pid) not in (None, "Z")


def session_of(pid):
    fields = stat_fields(pid)
    return int(fields[3]) if fields else None


def cpu_ticks(pid):
    fields = stat_fields(pid)
    return int(fields[11]) + int(fields[12]) if fields else 0


def all_pids():
    return [int(entry) for entry in os.listdir("/proc") if entry.isdigit()]


def children_of(pid):
    return [p for p in all_pids() if (stat_fields(p) or [None, None])[1] == str(pid)]


def same_binary(pid, binary):
    try:
        return os.path.samefile("/proc/%d/exe" % pid, binary)
    except OSError:
        return False


def rss_kib(pid):
    """VmRSS of pid in KiB, or None when it is gone."""
    status = read_file("/proc/%d/status" % pid)
    if status is None:
        return None
    match = re.search(r"^VmRSS:\s+(\d+) kB", status, re.M)
    return int(match.group(1)) if match else None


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
        survivors = [pid for pid in pids if alive(pid)]
        if not survivors or time.monotonic() > deadline:
            return survivors
        time.sleep(0.02)


# ---------------------------------------------------------------------------------------------
# Suites


class Suite:
    """One test suite's settings, and the waits and commands that depend on them.

    name: the prefix of its tmux sockets, sessions and temporary directories.
    scale_variable: the environment variable that stretches every wait for a screen or a
        process (not the fixed "stays still" intervals), for a very slow or loaded machine: =3.
    tmux_variable: the environment variable naming the tmux to run (CTest passes the one it
        found, empty or ...-NOTFOUND when there is none); "tmux" when unset. Without a tmux,
        every case that starts one is skipped.
    seed_variable: the environment variable that replays the random choices of a failed run.
    command_timeout: seconds a tmux command or a helper run of donut-tui (--dump,
        --list-ramps) may take before the test fails (at least PATIENCE).
    start_timeout: the default seconds for the program to show up (its pid, the first donut;
        at least PATIENCE).
    min_height: the default share of the rows the donut must span (0: no such check).
    """

    def __init__(self, name, scale_variable, tmux_variable, seed_variable, command_timeout,
                 start_timeout, min_height):
        self.name = name
        self.scale = float(os.environ.get(scale_variable, "1"))
        tmux = os.environ.get(tmux_variable, "tmux")
        self.tmux = shutil.which(tmux) if tmux else None
        self.seed_variable = seed_variable
        self.command_timeout = patient(command_timeout)
        self.start_timeout = patient(start_timeout)
        self.min_height = min_height

    def seed(self):
        """The seed for this run's random choices: the seed variable's, or a fresh one."""
        return int(os.environ.get(self.seed_variable, random.randrange(1 << 30)))

    def wait_until(self, predicate, timeout, what, interval=0.02, last=None):
        """Calls predicate() until it returns something true, and returns that; fails after
        timeout seconds (at least PATIENCE, scaled), adding last() to the message when given."""
        seconds = patient(timeout) * self.scale
        deadline = time.monotonic() + seconds
        while True:
            value = predicate()
            if value:
                return value
            if time.monotonic() > deadline:
                raise TestFailure("timed out after %.1f s waiting for %s%s"
                                  % (seconds, what, last() if last else ""))
            time.sleep(interval)

    def wait_for_screen(self, grab, predicate, timeout, what, interval=0.05):
        """Grabs screens until predicate(screen) is true; returns that screen."""
        seen = []

        def attempt():
            seen[:] = [grab()]
            return seen[0] if predicate(seen[0]) else None
        return self.wait_until(attempt, timeout, what, interval,
                               last=lambda: "\n--- last screen ---\n" + seen[0].text())

    def donut_problems(self, screen, **kwargs):
        """donut_problems() with this suite's min_height unless told otherwise."""
        kwargs.setdefault("min_height", self.min_height)
        return donut_problems(screen, **kwargs)

    def dump(self, binary, width, height, args=()):
        """The --dump picture of `args` at width x height."""
        out = subprocess.run([binary, "--dump", "--size", "%dx%d" % (width, height), *args],
                             stdout=subprocess.PIPE, text=True, timeout=self.command_timeout,
                             check=True).stdout
        return Screen(out.split("\n")[:height], width)

    def list_ramps(self, binary, env=None):
        """(name, glyphs) pairs from --list-ramps: name, glyphs, source per line (and after them
        one "skipped: ..." line per ramp file left out)."""
        out = subprocess.run([binary, "--list-ramps"], stdout=subprocess.PIPE, encoding="utf-8",
                             timeout=self.command_timeout, check=True, env=env).stdout
        return [tuple(line.split()[:2]) for line in out.splitlines()
                if line.strip() and not line.startswith("skipped: ")]

    def run_in_pty(self, argv, env, stdin_tty=True, stdout_tty=True, timeout=5.0,
                   size=(24, 80), address_space=None, stdin_flags=None, stdout_flags=None):
        """Runs argv with stdin and/or stdout on a fresh pty and stderr on a pipe.

        address_space: a limit (bytes) on the child's virtual memory, RLIMIT_AS.
        stdin_flags, stdout_flags: the pty opened anew with these (os.O_WRONLY, say) for that
        stream, instead of the pty's read-write descriptor.
        Returns a dict: rc, err (text), out (bytes written to the pty or the stdout file),
        seconds, modes_before/modes_after (the pty's termios), timed_out (killed after timeout
        seconds, at least PATIENCE, scaled), timeout (those seconds).
        """
        import fcntl
        import resource
        import select
        import struct
        import termios

        def limit():
            if address_space is not None:
                resource.setrlimit(resource.RLIMIT_AS, (address_space, address_space))

        master, slave = os.openpty()
        fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", size[0], size[1], 0, 0))
        modes_before = termios.tcgetattr(slave)
        out_file = tempfile.TemporaryFile()
        result = {"timed_out": False, "timeout": patient(timeout) * self.scale}
        reopened = []

        def pty_as(flags):
            if flags is None:
                return slave
            reopened.append(os.open(os.ttyname(slave), flags | os.O_NOCTTY))
            return reopened[-1]
        try:
            started = time.monotonic()
            child = subprocess.Popen(argv,
                                     stdin=pty_as(stdin_flags) if stdin_tty else subprocess.DEVNULL,
                                     stdout=pty_as(stdout_flags) if stdout_tty else out_file,
                                     stderr=subprocess.PIPE, env=env, start_new_session=True,
                                     preexec_fn=limit)
            status = None

            def reaped():
                nonlocal status
                if status is None:
                    pid, code = os.waitpid(child.pid, os.WNOHANG)
                    if pid == child.pid:
                        status = code
                        child.returncode = os.waitstatus_to_exitcode(code)
                return status is not None
            output = b""
            deadline = started + result["timeout"]
            while True:
                ready, _, _ = select.select([master], [], [], 0.02)
                if ready:
                    try:
                        output += os.read(master, 65536)
                    except OSError:
                        pass
                if not ready and reaped():
                    break
                if time.monotonic() > deadline:
                    child.kill()
                    while not reaped():
                        time.sleep(0.01)
                    result["timed_out"] = True
                    break
            result["err"] = child.stderr.read().decode("utf-8", "replace")
            child.stderr.close()
            result["rc"] = child.returncode
            result["seconds"] = time.monotonic() - started
            out_file.seek(0)
            result["out"] = output + out_file.read()
            result["modes_before"] = modes_before
            result["modes_after"] = termios.tcgetattr(slave)
        finally:
            out_file.close()
            for descriptor in reopened:
                os.close(descriptor)
            os.close(master)
            os.close(slave)
        return result


# ---------------------------------------------------------------------------------------------
# tmux

# The wrapper around the program in a pane: waits for the harness to look at the pane first
# (go file), records the tty modes and the exit status, then stays so the pane can be read.
# Its own traps keep it alive when a signal ends the program; no core files.
BEFORE_MARKER = "HARNESS-MARKER-BEFORE-START"
AFTER_MARKER = "HARNESS-MARKER-AFTER-EXIT"
WRAPPER = r'''
dir=$1; shift
ulimit -c 0
trap : INT TERM HUP QUIT
echo %s
: > "$dir/ready"
while [ ! -e "$dir/go" ]; do sleep 0.01; done
stty -g > "$dir/before"
"$@"
rc=$?
stty -g > "$dir/after"
echo "$rc" > "$dir/rc.tmp" && mv "$dir/rc.tmp" "$dir/rc"
echo %s
exec sleep 300
''' % (BEFORE_MARKER, AFTER_MARKER)

# The pane state a program may change and must give back. tmux reports each of these.
PANE_FLAGS = ("alternate_on", "cursor_flag", "keypad_flag", "keypad_cursor_flag", "insert_flag",
              "origin_flag", "wrap_flag", "mouse_any_flag", "mouse_button_flag", "mouse_all_flag",
              "mouse_sgr_flag", "scroll_region_upper", "scroll_region_lower")


class Tmux:
    """A private tmux server with one session (named after the suite) of one pane."""

    def __init__(self, suite, name, binary):
        if suite.tmux is None:
            raise TestSkipped("tmux not found (Debian: apt-get install tmux); this case runs "
                              "donut-tui in tmux")
        self.suite = suite
        self.binary = binary
        self.session = suite.name
        self.dir = tempfile.mkdtemp(prefix="donut-%s-%s-" % (suite.name, name))
        self.socket = "%s-%s-%d-%s" % (suite.name, name, os.getpid(), os.urandom(3).hex())
        self.env = dict(os.environ, TMUX_TMPDIR=self.dir)
        for variable in ("TMUX", "TMUX_PANE", "LINES", "COLUMNS"):
            self.env.pop(variable, None)
        self.env.setdefault("TERM", "xterm-256color")  # for the tmux server, not the pane
        self.started = False
        self.wrapped = False
        self.sessions = set()  # the pane processes' session ids
        self.members = set()   # every process seen in those sessions

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        # End donut-tui the ordinary way first: closing the terminal alone does not always end
        # it (see the e2e hangup scenario). Whatever still outlives the terminal is killed, so
        # no test leaves a process behind.
        if self.started:
            self.remember_members()
            programs = [pid for pid in self.members if same_binary(pid, self.binary)]
            for pid in programs:
                if alive(pid):
                    os.kill(pid, signal.SIGTERM)
            wait_gone(programs, 2.0)
            self.kill_server()
        survivors = wait_gone(list(self.members), 1.0)
        for pid in survivors:
            if session_of(pid) in self.sessions:
                os.kill(pid, signal.SIGKILL)
        if survivors:
            print("note: killed %s left in the pane's session after the terminal closed"
                  % ", ".join("%d (%s)" % (p, command_of(p)) for p in survivors))
        shutil.rmtree(self.dir, ignore_errors=True)
        return False

    def tmux(self, *args, check_rc=True):
        result = subprocess.run([self.suite.tmux, "-L", self.socket, "-f", "/dev/null", *args],
                                env=self.env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                text=True, timeout=self.suite.command_timeout)
        if check_rc and result.returncode != 0:
            raise TestFailure("tmux %s%s failed: %s" % (" ".join(args[:3]),
                                                        " ..." if len(args) > 3 else "",
                                                        result.stderr.strip()))
        return result.stdout

    def kill_server(self):
        """Closes the terminal: kills the tmux server and with it every pane's pty."""
        if self.started:
            self.remember_members()
            subprocess.run([self.suite.tmux, "-L", self.socket, "-f", "/dev/null", "kill-server"],
                           env=self.env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                           timeout=10)
            self.started = False

    def remember_members(self):
        """Each pane's process leads a session; remembers everything in those sessions."""
        panes = self.tmux("list-panes", "-a", "-F", "#{pane_pid}", check_rc=False).split()
        self.sessions |= {int(pid) for pid in panes if pid.isdigit()}
        self.members |= {pid for pid in all_pids() if session_of(pid) in self.sessions}

    def start(self, argv, width=80, height=24, env=None):
        """Starts the server with argv as the pane's process (env: variables for the pane)."""
        extra = []
        for key, value in (env or {}).items():
            extra += ["-e", "%s=%s" % (key, value)]
        self.tmux("new-session", "-d", "-s", self.session, "-x", str(width), "-y", str(height),
                  *extra, *argv, ";", "set-option", "-g", "remain-on-exit", "on")
        self.started = True
        self.remember_members()

    def start_wrapped(self, args, width=80, height=24, env=None, prefix=(), before_go=None):
        """Runs [prefix...] BINARY args in the wrapper; returns the pane flags from before.
        `before_go()`, given, runs just before the program starts."""
        command = ["bash", "--norc", "--noprofile", "-c", WRAPPER, "wrapper", self.dir]
        # env(1) so that variables can also be removed (a "-u NAME" entry in prefix).
        self.start(command + ["env", *prefix, self.binary, *args], width, height, env)
        self.wrapped = True
        self.suite.wait_until(lambda: os.path.exists(os.path.join(self.dir, "ready")), 5.0,
                              "the wrapper")
        if width >= 30:
            self.wait_screen(lambda s: s.contains(BEFORE_MARKER), 5.0, "the wrapper's first line")
        flags = self.pane_flags()
        if before_go is not None:
            before_go()
        open(os.path.join(self.dir, "go"), "w").close()
        return flags

    # -- looking

    def display(self, fmt):
        return self.tmux("display-message", "-p", "-t", self.session, fmt).rstrip("\n")

    def pane_pid(self):
        return int(self.display("#{pane_pid}"))

    def pane_size(self):
        width, height = (int(n) for n in self.display("#{pane_width} #{pane_height}").split())
        return width, height

    def pane_flags(self):
        values = self.display(" ".join("#{%s}" % f for f in PANE_FLAGS)).split(" ")
        return dict(zip(PANE_FLAGS, values))

    def capture(self, escapes=False):
        """The pane as a Screen; with escapes, its lines with the SGR sequences (capture -e)."""
        # One tmux call for the size and the contents, so they belong together.
        out = self.tmux("display-message", "-p", "-t", self.session,
                        "#{pane_width} #{pane_height}", ";",
                        "capture-pane", "-p", *(["-e"] if escapes else []), "-t", self.session)
        size, _, text = out.partition("\n")
        width, height = (int(n) for n in size.split())
        lines = text.split("\n")
        if lines and lines[-1] == "":
            lines.pop()
        if escapes:
            return lines
        return Screen((lines + [""] * height)[:height], width)

    def wait_screen(self, predicate, timeout, what):
        """Polls captures until predicate(screen) is true; returns that screen."""
        return self.suite.wait_for_screen(self.capture, predicate, timeout, what)

    def wait_donut(self, timeout=None, **kwargs):
        """Waits for a donut without problems (kwargs: donut_problems' options)."""
        return self.wait_screen(lambda s: not self.suite.donut_problems(s, **kwargs),
                                timeout or self.suite.start_timeout, "a donut with a margin")

    def program_pid(self, timeout=None):
        """The pid of the donut-tui process in the pane (the pane itself or below it)."""
        def find():
            top = self.pane_pid()
            if same_binary(top, self.binary):
                return top
            for kid in children_of(top):
                if same_binary(kid, self.binary):
                    return kid
                for grandchild in children_of(kid):
                    if same_binary(grandchild, self.binary):
                        return grandchild
            return None
        return self.suite.wait_until(find, timeout or self.suite.start_timeout,
                                     "the donut-tui process")

    # -- typing

    def keys(self, *names):
        """tmux key names: Tab, BTab, Escape, C-c, Up, Enter, ..."""
        self.tmux("send-keys", "-t", self.session, *names)

    def type(self, text):
        self.tmux("send-keys", "-t", self.session, "-l", text)

    def resize(self, width, height):
        self.tmux("resize-window", "-t", self.session, "-x", str(width), "-y", str(height))

    def resize_burst(self, sizes, per_command=50):
        """The pane changes size as fast as tmux can do it: `per_command` resizes to a tmux
        command line (None: all of them in one)."""
        step = per_command or len(sizes)
        for start in range(0, len(sizes), step):
            commands = []
            for width, height in sizes[start:start + step]:
                commands += ["resize-window", "-t", self.session, "-x", str(width), "-y",
                             str(height), ";"]
            self.tmux(*commands[:-1])

    def round_trip(self, what="the keys typed before"):
        """Returns once the program has read and acted on everything typed before: it reads its
        input in order, so once 'i' has hidden the status line and a second 'i' has shown it
        again, what came before 'i' has had its effect (or none). Needs the status line shown
        and a program that is not a screensaver. Returns the screen with the status line back.
        For the checks that something did nothing: no fixed sleep that a loaded machine might
        outlast."""
        self.type("i")
        self.wait_screen(lambda s: self.has_exited() or not s.rows[-1].strip(), PATIENCE,
                         "'i' after %s to hide the status line" % what)
        if self.has_exited():
            return self.capture()
        self.type("i")
        return self.wait_screen(lambda s: self.has_exited() or s.rows[-1].strip(), PATIENCE,
                                "'i' again after %s to show it" % what)

    # -- after the program ended (start_wrapped)

    def rc_path(self):
        return os.path.join(self.dir, "rc")

    def has_exited(self):
        return os.path.exists(self.rc_path())

    def exit_code(self, timeout=5.0):
        assert self.wrapped
        text = self.suite.wait_until(lambda: read_file(self.rc_path()), timeout,
                                     "donut-tui to exit (the wrapper's rc file)")
        return int(text.strip())

    def exit_problems(self, expected_rc, flags_before=None, rc_timeout=5.0, contents=True,
                      may_remain=lambda row: False):
        """Waits for the program to end; returns (rc, screen, problems): how the terminal
        differs from before the program ran.

        Always the exit status and `stty -g`; with flags_before (what start_wrapped returned)
        every pane flag; with contents the normal screen: the wrapper's line from before must
        be back, and nothing else but rows (stripped) for which may_remain is true.
        A pane narrower than 40 or shorter than 10 rows is first made 80x24 again: tmux
        reflows the wrapped lines and pulls them back in view.
        """
        rc = self.exit_code(rc_timeout)
        width, height = self.pane_size()
        if width < 40 or height < 10:
            self.resize(80, 24)
        screen = self.wait_screen(lambda s: s.contains(AFTER_MARKER), 3.0,
                                  "the wrapper to finish")
        problems = []
        if rc != expected_rc:
            problems.append("exit status %d, want %d" % (rc, expected_rc))
        before = read_file(os.path.join(self.dir, "before"))
        after = read_file(os.path.join(self.dir, "after"))
        if not before or before != after:
            problems.append("tty modes changed: stty -g before %r, after %r"
                            % ((before or "").strip(), (after or "").strip()))
        if flags_before is not None:
            flags_after = self.pane_flags()
            for flag in PANE_FLAGS:
                if flag.startswith("scroll_region") and (width, height) != (80, 24):
                    continue  # the region follows the pane size
                if flags_after[flag] != flags_before[flag]:
                    problems.append("#{%s} is %s, was %s before" % (flag, flags_after[flag],
                                                                     flags_before[flag]))
        if contents:
            if not screen.contains(BEFORE_MARKER):
                problems.append("the wrapper's line from before the program is gone: the "
                                "normal screen was not given back")
            leftovers = [r for r, row in enumerate(screen.rows)
                         if row.strip() and "HARNESS-MARKER" not in row
                         and not may_remain(row.strip())]
            if leftovers:
                problems.append("the normal screen has other text in rows %s" % leftovers)
        return rc, screen, problems


# ---------------------------------------------------------------------------------------------
# Running cases


def run_cases(cases, argv, doc):
    """cases: name -> function(binary). argv: [script, BINARY, NAME[,NAME...]|all|list].

    Exits 1 when a case failed, SKIPPED when every case was skipped, else 0."""
    if len(argv) != 3:
        print(doc, file=sys.stderr)
        return 2
    binary = os.path.abspath(argv[1])
    if argv[2] == "list":
        print("\n".join(cases))
        return 0
    names = list(cases) if argv[2] == "all" else argv[2].split(",")
    unknown = [n for n in names if n not in cases]
    if unknown:
        print("unknown case %s; known: %s" % (unknown, ", ".join(cases)), file=sys.stderr)
        return 2
    failed = []
    skipped = []
    for name in names:
        started = time.monotonic()
        try:
            cases[name](binary)
        except TestSkipped as reason:
            print("SKIP %s: %s" % (name, reason))
            skipped.append(name)
        except TestFailure as failure:
            print("FAIL %s (%.1f s): %s" % (name, time.monotonic() - started, failure))
            failed.append(name)
        except Exception:
            print("ERROR %s:\n%s" % (name, traceback.format_exc()))
            failed.append(name)
        else:
            print("PASS %s (%.1f s)" % (name, time.monotonic() - started))
        sys.stdout.flush()
    if len(names) > 1:
        print("%d of %d passed%s%s" % (len(names) - len(failed) - len(skipped), len(names),
                                       "; failed: " + ", ".join(failed) if failed else "",
                                       "; skipped: " + ", ".join(skipped) if skipped else ""))
    if failed:
        return 1
    return SKIPPED if len(skipped) == len(names) else 0
