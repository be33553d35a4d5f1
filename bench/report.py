#!/usr/bin/python3
"""Turns what bench/run measured into one Markdown table: figure, measured, target, result.

Inputs (all written by bench/run into one directory): frame.json (Google Benchmark),
alloc.json (GoogleTest), headless.txt (donut-tui --benchmark lines), processes.json
(measure_processes.py), donut_c_agreement.txt (and its exit status in donut_c_agreement.rc),
terminal.json (measure_terminal.py), machine.txt.
"""

import json
import os
import re
import sys

RATIO_TARGET = 0.2  # against the seed's method (issue 3)
DONUT_C_TARGETS = {"donut_c_2006": 0.1, "donut_c_2021": 0.13}  # issue 11
BRAILLE_FRAME_TARGET_US = 1000.0
BRAILLE_OVER_TEXT_TARGET = 8.0
CPU_TEXT_TARGET = 0.5
CPU_NAIVE_RATIO_TARGET = 0.3
CPU_BRAILLE_COLOUR_TARGET = 3.0
BRAILLE_COLOUR_BYTES_TARGET = 0.6
START_TARGET_MS = 10.0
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
    ("80x22_314x90", "80x22, `--samples 314x90` (donut.c's grid: 314 short rings of 90 samples)"),
    ("80x22_90x314", "80x22, `--samples 90x314` (the same samples as 90 long rings of 314)"),
]
DONUT_C = {
    "donut_c_2006": "donut.c 2006 (float, sinf/cosf per point, -O2; 90x315 points)",
    "donut_c_2021": "donut.c 2021 (no math library: sines walked by small rotations; 90x314)",
    "seed": "the seed's method (double; every sample's sines and rotation every frame)",
}
MODES = ("text", "half", "quadrant", "sextant", "braille")
SHADOW_COST_TARGET = 1.5  # the frame with self-shadowing over the same frame without (issue 18)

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


def ratio_text(summary, digits=3):
    fmt = "%%.%dfx" % digits
    return "**%s** (median of %d pairs, %s to %s)" % (
        fmt % summary["median"], len(summary["values"]), fmt % summary["min"],
        fmt % summary["max"])


def against_donut_c(directory, benchmarks):
    """Issue 11: donut-tui against donut.c as published, pair by pair, and where the time goes."""
    with open(os.path.join(directory, "processes.json")) as f:
        processes = json.load(f)
    pairs = processes["pairs"]
    section("Against donut.c as published: `donut-tui --benchmark %d --size %s --samples %s` and "
            "each baseline drawing %d frames of %s, run back to back, %d pairs each (the rest of "
            "the machine used %.2f cores meanwhile)"
            % (pairs["frames"], pairs["size"], pairs["samples"], pairs["frames"], pairs["size"],
               pairs["rounds"], pairs["other_cores"]))

    def t(name):
        return benchmarks[name][0]

    harness = {"donut_c_2006": t("donut_c_2006/80x22"), "donut_c_2021": t("donut_c_2021/80x22"),
               "seed": t("baseline/80x22_314x90")}
    whole = t("frame/80x22_314x90")
    for name, label in DONUT_C.items():
        result = pairs["baselines"][name]
        target = DONUT_C_TARGETS.get(name)
        cpu, frame = result["cpu_ratio"], result["frame_ratio"]
        row("donut-tui / %s: whole processes, CPU time (user + system)" % label,
            "%s; %.0f ms vs %.0f ms (medians)"
            % (ratio_text(cpu), 1e3 * result["tui_cpu_s"]["median"],
               1e3 * result["baseline_cpu_s"]["median"]),
            "≤ %.2fx" % target if target else "", cpu["median"] <= target if target else None)
        row("donut-tui / %s: per frame (each process's own median)" % label,
            "%s; %s vs %s; Google Benchmark (least of 5): %.3fx, %s vs %s"
            % (ratio_text(frame), micros(result["tui_frame_us"]["median"]),
               micros(result["baseline_frame_us"]["median"]), whole / harness[name],
               micros(whole), micros(harness[name])),
            "≤ %.2fx" % target if target else "", frame["median"] <= target if target else None)
    agreement = os.path.join(directory, "donut_c_agreement.txt")
    with open(agreement) as f:
        lines = [line.strip() for line in f if line.strip()]
    with open(agreement[:-4] + ".rc") as f:
        passed = f.read().strip() == "0"
    worst = {}
    for line in lines:
        m = re.match(r"(ok|FAIL) +(.*): ([\d.]+) \(limit", line)
        if m:
            worst[m.group(2)] = float(m.group(3))
    equal = re.search(r"worst: ([\d.]+)% of cells equal", " ".join(lines))
    row("the two donut.c programs draw donut.c's frames (bench.donut_c_agreement): 2006's first "
        "frame is the ring the geometry gives; 2021 against 2006",
        "frame 0: %.1f%% of cells equal, all within one brightness level; frames 0-299: at worst "
        "%.1f%% equal, %.1f%% within one level; frames 0-1999: at worst %s%% equal, %.1f%% "
        "within one level, %.1f%% both blank or both drawn (the 2021 walk turns by atan(step), "
        "so its angles fall behind)"
        % (100 * worst.get("frame 0: equal cells", 0),
           100 * worst.get("frames 0-299, worst: equal cells", 0),
           100 * worst.get("frames 0-299, worst: cells within one level", 0),
           equal.group(1) if equal else "?",
           100 * worst.get("frames 0-1999, worst: cells within one level", 0),
           100 * worst.get("frames 0-1999, worst: both blank or both drawn", 0)),
        "the test's limits", passed)

    # Where the time goes: the same samples as 314 short rings and as 90 long ones.
    short, long_ = "80x22_314x90", "80x22_90x314"
    rings = {short: int(benchmarks["frame/" + short][1]["theta"]),
             long_: int(benchmarks["frame/" + long_][1]["theta"])}
    samples = int(benchmarks["frame/" + short][1]["samples"])
    parts = []
    for stage, label in (("transform", "transform (per ring: T, the visible arc; per sample: "
                                       "projection)"),
                         ("depth", "depth test"), ("glyphs", "glyphs"), ("frame", "whole frame")):
        def stage_time(key):
            if stage == "depth":
                return t("rasterize/" + key) - t("transform/" + key)
            return t(stage + "/" + key)
        a, b = stage_time(short), stage_time(long_)
        per_ring = (a - b) / (rings[short] - rings[long_])
        per_sample = (a - rings[short] * per_ring) / samples
        parts.append((label, a, b, per_ring, per_sample))
    for label, a, b, per_ring, per_sample in parts:
        row("where a frame's time goes at donut.c's grid: %s" % label,
            "%s at 314x90, %s at 90x314: **%.0f ns per ring + %.2f ns per sample** "
            "(314 rings: %s, %.0f%% of it per ring)"
            % (micros(a), micros(b), 1e3 * per_ring, 1e3 * per_sample, micros(a),
               100 * rings[short] * per_ring / a if a > 0 else 0))


def frame_compute(benchmarks, context):
    repetitions = max(int(b.get("repetitions", 1)) for _, b in benchmarks.values())
    section("Frame compute against the seed's method (double precision; every sample's sines "
            "and whole rotation every frame, bench/baseline_renderer.cpp): CPU time per frame, "
            "least of %d runs (Google Benchmark)" % repetitions)

    def t(name):
        return benchmarks[name][0]

    for key, label in SETUPS:
        whole, baseline, culled = t("frame/" + key), t("baseline/" + key), t("baseline_culled/" + key)
        samples = int(benchmarks["frame/" + key][1]["samples"])
        theta = int(benchmarks["frame/" + key][1]["theta"])
        phi = int(benchmarks["frame/" + key][1]["phi"])
        ratio = whole / baseline
        row("donut-tui / the seed's method per frame, %s [%dx%d = %d samples]"
            % (label, theta, phi, samples),
            "**%.3fx** (%s vs %s; %.3fx of the seed's method with a back-face test, %s)"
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
                notes.append("%s: the seed's method %.1f%%, with holes in the grid the back side "
                             "shows through them; with the back-face test %s%%"
                             % (key, 100 * float(worst),
                                "%.1f" % (100 * float(context["agreement/baseline_culled/" + key]
                                                      .split()[0]))))
    row("the seed's method draws donut-tui's picture (bench.baseline_agrees): equal cells in the "
        "worst of 30 frames",
        "%.2f%% or more%s" % (100 * worst_required, "".join("; " + n for n in notes)),
        "≥ %.0f%%" % (100 * AGREEMENT_TARGET), worst_required >= AGREEMENT_TARGET)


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


def cpu_text(window):
    return ("%.2f%% (%d ticks in %.1f s, %d of them system; schedstat %.2f%%)"
            % (window["percent"], window["ticks"], window["seconds"],
               window.get("system_ticks", 0), window.get("schedstat_percent", float("nan"))))


def modes(benchmarks, term):
    """Every render mode: frame compute, CPU at 30 fps and bytes per frame, at two sizes."""
    machines = "; ".join("%s: %d programs at once, the rest of the machine (tmux included) %.2f "
                         "cores" % (size, m["machine"]["programs"], m["machine"]["other_cores"])
                         for size, m in term["modes"].items())
    section("Render modes (--mode): frame compute (Google Benchmark, least of the runs, "
            "monochrome, automatic density), CPU at 30 fps in a tmux pane (--no-hud, the "
            "programs of one size running at the same time: %s) and bytes per frame against "
            "the mode's full repaint (every cell's UTF-8 once, + a newline a row, + 3)" % machines)
    for size in ("80x24", "200x60"):
        programs = term["modes"][size]["programs"]
        for mode in MODES:
            frame, bench = benchmarks["mode/%s/%s" % (mode, size)]
            p = programs[mode]
            row("`--mode %s`, %s" % (mode, size),
                "frame **%s** [%dx%d = %d samples]; CPU at 30 fps **%.2f%%** (schedstat %.2f%%); "
                "**%.0f B per frame = %.2fx** its full repaint of %.0f B (%.1f fps)"
                % (micros(frame), bench["theta"], bench["phi"], bench["samples"],
                   p["cpu"]["percent"], p["cpu"].get("schedstat_percent", float("nan")),
                   p["per_frame"], p["per_frame"] / p["full_repaint"], p["full_repaint"],
                   p["fps"]))
    braille, text = (benchmarks["mode/%s/80x24" % m][0] for m in ("braille", "text"))
    row("frame compute, `--mode braille` at 80x24, automatic density", "**%s**" % micros(braille),
        "≤ %s" % micros(BRAILLE_FRAME_TARGET_US), braille <= BRAILLE_FRAME_TARGET_US)
    row("frame compute, braille / text at 80x24 (the same run)",
        "**%.2fx** (%s vs %s)" % (braille / text, micros(braille), micros(text)),
        "≤ %.0fx" % BRAILLE_OVER_TEXT_TARGET, braille / text <= BRAILLE_OVER_TEXT_TARGET)
    coloured = term["modes"]["80x24"]["programs"]["braille+ice"]
    row("CPU at 30 fps, 80x24, braille with colour (`--mode braille --colour ice`, 256 colours)",
        cpu_text(coloured["cpu"]), "≤ %.0f%% of one core" % CPU_BRAILLE_COLOUR_TARGET,
        coloured["cpu"]["percent"] <= CPU_BRAILLE_COLOUR_TARGET)
    share = coloured["per_frame"] / coloured["full_repaint"]
    row("bytes per frame, 80x24, braille with 256 colours (`--colour ice`), default spin",
        "**%.0f B = %.2fx** a full repaint of that frame, %.0f B (its UTF-8 and colour sequences, "
        "as `--dump` writes them; monochrome braille: %.0f B)"
        % (coloured["per_frame"], share, coloured["full_repaint"],
           term["modes"]["80x24"]["programs"]["braille"]["full_repaint"]),
        "≤ %.1fx" % BRAILLE_COLOUR_BYTES_TARGET, share <= BRAILLE_COLOUR_BYTES_TARGET)


def shadows(benchmarks):
    """Self-shadowing against the same frame without it, side by side in one run."""
    section("Self-shadowing (--shadows): the frame in colour under the light from the right, "
            "with the shadow map against without (Google Benchmark, least of the runs)")
    for size in ("80x24", "200x60"):
        for mode in MODES:
            off = benchmarks["shadows/%s/%s/off" % (mode, size)][0]
            on = benchmarks["shadows/%s/%s/on" % (mode, size)][0]
            row("shadows, `--mode %s`, %s" % (mode, size),
                "**%.2fx** (%s vs %s)" % (on / off, micros(on), micros(off)),
                "≤ %.1fx" % SHADOW_COST_TARGET, on / off <= SHADOW_COST_TARGET)


def terminal(term):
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
        detail = "%s; meanwhile the rest of the machine (tmux included) used %.2f cores, load " \
                 "average %s" % (cpu_text(window), window["other_cores"], window["loadavg"])
        row(label, detail, "≤ %.1f%% of one core" % target, window["percent"] <= target)

    side = term["side_by_side"]
    running = term["cpu_running"]
    cpu("CPU at 30 fps, text mode, default spin (utime + stime, /proc/PID/stat)", running,
        CPU_TEXT_TARGET)
    row("the same figure against the earlier target (issue 3 and the sub-cell issue)",
        "%.2f%%" % running["percent"], "≤ %.1f%% of one core" % CPU_RUNNING_TARGET,
        running["percent"] <= CPU_RUNNING_TARGET)
    naive = side["naive"]
    # The ratio from schedstat (nanoseconds), finer than the ticks at these rates.
    kind = "schedstat_percent" if "schedstat_percent" in naive else "percent"
    ratio = running[kind] / naive[kind] if naive[kind] > 0 else float("inf")
    row("donut-tui / the simplest correct ncurses program drawing the same donut "
        "(bench/naive_curses.cpp: the frame point by point by the seed's method, clear(), one "
        "mvaddch per covered cell, refresh()), CPU at 30 fps side by side over the same window",
        "**%.2fx** (schedstat: %.2f%% vs %.2f%%; ticks: %.2f%% vs %s; the naive program writes "
        "%.0f B per frame at %.1f fps)"
        % (ratio, running.get("schedstat_percent", float("nan")),
           naive.get("schedstat_percent", float("nan")), running["percent"], cpu_text(naive),
           side["naive_bytes_per_frame"], side["naive_fps"]),
        "≤ %.1fx" % CPU_NAIVE_RATIO_TARGET, ratio <= CPU_NAIVE_RATIO_TARGET)
    if "naive_terminal" in side:
        plain = side["naive_terminal"]
        plain_ratio = running[kind] / plain[kind] if plain[kind] > 0 else float("inf")
        row("the same against the naive program drawing donut-tui's own frame (--fast-picture: "
            "only its terminal side is plain), in the same window",
            "%.2fx (%.2f%% vs %.2f%%)" % (plain_ratio, running.get(kind, float("nan")),
                                         plain.get(kind, float("nan"))))
    if "floor" in side:
        floor = side["floor"]
        floor_us = floor["cpu"][kind] * 1e4 / floor["fps"]
        donut_us = running[kind] * 1e4 / side["donut_fps"]
        row("a 30 fps loop on a terminal that draws nothing (bench/terminal_floor.c: ppoll() on "
            "the terminal to each deadline, one write() of %.0f B a frame, against donut-tui's "
            "%.0f B), in the same window: what waking and writing alone cost here"
            % (floor["per_frame"], side["donut_bytes_per_frame"]),
            "%.2f%% (%.0f µs a frame at %.1f fps); donut-tui %.0f µs a frame at %.1f fps, %.0f µs "
            "above it (its picture and curses)"
            % (floor["cpu"][kind], floor_us, floor["fps"], donut_us, side["donut_fps"],
               donut_us - floor_us))
    status = term["modes"]["80x24"]["programs"]["text+status"]
    row("CPU at 30 fps, text mode with the status line (no --no-hud)", cpu_text(status["cpu"]))
    cpu("CPU while paused (space)", term["cpu_paused"], CPU_PAUSED_TARGET)
    p = term["pacing"]
    row("frame pacing at 60 fps (--frame-log): deviation of the intervals from 1/60 s, p99",
        "**%.2f ms** (median %.3f ms, max %.2f ms; mean interval %.3f ms over %d frames; "
        "CPU %.2f%%, the rest of the machine %.2f cores)"
        % (p["p99_deviation_ms"], p["p50_deviation_ms"], p["max_deviation_ms"],
           p["mean_interval_ms"], p["frames"], p["cpu"]["percent"], p["cpu"]["other_cores"]),
        "≤ %.0f ms" % PACING_TARGET_MS, p["p99_deviation_ms"] <= PACING_TARGET_MS)


def start_up(directory):
    with open(os.path.join(directory, "processes.json")) as f:
        processes = json.load(f)
    first, dump, true = processes["first_frame_ms"], processes["dump_ms"], processes["true_ms"]
    section("Start-up (wall time, %d runs each; the rest of the machine used %.2f cores)"
            % (len(first["values"]), processes["starts_other_cores"]))

    def spread(summary):
        return "**%.1f ms** (median; %.1f to %.1f ms)" % (summary["median"], summary["min"],
                                                         summary["max"])

    row("time to the first frame: spawning `donut-tui --no-hud` on an 80x24 pty to the frame's "
        "arrival (it leaves in one write())",
        spread(first), "≤ %.0f ms" % START_TARGET_MS, first["median"] <= START_TARGET_MS)
    row("`donut-tui --dump --size 80x24`, the whole process", spread(dump),
        "≤ %.0f ms" % START_TARGET_MS, dump["median"] <= START_TARGET_MS)
    row("for scale: /bin/true, the whole process, spawned the same way", spread(true))


def main():
    directory = sys.argv[1]
    with open(os.path.join(directory, "machine.txt")) as f:
        machine = f.read().strip()
    benchmarks, context = load_benchmarks(os.path.join(directory, "frame.json"))
    against_donut_c(directory, benchmarks)
    frame_compute(benchmarks, context)
    with open(os.path.join(directory, "terminal.json")) as f:
        term = json.load(f)
    modes(benchmarks, term)
    shadows(benchmarks)
    scaling(benchmarks)
    memory(directory)
    terminal(term)
    start_up(directory)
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
