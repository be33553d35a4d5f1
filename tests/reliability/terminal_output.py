#!/usr/bin/env python3
"""Terminal output and recording: a terminal left O_NONBLOCK by the parent, a reader that
stalls, a file size limit, what a recording carries, and what --record does to an existing file.

usage: terminal_output.py BINARY CASE[,CASE...]|all|list

Each case runs donut-tui on a bare pty of its own, driven here: the test decides when the pty is
read, so it can stall the way a slow terminal does. CPU time is the child's own (wait4's
rusage), never the wall clock. file_limit_screen compares screens through pyte (Debian's
python3-pyte), skipped without it. crash_recording and crash_before_frame need donut-tui-faults
(DONUT_REL_FAULT_BINARY).
"""

import fcntl
import json
import os
import re
import resource
import select
import signal
import stat
import struct
import subprocess
import sys
import tempfile
import termios
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rel_lib import SCALE, TestSkipped, check, run_cases  # noqa: E402

# The input modes a recording leaves out: mouse reports, focus reports, bracketed paste.
INPUT_MODE_SWITCH = re.compile(rb"\x1b\[\?(?:[0-9;]*;)?(9|100[0-6]|101[56]|2004)(?:;[0-9;]*)?[hl]")


def environment(**changes):
    env = dict(os.environ)
    for variable in ("LINES", "COLUMNS", "ESCDELAY", "TMUX", "COLORTERM", "LC_ALL"):
        env.pop(variable, None)
    env.update(TERM="xterm-256color", LANG="C.UTF-8", **changes)
    return env


class PtyRun:
    """donut-tui on a fresh pty (stdin and stdout), stderr on a pipe; read only when asked."""

    def __init__(self, argv, env, size=(24, 80), nonblocking=False, file_limit=None,
                 open_files=None, stoppable=False):
        """stoppable: a process group of its own in this session, not a session of its own (an
        orphaned process group, whose stop signals the system discards)."""
        self.master, self.slave = os.openpty()
        fcntl.ioctl(self.slave, termios.TIOCSWINSZ, struct.pack("HHHH", size[0], size[1], 0, 0))
        if nonblocking:  # as a previous program on the shared terminal can leave it
            flags = fcntl.fcntl(self.slave, fcntl.F_GETFL)
            fcntl.fcntl(self.slave, fcntl.F_SETFL, flags | os.O_NONBLOCK)
        self.flags_before = fcntl.fcntl(self.slave, fcntl.F_GETFL)

        def limits():
            if stoppable:
                os.setpgid(0, 0)
            if file_limit is not None:
                signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
                resource.setrlimit(resource.RLIMIT_FSIZE, (file_limit, file_limit))
            if open_files is not None:
                resource.setrlimit(resource.RLIMIT_NOFILE, (open_files, open_files))
        self.errors = tempfile.TemporaryFile()
        self.child = subprocess.Popen(argv, stdin=self.slave, stdout=self.slave,
                                      stderr=self.errors, env=env,
                                      start_new_session=not stoppable,
                                      preexec_fn=limits, close_fds=True)
        self.output = b""
        self.status = None
        self.rusage = None

    def read_some(self, seconds=0.05):
        """Reads what the pty has, waiting at most `seconds` for it; False once nothing more can
        come."""
        ready, _, _ = select.select([self.master], [], [], seconds)
        if ready:
            try:
                data = os.read(self.master, 1 << 16)
            except OSError:
                return False
            self.output += data
            return bool(data)
        return True

    def read_until(self, condition, timeout, what):
        deadline = time.monotonic() + timeout * SCALE
        while not condition():
            check(time.monotonic() < deadline and self.alive(),
                  "%s did not happen within %.0f s%s; the last output: %r"
                  % (what, timeout * SCALE, "" if self.alive() else " (the program ended)",
                     self.output[-300:]))
            self.read_some()

    def stall(self, seconds):
        """Reads nothing for `seconds` (the terminal does not drain)."""
        time.sleep(seconds)

    def type(self, data):
        os.write(self.master, data)

    def alive(self):
        if self.status is None:
            pid, status, usage = os.wait4(self.child.pid, os.WNOHANG)
            if pid == self.child.pid:
                self.status, self.rusage = status, usage
        return self.status is None

    def finish(self, timeout=20.0):
        """Reads until the program has ended and its output is all read; its exit status."""
        deadline = time.monotonic() + timeout * SCALE
        while self.alive():
            if time.monotonic() > deadline:
                self.child.kill()
                self.child.wait()
                check(False, "did not end within %.0f s; the last output: %r"
                      % (timeout * SCALE, self.output[-300:]))
            self.read_some()
        while self.read_some(0.05) and select.select([self.master], [], [], 0)[0]:
            pass
        return os.waitstatus_to_exitcode(self.status)

    def cpu_seconds(self):
        return self.rusage.ru_utime + self.rusage.ru_stime

    def stderr(self):
        self.errors.seek(0)
        return self.errors.read().decode("utf-8", "replace")

    def close(self):
        if self.status is None and self.alive():
            self.child.kill()
            self.alive()
        os.close(self.master)
        os.close(self.slave)
        self.errors.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def events(path):
    """The recording's events, after its header (each line checked to be JSON)."""
    with open(path, "rb") as handle:
        lines = handle.read().decode("utf-8").splitlines()
    check(lines and "version" in json.loads(lines[0]), "no asciicast header: %r" % lines[:1])
    return [json.loads(line) for line in lines[1:]]


def recorded_output(path):
    return "".join(data for _, code, data in events(path) if code == "o").encode("utf-8")


def output_events(path):
    """How many output events the recording at `path` has so far (0 while it is not one)."""
    try:
        with open(path, "rb") as handle:
            first = handle.readline()
        if not first.startswith(b'{"version"'):
            return 0
    except OSError:
        return 0
    return len([1 for _, code, _ in events(path) if code == "o"])


def teardown_problems(output):
    """What of xterm's set-up the output leaves on: the alternate screen, a hidden cursor, the
    mouse reports."""
    problems = []
    for name, on, off in (("the alternate screen", b"\x1b[?1049h", b"\x1b[?1049l"),
                          ("the hidden cursor", b"\x1b[?25l", b"\x1b[?25h"),
                          ("the mouse reports", b"\x1b[?1002h", b"\x1b[?1002l")):
        if on not in output:
            problems.append("%s never switched on" % name)
        elif output.rfind(off) < output.rfind(on):
            problems.append("%s left on at the end: %r" % (name, output[-200:]))
    return problems


def nonblocking_stall(recording):
    """The pty left O_NONBLOCK; the test stops reading for a few seconds, twice: mid-run, and
    from the q that ends the run until well after (a moment of slow output at quit). Every byte
    arrives: the teardown (alternate screen left, cursor shown, mouse off) and, with a
    recording, all that it recorded; the wait sleeps, so the child's CPU time stays far below
    the time it spent unable to write; the descriptor's flags are as the parent left them."""
    def run(binary):
        stall = 3.0
        with tempfile.TemporaryDirectory(prefix="donut-rel-output-") as directory:
            cast = os.path.join(directory, "run.cast")
            argv = [binary, "--fps", "30", "--colour", "ice"]
            argv += ["--record", cast] if recording else []
            with PtyRun(argv, environment(), size=(60, 200), nonblocking=True) as run:
                if recording:
                    run.read_until(lambda: output_events(cast) >= 2, 10, "the first frame")
                else:
                    run.read_until(lambda: len(run.output) > 20000, 10, "the first frame")
                run.stall(stall)
                run.type(b"q")
                run.stall(stall)
                rc = run.finish()
                problems = []
                if rc:
                    problems.append("exit status %d, want 0 (stderr: %r)" % (rc, run.stderr()))
                problems += teardown_problems(run.output)
                if recording:
                    sent = INPUT_MODE_SWITCH.sub(b"", run.output)
                    kept = recorded_output(cast)
                    if sent != kept:
                        problems.append("the terminal got %d bytes of the %d recorded (frames "
                                        "cut)" % (len(sent), len(kept)))
                cpu = run.cpu_seconds()
                # A generous bound: it could not write for 2 * stall seconds, and spinning
                # through them takes a second or more even on a busy machine; sleeping, 0.02 s.
                if cpu > stall / 3:
                    problems.append("%.2f s of CPU time while the terminal was stalled for "
                                    "%.0f s: it spun" % (cpu, 2 * stall))
                flags = fcntl.fcntl(run.slave, fcntl.F_GETFL)
                if flags != run.flags_before:
                    problems.append("the terminal's flags are %#o, were %#o" % (flags,
                                                                              run.flags_before))
                check(not problems, "\n  ".join(problems))
                print("all %d bytes arrived, the teardown among them; %.2f s of CPU"
                      % (len(run.output), cpu))
    return run


def process_state(pid):
    """The state letter /proc gives the process (T: stopped), or "" once it is gone."""
    try:
        with open("/proc/%d/stat" % pid) as handle:
            return handle.read().rsplit(")", 1)[1].split()[0]
    except OSError:
        return ""


def case_nonblocking_suspend(binary):
    """The pty left O_NONBLOCK: while the run is stopped (SIGTSTP, as Ctrl-Z sends) the
    terminal has its flags back, for the shell; continued, the run makes it blocking again; at
    the end the flags are as they were."""
    with PtyRun([binary, "--fps", "30"], environment(), nonblocking=True, stoppable=True) as run:
        run.read_until(lambda: len(run.output) > 500, 10, "the first frame")
        flags = lambda: fcntl.fcntl(run.slave, fcntl.F_GETFL)  # noqa: E731
        check(not flags() & os.O_NONBLOCK, "running, the terminal is still non-blocking")
        os.kill(run.child.pid, signal.SIGTSTP)
        run.read_until(lambda: process_state(run.child.pid) == "T", 10, "the stop")
        check(flags() == run.flags_before, "stopped, the flags are %#o, were %#o"
              % (flags(), run.flags_before))
        os.kill(run.child.pid, signal.SIGCONT)
        run.read_until(lambda: not flags() & os.O_NONBLOCK, 10, "blocking again once continued")
        run.type(b"q")
        rc = run.finish()
        check(rc == 0, "exit status %d: %s" % (rc, run.stderr()))
        check(flags() == run.flags_before, "after the run the flags are %#o, were %#o"
              % (flags(), run.flags_before))
        check(not teardown_problems(run.output), "; ".join(teardown_problems(run.output)))
        print("flags given back while stopped and at the end")


class Emulator:
    """A screen (pyte's) fed with a run's output as it comes."""

    def __init__(self, size):
        try:
            import pyte
        except ImportError:
            raise TestSkipped("needs pyte (Debian's python3-pyte)")
        self.screen = pyte.Screen(size[1], size[0])
        self.stream = pyte.ByteStream(self.screen)
        self.fed = 0

    def picture(self, output):
        """The screen's rows, all but the status line, once `output` is in."""
        self.stream.feed(output[self.fed:])
        self.fed = len(output)
        return self.screen.display[:-1]


def case_file_limit_screen(binary):
    """A file size limit of 64 KiB (as ulimit -f 64), a 300x100 terminal in colour, --record:
    the picture on the screen is the one a run without the limit shows, whole (each frame is
    larger than the limit); the recording stops at the limit, said after the run."""
    size = (100, 300)
    argv = [binary, "--paused", "--colour", "ice", "--mode", "half", "--record"]
    with tempfile.TemporaryDirectory(prefix="donut-rel-fsize-") as directory:
        reference_cast = os.path.join(directory, "reference.cast")
        with PtyRun(argv + [reference_cast], environment(), size=size) as run:
            run.read_until(lambda: output_events(reference_cast) >= 2, 10, "the first frame")
            frame = INPUT_MODE_SWITCH.sub(b"", recorded_output(reference_cast))
            run.read_until(lambda: INPUT_MODE_SWITCH.sub(b"", run.output).startswith(frame), 10,
                           "the whole first frame on the screen")
            want = Emulator(size).picture(run.output)
            run.type(b"q")
            check(run.finish() == 0, "the run without a limit failed: %s" % run.stderr())
        check(len(frame) > 64 * 1024, "the first frame is only %d bytes" % len(frame))
        cast = os.path.join(directory, "limited.cast")
        with PtyRun(argv + [cast], environment(), size=size, file_limit=64 * 1024) as run:
            screen = Emulator(size)
            run.read_until(lambda: screen.picture(run.output) == want, 10,
                           "the whole picture under the limit")
            run.type(b"q")
            rc = run.finish()
            errors = run.stderr()
        check(rc == 1 and "the recording was not all written: File too large" in errors,
              "want exit status 1 and the recording's loss said, got %d: %r" % (rc, errors))
        # Cut short, the recording still ends with the terminal's restore, and is asciicast:
        # each line JSON, the header and then events.
        with open(cast, "rb") as handle:
            lines = handle.read().split(b"\n")
        check(lines[-1] == b"", "the recording does not end with a whole line: %r" % lines[-1][-80:])
        parsed = [json.loads(line) for line in lines[:-1]]
        check(isinstance(parsed[0], dict) and all(isinstance(e, list) for e in parsed[1:]),
              "not asciicast: %r" % lines[:2])
        last = parsed[-1]
        check(last[1] == "o" and "\x1b[?1049l" in last[2],
              "the recording's last event is no restore: %r" % (last,))
        print("the screen is whole under the limit; %s; the recording ends with %r"
              % (errors.strip(), last[2][-40:]))


def case_recording_modes(binary):
    """A recording replays without changing the viewer's terminal modes: the mouse reports
    that the terminal was switched to (and bracketed paste, focus reports) are not in it; the
    alternate screen and the picture are."""
    with tempfile.TemporaryDirectory(prefix="donut-rel-modes-") as directory:
        cast = os.path.join(directory, "run.cast")
        with PtyRun([binary, "--record", cast], environment()) as run:
            run.read_until(lambda: output_events(cast) >= 2, 10, "the first frame")
            run.type(b"q")
            check(run.finish() == 0, "exit status not 0: %s" % run.stderr())
            check(b"\x1b[?1002h" in run.output, "the terminal was never sent the mouse on")
        recorded = recorded_output(cast)
        carried = INPUT_MODE_SWITCH.findall(recorded)
        check(not carried, "the recording switches input modes: %r" % carried)
        check(b"\x1b[?1049h" in recorded and b"\x1b[?1049l" in recorded,
              "the recording lost the alternate screen: %r" % recorded[:200])
        print("%d bytes recorded, no input mode switched" % len(recorded))


SYNC_BEGIN = b"\x1b[?2026h"
SYNC_END = b"\x1b[?2026l"


def case_synchronized_updates(binary):
    """Frames are wrapped in DEC private mode 2026 where the terminal's terminfo has Sync (an
    entry of its own made here with tic: xterm-256color and Sync, as kitty's and foot's have),
    each begin closed before the next, the last one too; nothing of it where the entry has no
    Sync."""
    if subprocess.run(["sh", "-c", "command -v tic"], capture_output=True).returncode != 0:
        raise TestSkipped("no tic (Debian: ncurses-bin)")
    with tempfile.TemporaryDirectory(prefix="donut-rel-sync-") as directory:
        source = os.path.join(directory, "sync.ti")
        with open(source, "w", encoding="ascii") as entry:
            entry.write("xterm-sync|xterm-256color with synchronized updates,\n"
                        "\tSync=\\E[?2026%?%p1%{1}%-%tl%eh%;,\n\tuse=xterm-256color,\n")
        made = subprocess.run(["tic", "-x", "-o", directory, source], capture_output=True)
        check(made.returncode == 0, "tic failed: %r" % made.stderr)
        for term, wrapped in (("xterm-sync", True), ("xterm-256color", False)):
            env = environment(TERMINFO=directory)
            env["TERM"] = term
            with PtyRun([binary], env) as run:
                run.read_until(lambda: b"help" in run.output, 10, "the first frame")
                if wrapped:
                    run.read_until(lambda: run.output.count(SYNC_END) >= 3, 10, "three frames")
                else:
                    time.sleep(0.3)  # a few frames more, none of them wrapped
                    run.read_some()
                run.type(b"q")
                check(run.finish() == 0, "exit status not 0: %s" % run.stderr())
                markers = re.findall(rb"\x1b\[\?2026[hl]", run.output)
            if not wrapped:
                check(not markers, "%s has no Sync, but was sent %r" % (term, markers[:4]))
                continue
            check(len(markers) >= 6, "%s: only %d markers" % (term, len(markers)))
            check(markers == [SYNC_BEGIN, SYNC_END] * (len(markers) // 2),
                  "%s: the markers do not pair up: %r" % (term, markers[:8]))
            before = run.output[:run.output.index(SYNC_BEGIN)]
            check(b"\x1b[?1049h" in before, "a frame began before the alternate screen")
            print("%s: %d frames wrapped" % (term, len(markers) // 2))


def case_record_keeps_file(binary):
    """--record naming an existing file: a run that cannot start (ulimit -n 6) leaves it as it
    was, and nothing beside it; a run that starts replaces it (keeping its permissions) once
    the first frame is drawn."""
    with tempfile.TemporaryDirectory(prefix="donut-rel-keep-") as directory:
        cast = os.path.join(directory, "old.cast")
        with open(cast, "w") as handle:
            handle.write("an earlier recording\n")
        os.chmod(cast, 0o640)
        with PtyRun([binary, "--record", cast], environment(), open_files=6) as run:
            rc = run.finish()
            errors = run.stderr()
        check(rc != 0, "started under ulimit -n 6 (exit status 0)")
        with open(cast) as handle:
            kept = handle.read()
        check(kept == "an earlier recording\n",
              "a run that failed to start (%r) changed the file: %r" % (errors.strip(), kept))
        check(os.listdir(directory) == ["old.cast"], "left beside it: %s" % os.listdir(directory))
        with PtyRun([binary, "--record", cast], environment()) as run:
            run.read_until(lambda: output_events(cast) >= 1, 10, "the recording in its place")
            run.type(b"q")
            check(run.finish() == 0, "exit status not 0: %s" % run.stderr())
        check(events(cast), "the recording replaced the file, without events")
        check(stat.S_IMODE(os.stat(cast).st_mode) == 0o640,
              "permissions %o, were 640" % stat.S_IMODE(os.stat(cast).st_mode))
        check(os.listdir(directory) == ["old.cast"], "left beside it: %s" % os.listdir(directory))
        print("kept after %r; replaced by a run that started" % errors.strip())


def case_crash_recording(binary):
    """A crash (SEGV injected after the first frame): the recording's last event is the
    restore bytes (normal attributes, cursor shown, keypad and alternate screen left), after
    the frames; the terminal gets them too."""
    del binary
    faults = os.environ.get("DONUT_REL_FAULT_BINARY", "")
    if not os.access(faults, os.X_OK):
        raise TestSkipped("no build with the fault hook: set DONUT_REL_FAULT_BINARY")
    restore = b"\x1b[?1l\x1b>\x1b[?1049l\x1b[23;0;0t"  # xterm-256color's rmkx and rmcup
    with tempfile.TemporaryDirectory(prefix="donut-rel-crash-") as directory:
        cast = os.path.join(directory, "crash.cast")
        with PtyRun([faults, "--paused", "--record", cast],
                    environment(DONUT_TUI_FAULT="segv")) as run:
            rc = run.finish()
        check(rc == -signal.SIGSEGV, "want death by SIGSEGV, got %d" % rc)
        check(run.output.endswith(restore), "the terminal's last bytes: %r" % run.output[-100:])
        recorded = [data.encode("utf-8") for _, code, data in events(cast) if code == "o"]
        check(len(recorded) >= 2, "the recording has %d output events" % len(recorded))
        check(recorded[-1].endswith(restore) and b"\x1b[?25h" in recorded[-1],
              "the recording ends with %r" % recorded[-1][-200:])
        check(not INPUT_MODE_SWITCH.search(recorded[-1]), "mouse switches in the last event")
        print("the recording ends with the restore: %r" % recorded[-1])


def blocked_signals(pid, tid):
    """The signals thread `tid` of process `pid` blocks, as /proc has them."""
    with open("/proc/%d/task/%d/status" % (pid, tid)) as handle:
        for line in handle:
            if line.startswith("SigBlk:"):
                mask = int(line.split()[1], 16)
                return {number for number in range(1, 65) if mask & (1 << (number - 1))}
    check(False, "no SigBlk for thread %d" % tid)
    return set()


def case_drain_takes_crash_signals(binary):
    """The recording's drain thread blocks the signals the main thread takes, but not the
    crash signals: a fault there would otherwise kill the process without the restore."""
    crash = {signal.SIGSEGV, signal.SIGBUS, signal.SIGFPE, signal.SIGABRT, signal.SIGILL,
             signal.SIGTRAP, signal.SIGSYS}
    with tempfile.TemporaryDirectory(prefix="donut-rel-drain-") as directory:
        cast = os.path.join(directory, "run.cast")
        with PtyRun([binary, "--record", cast], environment()) as run:
            run.read_until(lambda: output_events(cast) >= 2, 10, "the first frame")
            pid = run.child.pid
            threads = [int(tid) for tid in os.listdir("/proc/%d/task" % pid) if int(tid) != pid]
            check(len(threads) == 1, "want one thread beside the main one: %s" % threads)
            blocked = blocked_signals(pid, threads[0])
            run.type(b"q")
            check(run.finish() == 0, "exit status not 0: %s" % run.stderr())
        check(signal.SIGINT in blocked and signal.SIGWINCH in blocked,
              "the drain takes the main thread's signals: blocks %s" % sorted(blocked))
        check(not blocked & crash, "the drain blocks crash signals %s" % sorted(blocked & crash))
        print("the drain blocks %d signals, no crash signal" % len(blocked))


def case_crash_before_frame(binary):
    """A crash (SEGV injected) before the first frame, --record naming an existing file: the
    file is left as it was, and the new one begun beside it (.NAME.XXXXXX) is removed."""
    del binary
    faults = os.environ.get("DONUT_REL_FAULT_BINARY", "")
    if not os.access(faults, os.X_OK):
        raise TestSkipped("no build with the fault hook: set DONUT_REL_FAULT_BINARY")
    with tempfile.TemporaryDirectory(prefix="donut-rel-early-") as directory:
        cast = os.path.join(directory, "old.cast")
        with open(cast, "w") as handle:
            handle.write("an earlier recording\n")
        with PtyRun([faults, "--record", cast],
                    environment(DONUT_TUI_FAULT="segv-before-frame")) as run:
            rc = run.finish()
        check(rc == -signal.SIGSEGV, "want death by SIGSEGV, got %d" % rc)
        with open(cast) as handle:
            kept = handle.read()
        check(kept == "an earlier recording\n", "the file changed: %r" % kept)
        check(os.listdir(directory) == ["old.cast"], "left beside it: %s" % os.listdir(directory))
        print("the file kept, nothing beside it")


def case_dump_nonblocking(binary):
    """--dump into a pipe that another program left O_NONBLOCK, read only after a pause (a frame
    of 1000x1000 cells is far more than a pipe holds): the whole frame arrives, it exits 0, and
    the pipe has its flags back (stdio gave up at the first full pipe: 65536 bytes and exit 1)."""
    read_end, write_end = os.pipe()
    os.set_blocking(write_end, False)
    child = subprocess.Popen([binary, "--dump", "--size", "1000x1000", "--colour", "fire",
                              "--mode", "half"], stdin=subprocess.DEVNULL, stdout=write_end,
                             stderr=subprocess.PIPE)
    time.sleep(1)  # the pipe fills and the writer must wait: a stall, not a deadline
    chunks = []
    while child.poll() is None or select.select([read_end], [], [], 0)[0]:
        if select.select([read_end], [], [], 0.5)[0]:
            chunks.append(os.read(read_end, 65536))
    flags = fcntl.fcntl(write_end, fcntl.F_GETFL)
    os.close(write_end)
    os.close(read_end)
    code = child.wait(timeout=60 * SCALE)
    got = b"".join(chunks)
    check(code == 0, "exit status %d, not 0 (%d bytes arrived; %s)"
          % (code, len(got), child.stderr.read().decode(errors="replace").strip()))
    check(got.count(b"\n") == 1000, "%d of 1000 lines arrived" % got.count(b"\n"))
    check(flags & os.O_NONBLOCK, "the pipe was not given back non-blocking")


CASES = {
    "nonblocking_stall": nonblocking_stall(False),
    "nonblocking_stall_recording": nonblocking_stall(True),
    "nonblocking_suspend": case_nonblocking_suspend,
    "file_limit_screen": case_file_limit_screen,
    "recording_modes": case_recording_modes,
    "record_keeps_file": case_record_keeps_file,
    "synchronized_updates": case_synchronized_updates,
    "crash_recording": case_crash_recording,
    "crash_before_frame": case_crash_before_frame,
    "drain_takes_crash_signals": case_drain_takes_crash_signals,
    "dump_nonblocking": case_dump_nonblocking,
}

if __name__ == "__main__":
    sys.exit(run_cases(CASES, sys.argv, __doc__))
