"""Shared helpers for the reliability tests: private tmux servers, screens, processes, cases.

Only the Python standard library (and pexpect/pyte where a script says so); run with Debian's
/usr/bin/python3. Every tmux command goes to a private server (-L <unique socket>, -f /dev/null,
its own TMUX_TMPDIR) that is killed when the test ends, together with whatever is left in the
pane's session. Waits poll with a deadline; DONUT_REL_TIMEOUT_SCALE=3 stretches them on a slow
machine.
"""

import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import traceback

SCALE = float(os.environ.get("DONUT_REL_TIMEOUT_SCALE", "1"))
TMUX = os.environ.get("DONUT_REL_TMUX", "tmux")
CLASSIC_GLYPHS = set(".,-~:;=!*#$@")
STATUS_START = "x "


class TestFailure(Exception):
    pass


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


def wait_until(predicate, timeout, what, interval=0.02):
    deadline = time.monotonic() + timeout * SCALE
    while True:
        value = predicate()
        if value:
            return value
        if time.monotonic() > deadline:
            raise TestFailure("timed out after %.1f s waiting for %s" % (timeout * SCALE, what))
        time.sleep(interval)


# ---------------------------------------------------------------------------------------------
# Processes


def stat_fields(pid):
    """/proc/PID/stat after the command name: state, ppid, pgrp, session, ...; None if gone."""
    try:
        with open("/proc/%d/stat" % pid) as stat:
            return stat.read().rsplit(")", 1)[1].split()
    except OSError:
        return None


def process_state(pid):
    fields = stat_fields(pid)
    return fields[0] if fields else None


def alive(pid):
    return process_state(pid) not in (None, "Z")


def session_of(pid):
    fields = stat_fields(pid)
    return int(fields[3]) if fields else None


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
    deadline = time.monotonic() + timeout
    while True:
        survivors = [pid for pid in pids if alive(pid)]
        if not survivors or time.monotonic() > deadline:
            return survivors
        time.sleep(0.02)


# ---------------------------------------------------------------------------------------------
# Screens


class Screen:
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
        return self.rows[-1].rstrip() if self.rows else ""

    def picture(self, status_row=True):
        return self.rows[:-1] if status_row else self.rows

    def contains(self, text):
        return any(text in row for row in self.rows)

    def characters(self):
        return {ch for row in self.rows for ch in row}


def donut_problems(screen, glyphs=CLASSIC_GLYPHS, status_row=True, min_fill=0.10):
    """What is wrong with the donut on `screen` (empty when it looks right): enough ink, only
    ramp glyphs, a blank margin."""
    rows = screen.picture(status_row)
    cells = [ch for row in rows for ch in row if ch != " "]
    problems = []
    if len(cells) < min_fill * screen.width * screen.height:
        problems.append("only %d non-blank cells" % len(cells))
    strange = sorted(set(cells) - set(glyphs))
    if strange:
        problems.append("glyphs outside the ramp: %r" % "".join(strange))
    if rows and rows[0].strip():
        problems.append("row 0 is not blank")
    if any(row[:1].strip() or row[-1:].strip() for row in rows):
        problems.append("the first or last column is not blank")
    return problems


# ---------------------------------------------------------------------------------------------
# tmux

# The wrapper around the program in a pane: waits for the harness to look at the pane first
# (go file), records the tty modes and the exit status, then stays so the pane can be read.
WRAPPER = r'''
dir=$1; shift
ulimit -c 0
trap : INT TERM HUP QUIT
echo REL-MARKER-BEFORE-START
: > "$dir/ready"
while [ ! -e "$dir/go" ]; do sleep 0.01; done
stty -g > "$dir/before"
"$@"
rc=$?
stty -g > "$dir/after"
echo "$rc" > "$dir/rc.tmp" && mv "$dir/rc.tmp" "$dir/rc"
echo REL-MARKER-AFTER-EXIT
exec sleep 300
'''

# The pane state a program may change and must give back. tmux reports each of these.
PANE_FLAGS = ("alternate_on", "cursor_flag", "keypad_flag", "keypad_cursor_flag", "insert_flag",
              "origin_flag", "wrap_flag", "mouse_any_flag", "scroll_region_upper",
              "scroll_region_lower")

# What bash (the wrapper) itself prints when its child dies of a signal.
BASH_SIGNAL_REPORT = re.compile(r"(line \d+: +\d+ .*\"\$@\"|^(Terminated|Hangup|Quit|Aborted|"
                                r"Segmentation fault|Floating point exception|Bus error|"
                                r"Interrupt|Killed)( \(core dumped\))?$)")


class Tmux:
    """A private tmux server with one session, "rel", of one pane."""

    def __init__(self, name, binary):
        self.binary = binary
        self.dir = tempfile.mkdtemp(prefix="donut-rel-%s-" % name)
        self.socket = "rel-%s-%d-%s" % (name, os.getpid(), os.urandom(3).hex())
        self.env = dict(os.environ, TMUX_TMPDIR=self.dir)
        for variable in ("TMUX", "TMUX_PANE", "LINES", "COLUMNS"):
            self.env.pop(variable, None)
        self.env.setdefault("TERM", "xterm-256color")  # for the tmux server, not the pane
        self.started = False
        self.wrapped = False
        self.sessions = set()
        self.members = set()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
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
            print("note: killed %s left in the pane's session"
                  % ", ".join("%d (%s)" % (p, command_of(p)) for p in survivors))
        shutil.rmtree(self.dir, ignore_errors=True)
        return False

    def tmux(self, *args, check_rc=True):
        result = subprocess.run([TMUX, "-L", self.socket, "-f", "/dev/null", *args],
                                env=self.env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                text=True, timeout=20)
        if check_rc and result.returncode != 0:
            raise TestFailure("tmux %s failed: %s" % (" ".join(args[:3]), result.stderr.strip()))
        return result.stdout

    def kill_server(self):
        if self.started:
            self.remember_members()
            subprocess.run([TMUX, "-L", self.socket, "-f", "/dev/null", "kill-server"],
                           env=self.env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                           timeout=10)
            self.started = False

    def remember_members(self):
        panes = self.tmux("list-panes", "-a", "-F", "#{pane_pid}", check_rc=False).split()
        self.sessions |= {int(pid) for pid in panes if pid.isdigit()}
        self.members |= {pid for pid in all_pids() if session_of(pid) in self.sessions}

    def start(self, argv, width=80, height=24, env=None):
        extra = []
        for key, value in (env or {}).items():
            extra += ["-e", "%s=%s" % (key, value)]
        self.tmux("new-session", "-d", "-s", "rel", "-x", str(width), "-y", str(height),
                  *extra, *argv, ";", "set-option", "-g", "remain-on-exit", "on")
        self.started = True
        self.remember_members()

    def start_wrapped(self, args, width=80, height=24, env=None, prefix=()):
        """Runs [prefix...] BINARY args in the wrapper; returns the pane flags from before."""
        command = ["bash", "--norc", "--noprofile", "-c", WRAPPER, "wrapper", self.dir]
        # env(1) so that variables can also be removed (a "-u NAME" entry in prefix).
        self.start(command + ["env", *prefix, self.binary, *args], width, height, env)
        self.wrapped = True
        wait_until(lambda: os.path.exists(os.path.join(self.dir, "ready")), 5.0, "the wrapper")
        if width >= 30:
            self.wait_screen(lambda s: s.contains("REL-MARKER-BEFORE-START"), 5.0,
                             "the wrapper's first line")
        flags = self.pane_flags()
        open(os.path.join(self.dir, "go"), "w").close()
        return flags

    def display(self, fmt):
        return self.tmux("display-message", "-p", "-t", "rel", fmt).rstrip("\n")

    def pane_flags(self):
        values = self.display(" ".join("#{%s}" % f for f in PANE_FLAGS)).split(" ")
        return dict(zip(PANE_FLAGS, values))

    def capture(self, escapes=False):
        out = self.tmux("display-message", "-p", "-t", "rel", "#{pane_width} #{pane_height}", ";",
                        "capture-pane", "-p", *(["-e"] if escapes else []), "-t", "rel")
        size, _, text = out.partition("\n")
        width, height = (int(n) for n in size.split())
        lines = text.split("\n")
        if lines and lines[-1] == "":
            lines.pop()
        if escapes:
            return lines
        return Screen((lines + [""] * height)[:height], width)

    def wait_screen(self, predicate, timeout, what):
        deadline = time.monotonic() + timeout * SCALE
        while True:
            screen = self.capture()
            if predicate(screen):
                return screen
            if time.monotonic() > deadline:
                raise TestFailure("timed out after %.1f s waiting for %s\n--- last screen ---\n%s"
                                  % (timeout * SCALE, what, screen.text()))
            time.sleep(0.03)

    def wait_donut(self, timeout=5.0, **kwargs):
        return self.wait_screen(lambda s: not donut_problems(s, **kwargs), timeout, "a donut")

    def program_pid(self, timeout=5.0):
        def find():
            top = int(self.display("#{pane_pid}"))
            if same_binary(top, self.binary):
                return top
            for kid in children_of(top):
                if same_binary(kid, self.binary):
                    return kid
                for grandchild in children_of(kid):  # under env(1) that has exec'd: same pid
                    if same_binary(grandchild, self.binary):
                        return grandchild
            return None
        return wait_until(find, timeout, "the donut-tui process")

    def keys(self, *names):
        self.tmux("send-keys", "-t", "rel", *names)

    def type(self, text):
        self.tmux("send-keys", "-t", "rel", "-l", text)

    def resize(self, width, height):
        self.tmux("resize-window", "-t", "rel", "-x", str(width), "-y", str(height))

    # -- after the program ended

    def rc_path(self):
        return os.path.join(self.dir, "rc")

    def has_exited(self):
        return os.path.exists(self.rc_path())

    def exit_code(self, timeout=5.0):
        text = wait_until(lambda: read_file(self.rc_path()), timeout,
                          "donut-tui to exit (the wrapper's rc file)")
        return int(text.strip())

    def restore_problems(self, expected_rc, flags_before, rc_timeout=5.0, allowed=None,
                         contents=True):
        """Everything that differs from before the program ran: exit status, stty modes, pane
        flags, the normal screen's contents (`allowed`: a regex for the program's own lines),
        attributes left on.

        contents=False skips the normal screen's contents: after the pane's width changed on the
        alternate screen, tmux 3.3a itself shows alternate-screen text on the normal screen once
        the alternate screen is left (a shell script doing smcup, a resize, rmcup shows the same),
        so they say nothing about the program."""
        rc = self.exit_code(rc_timeout)
        width, height = (int(n) for n in self.display("#{pane_width} #{pane_height}").split())
        if width < 40 or height < 10:
            self.resize(80, 24)
        screen = self.wait_screen(lambda s: s.contains("REL-MARKER-AFTER-EXIT"), 3.0,
                                  "the wrapper to finish")
        problems = []
        if rc != expected_rc:
            problems.append("exit status %d, want %d" % (rc, expected_rc))
        before = read_file(os.path.join(self.dir, "before"))
        after = read_file(os.path.join(self.dir, "after"))
        if not before or before != after:
            problems.append("tty modes changed: stty -g before %r, after %r"
                            % ((before or "").strip(), (after or "").strip()))
        flags_after = self.pane_flags()
        for flag in PANE_FLAGS:
            if flag.startswith("scroll_region") and (width, height) != (80, 24):
                continue  # the region follows the pane size
            if flags_after[flag] != flags_before[flag]:
                problems.append("#{%s} is %s, was %s before" % (flag, flags_after[flag],
                                                                 flags_before[flag]))
        if contents and not screen.contains("REL-MARKER-BEFORE-START"):
            problems.append("the wrapper's line from before the program is gone: the normal "
                            "screen was not given back")
        leftovers = [r for r, row in enumerate(screen.rows) if row.strip() and "REL-MARKER"
                     not in row and not BASH_SIGNAL_REPORT.search(row.strip())
                     and not (allowed and re.search(allowed, row.strip()))]
        if contents and leftovers:
            problems.append("the normal screen has other text in rows %s" % leftovers)
        styled = [line for line in self.capture(escapes=True) if "REL-MARKER-AFTER" in line]
        if styled and "\x1b[" in styled[0]:
            problems.append("text after the exit is drawn with attributes left on: %r" % styled[0])
        return rc, screen, problems


# ---------------------------------------------------------------------------------------------
# Running cases


def run_cases(cases, argv, doc):
    """cases: name -> function(binary). argv: [script, BINARY, NAME|all|list]."""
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
    for name in names:
        started = time.monotonic()
        try:
            cases[name](binary)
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
        print("%d of %d passed%s" % (len(names) - len(failed), len(names),
                                     "; failed: " + ", ".join(failed) if failed else ""))
    return 1 if failed else 0


# ---------------------------------------------------------------------------------------------
# A pty without tmux: for programs that must refuse to start


def run_in_pty(argv, env, stdin_tty=True, stdout_tty=True, timeout=5.0, size=(24, 80),
               address_space=None):
    """Runs argv with stdin and/or stdout on a fresh pty and stderr on a pipe.

    address_space: a limit (bytes) on the child's virtual memory, RLIMIT_AS.
    Returns a dict: rc, err (text), out (bytes written to the pty or the stdout file), seconds,
    modes_before/modes_after (the pty's termios), timed_out.
    """
    import resource

    def limit():
        if address_space is not None:
            resource.setrlimit(resource.RLIMIT_AS, (address_space, address_space))
    import fcntl
    import select
    import struct
    import termios

    master, slave = os.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", size[0], size[1], 0, 0))
    modes_before = termios.tcgetattr(slave)
    out_file = tempfile.TemporaryFile()
    result = {"timed_out": False, "timeout": timeout * SCALE}
    try:
        started = time.monotonic()
        child = subprocess.Popen(argv, stdin=slave if stdin_tty else subprocess.DEVNULL,
                                 stdout=slave if stdout_tty else out_file,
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
        deadline = started + timeout * SCALE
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
        os.close(master)
        os.close(slave)
    return result


def refusal_problems(result, limit_seconds=1.0, want_rc=None):
    """A clean refusal: non-zero exit (or want_rc), exactly one stderr line starting
    "donut-tui: ", nothing on stdout (no escape bytes either), the tty modes untouched, in time."""
    problems = []
    if result["timed_out"]:
        return ["did not exit within %.1f s (killed)" % result["timeout"]]
    if want_rc is not None and result["rc"] != want_rc:
        problems.append("exit status %d, want %d" % (result["rc"], want_rc))
    if result["rc"] == 0:
        problems.append("exit status 0, want non-zero")
    if result["rc"] < 0:
        problems.append("killed by signal %d" % -result["rc"])
    lines = result["err"].splitlines()
    if len(lines) != 1 or not result["err"].endswith("\n"):
        problems.append("stderr has %d lines, want exactly one: %r" % (len(lines),
                                                                       result["err"][:500]))
    elif not lines[0].startswith("donut-tui: "):
        problems.append("stderr does not start with 'donut-tui: ': %r" % result["err"])
    if result["out"]:
        problems.append("%d bytes on stdout: %r" % (len(result["out"]), result["out"][:120]))
    if result["modes_before"] != result["modes_after"]:
        problems.append("the tty modes changed")
    if result["seconds"] > limit_seconds * SCALE:
        problems.append("took %.2f s, want under %.1f s" % (result["seconds"], limit_seconds))
    return problems
