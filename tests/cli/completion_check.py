#!/usr/bin/python3
"""The bash completion against the program: sourced in bash with Debian's bash-completion, it
completes every option --help lists, and the values of the options that take a name.

Usage: completion_check.py BINARY COMPLETION_SCRIPT

Each completion runs in a fresh bash, with COMP_WORDS split as bash splits a command line
(COMP_WORDBREAKS makes "=" a word of its own), from a scratch directory holding a ramp file, a
config file and a subdirectory, so that file completion has something to offer.
"""

import os
import re
import shlex
import subprocess
import sys
import tempfile

BASH_COMPLETION = "/usr/share/bash-completion/bash_completion"
SKIPPED = 77


def command_line(words):
    """The line as typed: "=" joins an option and its value."""
    return " ".join(words).replace(" = ", "=")


def complete(script, words, cwd):
    """What bash offers for the last of `words` (the binary first)."""
    program = """
source %s
source %s
COMP_WORDS=(%s)
COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
COMP_LINE=%s
COMP_POINT=${#COMP_LINE}
COMPREPLY=()
_donut_tui "${COMP_WORDS[0]}" "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD-1]}"
printf '%%s\\n' "${COMPREPLY[@]}"
""" % (shlex.quote(BASH_COMPLETION), shlex.quote(script), " ".join(shlex.quote(w) for w in words),
       shlex.quote(command_line(words)))
    done = subprocess.run(["bash", "--norc", "--noprofile", "-c", program], cwd=cwd,
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=30)
    if done.returncode != 0 or done.stderr:
        raise SystemExit("bash failed on %r: %s" % (words, done.stderr.decode()))
    return {line for line in done.stdout.decode().split("\n") if line}


def help_options(binary):
    out = subprocess.run([binary, "--help"], stdout=subprocess.PIPE, check=True,
                         timeout=10).stdout.decode().partition("Keys while it runs")[0]
    names = set()
    for line in out.splitlines():
        match = re.match(r"^  (-\S+)", line)
        if match:
            names.update(match.group(1).split(","))
    return names


def ramp_names(binary):
    out = subprocess.run([binary, "--list-ramps"], stdout=subprocess.PIPE, check=True,
                         timeout=10).stdout.decode()
    return {line.split()[0] for line in out.splitlines() if line.strip()}


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    binary, script = os.path.abspath(argv[1]), os.path.abspath(argv[2])
    if not os.path.exists(BASH_COMPLETION):
        print("SKIP: %s not found (Debian: bash-completion)" % BASH_COMPLETION)
        return SKIPPED
    options = help_options(binary)
    ramps = ramp_names(binary)
    expectations = [
        # (words, exactly what bash must offer)
        (["--"], {o for o in options if o.startswith("--")}),
        (["-"], options),
        (["--co"], {"--config", "--colour", "--color"}),
        (["--mode", ""], {"text", "half", "quadrant", "sextant", "braille"}),
        (["--mode", "=", "b"], {"braille"}),
        (["--mode", "s"], {"sextant"}),
        (["--colour", ""], {"off", "gray", "amber", "ice", "fire", "green", "ansi"}),
        (["--color", "i"], {"ice"}),
        (["--projection", ""], {"perspective", "orthographic"}),
        (["--light", ""], {"front", "above", "upper-left", "right", "behind"}),
        (["--light", "=", "u"], {"upper-left"}),
        # The ramps from --list-ramps, and .ramp files and directories from here.
        (["--ramp", ""], ramps | {"mine.ramp", "sub"}),
        (["--ramp", "mi"], {"mine.ramp"}),
        (["--config", ""], {"mine.ramp", "my.toml", "sub"}),
        (["--frame-log", "my"], {"my.toml"}),
        # Numbers, lists and sizes: nothing to offer (not even file names).
        (["--radius", ""], set()),
        (["--rates", ""], set()),
        (["--size", ""], set()),
        (["--paused", "--ra"], {"--radius", "--ramp", "--rates"}),
    ]
    problems = []
    if len(options) < 30 or len(ramps) < 3:
        problems.append("read only %d options and %d ramps" % (len(options), len(ramps)))
    with tempfile.TemporaryDirectory(prefix="donut-completion-") as directory:
        for name in ("mine.ramp", "my.toml"):
            open(os.path.join(directory, name), "w").close()
        os.mkdir(os.path.join(directory, "sub"))
        for words, expected in expectations:
            got = complete(script, [binary, *words], directory)
            line = "donut-tui " + command_line(words) + "<TAB>"
            print("%-30s -> %s" % (line, " ".join(sorted(got))))
            if got != expected:
                problems.append("%s: offers %s, want %s" % (line, sorted(got), sorted(expected)))
    if problems:
        print("\n".join(problems))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
