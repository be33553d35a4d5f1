#!/usr/bin/python3
"""Terminals of any claimed size, on a bare pty: memory, running out of it, the scroll region,
the alternate screen.

Usage: screen_size.py BINARY CASE[,CASE...]|all|list

The pty claims its size with TIOCSWINSZ (up to 30000x30000, which no tmux pane takes) and a
resize is that and a SIGWINCH. donut-tui draws in at most drawn_size() of it (250 000 cells):
its peak memory (VmHWM) stays under 64 MiB whatever the claim, at the start and after a resize.
Under an address-space limit (ulimit -v) too small for that, the start and the resize end with
one line naming memory and ulimit -v, the terminal restored.
"""

import fcntl
import os
import re
import resource
import select
import signal
import struct
import subprocess
import sys
import termios
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import environment  # noqa: E402
from rel_lib import SCALE, TestFailure, check, read_file, run_cases  # noqa: E402

PEAK_LIMIT_KIB = 64 * 1024
DRAWN_CELLS = 250_000  # kMaxScreenCells (include/donut/options/terminal_size.hpp)
HUGE = [(3000, 3000), (30000, 30000)]  # (rows, columns)
ENTER_ALTERNATE = b"\x1b[?1049h"
LEAVE_ALTERNATE = b"\x1b[?1049l"
# DECSTBM: a scroll region from one row to another, or (no numbers) the whole screen.
SCROLL_REGION = re.compile(rb"\x1b\[(?:(\d+);(\d+))?r")
CURSOR_TO = re.compile(rb"\x1b\[(\d+);(\d+)H")


def base_env(**changes):
    """environment.py's, for xterm-256color in 256 colours."""
    return environment.base_env(**{"TERM": "xterm-256color", "COLORTERM": None, **changes})


def set_size(descriptor, rows, columns):
    fcntl.ioctl(descriptor, termios.TIOCSWINSZ, struct.pack("HHHH", rows, columns, 0, 0))


def status_kib(pid, field):
    status = read_file("/proc/%d/status" % pid) or ""
    match = re.search(r"^%s:\s+(\d+) kB" % field, status, re.M)
    return int(match.group(1)) if match else None


STEPS = 5

PPOLL = {"x86_64": 271, "aarch64": 73}.get(os.uname().machine)


def waiting_in_ppoll(pid):
    """Whether pid sits in ppoll (/proc/PID/syscall); where that cannot be told, whether it
    sleeps."""
    call = (read_file("/proc/%d/syscall" % pid) or "").split()
    if PPOLL is not None and call and call[0].isdigit():
        return int(call[0]) == PPOLL
    stat = read_file("/proc/%d/stat" % pid) or ""
    return stat.rsplit(")", 1)[-1].split()[:1] == ["S"]


class PtyRun:
    """donut-tui on a fresh pty of `size` (rows, columns; 0x0: a pty that reports none), stderr
    on a pipe; what it writes is read as it comes, so that it never waits on a full pty."""

    def __init__(self, binary, args, size, env=None, address_space=None):
        self.master, self.slave = os.openpty()
        set_size(self.slave, *size)
        self.modes_before = termios.tcgetattr(self.slave)
        self.out = b""
        self.stderr = None

        def limit():
            resource.setrlimit(resource.RLIMIT_CORE, (0, 0))  # the crash case: no core file
            if address_space is not None:
                resource.setrlimit(resource.RLIMIT_AS, (address_space, address_space))
        self.child = subprocess.Popen([binary, *args], stdin=self.slave, stdout=self.slave,
                                      stderr=subprocess.PIPE, env=env or base_env(),
                                      start_new_session=True, preexec_fn=limit)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if self.child.poll() is None:
            self.child.kill()
            self.child.wait()
        self.child.stderr.close()
        os.close(self.master)
        os.close(self.slave)

    def pump(self, seconds=0.05):
        ready, _, _ = select.select([self.master], [], [], seconds)
        if ready:
            try:
                self.out += os.read(self.master, 1 << 20)
            except OSError:
                pass

    def wait_for(self, predicate, timeout, what):
        deadline = time.monotonic() + timeout * SCALE
        while not predicate(self.out):
            if self.child.poll() is not None:
                self.pump(0)
                if predicate(self.out):
                    return
                raise TestFailure("exited (status %s) before %s: %s"
                                  % (self.child.returncode, what, self.err()))
            if time.monotonic() > deadline:
                raise TestFailure("no %s within %.0f s" % (what, timeout * SCALE))
            self.pump()

    def wait_frame(self, what, since=0):
        """Until a frame (its status line, PAUSED, written whole) has come after `since`."""
        self.wait_for(lambda out: b"PAUSED" in out[since:], 30, what)

    def settle(self, timeout=30):
        """Until it waits for input (in ppoll), everything it wrote read: a frame's last bytes
        come after its status line."""
        deadline = time.monotonic() + timeout * SCALE
        while not waiting_in_ppoll(self.child.pid):
            if self.child.poll() is not None or time.monotonic() > deadline:
                raise TestFailure("not waiting for input within %.0f s" % (timeout * SCALE))
            self.pump(0.01)
        while select.select([self.master], [], [], 0)[0]:
            self.pump(0)

    def resize(self, rows, columns):
        set_size(self.slave, rows, columns)
        self.child.send_signal(signal.SIGWINCH)

    def type(self, data):
        os.write(self.master, data)

    def peak_kib(self):
        return status_kib(self.child.pid, "VmHWM")

    def finish(self, timeout=30):
        """Waits for the exit; returns the exit status."""
        deadline = time.monotonic() + timeout * SCALE
        while self.child.poll() is None:
            if time.monotonic() > deadline:
                self.child.kill()
                raise TestFailure("did not exit within %.0f s" % (timeout * SCALE))
            self.pump()
        self.pump(0)
        return self.child.returncode

    def err(self):
        """What it wrote on stderr, once it has exited."""
        if self.stderr is None and self.child.poll() is not None:
            self.stderr = self.child.stderr.read().decode("utf-8", "replace")
        return self.stderr or ""

    def restore_problems(self):
        """The terminal as it was: tty modes, out of the alternate screen as often as in it."""
        problems = []
        if termios.tcgetattr(self.slave) != self.modes_before:
            problems.append("the tty modes changed")
        entered, left = self.out.count(ENTER_ALTERNATE), self.out.count(LEAVE_ALTERNATE)
        if entered != left or (entered and self.out.rfind(LEAVE_ALTERNATE) <
                               self.out.rfind(ENTER_ALTERNATE)):
            problems.append("left in the alternate screen (%d in, %d out)" % (entered, left))
        return problems


def drawn_problems(out, rows, columns, start=0):
    """Cursor moves past the part drawn in (drawn_size() of rows x columns)."""
    cells = min(rows, 1000) * min(columns, 1000)
    widest = 1000 if cells <= DRAWN_CELLS else int(1000 * (DRAWN_CELLS / cells) ** 0.5) + 1
    far = [m.group(0) for m in CURSOR_TO.finditer(out, start)
           if int(m.group(1)) > min(rows, widest) or int(m.group(2)) > min(columns, widest)]
    return ["the cursor was sent past the part drawn in: %r" % far[:3]] if far else []


def scroll_region_problems(out, rows):
    """The last scroll region set is the whole screen, `rows` rows (0: however many it has), or
    none was set."""
    regions = SCROLL_REGION.findall(out)
    whole = [(b"", b"")] + ([(b"1", str(rows).encode())] if rows else [])
    if regions and regions[-1] not in whole:
        return ["the scroll region is left at rows %s to %s of %s"
                % (regions[-1][0].decode(), regions[-1][1].decode(), rows or "all")]
    # Setting it moves the cursor home: after the alternate screen is left, that is the shell's.
    left = out.rfind(b"\x1b[?1049l")
    if left >= 0 and SCROLL_REGION.search(out, left):
        return ["the scroll region is set after the alternate screen was left (the shell's "
                "cursor goes home): %r" % out[left:][-40:]]
    return []


def quit_problems(run):
    run.type(b"q")
    rc = run.finish()
    problems = ["exit status %d after q: %s" % (rc, run.err())] if rc != 0 else []
    return problems + run.restore_problems()


def peak_problems(run, when):
    peak = run.peak_kib()
    if peak is None:
        return ["%s: no VmHWM (exited?)" % when]
    print("%s: peak %.1f MiB" % (when, peak / 1024))
    if peak >= PEAK_LIMIT_KIB:
        return ["%s: peak memory %.1f MiB, want under %d MiB"
                % (when, peak / 1024, PEAK_LIMIT_KIB >> 10)]
    return []


# Text mode (the smallest raster) and braille (the largest: 8 pixels a cell), both with colour.
MODES = [["--colour", "ice"], ["--mode", "braille", "--colour", "ice"]]


def case_huge_start(binary):
    """A pty claiming 3000x3000 and 30000x30000 from the start: drawn in its top-left 500x500,
    peak memory under 64 MiB in text and braille mode; q restores it all, the scroll region
    over all of its rows."""
    problems = []
    for rows, columns in HUGE:
        for mode in MODES:
            what = "%dx%d %s" % (columns, rows, " ".join(mode))
            with PtyRun(binary, ["--paused", *mode], (rows, columns),
                        env=base_env(LANG="C.UTF-8")) as run:
                run.wait_frame("first frame at " + what)
                found = peak_problems(run, what)
                found += drawn_problems(run.out, rows, columns)
                found += quit_problems(run)
                found += scroll_region_problems(run.out, rows)
                problems += ["%s: %s" % (what, problem) for problem in found]
    check(not problems, "\n  ".join(problems))


def case_huge_resize(binary):
    """80x24, then resized to 3000x3000 and to 30000x30000, then back to 100x30: peak memory
    under 64 MiB throughout, each size drawn, q restores it all."""
    with PtyRun(binary, ["--paused", "--mode", "braille", "--colour", "ice"], (24, 80),
                env=base_env(LANG="C.UTF-8")) as run:
        run.wait_frame("first frame at 80x24")
        problems = []
        for rows, columns in HUGE + [(30, 100)]:
            run.settle()
            mark = len(run.out)
            run.resize(rows, columns)
            run.wait_frame("frame after a resize to %dx%d" % (columns, rows), since=mark)
            run.settle()
            # Drawn whole at the new size (after a resize every cell is), and no further.
            problems += drawn_problems(run.out, rows, columns, start=mark)
        problems += peak_problems(run, "after resizes to 3000x3000, 30000x30000, 100x30")
        problems += quit_problems(run)
        check(not problems, "\n  ".join(problems))


def small_address_space(binary):
    """An address-space limit that an 80x24 run fits in, with room for little more."""
    with PtyRun(binary, ["--paused"], (24, 80)) as run:
        run.wait_frame("first frame at 80x24")
        peak = status_kib(run.child.pid, "VmPeak")
        quit_problems(run)
    return (peak + 6 * 1024) * 1024


def out_of_memory_problems(run, rc):
    err = run.err()
    problems = []
    if rc <= 0:
        problems.append("exit status %d, want a failure (not a signal)" % rc)
    lines = err.splitlines()
    if len(lines) != 1 or not lines[0].startswith("donut-tui: "):
        problems.append("want one line on stderr, got %r" % err)
    if "out of memory" not in err or "ulimit -v" not in err:
        problems.append("the message does not name memory and ulimit -v: %r" % err)
    for wrong in ("--size", "TERM"):
        if wrong in err:
            problems.append("the message suggests %s: %r" % (wrong, err))
    return problems + run.restore_problems()


def case_memory_limit_start(binary):
    """Under ulimit -v with room for an 80x24 screen but not a 500x500 one, a pty claiming
    3000x3000: one line naming memory and ulimit -v (not "check TERM"), the terminal as it
    was."""
    limit = small_address_space(binary)
    with PtyRun(binary, ["--paused"], (3000, 3000), address_space=limit) as run:
        rc = run.finish()
        problems = out_of_memory_problems(run, rc)
        print("ulimit -v %d: %s" % (limit >> 10, run.err().strip()))
        check(not problems, "\n  ".join(problems))


def case_memory_limit_resize(binary):
    """The same limit, an 80x24 start, then a resize to 3000x3000: one line naming memory and
    ulimit -v (not --size, which the interactive run does not take), the terminal restored.
    Once with room for little more than 80x24 (curses' resize fails), once in braille mode
    with room for curses' 500x500 screens but not the picture's (the renderer's buffers)."""
    problems = []
    room = small_address_space(binary)
    for args, limit in ((["--paused"], room),
                        (["--paused", "--mode", "braille"], room + (24 << 20))):
        with PtyRun(binary, args, (24, 80), env=base_env(LANG="C.UTF-8"),
                    address_space=limit) as run:
            run.wait_frame("first frame at 80x24")
            run.resize(3000, 3000)
            rc = run.finish()
            found = out_of_memory_problems(run, rc)
            print("%s, ulimit -v %d: %s" % (" ".join(args), limit >> 10, run.err().strip()))
            problems += ["%s: %s" % (" ".join(args), problem) for problem in found]
    check(not problems, "\n  ".join(problems))


def case_no_size_scroll_region(binary):
    """A pty that reports no size (0x0), LINES=20 and COLUMNS=60: drawn at 60x20, and after q
    the scroll region is the whole screen again (curses set one over those 20 rows, and left it
    so, on a terminal whose rows nobody knows)."""
    with PtyRun(binary, ["--paused"], (0, 0), env=base_env(LINES="20", COLUMNS="60")) as run:
        run.wait_frame("first frame")
        problems = quit_problems(run) + scroll_region_problems(run.out, 0)
        check(b"\x1b[20;1H" in run.out or re.search(rb"\x1b\[20d", run.out),
              "nothing drawn on row 20")
        check(not problems, "\n  ".join(problems))


def case_crash_scroll_region(binary):
    """Killed by SIGSEGV, the crash handler's restore sets the scroll region back over the whole
    screen too: a pty claiming 3000x3000, and one that reports no size with LINES=20."""
    problems = []
    for size, env, rows in (((3000, 3000), base_env(), 3000),
                            ((0, 0), base_env(LINES="20", COLUMNS="60"), 0)):
        with PtyRun(binary, ["--paused"], size, env=env) as run:
            run.wait_frame("first frame")
            run.settle()
            mark = len(run.out)
            run.child.send_signal(signal.SIGSEGV)
            rc = run.finish()
            found = [] if rc == -signal.SIGSEGV else ["exit status %d, want -SIGSEGV" % rc]
            if not SCROLL_REGION.search(run.out, mark):
                found.append("the restore sets no scroll region: %r" % run.out[mark:])
            found += scroll_region_problems(run.out, rows) + run.restore_problems()
            problems += ["%dx%d: %s" % (size[1], size[0], problem) for problem in found]
    check(not problems, "\n  ".join(problems))


def case_crash_after_resize(binary):
    """The crash restore follows the size: started at 80x24 (no scroll region to reset),
    resized to 3000x3000 (drawn in part of it), then killed by SIGSEGV, the restore sets the
    scroll region back over all 3000 rows; resized back to 100x30 first, it sets none."""
    problems = []
    for sizes, rows in ((((3000, 3000),), 3000), (((3000, 3000), (30, 100)), None)):
        with PtyRun(binary, ["--paused"], (24, 80), env=base_env()) as run:
            run.wait_frame("first frame")
            for size in sizes:
                run.settle()
                mark = len(run.out)
                run.resize(*size)
                run.wait_frame("frame after a resize to %dx%d" % (size[1], size[0]), since=mark)
            run.settle()
            mark = len(run.out)
            run.child.send_signal(signal.SIGSEGV)
            rc = run.finish()
            found = [] if rc == -signal.SIGSEGV else ["exit status %d, want -SIGSEGV" % rc]
            set_after = SCROLL_REGION.search(run.out, mark)
            if rows is not None and not set_after:
                found.append("the restore sets no scroll region: %r" % run.out[mark:])
            if rows is None and set_after:
                found.append("the restore sets a scroll region: %r" % run.out[mark:])
            if rows is not None:
                found += scroll_region_problems(run.out, rows)
            found += run.restore_problems()
            what = " then ".join("%dx%d" % (size[1], size[0]) for size in sizes)
            problems += ["%s: %s" % (what, problem) for problem in found]
    check(not problems, "\n  ".join(problems))


def case_alternate_screen_once(binary):
    """Start-up enters the alternate screen once, before the first frame, never leaving it in
    between (it did 1049h, 1049l, 1049h: a flash in some terminals); q leaves it once."""
    with PtyRun(binary, ["--paused", "--colour", "off"], (24, 80)) as run:
        run.wait_frame("first frame")
        first_frame = run.out.find(b"PAUSED")
        start = run.out[:first_frame]
        problems = []
        if start.count(ENTER_ALTERNATE) != 1 or LEAVE_ALTERNATE in start:
            problems.append("before the first frame: %d times 1049h, %d times 1049l: %r"
                            % (start.count(ENTER_ALTERNATE), start.count(LEAVE_ALTERNATE),
                               start[:200]))
        # Each frame still goes out in one write() (curses flushes after every cursor move
        # until its first endwin(), which start-up still makes, unseen): "." steps one frame
        # (the picture moves: only what changed is sent).
        problems += steps_in_one_write(run)[0]
        problems += quit_problems(run)
        if run.out.count(ENTER_ALTERNATE) != 1 or run.out.count(LEAVE_ALTERNATE) != 1:
            problems.append("in all: %d times 1049h, %d times 1049l"
                            % (run.out.count(ENTER_ALTERNATE), run.out.count(LEAVE_ALTERNATE)))
        check(not problems, "\n  ".join(problems))


WRITE = {"x86_64": 1, "aarch64": 64}.get(os.uname().machine)


def blocked_write(pid):
    """(descriptor, byte count) of the write() pid waits in (/proc/PID/syscall), or None."""
    call = (read_file("/proc/%d/syscall" % pid) or "").split()
    if WRITE is None or len(call) < 4 or not call[0].isdigit() or int(call[0]) != WRITE:
        return None
    return int(call[1], 16), int(call[3], 16)


def steps_in_one_write(run, steps=STEPS):
    """Steps the paused picture `steps` frames ("." each) with the terminal's output stopped
    (TCOOFF) until donut-tui waits in a write() to it: that write's byte count must be all the
    frame sends, so that the terminal gets each frame in one piece. Returns the problems and
    what the frames sent."""
    check(WRITE is not None, "no write() number for %s" % os.uname().machine)
    problems = []
    run.settle()
    start = len(run.out)
    for step in range(steps):
        mark = len(run.out)
        termios.tcflow(run.slave, termios.TCOOFF)
        try:
            run.type(b".")
            deadline = time.monotonic() + 30 * SCALE
            while (blocked := blocked_write(run.child.pid)) is None:
                if run.child.poll() is not None or time.monotonic() > deadline:
                    raise TestFailure("step %d: never waited in write()" % (step + 1))
                time.sleep(0.005)
        finally:
            termios.tcflow(run.slave, termios.TCOON)
        # The pty may hand its bytes on after the writer is back in ppoll: the write's count
        # first, then whatever else comes.
        run.wait_for(lambda out: len(out) - mark >= blocked[1], 30, "step %d" % (step + 1))
        run.settle()
        sent = len(run.out) - mark
        if blocked != (1, sent):
            problems.append("step %d: a write() of %d bytes to descriptor %d, of the frame's %d"
                            % (step + 1, blocked[1], blocked[0], sent))
    return problems, run.out[start:]


def case_colour_frame_one_write(binary):
    """A frame in 24-bit colour at 200x60, tens of KB, larger than curses' output buffer (about
    a screen's cells), still leaves in one write(): the terminal never sees half of it."""
    env = base_env(COLORTERM="truecolor")
    args = ["--paused", "--mode", "half", "--colour", "amber", "--no-hud"]
    with PtyRun(binary, args, (60, 200), env=env) as run:
        run.wait_for(lambda out: out.count(b"\x1b[38") > 100, 30, "first frame")
        problems, sent = steps_in_one_write(run)
        if len(sent) < STEPS * (202 * 62):
            problems.append("the frames (%d bytes in all) fit curses' buffer: no test" % len(sent))
        problems += quit_problems(run)
        check(not problems, "\n  ".join(problems))
        print("%d frames, %d bytes, each in one write()" % (STEPS, len(sent)))


ASK_SYNC = b"\x1b7\x1b[?2026$p\x1b8\x1b[K"
SYNC_ON, SYNC_OFF = b"\x1b[?2026h", b"\x1b[?2026l"


def case_sync_when_asked(binary):
    """Start-up asks the terminal (DECRQM) whether it takes synchronized updates: a terminal
    that answers 2 (or 1) gets each frame between 2026h and 2026l, in the same write(); the
    answer reads as no key (? would open the help, digits set the speed). One that never
    answers gets plain frames and waits for nothing."""
    env = base_env(COLORTERM="truecolor")  # xterm-256color: no Sync in terminfo
    args = ["--paused", "--mode", "half", "--colour", "amber"]
    problems = []
    for answer in (b"\x1b[?2026;2$y", b"\x1b[?2026;1$y", None, b"\x1b[?2026;0$y"):
        with PtyRun(binary, args, (30, 100), env=env) as run:
            run.wait_frame("first frame")
            if ASK_SYNC not in run.out[:run.out.find(b"PAUSED")]:
                problems.append("no DECRQM for mode 2026 before the first frame")
            if answer is not None:
                run.type(answer)
            one_write, sent = steps_in_one_write(run)
            synchronized = answer is not None and answer[8:9] in b"12"
            what = repr(answer)
            if synchronized and not (sent.startswith(SYNC_ON) and sent.endswith(SYNC_OFF)
                                     and sent.count(SYNC_ON) == STEPS):
                problems.append("%s: the frames are not between 2026h and 2026l: %r ... %r"
                                % (what, sent[:20], sent[-20:]))
            if not synchronized and SYNC_ON in run.out:
                problems.append("%s: synchronized updates without an answer of 1 or 2" % what)
            problems += ["%s: %s" % (what, p) for p in one_write]
            if b"donut-tui keys" in run.out:
                problems.append("%s: the answer was read as keys" % what)
            problems += ["%s: %s" % (what, p) for p in quit_problems(run)]
    check(not problems, "\n  ".join(problems))


CASES = {
    "huge_start": case_huge_start,
    "huge_resize": case_huge_resize,
    "memory_limit_start": case_memory_limit_start,
    "memory_limit_resize": case_memory_limit_resize,
    "no_size_scroll_region": case_no_size_scroll_region,
    "crash_scroll_region": case_crash_scroll_region,
    "crash_after_resize": case_crash_after_resize,
    "alternate_screen_once": case_alternate_screen_once,
    "colour_frame_one_write": case_colour_frame_one_write,
    "sync_when_asked": case_sync_when_asked,
}

if __name__ == "__main__":
    sys.exit(run_cases(CASES, sys.argv, __doc__))
