#!/usr/bin/python3
"""Bad command lines and ramp files against the real binary, table-driven.

Usage: bad_input.py BINARY GROUP[,GROUP...]|all|list
Groups: options (bad values for every option), combinations (options that do not go
together), echoed_values (values with newlines or escapes, echoed in the message),
empty_names (--frame-log '', --record ''), frame_log_files and record_files (--frame-log or
--record to a FIFO, a device, a directory), config_files (bad config files, and --config naming
what is not one), allocation (huge --size/--samples refused before anything is allocated),
ramp_files (bad ramp files), accepted (CRLF, BOM and other ramp files that must work).

Each bad command line runs on a pty (stdin and stdout a terminal, TERM set), so that a line
that were wrongly accepted would start the program rather than be refused for want of a
terminal. It must give exactly one line on stderr, starting "donut-tui: ", naming the option or
file, without control characters; nothing on stdout; a non-zero exit. (How fast is not judged:
that belongs to bench/run.)
"""

import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import subprocess  # noqa: E402

from rel_lib import check, refusal_problems, run_in_pty, run_cases  # noqa: E402

# (arguments, what the message must mention). Grouped by option; every option gets non-finite,
# negative, zero, huge and malformed values where they make sense.
OPTIONS = [
    # --rates A,B,G: each within +-10
    (["--rates", "nan,0,0"], "--rates"),
    (["--rates=0,inf,0"], "--rates"),
    (["--rates=-11,0,0"], "--rates"),
    (["--rates", "1e308,0,0"], "--rates"),
    (["--rates", "1,2"], "--rates"),
    (["--rates", "1,2,3,4"], "--rates"),
    (["--rates", "1,,2"], "--rates"),
    (["--rates", "a,b,c"], "--rates"),
    (["--rates", ""], "--rates"),
    # --angles A,B,G
    (["--angles", "nan,0,0"], "--angles"),
    (["--angles=-inf,0,0"], "--angles"),
    (["--angles", "1e999,0,0"], "--angles"),
    (["--angles", "0,0"], "--angles"),
    (["--angles", "0;0;0"], "--angles"),
    # --radius R: 1 to 10
    (["--radius", "nan"], "--radius"),
    (["--radius", "inf"], "--radius"),
    (["--radius=-2"], "--radius"),
    (["--radius=-0"], "--radius"),
    (["--radius", "0"], "--radius"),
    (["--radius", "0.999"], "--radius"),
    (["--radius", "10.001"], "--radius"),
    (["--radius", "1e300"], "--radius"),
    (["--radius", "1e-400"], "--radius"),
    (["--radius", "abc"], "--radius"),
    (["--radius", "2abc"], "--radius"),
    (["--radius", "0x1p1"], "--radius"),
    (["--radius", ""], "--radius"),
    (["--radius", "\uff12"], "--radius"),  # a full-width digit two
    # --density D: 0.01 to 8
    (["--density", "nan"], "--density"),
    (["--density=-1"], "--density"),
    (["--density", "0"], "--density"),
    (["--density", "8.5"], "--density"),
    (["--density", "1e9"], "--density"),
    (["--density", "1,5"], "--density"),
    # --samples TxP: each 4 to 100000, at most 4 million in all
    (["--samples", "0x0"], "--samples"),
    (["--samples", "3x100"], "--samples"),
    (["--samples=-4x4"], "--samples"),
    (["--samples", "100001x4"], "--samples"),
    (["--samples", "90x"], "--samples"),
    (["--samples", "x90"], "--samples"),
    (["--samples", "90.5x90"], "--samples"),
    (["--samples", "90x90x90"], "--samples"),
    (["--samples", "nanxnan"], "--samples"),
    # --fps N: 1 to 240
    (["--fps", "0"], "--fps"),
    (["--fps=-30"], "--fps"),
    (["--fps", "241"], "--fps"),
    (["--fps", "99999999999"], "--fps"),
    (["--fps", "30.5"], "--fps"),
    (["--fps", "nan"], "--fps"),
    (["--fps", "inf"], "--fps"),
    (["--fps", "thirty"], "--fps"),
    (["--fps", "+30"], "--fps"),
    # --cell-aspect H/W: 0.25 to 4
    (["--cell-aspect", "0"], "--cell-aspect"),
    (["--cell-aspect=-2"], "--cell-aspect"),
    (["--cell-aspect", "nan"], "--cell-aspect"),
    (["--cell-aspect", "inf"], "--cell-aspect"),
    (["--cell-aspect", "4.01"], "--cell-aspect"),
    (["--cell-aspect", "0.2"], "--cell-aspect"),
    # --light X,Y,Z: a direction
    (["--light", "0,0,0"], "--light"),
    (["--light", "nan,0,1"], "--light"),
    (["--light=-inf,0,0"], "--light"),
    (["--light", "-0,0,-0"], "--light"),
    (["--light", "1,0"], "--light"),
    (["--light", "x,y,z"], "--light"),
    # --projection KIND
    (["--projection", "fisheye"], "--projection"),
    (["--projection", "Perspective"], "--projection"),
    (["--projection", ""], "--projection"),
    # --colour NAME / --color NAME
    (["--colour", "plaid"], "--colour"),
    (["--color", "GRAY"], "--color"),
    (["--colour="], "--colour"),
    (["--color", "nan"], "--color"),
    (["--colour", "a" * 5000], "--colour"),
    # --frames N (with --dump): 1 to 10 million
    (["--dump", "--frames", "0"], "--frames"),
    (["--dump", "--frames=-1"], "--frames"),
    (["--dump", "--frames", "10000001"], "--frames"),
    (["--dump", "--frames", "1e3"], "--frames"),
    (["--dump", "--frames", "99999999999999999999"], "--frames"),
    # --size WxH (with --dump or --benchmark): 12x5 to 1000x1000
    (["--dump", "--size", "0x24"], "--size"),
    (["--dump", "--size", "80x0"], "--size"),
    (["--dump", "--size=-80x24"], "--size"),
    (["--dump", "--size", "1001x24"], "--size"),
    (["--dump", "--size", "80x"], "--size"),
    (["--dump", "--size", "80*24"], "--size"),
    (["--dump", "--size", "nanxnan"], "--size"),
    (["--dump", "--size", "80 x 24"], "--size"),
    (["--dump", "--size", "11x24"], "--size"),  # smaller than a terminal that shows a picture
    (["--benchmark", "5", "--size", "80x4"], "--size"),
    # --benchmark N: 1 to a million
    (["--benchmark", "0"], "--benchmark"),
    (["--benchmark=-5"], "--benchmark"),
    (["--benchmark", "1000001"], "--benchmark"),
    (["--benchmark", "1e6"], "--benchmark"),
    (["--benchmark", "inf"], "--benchmark"),
    # --ramp NAME|PATH
    (["--ramp", "no-such-ramp"], "--ramp"),
    (["--ramp", ""], "--ramp"),
    # --frame-log FILE (interactive only)
    (["--frame-log", "/nonexistent-dir/frames.log"], "--frame-log"),
    (["--frame-log", "/"], "--frame-log"),
    # --record FILE (interactive only)
    (["--record", "/nonexistent-dir/session.cast"], "--record"),
    (["--record", "/"], "--record"),
    # missing values, unknown options, stray arguments, repeats
    (["--radius"], "--radius"),
    (["--rates"], "--rates"),
    (["--bogus"], "--bogus"),
    (["-x"], "-x"),
    (["stray"], "stray"),
    (["--paused=maybe"], "--paused"),
]

# Values echoed in the message that would make it more than one line, or would write control
# bytes to the user's terminal: the message must still be one line of printable text.
ECHOED_VALUES = [
    (["--radius", "2\n3"], "--radius"),
    (["--projection", "\x1b[2J\x1b[31mred"], "--projection"),
    (["--ramp", "a\rb"], "--ramp"),
    (["--bogus\nx"], "--bogus"),
]

# An empty file name is not a file: refused like any other that cannot be opened.
EMPTY_NAMES = [
    (["--frame-log", ""], "--frame-log"),
    (["--frame-log="], "--frame-log"),
    (["--record", ""], "--record"),
    (["--record="], "--record"),
]

COMBINATIONS = [
    (["--dump", "--benchmark", "5"], "--benchmark"),
    (["--frames", "5"], "--frames"),
    (["--size", "80x24"], "--size"),
    (["--samples", "90x90", "--density", "2"], "--density"),
    (["--dump", "--frame-log", "frames.log"], "--frame-log"),
    (["--benchmark", "5", "--frame-log", "frames.log"], "--frame-log"),
    (["--dump", "--screensaver"], "--screensaver"),
    (["--dump", "-s"], "--screensaver"),
    (["--benchmark", "5", "--no-mouse"], "--no-mouse"),
    (["--dump", "--record", "session.cast"], "--record"),
    (["--list-ramps", "--record", "session.cast"], "--record"),
    # One rule: at most one mode, only the options that go with it, nothing else.
    (["--list-ramps", "--dump"], "--dump"),
    (["--list-ramps", "--benchmark", "5"], "--benchmark"),
    (["--list-ramps", "--frame-log", "frames.log"], "--frame-log"),
    (["--list-ramps", "--radius", "3"], "--radius"),
    (["--version", "extra"], "extra"),
    (["--help", "--radius", "3"], "--radius"),
    (["--version", "--help"], "--help"),
]

# Huge sizes: refused before any allocation, so quickly and in little memory.
ALLOCATION = [
    (["--dump", "--size", "1000000x1000000"], "--size"),
    (["--dump", "--size", "2147483647x2147483647"], "--size"),
    (["--benchmark", "1", "--size", "1001x1001"], "--size"),
    (["--dump", "--size", "99999999999999x1"], "--size"),
    (["--samples", "100000x100000"], "--samples"),
    (["--samples", "2001x2000"], "--samples"),  # 4,002,000: just over 4 million in all
    (["--dump", "--samples", "2147483647x2147483647"], "--samples"),
    (["--dump", "--samples", "99999999999x4"], "--samples"),
]


def ramp_files(directory):
    """(name, path, what the message must mention) for every bad ramp file."""
    def make(name, data):
        path = os.path.join(directory, name)
        with open(path, "wb") as handle:
            handle.write(data)
        return path

    os.mkdir(os.path.join(directory, "a-directory.ramp"))
    fifo = os.path.join(directory, "fifo.ramp")
    os.mkfifo(fifo)
    loop = os.path.join(directory, "loop.ramp")
    os.symlink(loop, loop)
    files = [
        ("missing", os.path.join(directory, "missing.ramp")),
        ("directory", os.path.join(directory, "a-directory.ramp")),
        ("directory without .ramp", directory),
        ("/dev/null", "/dev/null"),
        ("/dev/zero", "/dev/zero"),
        ("a FIFO", fifo),
        ("a symlink loop", loop),
        ("a path too long", os.path.join(directory, "x" * 300 + ".ramp")),
        ("empty", make("empty.ramp", b"")),
        ("only a BOM", make("bom-only.ramp", b"\xef\xbb\xbf")),
        ("only comments", make("comments.ramp", b"# nothing here\n\n   \n")),
        ("invalid UTF-8 0xff", make("ff.ramp", b"glyphs = .:\xff#\n")),
        ("a lone continuation byte", make("cont.ramp", b"glyphs = .:\x80#\n")),
        ("a truncated sequence", make("trunc.ramp", b"glyphs = .:\xe2\x96\n")),
        ("an overlong encoding", make("overlong.ramp", b"glyphs = .:\xc0\xae#\n")),
        ("an encoded surrogate", make("surrogate.ramp", b"glyphs = .:\xed\xa0\x80#\n")),
        ("past U+10FFFF", make("toobig.ramp", b"glyphs = .:\xf4\x90\x80\x80\n")),
        ("invalid UTF-8 in a comment", make("comment-ff.ramp", b"# caf\xe9\nglyphs = .:\n")),
        ("Latin-1, not UTF-8", make("latin1.ramp", b"glyphs = .:\xb0\xb1\xb2\n")),
        ("UTF-16", make("utf16.ramp", "glyphs = .:#\n".encode("utf-16"))),
        ("a NUL", make("nul.ramp", b"glyphs = .:\x00#\n")),
        ("a control character", make("ctrl.ramp", b"glyphs = .:\x01#\n")),
        ("an escape", make("esc.ramp", b"glyphs = .:\x1b[31m#\n")),
        ("DEL", make("del.ramp", b"glyphs = .:\x7f#\n")),
        ("a C1 control", make("c1.ramp", b"glyphs = .:\xc2\x85#\n")),
        ("a lone CR mid-line", make("cr.ramp", b"glyphs = .:\r#\n")),
        ("a form feed", make("ff-ctrl.ramp", b"\x0cglyphs = .:#\n")),
        ("very large (1 MiB)", make("large.ramp", b"# " + b"x" * (1 << 20) + b"\nglyphs = .:\n")),
        ("one byte over 64 KiB", make("over.ramp", b"glyphs = .:\n" + b"#" * (64 * 1024 - 12)
                                      + b"\n")),
        ("one glyph", make("one.ramp", b"glyphs = .\n")),
        ("no glyphs after =", make("none.ramp", b"glyphs =\n")),
        ("257 glyphs", make("many.ramp", ("glyphs = " + "".join(
            chr(c) for c in range(0x4E00, 0x4E00 + 257)) + "\n").encode())),
        ("a space in the glyphs", make("space.ramp", b"glyphs = .: #\n")),
        ("a tab in the glyphs", make("tab.ramp", b"glyphs = .:\t#\n")),
        ("no '='", make("noeq.ramp", b"glyphs .:#\n")),
        ("an unknown key", make("key.ramp", b"colour = red\nglyphs = .:#\n")),
        ("a bad name", make("badname.ramp", b"name = Bad Name\nglyphs = .:#\n")),
        ("an empty name", make("emptyname.ramp", b"name =\nglyphs = .:#\n")),
        ("a 65-character name", make("longname.ramp", b"name = " + b"a" * 65 + b"\nglyphs = .:\n")),
        ("a bad default name", make("Bad Stem.ramp", b"glyphs = .:#\n")),
        ("a shell script", make("script.ramp", b"#!/bin/sh\necho hello\n")),
    ]
    return files


def accepted_files(directory):
    """(name, path, glyphs) for ramp files that must be accepted and drawn."""
    def make(name, data):
        path = os.path.join(directory, name)
        with open(path, "wb") as handle:
            handle.write(data)
        return path

    return [
        ("CRLF line ends", make("crlf.ramp", b"# crlf\r\nname = crlf\r\nglyphs = .:-=\r\n"), ".:-="),
        ("a byte order mark", make("bom.ramp", b"\xef\xbb\xbfname = bom\nglyphs = .:-=\n"), ".:-="),
        ("BOM and CRLF", make("bomcrlf.ramp", b"\xef\xbb\xbfglyphs = .:o@\r\n"), ".:o@"),
        ("no final newline", make("nonl.ramp", b"glyphs = .:o@"), ".:o@"),
        ("tabs and blanks around", make("blank.ramp", b"\n \t# c\n\tglyphs\t=\t.:o@ \t\n\n"),
         ".:o@"),
        ("exactly 64 KiB", make("exact.ramp", b"glyphs = .:o@\n" + b"#" * (64 * 1024 - 15)
                                + b"\n"), ".:o@"),
        ("256 glyphs", make("max.ramp", ("glyphs = " + "".join(
            chr(c) for c in range(0x0100, 0x0100 + 256)) + "\n").encode()), None),
        ("two glyphs", make("two.ramp", b"glyphs = .@\n"), ".@"),
        ("UTF-8 glyphs", make("shades.ramp", "glyphs = \u2591\u2592\u2593\u2588\n".encode()),
         "\u2591\u2592\u2593\u2588"),
        ("a ramp name of the library's", make("classic.ramp", b"name = classic\nglyphs = ab\n"),
         "ab"),
    ]


def env_for_tty():
    env = dict(os.environ, TERM="xterm-256color", LC_ALL="C.UTF-8")
    for name in ("LINES", "COLUMNS", "DONUT_TUI_FAULT", "ESCDELAY"):
        env.pop(name, None)
    return env


def refuse(binary, args, mentions, env=None):
    """Problems with how `args` was refused (empty when it was refused well)."""
    result = run_in_pty([binary, *args], env or env_for_tty())
    problems = refusal_problems(result)
    err = result["err"]
    if not problems and mentions not in err:
        problems.append("the message does not mention %r" % mentions)
    controls = sorted({c for c in err.rstrip("\n") if ord(c) < 0x20 or 0x7F <= ord(c) < 0xA0})
    if controls:
        problems.append("control characters in the message: %r" % "".join(controls))
    return result, problems


def table_group(rows, name):
    def run(binary):
        failures = []
        for args, mentions in rows:
            result, problems = refuse(binary, args, mentions)
            line = "%-50s -> %s" % (" ".join(repr(a) if not a.isprintable() or " " in a or not a
                                              else a for a in args)[:50],
                                    result["err"].strip()[:110].replace("\n", "\\n")
                                    .replace("\r", "\\r").replace("\x1b", "\\e"))
            print(("FAIL " if problems else "ok   ") + line)
            if problems:
                failures.append("%r: %s" % (args, "; ".join(problems)))
        print("%s: %d of %d refused cleanly" % (name, len(rows) - len(failures), len(rows)))
        check(not failures, "%d of %d bad command lines not refused cleanly:\n  %s"
              % (len(failures), len(rows), "\n  ".join(failures)))
    return run


def output_files(option):
    """OPTION (--frame-log, --record) naming anything but a regular file is refused before the
    terminal is touched, with exit status 2 and what the path is: a FIFO with no reader (whose
    open would hang), a FIFO with one, /dev/full (where every write fails), /dev/null, /dev/tty,
    a directory."""
    return lambda binary: case_output_files(binary, option)


def case_output_files(binary, option):
    failures = []
    with tempfile.TemporaryDirectory(prefix="donut-rel-output-file-") as directory:
        fifo = os.path.join(directory, "fifo")
        os.mkfifo(fifo)
        rows = [(fifo, "a FIFO", False), (fifo, "a FIFO", True),
                ("/dev/full", "a character device", False),
                ("/dev/null", "a character device", False),
                ("/dev/tty", "a character device", False), (directory, "a directory", False)]
        for path, kind, reader in rows:
            reading = os.open(fifo, os.O_RDONLY | os.O_NONBLOCK) if reader else None
            try:
                result, problems = refuse(binary, [option, path], kind)
            finally:
                if reading is not None:
                    os.close(reading)
            if result["rc"] != 2:
                problems.append("exit status %s, want 2" % result["rc"])
            what = path + (" (with a reader)" if reader else "")
            print(("FAIL " if problems else "ok   ") + "%-40s -> %s" % (what, result["err"].strip()))
            if problems:
                failures.append("%s: %s" % (what, "; ".join(problems)))
    check(not failures, "%d of %d %s files not refused cleanly:\n  %s"
          % (len(failures), len(rows), option, "\n  ".join(failures)))


# Bad config files (at $XDG_CONFIG_HOME/donut-tui/config.toml): (what, content, what the
# message must say after "config file 'PATH'").
CONFIG_FILES = [
    ("an unknown key", b"radius = 3\nradus = 4\n", ", line 2: unknown key 'radus'"),
    ("a line without =", b"radius 3\n", ", line 1: a key without = and a value after it (found '3'); write key = value"),
    ("a section", b"[donut]\nradius = 3\n", ", line 1: sections"),
    ("an inline table", b"mode = { name = \"half\" }\n",
     ", line 1: 'mode' is an inline table ({...}), which no key takes"),
    ("arrays nested deep", b"rates = " + b"[" * 300 + b"\n", ", line 1: arrays nested too deep"),
    ("a date", b"fps = 2026-13-01\n", ", line 1: a date that is not one"),
    ("a bad value", b"# c\n\nfps = 0\n", ", line 3: fps 0 is out of range"),
    ("nan", b"radius = nan\n", ", line 1: radius expects a finite number"),
    ("a mode", b"dump = true\n", ", line 1: 'dump' cannot be set in a config file"),
    ("an output file", b"record = \"x.cast\"\n", ", line 1: 'record' cannot be set"),
    ("a key twice", b"mode = \"half\"\nmode = \"text\"\n", ", line 2: a key set twice; keep one"),
    ("two spellings of a key", b"colour = \"ice\"\ncolor = \"gray\"\n",
     ", line 2: 'color' is set twice"),
    ("an array left open", b"rates = [1,\n0, 0\n", ", line 2: the file ends inside a value; close"),
    ("an open string", b"colour = \"ice\n", ", line 1: a string not ended on its line"),
    ("escapes in a value", b"colour = \"\x1b[2J\x1b[31m\"\n", ", line 1: a string not ended on its line, or a control"),
    ("escaped escapes", b"colour = \"\\u001b[2J\"\n", ", line 1: colour '\\x1b[2J' is unknown"),
    ("a NUL", b"radius = 3\x00\n", ", line 1: a number that is not one"),
    ("invalid UTF-8", b"projection = \"\xff\"\n", ", line 1: text that is not UTF-8; save"),
    ("a lone CR", b"radius = 3\rfps = 4\r", ", line 1: a carriage return without a line feed"),
    ("a string for a number", b"fps = \"30\"\n", ", line 1: fps expects a number"),
    ("samples and density", b"samples = \"90x90\"\ndensity = 2\n", ", line 1: samples sets"),
    ("an unknown ramp", b"ramp = \"no-such-ramp\"\n", ", line 1: ramp 'no-such-ramp' is neither"),
    ("too large", b"# " + b"x" * (64 * 1024) + b"\n", " is larger than 64 KiB"),
]


def case_config_files(binary):
    """Bad config files are refused before the terminal is touched: one line naming the file and
    the line, exit status 2. So is --config naming a missing file, a directory, a FIFO (whose
    open must not hang) or a device."""
    failures = []
    with tempfile.TemporaryDirectory(prefix="donut-rel-config-") as directory:
        path = os.path.join(directory, "donut-tui", "config.toml")
        os.mkdir(os.path.dirname(path))
        env = dict(env_for_tty(), XDG_CONFIG_HOME=directory)
        env.pop("NO_COLOR", None)
        for what, content, says in CONFIG_FILES:
            with open(path, "wb") as handle:
                handle.write(content)
            result, problems = refuse(binary, [], "config file '%s'%s" % (path, says), env)
            if result["rc"] != 2:
                problems.append("exit status %s, want 2" % result["rc"])
            print(("FAIL " if problems else "ok   ") + "%-26s -> %s"
                  % (what, result["err"].strip()[:110].replace(directory, "DIR")))
            if problems:
                failures.append("%s: %s" % (what, "; ".join(problems)))
        os.remove(path)
        fifo = os.path.join(directory, "fifo.toml")
        os.mkfifo(fifo)
        for what, target, says in (("missing", os.path.join(directory, "missing.toml"),
                                    "No such file or directory"),
                                   ("a directory", directory, "is a directory"),
                                   ("a FIFO", fifo, "is not a regular file"),
                                   ("/dev/null", "/dev/null", "is not a regular file")):
            result, problems = refuse(binary, ["--config", target],
                                      "config file '%s'" % target, env)
            if not problems and says not in result["err"]:
                problems.append("the message does not say %r" % says)
            if result["rc"] != 2:
                problems.append("exit status %s, want 2" % result["rc"])
            print(("FAIL " if problems else "ok   ") + "--config %-17s -> %s"
                  % (what, result["err"].strip()[:110].replace(directory, "DIR")))
            if problems:
                failures.append("--config %s: %s" % (what, "; ".join(problems)))
    check(not failures, "%d bad config files not refused cleanly:\n  %s"
          % (len(failures), "\n  ".join(failures)))


def case_ramp_files(binary):
    with tempfile.TemporaryDirectory(prefix="donut-rel-bad-ramps-") as directory:
        files = ramp_files(directory)
        failures = []
        for what, path in files:
            for mode in ([], ["--dump"]):
                result, problems = refuse(binary, [*mode, "--ramp", path], "ramp")
                if problems:
                    failures.append("%s (%s): %s" % (what, " ".join(mode) or "interactive",
                                                     "; ".join(problems)))
            print(("FAIL " if problems else "ok   ") + "%-28s -> %s"
                  % (what, result["err"].strip()[:120].replace(directory, "DIR")))
        print("ramp files: %d of %d refused cleanly (each interactive and with --dump)"
              % (len(files) - len({f.split(" (")[0] for f in failures}), len(files)))
        check(not failures, "%d bad ramp runs not refused cleanly:\n  %s"
              % (len(failures), "\n  ".join(failures)))


# The address space the refusals must fit in: --version runs in 8 MiB, a 1000x1000 frame does
# not fit in 16 MiB, so a refusal that allocated the frame or the samples first would fail.
REFUSAL_ADDRESS_SPACE = 16 << 20


def case_allocation(binary):
    """Huge sizes are refused before anything is allocated: within an address space limit too
    small for even the largest size that is allowed."""
    control = run_in_pty([binary, "--dump", "--size", "1000x1000"], env_for_tty(),
                         address_space=REFUSAL_ADDRESS_SPACE)
    check(control["rc"] != 0, "the control run (--dump --size 1000x1000, allowed) succeeded in "
          "%d MiB of address space, so this limit would not catch an allocation; lower it"
          % (REFUSAL_ADDRESS_SPACE >> 20))
    # Running out is said as such, in one line: not an "internal error: std::bad_alloc".
    out_of_memory = refusal_problems(control, want_rc=1)
    if "out of memory" not in control["err"]:
        out_of_memory.append("the message does not say out of memory: %r" % control["err"])
    check(not out_of_memory, "the control run: " + "; ".join(out_of_memory))
    failures = []
    for args, mentions in ALLOCATION:
        result = run_in_pty([binary, *args], env_for_tty(), address_space=REFUSAL_ADDRESS_SPACE)
        problems = refusal_problems(result)
        if not problems and mentions not in result["err"]:
            problems.append("the message does not mention %r (out of memory first?)" % mentions)
        print(("FAIL " if problems else "ok   ") + "%-42s %4.0f ms in %d MiB -> %s"
              % (" ".join(args), result["seconds"] * 1000, REFUSAL_ADDRESS_SPACE >> 20,
                 result["err"].strip()[:90]))
        if problems:
            failures.append("%r: %s" % (args, "; ".join(problems)))
    check(not failures, "\n  ".join(failures))


def case_accepted(binary):
    with tempfile.TemporaryDirectory(prefix="donut-rel-good-ramps-") as directory:
        failures = []
        for what, path, glyphs in accepted_files(directory):
            run = subprocess.run([binary, "--dump", "--size", "40x12", "--ramp", path],
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=10,
                                 env=env_for_tty())
            out = run.stdout.decode("utf-8", "replace")
            rows = out.split("\n")
            problems = []
            if run.returncode != 0 or run.stderr:
                problems.append("exit %d, stderr %r" % (run.returncode, run.stderr[:200]))
            elif len(rows) != 13 or rows[-1] != "" or any(len(r) != 40 for r in rows[:-1]):
                problems.append("not 12 rows of 40 cells")
            else:
                used = {c for c in out if c not in " \n"}
                if not used:
                    problems.append("nothing drawn")
                if glyphs is not None and not used <= set(glyphs):
                    problems.append("glyphs %r outside the ramp %r" % ("".join(sorted(used)),
                                                                       glyphs))
            listing = subprocess.run([binary, "--list-ramps", "--ramp", path],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=10)
            if listing.returncode != 0 or path.encode() not in listing.stdout:
                problems.append("--list-ramps --ramp FILE does not list it: %r"
                                % (listing.stderr or listing.stdout)[:200])
            print(("FAIL " if problems else "ok   ") + what)
            if problems:
                failures.append("%s: %s" % (what, "; ".join(problems)))
        check(not failures, "ramp files that must be accepted:\n  " + "\n  ".join(failures))


CASES = {
    "options": table_group(OPTIONS, "options"),
    "combinations": table_group(COMBINATIONS, "combinations"),
    "echoed_values": table_group(ECHOED_VALUES, "echoed values"),
    "empty_names": table_group(EMPTY_NAMES, "empty names"),
    "allocation": case_allocation,
    "frame_log_files": output_files("--frame-log"),
    "record_files": output_files("--record"),
    "config_files": case_config_files,
    "ramp_files": case_ramp_files,
    "accepted": case_accepted,
}

if __name__ == "__main__":
    sys.exit(run_cases(CASES, sys.argv, __doc__))
