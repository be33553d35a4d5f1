#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""cli.model.*: --model FILE through the real program.

usage: model_check.py DONUT_TUI SOURCE_DIR CASE

CASE shipped: every model in assets/models draws something with --dump, in text and braille,
and not the torus. Any other CASE is a bad file (see BAD below): exit status 2, nothing on
stdout, one line on stderr naming the file and what is wrong with it.
"""
import os
import struct
import subprocess
import sys
import tempfile


def stl(triangles, count=None):
    data = b" " * 80 + struct.pack("<I", len(triangles) if count is None else count)
    for t in triangles:
        data += struct.pack("<12fH", 0, 0, 0, *t, 0)
    return data


GOOD = (0, 0, 0, 1, 0, 0, 0, 1, 0)
# name, content (None: not made), what the message must say
BAD = {
    "missing": (None, "no such file; check the path"),
    "empty": (b"", "is empty"),
    "truncated": (stl([GOOD] * 4)[:-70], "not a model the importer can read"),
    "junk": (bytes((i * 7919 + 13) % 251 for i in range(3000)), "not in a format the importer knows"),
    "degenerate": (stl([(0, 0, 0, 1, 1, 1, 2, 2, 2)] * 3), "no triangle with any area in it"),
    "nan": (stl([(0, 0, 0, float("nan"), 0, 0, 0, 1, 0)]), "not a finite number"),
    "too_big": (b"solid", "larger than the limit of 256 MB"),
    "too_many": (b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                 b"property float z\nelement face 6000000\n"
                 b"property list uchar int vertex_indices\nend_header\n",
                 "more than the limit of 5000000"),
}
EXTENSION = {"junk": ".bin", "truncated": ".stl", "degenerate": ".stl", "nan": ".stl", "too_big": ".stl",
             "too_many": ".ply"}


def run(program, *args):
    return subprocess.run([program, *args], capture_output=True, timeout=120)


def shipped(program, source):
    folder = os.path.join(source, "assets", "models")
    models = sorted(f for f in os.listdir(folder) if f != "LICENSE")
    assert len(models) >= 3, models
    for mode in ("text", "braille"):
        torus = run(program, "--dump", "--size", "60x20", "--mode", mode).stdout
        for model in models:
            result = run(program, "--model", os.path.join(folder, model), "--dump", "--size",
                         "60x20", "--mode", mode)
            assert result.returncode == 0, (model, result.stderr)
            picture = result.stdout.decode()
            drawn = sum(1 for c in picture if not c.isspace())
            assert drawn > 40, (model, mode, picture)
            assert result.stdout != torus, (model, mode, "drew the torus")
            print(f"{model} in {mode}: {drawn} cells drawn")


def bad(program, case):
    content, expected = BAD[case]
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, case + EXTENSION.get(case, ".obj"))
        if content is not None:
            with open(path, "wb") as out:
                out.write(content)
            if case == "too_big":
                os.truncate(path, 256 * 1024 * 1024 + 1)  # sparse
        result = run(program, "--model", path, "--dump")
    err = result.stderr.decode()
    assert result.returncode == 2, (case, result.returncode, err)
    assert result.stdout == b"", (case, result.stdout[:200])
    assert err.count("\n") == 1, (case, err)
    assert err.startswith(f"donut-tui: model file '{path}': "), (case, err)
    assert expected in err, (case, expected, err)
    print(err.strip())


def main():
    program, source, case = sys.argv[1:4]
    shipped(program, source) if case == "shipped" else bad(program, case)


if __name__ == "__main__":
    main()
