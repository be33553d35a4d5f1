#!/usr/bin/python3
"""Turns what bench/run measured into one Markdown table: figure, measured, target, result.

Inputs (all written by bench/run into one directory): frame.json (Google Benchmark),
alloc.json (GoogleTest), headless.txt (donut-tui --benchmark lines), terminal.json
(measure_terminal.py), machine.txt.
"""

import json
import os
import re
import sys

RATIO_TARGET = 0.2
AGREEMENT_TARGET = 0.99
RSS_TARGET_MIB = 8.0
LINEAR_R2_TARGET = 0.99
BYTES_TARGET = 0.6
COLOUR_BYTES_TARGET = 1.5
CPU_RUNNING_TARGET = 1.0
CPU_PAUSED_TARGET = 0.3
PACING_TARGET_MS = 2.0

SETUPS = [
    ("80x24", "80x24, automatic density"),
    ("200x60", "200x60, automatic density"),
    ("400x150", "400x150, automatic density"),
    ("80x22_315x90", "80x22, 315x90 samples (donut.c's grid: 315 around the ring, 90 around the tube)"),
    ("80x22_90x315", "80x22, `--samples 90x315` (90 around the ring, 315 around the tube)"),
]

rows = []


def row(figure, measured, target="", met=None):
    result = "info" if met is None else ("PASS" if met else "FAIL")
    rows.append((figure, measured, target, result))


def section(title):
    rows.append(("**%s**" % title, "", "", ""))


def micros(value):
    return "%.0f µs" % value if value >= 100 else "%.1f µs" % value


def load_benchmarks(path):
    """Name -> (cpu time in µs, counters): the least of the repetitions (bench/run asks for the
    "min" aggregate only), or the single run."""
    with open(path) as f:
        data = json.load(f)
    results = {}
    for bench in data["benchmarks"]:
        if bench.get("run_type") == "aggregate" and bench.get("aggregate_name") != "min":
            continue
        name = bench.get("run_name", bench["name"])
        if bench.get("run_type") == "aggregate" or name not in results:
            unit = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[bench.get("time_unit", "ns")]
            results[name] = (bench["cpu_time"] * unit, bench)
    return results, data["context"]


def frame_compute(directory):
    benchmarks, context = load_benchmarks(os.path.join(directory, "frame.json"))
    repetitions = max(int(b.get("repetitions", 1)) for _, b in benchmarks.values())
    section("Frame compute: CPU time per frame, least of %d runs (Google Benchmark)" % repetitions)

    def t(name):
        return benchmarks[name][0]

    for key, label in SETUPS:
        whole, baseline, culled = t("frame/" + key), t("baseline/" + key), t("baseline_culled/" + key)
        samples = int(benchmarks["frame/" + key][1]["samples"])
        theta = int(benchmarks["frame/" + key][1]["theta"])
        phi = int(benchmarks["frame/" + key][1]["phi"])
        ratio = whole / baseline
        row("fast / baseline per frame, %s [%dx%d = %d samples]" % (label, theta, phi, samples),
            "**%.3fx** (%s vs %s; %.3fx of the baseline with a back-face test, %s)"
            % (ratio, micros(whole), micros(baseline), whole / culled, micros(culled)),
            "≤ %.1fx" % RATIO_TARGET, ratio <= RATIO_TARGET)
    for key, label in SETUPS:
        transform, draw, glyphs, whole = (t(stage + "/" + key)
                                          for stage in ("transform", "rasterize", "glyphs", "frame"))
        depth = draw - transform
        row("stages, %s: transform / depth test (draw − transform) / glyphs / whole" % key,
            "%s / %s (%.0f%% of the frame) / %s / %s"
            % (micros(transform), micros(depth), 100 * depth / whole, micros(glyphs), micros(whole)))

    worst_required = 1.0
    notes = []
    for key, _ in SETUPS:
        for kind in ("baseline", "baseline_culled"):
            worst, mean, covered, required = context["agreement/%s/%s" % (kind, key)].split()
            if required == "1":
                worst_required = min(worst_required, float(worst))
            elif kind == "baseline":
                notes.append("%s: donut.c's method %.1f%%, with holes in the grid the back side "
                             "shows through them; with the back-face test %s%%"
                             % (key, 100 * float(worst),
                                "%.1f" % (100 * float(context["agreement/baseline_culled/" + key]
                                                      .split()[0]))))
    row("baseline draws the fast path's picture: equal cells in the worst of 30 frames",
        "%.2f%% or more%s" % (100 * worst_required, "".join("; " + n for n in notes)),
        "≥ %.0f%%" % (100 * AGREEMENT_TARGET), worst_required >= AGREEMENT_TARGET)
    return benchmarks


def fit(points):
    """Least squares y = a + b x; returns a, b, r²."""
    n = len(points)
    mx = sum(x for x, _ in points) / n
    my = sum(y for _, y in points) / n
    sxx = sum((x - mx) ** 2 for x, _ in points)
    sxy = sum((x - mx) * (y - my) for x, y in points)
    b = sxy / sxx
    a = my - b * mx
    ss_res = sum((y - a - b * x) ** 2 for x, y in points)
    ss_tot = sum((y - my) ** 2 for _, y in points)
    return a, b, 1 - ss_res / ss_tot


def scaling(benchmarks):
    section("Scaling: time per frame (CPU, Model::advance + FrameRenderer::render)")
    sweep = sorted((b["samples"], t, b) for name, (t, b) in benchmarks.items()
                   if name.startswith("sweep_samples/"))
    a, b, r2 = fit([(s, t) for s, t, _ in sweep])
    row("against the sample count, one 200x60 raster, %d to %d samples: least-squares line"
        % (sweep[0][0], sweep[-1][0]),
        "**%.2f ns per sample** + %.0f µs, r² = %.4f" % (1e3 * b, a, r2),
        "linear (r² ≥ %.2f)" % LINEAR_R2_TARGET, r2 >= LINEAR_R2_TARGET)
    for samples, t, bench in sweep:
        row("  %dx%d samples (%d)" % (bench["theta"], bench["phi"], samples),
            "%s (%.2f ns per sample; line: %s)" % (micros(t), 1e3 * t / samples,
                                                    micros(a + b * samples)))
    sizes = sorted((b["samples"], t, name, b) for name, (t, b) in benchmarks.items()
                   if name.startswith("sweep_size/"))
    for samples, t, name, bench in sizes:
        w, h = re.search(r"w:(\d+)/h:(\d+)", name).groups()
        row("  terminal %sx%s, automatic density: %dx%d samples (%d)"
            % (w, h, bench["theta"], bench["phi"], samples),
            "%s (%.2f ns per sample)" % (micros(t), 1e3 * t / samples))


def memory(directory):
    section("Memory")
    with open(os.path.join(directory, "alloc.json")) as f:
        alloc = json.load(f)
    counted = []
    failed = alloc["failures"] > 0
    for suite in alloc["testsuites"]:
        for test in suite["testsuite"]:
            if test.get("result") == "SUPPRESSED" or test.get("status") == "NOTRUN":
                continue
            if "allocations" in test:
                counted.append("%s: %s" % (test["name"].split("/")[-1], test["allocations"]))
    row("heap allocations in 1000 steady-state frames (advance + render + status line; "
        "tests/alloc)",
        "%s (%s); also 0 after R/density/projection changes, while paused and with a "
        "multibyte ramp"
        % ("0" if not failed else "see the test output", ", ".join(counted)),
        "0", not failed)
    with open(os.path.join(directory, "headless.txt")) as f:
        lines = [line.strip() for line in f if line.strip()]
    for line in lines:
        m = re.search(r"benchmark: (\d+x\d+), (\d+x\d+) samples, (\d+) frames?: (\d+) fps, "
                      r"median ([\d.]+) ms, p99 ([\d.]+) ms per frame, peak RSS ([\d.]+) MiB", line)
        if not m:
            row("donut-tui --benchmark", line, "", False)
            continue
        size, samples, frames, fps, median, p99, rss = m.groups()
        rss_met = float(rss) <= RSS_TARGET_MIB if size == "80x24" else None
        row("`donut-tui --benchmark %s --size %s` (%s samples): peak RSS" % (frames, size, samples),
            "%s MiB; %s fps, median %s ms, p99 %s ms per frame" % (rss, fps, median, p99),
            "≤ %.0f MiB" % RSS_TARGET_MIB if rss_met is not None else "", rss_met)


def terminal(directory):
    with open(os.path.join(directory, "terminal.json")) as f:
        term = json.load(f)
    section("Terminal: the real program in a %dx%d tmux pane (TERM=%s), --no-hud"
            % (term["width"], term["height"], term["term"]))
    full = term["full_repaint_bytes"]
    b = term["bytes"]
    share = b["per_frame"] / full
    row("bytes written per frame, default spin, 30 fps",
        "**%.0f B = %.2fx** a full repaint of %d B (%d frames at %.1f fps; set-up and first "
        "frame %d B, not counted)" % (b["per_frame"], share, full, b["running_frames"], b["fps"],
                                      b["first_frame_and_setup"]),
        "≤ %.1fx" % BYTES_TARGET, share <= BYTES_TARGET)
    if "writes" in term:
        w = term["writes"]
        row("write() calls to the terminal per frame (strace, the same subtraction)",
            "%.2f (%d calls for %d frames, %d of them in set-up, first frame and tear-down)"
            % (w["per_frame"], w["running_writes"], w["running_frames"], w["reference_writes"]))
    for term_name, c in sorted(term["colour_bytes"].items()):
        share = c["per_frame"] / full
        row("bytes written per frame with colour (`--colour ice`, TERM=%s)" % term_name,
            "**%.0f B = %.2fx** a monochrome full repaint (%d frames at %.1f fps)"
            % (c["per_frame"], share, c["running_frames"], c["fps"]),
            "≤ %.1fx" % COLOUR_BYTES_TARGET, share <= COLOUR_BYTES_TARGET)

    def cpu(label, window, target):
        detail = "%.2f%% (%d ticks in %.1f s; schedstat %.2f%%); meanwhile the rest of the " \
                 "machine (tmux included) used %.2f cores, load average %s" % (
                     window["percent"], window["ticks"], window["seconds"],
                     window.get("schedstat_percent", float("nan")), window["other_cores"],
                     window["loadavg"])
        row(label, detail, "≤ %.1f%% of one core" % target, window["percent"] <= target)

    cpu("CPU at 30 fps (utime + stime, /proc/PID/stat)", term["cpu_running"], CPU_RUNNING_TARGET)
    cpu("CPU while paused (space)", term["cpu_paused"], CPU_PAUSED_TARGET)
    p = term["pacing"]
    row("frame pacing at 60 fps (--frame-log): deviation of the intervals from 1/60 s, p99",
        "**%.2f ms** (median %.3f ms, max %.2f ms; mean interval %.3f ms over %d frames; "
        "CPU %.2f%%, the rest of the machine %.2f cores)"
        % (p["p99_deviation_ms"], p["p50_deviation_ms"], p["max_deviation_ms"],
           p["mean_interval_ms"], p["frames"], p["cpu"]["percent"], p["cpu"]["other_cores"]),
        "≤ %.0f ms" % PACING_TARGET_MS, p["p99_deviation_ms"] <= PACING_TARGET_MS)


def main():
    directory = sys.argv[1]
    with open(os.path.join(directory, "machine.txt")) as f:
        machine = f.read().strip()
    benchmarks = frame_compute(directory)
    scaling(benchmarks)
    memory(directory)
    terminal(directory)
    print(machine)
    print()
    print("| figure | measured | target | result |")
    print("|---|---|---|---|")
    for figure, measured, target, result in rows:
        print("| %s | %s | %s | %s |" % (figure, measured, target, result))
    failed = [r for r in rows if r[3] == "FAIL"]
    print()
    print("%d figures with a target: %d met, %d missed."
          % (sum(r[3] in ("PASS", "FAIL") for r in rows),
             sum(r[3] == "PASS" for r in rows), len(failed)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
