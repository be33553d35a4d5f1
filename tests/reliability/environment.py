#!/usr/bin/python3
"""Hostile terminals and environments: TERM unset, empty, dumb, unknown, hardcopy, too long or
without cursor addressing; stdin or stdout not a terminal; a non-UTF-8 locale; ESCDELAY.

Usage: environment.py BINARY CASE[,CASE...]|all|list

Refusals run on a bare pty (stderr on a pipe): one line starting "donut-tui: " on stderr,
nothing on stdout, exit status 2, the pty's modes untouched (not how fast). The locale and
ESCDELAY cases run in a private tmux pane.
"""

import json
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rel_lib import (SUITE, Tmux, TestFailure, check, compile_terminfo,  # noqa: E402
                     refusal_problems, run_cases, run_in_pty)

PRINTABLE_ASCII = {chr(c) for c in range(0x20, 0x7F)}
BOX_DRAWING = {chr(c) for c in range(0x2500, 0x2580)}


def base_env(**changes):
    env = dict(os.environ)
    for name in ("LINES", "COLUMNS", "ESCDELAY", "DONUT_TUI_FAULT", "TMUX"):
        env.pop(name, None)
    env.setdefault("TERM", "xterm-256color")
    for name, value in changes.items():
        if value is None:
            env.pop(name, None)
        else:
            env[name] = value
    return env


def refusal(args=(), stdin_tty=True, stdout_tty=True, **env_changes):
    def run(binary):
        result = run_in_pty([binary, *args], base_env(**env_changes), stdin_tty, stdout_tty)
        problems = refusal_problems(result, want_rc=2)
        check(not problems, "\n  ".join(problems))
        print("refused in %.2f s: %s" % (result["seconds"], result["err"].strip()))
    return run


def case_term_nocup(binary):
    """A terminal type that exists but cannot move the cursor (compiled with tic)."""
    with tempfile.TemporaryDirectory(prefix="donut-rel-terminfo-") as directory:
        compile_terminfo(directory, "rel-nocup|a printing terminal without cursor addressing,\n"
                         "\tcols#80, lines#24, bel=^G, cr=\\r, cud1=\\n, ind=\\n,\n")
        refusal(TERM="rel-nocup", TERMINFO=directory)(binary)


def case_term_hardcopy(binary):
    """A hardcopy (printing) terminal type is refused as one, not as an unknown type: one
    compiled with tic, and tty33 and lpr where the terminfo database has them."""
    with tempfile.TemporaryDirectory(prefix="donut-rel-terminfo-") as directory:
        compile_terminfo(directory, "rel-hardcopy|a printing terminal,\n"
                         "\tcols#72, hc, bel=^G, cr=\\r, ind=\\n,\n")
        terms = [("rel-hardcopy", directory)]
        terms += [(term, None) for term in ("tty33", "lpr")
                  if subprocess.run(["infocmp", term], stdout=subprocess.DEVNULL,
                                    stderr=subprocess.DEVNULL).returncode == 0]
        for term, terminfo in terms:
            result = run_in_pty([binary], base_env(TERM=term, TERMINFO=terminfo))
            problems = refusal_problems(result, want_rc=2)
            if not problems and "hardcopy" not in result["err"]:
                problems.append("the message does not say hardcopy: %r" % result["err"])
            check(not problems, "TERM=%s: %s" % (term, "\n  ".join(problems)))
            print("TERM=%s: %s" % (term, result["err"].strip()))


def case_term_too_long(binary):
    """A TERM longer than ncurses looks up (512 characters) is said to be too long, not the
    terminfo database to be missing; 512 characters are looked up as a name."""
    for length, mention in ((10000, "10000 characters long"), (513, "513 characters long"),
                            (512, "not a terminal type this system knows")):
        result = run_in_pty([binary], base_env(TERM="x" * length))
        problems = refusal_problems(result, want_rc=2)
        if not problems and mention not in result["err"]:
            problems.append("the message does not say %r: %r" % (mention, result["err"]))
        check(not problems, "a %d-character TERM: %s" % (length, "\n  ".join(problems)))
        print("%d characters: %s" % (length, result["err"].strip()))


def case_both_not_tty(binary):
    result = run_in_pty([binary], base_env(), stdin_tty=False, stdout_tty=False)
    problems = refusal_problems(result, want_rc=2)
    check(not problems, "\n  ".join(problems))


# -- locales


def shipped_ramps(binary):
    """(name, glyphs) of the ramps --list-ramps lists."""
    return SUITE.list_ramps(binary, env=base_env(LC_ALL="C.UTF-8"))


def locale_pictures(binary, locale_prefix, what):
    """In a non-UTF-8 locale: each shipped ASCII ramp, the help box and the status line in only
    printable ASCII (and the help box's line drawing, which curses draws with the terminal's own
    line characters); Tab going round the ASCII ramps only; a Unicode ramp asked for refused;
    a Unicode mode asked for falling back to text, which the status line says, and m or M
    saying why the mode stays text."""
    problems = []
    ramps = shipped_ramps(binary)
    names = [name for name, glyphs in ramps if glyphs.isascii()]
    unicode_names = [name for name, glyphs in ramps if not glyphs.isascii()]
    check(len(names) >= 2 and unicode_names, "--list-ramps lists %r" % ramps)
    listed = subprocess.run([binary, "--list-ramps"], env=base_env(**locale_env(locale_prefix)),
                            stdout=subprocess.PIPE, timeout=10).stdout
    marked = sorted(line.split()[0].decode() for line in listed.splitlines()
                    if line.endswith(b"  (needs a UTF-8 locale)"))
    if not listed.isascii() or marked != sorted(unicode_names):
        problems.append("--list-ramps under %s marks %s, not %s, or shows bytes it cannot:\n%s"
                        % (what, marked, sorted(unicode_names), listed.decode("utf-8", "replace")))
    for name in names:
        with Tmux("locale-" + name, binary) as t:
            before = t.start_wrapped(["--paused", "--ramp", name, "--angles", "0.9,0.3,0.4"],
                                     100, 30, prefix=locale_prefix)
            screen = t.wait_screen(lambda s: s.contains("ramp " + name), 5.0,
                                   "the %s ramp under %s" % (name, what))
            strange = screen.characters() - PRINTABLE_ASCII
            if strange:
                problems.append("ramp %s: %r\n%s" % (name, "".join(sorted(strange)),
                                                     screen.text()))
            if name == names[0]:
                t.type("?")
                helped = t.wait_screen(lambda s: s.contains("donut-tui keys"), 3.0, "the help")
                strange = helped.characters() - PRINTABLE_ASCII - BOX_DRAWING
                if strange:
                    problems.append("help box: %r\n%s" % ("".join(sorted(strange)),
                                                           helped.text()))
                t.type("?")
                # Tab goes round the ASCII ramps and back to the first, none of the others.
                for expected in names[1:] + names[:1]:
                    t.keys("Tab")
                    t.wait_screen(lambda s, e=expected: s.contains("ramp %-8s" % e), 3.0,
                                  "Tab to reach %s under %s" % (expected, what))
            t.type("q")
            rc, screen, after = t.restore_problems(0, before)
            if after:
                problems.append("ramp %s, after q: %s" % (name, "; ".join(after)))
    for name in unicode_names:
        result = run_in_pty([binary, "--ramp", name], base_env(**locale_env(locale_prefix)))
        refused = refusal_problems(result, want_rc=2)
        if not refused and "UTF-8" not in result["err"]:
            refused.append("the message does not name UTF-8: %r" % result["err"])
        problems.extend("--ramp %s: %s" % (name, problem) for problem in refused)
    with Tmux("locale-mode", binary) as t:
        before = t.start_wrapped(["--paused", "--mode", "braille"], 100, 30, prefix=locale_prefix)
        screen = t.wait_screen(lambda s: s.contains("text (braille needs UTF-8)"), 5.0,
                               "--mode braille under %s to fall back to text, saying so" % what)
        strange = screen.characters() - PRINTABLE_ASCII
        if strange:
            problems.append("--mode braille: %r\n%s" % ("".join(sorted(strange)), screen.text()))
        t.type("m")  # no mode but text to go to
        screen = t.wait_screen(lambda s: s.contains("the other modes need a UTF-8 locale"), 2.0,
                               "m to stay in text, saying why")
        if not screen.contains("text (braille needs UTF-8)"):
            problems.append("m: the mode is no longer said to be text\n" + screen.text())
        t.type("q")
        rc, screen, after = t.restore_problems(0, before)
        problems.extend("--mode braille, after q: " + problem for problem in after)
    for key in ("m", "M"):  # each in a session of its own: the notice lasts a few seconds
        with Tmux("locale-mode-key", binary) as t:
            before = t.start_wrapped(["--paused"], 100, 30, prefix=locale_prefix)
            t.wait_screen(lambda s: s.contains("PAUSED"), 5.0, "the start under %s" % what)
            t.type(key)
            t.wait_screen(lambda s: s.contains("the other modes need a UTF-8 locale"), 2.0,
                          "%s to say why it stays in text under %s" % (key, what))
            t.type("q")
            rc, screen, after = t.restore_problems(0, before)
            problems.extend("%s in text mode, after q: %s" % (key, problem) for problem in after)
    check(not problems, "under %s:\n%s" % (what, "\n".join(problems)))
    print("%s: %d shipped ASCII ramps and the help drawn in printable ASCII, Tab among them, "
          "%d Unicode ramps refused, braille falling back to text" % (what, len(names),
                                                                      len(unicode_names)))


def locale_env(prefix):
    """The environment changes a `env` prefix (NAME=value, -u NAME) makes."""
    changes, words = {}, list(prefix)
    while words:
        word = words.pop(0)
        if word == "-u":
            changes[words.pop(0)] = None
        else:
            key, value = word.split("=", 1)
            changes[key] = value
    return changes


def case_lc_all_c(binary):
    locale_pictures(binary, ["LC_ALL=C"], "LC_ALL=C")


def case_lang_c(binary):
    locale_pictures(binary, ["-u", "LC_ALL", "-u", "LC_CTYPE", "LANG=C"], "LANG=C")


def case_other_category_unknown(binary):
    """Only the characters come from the locale: a category donut-tui does not use naming a
    locale that is not installed (LC_TIME, LC_MESSAGES) leaves LANG=C.UTF-8 in force, so
    braille is drawn (setlocale(LC_ALL, "") would fail as a whole and leave the C locale)."""
    prefix = ["-u", "LC_ALL", "-u", "LC_CTYPE", "LANG=C.UTF-8", "LC_TIME=xx_XX.UTF-8",
              "LC_MESSAGES=xx_XX.UTF-8"]
    with Tmux("locale-other-category", binary) as t:
        before = t.start_wrapped(["--paused", "--mode", "braille"], 100, 30, prefix=prefix)
        t.wait_screen(lambda s: any(0x2801 <= ord(c) <= 0x28FF for c in s.characters()), 5.0,
                      "braille cells with LC_TIME and LC_MESSAGES naming no installed locale")
        t.type("q")
        rc, screen, after = t.restore_problems(0, before)
        check(not after, "after q: " + "; ".join(after))
    print("LC_TIME and LC_MESSAGES unknown, LANG=C.UTF-8: braille drawn")


def case_locale_not_installed(binary):
    """A UTF-8 locale asked for that is not installed: the refusal of a Unicode mode says so,
    naming the variable, besides the locale in force; the interactive run's status line says the
    same."""
    result = run_in_pty([binary, "--dump", "--mode", "braille"],
                        base_env(LC_ALL=None, LC_CTYPE=None, LANG="xx_XX.UTF-8"))
    problems = refusal_problems(result, want_rc=2)
    if "LANG='xx_XX.UTF-8' is not installed" not in result["err"]:
        problems.append("the missing locale is not named: %r" % result["err"])
    # The interactive run falls back to text, and its status line names the locale as --dump does.
    note = "LANG='xx_XX.UTF-8' is not installed here"
    with Tmux("locale-missing-status", binary) as t:
        before = t.start_wrapped(["--paused", "--mode", "braille"], 200, 30,
                                 prefix=["-u", "LC_ALL", "-u", "LC_CTYPE", "LANG=xx_XX.UTF-8"])
        t.wait_screen(lambda s: s.contains("text (braille needs UTF-8; %s)" % note), 5.0,
                      "the status line to name the missing locale as --dump does")
        t.type("q")
        rc, screen, after = t.restore_problems(0, before)
        problems.extend("the interactive run, after q: " + problem for problem in after)
    for installed in ("C", "POSIX"):
        said = run_in_pty([binary, "--dump", "--mode", "braille"],
                          base_env(LC_ALL=None, LC_CTYPE=None, LANG=installed))["err"]
        if "not installed" in said or "UTF-8 locale" not in said:
            problems.append("LANG=%s: %r" % (installed, said))
    check(not problems, "\n  ".join(problems))
    print("refused, naming it: %s" % result["err"].strip())


def case_unicode_from_config(binary):
    """Under LC_ALL=C, a Unicode ramp that a config file asks for is refused naming the file and
    the line, not the command line's option, and so is its Unicode mode by --dump (the
    interactive run falls back to text)."""
    problems = []
    with tempfile.TemporaryDirectory(prefix="donut-rel-config-") as directory:
        for line, named, runs in (
                ('ramp = "dots"', "line 2: ramp 'dots' has non-ASCII glyphs", (["--dump"], [])),
                ('mode = "braille"', "line 2: mode braille draws Unicode glyphs", (["--dump"],))):
            path = os.path.join(directory, "config.toml")
            with open(path, "w") as config:
                config.write("# donut-tui\n%s\n" % line)
            for args in runs:
                result = run_in_pty([binary, "--config", path, *args], base_env(LC_ALL="C"))
                found = refusal_problems(result, want_rc=2)
                if "config file '%s', %s" % (path, named) not in result["err"]:
                    found.append("the file's line is not named: %r" % result["err"])
                problems += ["%s %s: %s" % (line, " ".join(args), p) for p in found]
    check(not problems, "\n  ".join(problems))
    print("a config file's Unicode ramp and mode refused, naming its line")


def case_terminal_one_way(binary):
    """Standard output a terminal open only for reading (1< /dev/tty), or standard input one
    open only for writing (0> /dev/tty): refused before anything is drawn (a blank screen, or a
    program that could not read its keys)."""
    problems = []
    for flags, stream in ((dict(stdout_flags=os.O_RDONLY), "standard output"),
                          (dict(stdin_flags=os.O_WRONLY), "standard input")):
        result = run_in_pty([binary], base_env(), **flags)
        found = refusal_problems(result, want_rc=2)
        if stream not in result["err"]:
            found.append("%s is not named: %r" % (stream, result["err"]))
        problems += ["%s one way: %s" % (stream, problem) for problem in found]
    check(not problems, "\n  ".join(problems))
    print("a terminal open one way only, refused for stdin and stdout")


def case_stale_size_variables(binary):
    """LINES and COLUMNS left from another size (a shell that exports them) do not decide the
    size: the terminal's own does, after a resize too, and q leaves the whole screen scrolling
    (curses had set a scroll region of LINES rows and left it); with --record as well, whose
    header then gives the terminal's size."""
    for recording in (False, True):
        with Tmux("stale-size", binary) as t:
            cast = os.path.join(t.dir, "run.cast")
            args = ["--paused"] + (["--record", cast] if recording else [])
            before = t.start_wrapped(args, 100, 30, prefix=["LINES=10", "COLUMNS=30"])
            screen = t.wait_screen(lambda s: s.last_row.startswith("PAUSED"), 5.0,
                                   "the status line on the pane's last row, not on row 10")
            widest = max(len(row.rstrip()) for row in screen.picture())
            check(widest > 60, "the picture is %d columns wide, not the pane's 100:\n%s"
                  % (widest, screen.text()))
            t.resize(80, 24)
            t.wait_screen(lambda s: s.height == 24 and s.last_row.startswith("PAUSED"), 5.0,
                          "the status line on the last row after a resize to 80x24")
            t.resize(100, 30)  # back, for the flags to compare with those from before
            t.wait_screen(lambda s: s.height == 30 and s.last_row.startswith("PAUSED"), 5.0,
                          "the status line on the last row after a resize back to 100x30")
            t.type("q")
            rc, screen, after = t.restore_problems(0, before)
            check(not after, "after q%s: %s" % (" (--record)" if recording else "",
                                                "; ".join(after)))
            if recording:
                with open(cast) as recorded:
                    header = json.loads(recorded.readline())
                check((header["width"], header["height"]) == (100, 30),
                      "--record's header says %sx%s" % (header["width"], header["height"]))
    print("LINES=10 COLUMNS=30 in a 100x30 pane: drawn at 100x30, 80x24 and 100x30, with and "
          "without --record; restored")


def write_ramp(directory, name, glyphs):
    path = os.path.join(directory, name + ".ramp")
    with open(path, "wb") as handle:
        handle.write(b"name = " + name.encode() + b"\nglyphs = " + glyphs.encode("utf-8") + b"\n")
    return path


def case_unicode_ramp_refused_in_c(binary):
    """A ramp file with non-ASCII glyphs under LC_ALL=C: refused with one clear line before the
    terminal is touched; the same file under C.UTF-8 is drawn."""
    with tempfile.TemporaryDirectory(prefix="donut-rel-ramp-") as directory:
        path = write_ramp(directory, "shades", "\u2591\u2592\u2593\u2588")
        for locale in ({"LC_ALL": "C"}, {"LC_ALL": None, "LC_CTYPE": None, "LANG": "C"},
                       {"LC_ALL": "POSIX"}):
            result = run_in_pty([binary, "--ramp", path], base_env(**locale))
            problems = refusal_problems(result, want_rc=2)
            if "UTF-8" not in result["err"] and not problems:
                problems.append("the message does not say a UTF-8 locale is needed: %r"
                                % result["err"])
            check(not problems, "%s: %s" % (locale, "\n  ".join(problems)))
            print("%s: %s" % (locale, result["err"].strip()))
        # --dump refuses what the live program refuses: the ramp, and the modes beyond text.
        for args in (["--ramp", path], ["--ramp", "shades"], ["--mode", "braille"]):
            dumped = subprocess.run([binary, "--dump", *args], env=base_env(LC_ALL="C"),
                                    capture_output=True, text=True)
            lines = dumped.stderr.strip().splitlines()
            check(dumped.returncode == 2 and dumped.stdout == "" and len(lines) == 1 and
                  "UTF-8" in lines[0],
                  "--dump %s under LC_ALL=C: exit %d, stdout %r, stderr %r"
                  % (" ".join(args), dumped.returncode, dumped.stdout[:80], dumped.stderr))
            print("--dump %s: %s" % (" ".join(args), lines[0]))
        # Accepted and drawn where the locale is UTF-8.
        with Tmux("unicode-ok", binary) as t:
            before = t.start_wrapped(["--paused", "--ramp", path], 100, 30,
                                     prefix=["LC_ALL=C.UTF-8"])
            t.wait_donut(glyphs=set("\u2591\u2592\u2593\u2588"))
            t.type("q")
            rc, screen, problems = t.restore_problems(0, before)
            check(not problems, "the shades ramp under C.UTF-8: %s" % problems, screen)


def case_wide_glyph_refused(binary):
    """Glyphs two cells wide (CJK) cannot be one cell: refused with one line, even in UTF-8."""
    with tempfile.TemporaryDirectory(prefix="donut-rel-ramp-") as directory:
        path = write_ramp(directory, "wide", ".:\u4e2d\u6587")
        result = run_in_pty([binary, "--ramp", path], base_env(LC_ALL="C.UTF-8"))
        problems = refusal_problems(result, want_rc=2)
        check(not problems, "\n  ".join(problems))
        print(result["err"].strip())


# -- ESCDELAY


def escape_to_exit(binary, prefix, name):
    """Seconds from sending Esc to the wrapper seeing the program's exit status."""
    with Tmux(name, binary) as t:
        t.start_wrapped([], 80, 24, prefix=prefix)
        t.wait_donut()
        t.round_trip("the start")  # the program reads its keys: Esc comes alone
        sent = time.monotonic()
        t.keys("Escape")
        t.exit_code()  # fails at the harness's deadline if Esc never ends it
        elapsed = time.monotonic() - sent
        check(t.exit_code() == 0, "Esc exited %d" % t.exit_code())
        return elapsed


def case_escdelay_default(binary):
    """Without ESCDELAY, Esc quits without ncurses' own second of waiting for the rest of a
    sequence: sooner, three times out of three, than beside it with ESCDELAY=1000 (which waits
    at least that second whatever the machine's load; no wall-clock limit is held)."""
    pairs = [(escape_to_exit(binary, ["-u", "ESCDELAY"], "esc%d" % i),
              escape_to_exit(binary, ["ESCDELAY=1000"], "esc1000-%d" % i)) for i in range(3)]
    print("Esc to exit, default / ESCDELAY=1000: %s ms"
          % ", ".join("%.0f / %.0f" % (a * 1000, b * 1000) for a, b in pairs))
    check(all(b >= 0.9 for _, b in pairs), "ESCDELAY=1000 was not honoured, so this check "
          "could not fail: %s" % pairs)
    check(all(a < b for a, b in pairs), "without ESCDELAY Esc took as long as with "
          "ESCDELAY=1000: %s ms" % ", ".join("%.0f / %.0f" % (a * 1000, b * 1000)
                                             for a, b in pairs))


def case_escdelay_user(binary):
    """ESCDELAY=1500 set by the user is honoured: Esc quits after at least 1.5 s, not at once
    (an upper limit would be a limit on the machine: a wait that never ends fails at the
    harness's deadline)."""
    elapsed = escape_to_exit(binary, ["ESCDELAY=1500"], "escuser")
    print("ESCDELAY=1500: Esc to exit %.0f ms" % (elapsed * 1000))
    check(elapsed >= 1.2, "with ESCDELAY=1500 Esc took %.0f ms, want about 1500"
          % (elapsed * 1000))


def case_escdelay_bad(binary):
    """An ESCDELAY that is not a number of milliseconds (ncurses would quietly wait a second for
    Esc) is refused with one line, before the terminal is touched."""
    for value in ("abc", "-1", "1e3", "25ms", "99999999999", "2147483647"):
        result = run_in_pty([binary, "--paused"], base_env(ESCDELAY=value))
        problems = refusal_problems(result, want_rc=2)
        if "ESCDELAY" not in result["err"] and not problems:
            problems.append("the message does not name ESCDELAY: %r" % result["err"])
        check(not problems, "ESCDELAY=%r: %s" % (value, "\n  ".join(problems)))
        print("ESCDELAY=%r: %s" % (value, result["err"].strip()))
    # Said before --record empties its file.
    with tempfile.TemporaryDirectory(prefix="donut-rel-esc-") as directory:
        kept = os.path.join(directory, "kept.cast")
        with open(kept, "w") as handle:
            handle.write("the user's file\n")
        result = run_in_pty([binary, "--record", kept], base_env(ESCDELAY="abc"))
        check(result["rc"] == 2, "ESCDELAY=abc with --record: exit %r" % result["rc"])
        with open(kept) as handle:
            check(handle.read() == "the user's file\n", "ESCDELAY=abc emptied the --record file")


def case_open_files_limit(binary):
    """No descriptor left for curses to read the terminal's description (prlimit --nofile):
    one line naming the limit, exit 1, the terminal untouched; not "check TERM"."""
    with tempfile.TemporaryDirectory(prefix="donut-rel-nofile-") as directory:
        log = os.path.join(directory, "frames.log")
        # 0, 1, 2 and the frame log: four is every descriptor allowed.
        result = run_in_pty(["prlimit", "--nofile=4", binary, "--frame-log", log], base_env())
        problems = refusal_problems(result, want_rc=1)
        if "Too many open files" not in result["err"] or "TERM" in result["err"]:
            problems.append("the message does not name the limit: %r" % result["err"])
        check(not problems, "under prlimit --nofile=4: %s" % "\n  ".join(problems))
        print("prlimit --nofile=4: %s" % result["err"].strip())


def case_record_small_file_limit(binary):
    """--record under a file size limit too small for a frame (ulimit -f 0): refused with one
    line before the terminal is touched or the file created, not a run that draws nothing."""
    with tempfile.TemporaryDirectory(prefix="donut-rel-fsize-") as directory:
        cast = os.path.join(directory, "r.cast")
        result = run_in_pty(["/bin/sh", "-c", 'ulimit -f 0; exec "$0" --record "$1"', binary,
                             cast], base_env())
        problems = refusal_problems(result, want_rc=2)
        if "ulimit -f" not in result["err"] and not problems:
            problems.append("the message does not name the limit: %r" % result["err"])
        if os.path.exists(cast):
            problems.append("the recording file was created")
        check(not problems, "\n  ".join(problems))
        print(result["err"].strip())


# -- other terminal types that can run it


def case_other_terms(binary):
    """Terminal types other than tmux's own: each starts, draws, and quits with the tty modes
    and the cursor as before."""
    problems = []
    for term in ("xterm-256color", "xterm", "screen", "screen-256color", "tmux-256color",
                 "vt100", "vt220", "linux", "ansi"):
        with Tmux("term-" + term, binary) as t:
            before = t.start_wrapped(["--paused"], 100, 30, prefix=["TERM=" + term])
            try:
                t.wait_screen(lambda s: s.contains("PAUSED"), 5.0, "the status line")
            except TestFailure as failure:
                problems.append("TERM=%s: %s" % (term, str(failure).splitlines()[0]))
                continue
            t.type("q")
            # Without smcup/rmcup (vt100, linux, ansi) the picture stays on the screen, as it
            # does for every curses program there; everything else must be as before.
            rc, screen, after = t.restore_problems(0, before, contents=False)
            if after:
                problems.append("TERM=%s: %s" % (term, "; ".join(after)))
    check(not problems, "\n".join(problems))


CASES = {
    "term_unset": refusal(TERM=None),
    "term_empty": refusal(TERM=""),
    "term_dumb": refusal(TERM="dumb"),
    "term_unknown": refusal(TERM="no-such-terminal-type"),
    "term_nocup": case_term_nocup,
    "term_hardcopy": case_term_hardcopy,
    "term_too_long": case_term_too_long,
    "stdin_not_tty": refusal(stdin_tty=False),
    "stdout_not_tty": refusal(stdout_tty=False),
    "stdin_stdout_not_tty": case_both_not_tty,
    "lc_all_c": case_lc_all_c,
    "lang_c": case_lang_c,
    "other_category_unknown": case_other_category_unknown,
    "unicode_ramp_in_c": case_unicode_ramp_refused_in_c,
    "escdelay_bad": case_escdelay_bad,
    "record_small_file_limit": case_record_small_file_limit,
    "open_files_limit": case_open_files_limit,
    "wide_glyph_ramp": case_wide_glyph_refused,
    "escdelay_default": case_escdelay_default,
    "escdelay_user": case_escdelay_user,
    "other_terms": case_other_terms,
    "stale_size_variables": case_stale_size_variables,
    "locale_not_installed": case_locale_not_installed,
    "unicode_from_config": case_unicode_from_config,
    "terminal_one_way": case_terminal_one_way,
}

if __name__ == "__main__":
    sys.exit(run_cases(CASES, sys.argv, __doc__))
