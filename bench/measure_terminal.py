#!/usr/bin/python3
"""What donut-tui costs in a real terminal: bytes per frame, CPU running and paused, frame pacing.

Each program runs in its own private tmux server (-L <unique name>, -f /dev/null, its own
TMUX_TMPDIR), which is killed afterwards whatever happens; every pane runs with LC_ALL=C.UTF-8.
Prints one JSON object. Standard library only (Debian's /usr/bin/python3).

  side by side  donut-tui (text mode, --no-hud, 30 fps) and the simplest correct ncurses program
          drawing the same donut (bench/naive_curses.cpp: clear, mvaddch per covered cell,
          refresh) in 80x24 panes at the same time, their CPU over the same window; and,
          when given, bench/terminal_floor.c's program, a 30 fps loop that only waits on its
          terminal and writes 470 B a frame: what waking and writing alone cost here.
  modes   every render mode at 80x24 and at 200x60 (--no-hud; at 80x24 also braille with
          --colour ice, and text mode with its status line), the programs of one size running
          at the same time: CPU over one window, and bytes per frame over the same window (the
          capture's growth over the frames logged in it) against the mode's full repaint: the
          UTF-8 bytes (and colour sequences) of `--dump` of frames of the same spin, + 3.

  bytes   tmux pipe-pane copies everything the program writes to its pty into a file, from before
          the program starts until it exits. A second run that starts paused and quits at once
          (set-up, one frame, tear-down) is subtracted, and the rest divided by the frames the
          program logged beyond its first (--frame-log), so set-up and tear-down do not count.
          The same with --colour ice (11 colours) with TERM=screen (8 colours) and
          TERM=screen-256color.
  cpu     utime + stime from /proc/PID/stat (clock ticks) over a window of at least 10 s, after a
          warm-up, each given too; /proc/PID/schedstat (nanoseconds on the CPU) over the same
          window as a finer second reading.
  pacing  --frame-log at 60 fps: the intervals between frames, their deviation from 1/60 s.
  writes  write() calls to the terminal per frame, under strace (when it is installed), with the
          same subtraction of a paused run as for the bytes.
"""

import argparse
import contextlib
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

CLOCK_TICKS = os.sysconf("SC_CLK_TCK")
FLOOR_BYTES = 470  # what terminal_floor.c writes a frame: about what donut-tui writes at 80x24
LOCALE = "C.UTF-8"  # the non-text modes draw Unicode


def machine_busy():
    """(busy, total) jiffies summed over all CPUs, from /proc/stat."""
    with open("/proc/stat") as stat:
        fields = [int(v) for v in stat.readline().split()[1:]]
    idle = fields[3] + fields[4]  # idle + iowait
    total = sum(fields[:8])       # without guest time, which is inside user already
    return total - idle, total


def process_ticks(pid):
    """(utime, stime) in clock ticks."""
    with open("/proc/%d/stat" % pid) as stat:
        # The command name is in parentheses and may contain spaces: split after it.
        fields = stat.read().rsplit(")", 1)[1].split()
    return int(fields[11]), int(fields[12])  # fields 14 and 15


def process_runtime_ns(pid):
    try:
        with open("/proc/%d/schedstat" % pid) as schedstat:
            return int(schedstat.read().split()[0])
    except OSError:
        return None


def alive(pid):
    try:
        with open("/proc/%d/stat" % pid) as stat:
            return stat.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def wait_for_quiet(max_wait, threshold_cores=0.5):
    """Waits (up to max_wait s) until the machine is nearly idle; returns the busy cores seen."""
    deadline = time.monotonic() + max_wait
    while True:
        b0, t0 = machine_busy()
        time.sleep(1.0)
        b1, t1 = machine_busy()
        cores = os.cpu_count() * (b1 - b0) / max(1, t1 - t0)
        if cores < threshold_cores or time.monotonic() >= deadline:
            return cores


class CpuWindow:
    """CPU of one process, and of the whole machine, over a window of wall time."""

    def __init__(self, pid):
        self.pid = pid
        self.t0 = time.monotonic()
        self.ticks0 = process_ticks(pid)
        self.ns0 = process_runtime_ns(pid)
        self.busy0, self.total0 = machine_busy()

    def close(self):
        t1 = time.monotonic()
        ticks1 = process_ticks(self.pid)
        ns1 = process_runtime_ns(self.pid)
        busy1, total1 = machine_busy()
        seconds = t1 - self.t0
        user, system = (ticks1[i] - self.ticks0[i] for i in (0, 1))
        own = (user + system) / CLOCK_TICKS
        machine = os.cpu_count() * (busy1 - self.busy0) / max(1, total1 - self.total0)
        result = {
            "start": self.t0,
            "end": t1,
            "seconds": round(seconds, 3),
            "ticks": user + system,
            "user_ticks": user,
            "system_ticks": system,
            "percent": 100.0 * own / seconds,
            # What the rest of the machine was doing meanwhile, in cores (of os.cpu_count()).
            "other_cores": max(0.0, machine - own / seconds),
            "loadavg": open("/proc/loadavg").read().split()[0],
        }
        if ns1 is not None and self.ns0 is not None:
            result["schedstat_percent"] = 100.0 * (ns1 - self.ns0) / 1e9 / seconds
        return result


class Terminal:
    """A private tmux server with one 80x24 (or other) pane running one command."""

    def __init__(self, name, tmux):
        self.tmux_binary = tmux
        self.dir = tempfile.mkdtemp(prefix="donut-bench-")
        self.socket = "donut-bench-%s-%d-%s" % (name, os.getpid(), os.urandom(3).hex())
        self.env = dict(os.environ, TMUX_TMPDIR=self.dir)
        self.env.pop("TMUX", None)
        self.env.pop("TMUX_PANE", None)
        self.env.setdefault("TERM", "xterm-256color")  # for the tmux client side only
        self.pid = None
        self.started = False
        self.started_at = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if self.pid is not None and alive(self.pid):
            os.kill(self.pid, signal.SIGTERM)
            self.wait_gone(2.0)
        if self.started:
            subprocess.run([self.tmux_binary, "-L", self.socket, "-f", "/dev/null", "kill-server"],
                           env=self.env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                           timeout=10)
        if self.pid is not None and alive(self.pid):
            os.kill(self.pid, signal.SIGKILL)
        shutil.rmtree(self.dir, ignore_errors=True)
        return False

    def tmux(self, *args):
        result = subprocess.run([self.tmux_binary, "-L", self.socket, "-f", "/dev/null", *args],
                                env=self.env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                text=True, timeout=10)
        if result.returncode != 0:
            raise RuntimeError("tmux %s: %s" % (" ".join(args), result.stderr.strip()))
        return result.stdout

    def start(self, argv, width, height, capture, wrapper=(), exe=None):
        """Starts argv (under `wrapper`, if any) in a pane of width x height; everything it
        writes goes to `capture`. Sets self.pid to the program's process: the one running `exe`
        (argv[0] unless told)."""
        go = os.path.join(self.dir, "go")
        # The pane waits for the pipe to be attached before the program starts.
        script = 'while [ ! -e "$1" ]; do sleep 0.02; done; shift; exec "$@"'
        self.tmux("new-session", "-d", "-s", "bench", "-x", str(width), "-y", str(height),
                  "sh", "-c", script, "sh", go, *wrapper, *argv)
        self.started = True
        size = self.tmux("display-message", "-p", "-t", "bench",
                         "#{pane_width}x#{pane_height} #{pane_pid}").split()
        if size[0] != "%dx%d" % (width, height):
            raise RuntimeError("the pane is %s, not %dx%d" % (size[0], width, height))
        pane = int(size[1])
        self.pid = pane  # until the program is found: the pane's process is ours to end
        self.tmux("pipe-pane", "-t", "bench", "-o", "cat >> '%s'" % capture)
        open(go, "w").close()
        deadline = time.monotonic() + 10
        while True:
            program = self.find_program(pane, os.path.realpath(exe or argv[0]))
            if program is not None:
                self.pid = program
                self.started_at = time.monotonic()  # its --frame-log clock starts about now
                return
            if time.monotonic() > deadline:
                raise RuntimeError("%s did not start" % argv[0])
            time.sleep(0.02)

    @staticmethod
    def find_program(pane, binary):
        """The pane's process or one of its children, once it runs `binary`."""
        candidates = [pane]
        try:
            with open("/proc/%d/task/%d/children" % (pane, pane)) as children:
                candidates += [int(pid) for pid in children.read().split()]
        except OSError:
            pass
        for pid in candidates:
            try:
                if os.readlink("/proc/%d/exe" % pid) == binary:
                    return pid
            except OSError:
                pass
        return None

    def keys(self, *names):
        self.tmux("send-keys", "-t", "bench", *names)

    def wait_gone(self, timeout):
        deadline = time.monotonic() + timeout
        while alive(self.pid):
            if time.monotonic() > deadline:
                return False
            time.sleep(0.02)
        return True

    def quit(self, capture):
        """Sends q and waits for the program to end and the capture to settle."""
        self.keys("q")
        if not self.wait_gone(10):
            raise RuntimeError("donut-tui did not quit on q")
        # The pipe's cat ends when the pane closes; wait until the file stops growing.
        size = -1
        while size != os.path.getsize(capture):
            size = os.path.getsize(capture)
            time.sleep(0.2)


def frame_times(path):
    with open(path) as log:
        return [float(line) for line in log if line.strip()]


def percentile(values, quantile):
    """The smallest value with at least `quantile` of the values at or below it."""
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, max(0, math.ceil(quantile * len(ordered)) - 1))]


def run(binary, tmux, args, width, height, scenario, strace=None, term=None):
    """Runs one scenario (with TERM=term, if given); returns what it measured."""
    with Terminal(scenario.__name__, tmux) as terminal:
        capture = os.path.join(terminal.dir, "capture")
        frame_log = os.path.join(terminal.dir, "frames")
        trace = os.path.join(terminal.dir, "trace")
        wrapper = ["env", "LC_ALL=" + LOCALE] + (["TERM=" + term] if term else [])
        if strace:
            wrapper += [strace, "-e", "trace=write,writev", "-o", trace]
        open(capture, "w").close()
        terminal.start([binary, "--frame-log", frame_log, *args], width, height, capture,
                       wrapper)
        result = scenario(terminal)
        terminal.quit(capture)
        result["bytes"] = os.path.getsize(capture)
        result["frames"] = len(frame_times(frame_log))
        result["frame_times"] = frame_times(frame_log)
        if strace:
            with open(trace) as calls:
                # Writes to the terminal (stdout); the frame log goes to another descriptor.
                result["writes"] = sum(1 for call in calls if call.startswith(("write(1,",
                                                                               "writev(1,")))
        return result


class Program:
    """One program of a group run by measure_together."""

    def __init__(self, name, argv, term=None, frame_marker=None):
        self.name = name
        self.argv = argv
        self.term = term
        # Programs without --frame-log: a byte string each frame starts with, counted instead.
        self.frame_marker = frame_marker


def measure_together(programs, tmux, width, height, seconds, quiet_wait):
    """Starts every program at once, each in its own width x height pane, once the machine is
    quiet; after a warm-up, one window of `seconds` over all of them: each one's CPU, and the
    bytes it wrote and the frames it drew in the window. Returns (results by name, the machine)."""
    quiet = wait_for_quiet(quiet_wait)
    with contextlib.ExitStack() as stack:
        sessions = []
        for program in programs:
            terminal = stack.enter_context(Terminal(program.name.replace("+", "-"), tmux))
            capture = os.path.join(terminal.dir, "capture")
            frame_log = os.path.join(terminal.dir, "frames")
            open(capture, "w").close()
            logged = [] if program.frame_marker else ["--frame-log", frame_log]
            argv = [program.argv[0], *logged, *program.argv[1:]]
            wrapper = ["env", "LC_ALL=" + LOCALE] + (["TERM=" + program.term] if program.term
                                                     else [])
            terminal.start(argv, width, height, capture, wrapper)
            sessions.append((program, terminal, capture, frame_log))
        time.sleep(2.0)  # warm-up: first frames, page faults, curses set-up
        busy0, total0 = machine_busy()
        windows = [CpuWindow(terminal.pid) for _, terminal, _, _ in sessions]
        sizes0 = [os.path.getsize(capture) for _, _, capture, _ in sessions]
        time.sleep(seconds)
        cpus = [window.close() for window in windows]
        sizes1 = [os.path.getsize(capture) for _, _, capture, _ in sessions]
        busy1, total1 = machine_busy()
        machine = os.cpu_count() * (busy1 - busy0) / max(1, total1 - total0)
        others = max(0.0, machine - sum(cpu["percent"] for cpu in cpus) / 100.0)
        results = {}
        for (program, terminal, capture, frame_log), cpu, size0, size1 in zip(
                sessions, cpus, sizes0, sizes1):
            terminal.quit(capture)
            cpu["other_cores"] = others  # the rest of the machine: tmux and everything else
            result = {"cpu": cpu, "window_bytes": size1 - size0,
                      "bytes": os.path.getsize(capture)}
            if program.frame_marker:
                with open(capture, "rb") as drawn:
                    drawn.seek(size0)
                    result["window_frames"] = drawn.read(size1 - size0).count(
                        program.frame_marker)
            else:
                times = frame_times(frame_log)
                first, last = cpu["start"] - terminal.started_at, cpu["end"] - terminal.started_at
                result["window_frames"] = sum(1 for t in times if first <= t <= last)
                result["frames"] = len(times)
                result["frame_times"] = times
            result["per_frame"] = result["window_bytes"] / max(1, result["window_frames"])
            result["fps"] = result["window_frames"] / cpu["seconds"]
            results[program.name] = result
    return results, {"quiet_before": quiet, "machine_cores": machine, "other_cores": others,
                     "programs": len(programs)}


def terminfo_string(term, capability):
    """A terminfo string capability of `term`, as bytes (tput clear adds E3, so not tput)."""
    import curses
    with open(os.devnull, "w") as nowhere:
        curses.setupterm(term, nowhere.fileno())
    value = curses.tigetstr(capability)
    if not value:
        raise RuntimeError("terminfo %s has no %s" % (term, capability))
    return value


MODES = ("text", "half", "quadrant", "sextant", "braille")


def status_option(args):
    """--no-hud, unless the options ask for the status line (a marker only this script uses)."""
    return [] if "--status-line" in args else ["--no-hud"]


def args_of(args):
    return [arg for arg in args if arg != "--status-line"]


def dump_bytes(binary, args):
    env = dict(os.environ, LC_ALL=LOCALE)
    env.pop("COLORTERM", None)  # 256 colours, as in the pane
    return len(subprocess.run([binary, "--dump", *args], env=env, stdout=subprocess.PIPE,
                              check=True).stdout)


def full_repaint(binary, width, height, args):
    """The mean bytes of drawing every cell once (the --dump text, colour sequences included,
    + 3 for going home) over frames of the spin the CPU window saw (2 s to 14 s after start)."""
    frames = range(61, 422, 36)
    sizes = [dump_bytes(binary, ["--size", "%dx%d" % (width, height), "--frames", str(frame),
                                 *args]) + 3 for frame in frames]
    return sum(sizes) / len(sizes)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("binary")
    parser.add_argument("naive", help="bench/naive_curses.cpp's program (donut_naive_curses)")
    parser.add_argument("floor", nargs="?",
                        help="bench/terminal_floor.c's program (donut_terminal_floor)")
    parser.add_argument("--tmux", default=shutil.which("tmux") or "tmux")
    parser.add_argument("--seconds", type=float, default=12.0, help="each CPU window (>= 10)")
    parser.add_argument("--width", type=int, default=80)
    parser.add_argument("--height", type=int, default=24)
    parser.add_argument("--quiet-wait", type=float, default=20.0,
                        help="wait up to this long for an idle machine before each CPU window")
    options = parser.parse_args()
    binary = os.path.realpath(options.binary)
    naive = os.path.realpath(options.naive)
    width, height = options.width, options.height
    seconds = max(10.0, options.seconds)
    default_term = subprocess.run(
        [options.tmux, "-L", "donut-bench-term-%d" % os.getpid(), "-f", "/dev/null",
         "start-server", ";", "show-options", "-gv", "default-terminal"],
        capture_output=True, text=True).stdout.strip() or "unknown"
    report = {"width": width, "height": height, "term": "%s (tmux's default)" % default_term,
              "full_repaint_bytes": width * height + height + 3}

    def cpu_window(terminal, label):
        """The program's CPU over `seconds`, once the rest of the machine is quiet."""
        report["quiet_before_" + label] = wait_for_quiet(options.quiet_wait)
        window = CpuWindow(terminal.pid)
        time.sleep(seconds)
        return window.close()

    def reference(terminal):
        time.sleep(1.0)
        return {}

    def briefly(terminal):
        time.sleep(4.0)
        return {}

    def paused(terminal):
        time.sleep(2.0)
        terminal.keys("Space")
        time.sleep(1.0)
        return {"cpu": cpu_window(terminal, "paused")}

    def pacing(terminal):
        time.sleep(0.5)
        cpu = cpu_window(terminal, "pacing")
        # The window on the program's --frame-log clock.
        return {"cpu": cpu, "window": (cpu["start"] - terminal.started_at,
                                       cpu["end"] - terminal.started_at)}

    def bytes_per_frame(a, b):
        """From a spinning run `a` and a paused reference run `b` with the same options."""
        if b["frames"] != 1:
            raise RuntimeError("the paused reference run drew %d frames, not 1" % b["frames"])
        return {
            "running_bytes": a["bytes"], "running_frames": a["frames"],
            "reference_bytes": b["bytes"],
            "per_frame": (a["bytes"] - b["bytes"]) / (a["frames"] - b["frames"]),
            "first_frame_and_setup": b["bytes"],
            "fps": (a["frames"] - 1) / (a["frame_times"][-1] - a["frame_times"][0]),
        }

    spin = ["--no-hud", "--fps", "30"]
    still = ["--no-hud", "--paused"]
    # Side by side: donut-tui and the simplest correct ncurses program, over the same window.
    # The naive program's frames each start by clearing the screen.
    clear = terminfo_string(default_term, "clear")
    together, machine = measure_together(
        [Program("donut-tui", [binary, *spin]), Program("naive", [naive], frame_marker=clear),
         Program("naive-terminal", [naive, "--fast-picture"], frame_marker=clear)]
        + ([Program("floor", [os.path.realpath(options.floor), str(FLOOR_BYTES)],
                    frame_marker=b"\033[H")] if options.floor else []),
        options.tmux, width, height, seconds, options.quiet_wait)
    report["side_by_side"] = {"machine": machine, "donut-tui": together["donut-tui"]["cpu"],
                              "donut_fps": together["donut-tui"]["fps"],
                              "donut_bytes_per_frame": together["donut-tui"]["per_frame"],
                              "naive": together["naive"]["cpu"],
                              "naive_bytes_per_frame": together["naive"]["per_frame"],
                              "naive_fps": together["naive"]["fps"],
                              "naive_terminal": together["naive-terminal"]["cpu"]}
    if options.floor:
        report["side_by_side"]["floor"] = {key: together["floor"][key]
                                           for key in ("cpu", "per_frame", "fps")}
    a = together["donut-tui"]
    b = run(binary, options.tmux, still, width, height, reference)
    report["bytes"] = bytes_per_frame(a, b)
    report["cpu_running"] = a["cpu"]

    # Every mode at two sizes, the programs of one size at the same time; text mode at 80x24 is
    # the side-by-side run. Each name's options besides --no-hud --fps 30:
    report["modes"] = {}
    for mode_width, mode_height in ((80, 24), (200, 60)):
        options_of = {mode: ["--mode", mode] for mode in MODES}
        if (mode_width, mode_height) == (80, 24):
            options_of.update({"braille+ice": ["--mode", "braille", "--colour", "ice"],
                               "text+status": ["--status-line"]})
        shared = (mode_width, mode_height) == (width, height)
        programs = [Program(name, [binary, "--fps", "30", *status_option(args), *args_of(args)])
                    for name, args in options_of.items() if not (shared and name == "text")]
        results, group = measure_together(programs, options.tmux, mode_width, mode_height,
                                          seconds, options.quiet_wait)
        if shared:
            results["text"] = a
        for name, result in results.items():
            result.pop("frame_times", None)
            result["full_repaint"] = full_repaint(binary, mode_width, mode_height,
                                                  args_of(options_of[name]))
        report["modes"]["%dx%d" % (mode_width, mode_height)] = {"machine": group,
                                                                "programs": results}

    # Colour: the palette with the most colours, in tmux's 8-colour default and with 256.
    colour = ["--colour", "ice"]
    report["colour_bytes"] = {}
    for term in ("screen", "screen-256color"):
        report["colour_bytes"][term] = bytes_per_frame(
            run(binary, options.tmux, spin + colour, width, height, briefly, term=term),
            run(binary, options.tmux, still + colour, width, height, reference, term=term))
    c = run(binary, options.tmux, spin, width, height, paused)
    report["cpu_paused"] = c["cpu"]
    d = run(binary, options.tmux, ["--no-hud", "--fps", "60"], width, height, pacing)
    first, last = d["window"]
    times = [t for t in d["frame_times"] if first <= t <= last]
    intervals = [t1 - t0 for t0, t1 in zip(times, times[1:])]
    deviations = [abs(i - 1.0 / 60) for i in intervals]
    report["pacing"] = {
        "frames": len(intervals) + 1,
        "mean_interval_ms": 1e3 * sum(intervals) / len(intervals),
        "p50_deviation_ms": 1e3 * percentile(deviations, 0.50),
        "p99_deviation_ms": 1e3 * percentile(deviations, 0.99),
        "max_deviation_ms": 1e3 * max(deviations),
        "cpu": d["cpu"],
    }
    strace = shutil.which("strace")
    if strace:
        e = run(binary, options.tmux, spin, width, height, briefly, strace)
        f = run(binary, options.tmux, still, width, height, reference, strace)
        report["writes"] = {
            "per_frame": (e["writes"] - f["writes"]) / (e["frames"] - f["frames"]),
            "running_writes": e["writes"], "running_frames": e["frames"],
            "reference_writes": f["writes"],
        }
    json.dump(report, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
