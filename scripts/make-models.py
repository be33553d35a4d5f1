#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes the small models in assets/models/, which the project made itself (MIT, see LICENSE
there): a faceted gem (OBJ, with a normal per facet), a low-poly rocket (binary STL) and a lumpy
asteroid (ASCII PLY, no normals: donut-tui computes smooth ones). Deterministic: running it
again writes the same bytes.

usage: scripts/make-models.py [OUTPUT_DIR]   (default: assets/models beside this script)
"""
import math
import os
import struct
import sys


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def unit(v):
    size = math.sqrt(sum(c * c for c in v))
    return tuple(c / size for c in v)


def face_normal(points, tri):
    a, b, c = (points[i] for i in tri)
    return unit(cross(sub(b, a), sub(c, a)))


def ring(count, radius, z, turn=0.0):
    return [(radius * math.cos(2 * math.pi * (k + turn) / count),
             radius * math.sin(2 * math.pi * (k + turn) / count), z) for k in range(count)]


def band(first, second, count):
    """Quads between two rings of `count` points starting at indices first and second."""
    tris = []
    for k in range(count):
        a, b = first + k, first + (k + 1) % count
        c, d = second + (k + 1) % count, second + k
        tris += [(a, b, c), (a, c, d)]
    return tris


def fan(centre, first, count):
    return [(centre, first + k, first + (k + 1) % count) for k in range(count)]


def outward(points, tris):
    """Each triangle of a convex part wound counterclockwise seen from outside."""
    centre = tuple(sum(c) / len(points) for c in zip(*points))
    oriented = []
    for t in tris:
        a, b, c = (points[i] for i in t)
        middle = tuple((p + q + r) / 3 for p, q, r in zip(a, b, c))
        facing = sum(n * d for n, d in zip(cross(sub(b, a), sub(c, a)), sub(middle, centre)))
        oriented.append(t if facing > 0 else (t[0], t[2], t[1]))
    return oriented


def gem():
    """A brilliant of 8 sides: table, crown, girdle, pavilion down to the culet."""
    sides = 8
    points = [(0.0, 0.0, 0.62)]                       # the table's centre
    points += ring(sides, 0.55, 0.62, 0.5)            # the table
    points += ring(sides, 1.0, 0.25)                  # the girdle, top
    points += ring(sides, 1.0, 0.15)                  # the girdle, bottom
    points.append((0.0, 0.0, -0.9))                   # the culet
    tris = fan(0, 1, sides) + band(1, 1 + sides, sides) + band(1 + sides, 1 + 2 * sides, sides)
    tris += fan(len(points) - 1, 1 + 2 * sides, sides)
    return points, outward(points, tris)


def rocket():
    """A body of 10 sides, a nose cone, a nozzle and three fins, each part closed."""
    sides = 10
    points, tris = [], []

    def add(part_points, part_tris):
        base = len(points)
        points.extend(part_points)
        tris.extend(tuple(base + i for i in t) for t in outward(part_points, part_tris))

    body = [(0.0, 0.0, -1.0)] + ring(sides, 0.3, -1.0) + ring(sides, 0.3, 0.6) + [(0.0, 0.0, 1.3)]
    body_tris = fan(0, 1, sides) + band(1, 1 + sides, sides) + fan(len(body) - 1, 1 + sides, sides)
    add(body, body_tris)
    for k in range(3):
        angle = 2 * math.pi * k / 3
        c, s = math.cos(angle), math.sin(angle)

        def place(r, t, z):
            return (r * c - t * s, r * s + t * c, z)

        w = 0.03
        fin = [place(0.25, -w, -1.05), place(0.75, -w, -1.2), place(0.75, -w, -0.85),
               place(0.25, -w, -0.3), place(0.25, w, -1.05), place(0.75, w, -1.2),
               place(0.75, w, -0.85), place(0.25, w, -0.3)]
        quads = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
        add(fin, [t for q in quads for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))])
    return points, tris


def asteroid():
    """An icosahedron split twice, its points pushed in and out by a few fixed waves."""
    g = (1 + math.sqrt(5)) / 2
    points = [unit(p) for p in [(-1, g, 0), (1, g, 0), (-1, -g, 0), (1, -g, 0), (0, -1, g), (0, 1, g),
                                (0, -1, -g), (0, 1, -g), (g, 0, -1), (g, 0, 1), (-g, 0, -1), (-g, 0, 1)]]
    tris = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
            (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
            (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(2):
        middle = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in middle:
                middle[key] = len(points)
                points.append(unit(tuple((p + q) / 2 for p, q in zip(points[a], points[b]))))
            return middle[key]

        split = []
        for a, b, c in tris:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            split += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        tris = split
    tris = outward(points, tris)

    def lump(p):
        x, y, z = p
        r = 1 + 0.12 * math.sin(3 * x + 1) * math.cos(2 * y) + 0.08 * math.sin(5 * z + 2 * x)
        return (r * x, 0.8 * r * y, 0.9 * r * z)

    return [lump(p) for p in points], tris


def write_obj(path, points, tris):
    with open(path, "w", newline="\n") as out:
        out.write("# A faceted gem, made by scripts/make-models.py (MIT, see LICENSE)\n")
        for p in points:
            out.write("v " + " ".join(f"{c:.5f}" for c in p) + "\n")
        for t in tris:
            out.write("vn " + " ".join(f"{c:.5f}" for c in face_normal(points, t)) + "\n")
        for k, t in enumerate(tris):
            out.write("f " + " ".join(f"{i + 1}//{k + 1}" for i in t) + "\n")


def write_stl(path, points, tris):
    with open(path, "wb") as out:
        out.write(b"A low-poly rocket, made by scripts/make-models.py (MIT, see LICENSE)".ljust(80))
        out.write(struct.pack("<I", len(tris)))
        for t in tris:
            out.write(struct.pack("<3f", *face_normal(points, t)))
            for i in t:
                out.write(struct.pack("<3f", *points[i]))
            out.write(b"\0\0")


def write_ply(path, points, tris):
    with open(path, "w", newline="\n") as out:
        out.write("ply\nformat ascii 1.0\n")
        out.write("comment A lumpy asteroid, made by scripts/make-models.py (MIT, see LICENSE)\n")
        out.write(f"element vertex {len(points)}\nproperty float x\nproperty float y\n"
                  f"property float z\nelement face {len(tris)}\n"
                  "property list uchar int vertex_indices\nend_header\n")
        for p in points:
            out.write(" ".join(f"{c:.5f}" for c in p) + "\n")
        for t in tris:
            out.write("3 " + " ".join(str(i) for i in t) + "\n")


def upright(points):
    """Turned a quarter about x, so that the model's z axis points up the screen (donut-tui
    looks along +z, with y up): (x, y, z) to (x, z, -y), a rotation, so windings keep."""
    return [(x, z, -y) for x, y, z in points]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    target = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "assets", "models")
    os.makedirs(target, exist_ok=True)
    points, tris = gem()
    write_obj(os.path.join(target, "gem.obj"), upright(points), tris)
    points, tris = rocket()
    write_stl(os.path.join(target, "rocket.stl"), upright(points), tris)
    write_ply(os.path.join(target, "asteroid.ply"), *asteroid())


if __name__ == "__main__":
    main()
