#!/usr/bin/python3
"""What donut-tui costs in a real terminal: bytes per frame, CPU running and paused, frame pacing.

Each scenario runs the real program in its own private tmux server (-L <unique name>,
-f /dev/null, its own TMUX_TMPDIR), which is killed afterwards whatever happens. Prints one JSON
object. Standard library only (Debian's /usr/bin/python3).

  bytes   tmux pipe-pane copies everything the program writes to its pty into a file, from before
          the program starts until it exits. A second run that starts paused and quits at once
          (set-up, one frame, tear-down) is subtracted, and the rest divided by the frames the
          program logged beyond its first (--frame-log), so set-up and tear-down do not count.
          The same with --colour ice (11 colours) with TERM=screen (8 colours) and
          TERM=screen-256color.
  cpu     utime + stime from /proc/PID/stat (clock ticks) over a window of at least 10 s, after a
          warm-up; /proc/PID/schedstat (nanoseconds on the CPU) over the same window as a finer
          second reading.
  pacing  --frame-log at 60 fps: the intervals between frames, their deviation from 1/60 s.
  writes  write() calls to the terminal per frame, under strace (when it is installed), with the
          same subtraction of a paused run as for the bytes.
"""

import argparse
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


def machine_busy():
    """(busy, total) jiffies summed over all CPUs, from /proc/stat."""
    with open("/proc/stat") as stat:
        fields = [int(v) for v in stat.readline().split()[1:]]
    idle = fields[3] + fields[4]  # idle + iowait
    total = sum(fields[:8])       # without guest time, which is inside user already
    return total - idle, total


def process_ticks(pid):
    with open("/proc/%d/stat" % pid) as stat:
        # The command name is in parentheses and may contain spaces: split after it.
        fields = stat.read().rsplit(")", 1)[1].split()
    return int(fields[11]) + int(fields[12])  # utime, stime (fields 14 and 15)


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
        own = (ticks1 - self.ticks0) / CLOCK_TICKS
        machine = os.cpu_count() * (busy1 - self.busy0) / max(1, total1 - self.total0)
        result = {
            "start": self.t0,
            "end": t1,
            "seconds": round(seconds, 3),
            "ticks": ticks1 - self.ticks0,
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

    def start(self, argv, width, height, capture, wrapper=()):
        """Starts argv (under `wrapper`, if any) in a pane of width x height; everything it
        writes goes to `capture`. Sets self.pid to the program's process."""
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
            program = self.find_program(pane, os.path.realpath(argv[0]))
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
        wrapper = ["env", "TERM=" + term] if term else []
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


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("binary")
    parser.add_argument("--tmux", default=shutil.which("tmux") or "tmux")
    parser.add_argument("--seconds", type=float, default=12.0, help="each CPU window (>= 10)")
    parser.add_argument("--width", type=int, default=80)
    parser.add_argument("--height", type=int, default=24)
    parser.add_argument("--quiet-wait", type=float, default=20.0,
                        help="wait up to this long for an idle machine before each CPU window")
    options = parser.parse_args()
    binary = os.path.realpath(options.binary)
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

    def running(terminal):
        time.sleep(2.0)  # warm-up: first frames, page faults, curses set-up
        return {"cpu": cpu_window(terminal, "running")}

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
    a = run(binary, options.tmux, spin, width, height, running)
    b = run(binary, options.tmux, still, width, height, reference)
    report["bytes"] = bytes_per_frame(a, b)
    report["cpu_running"] = a["cpu"]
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
