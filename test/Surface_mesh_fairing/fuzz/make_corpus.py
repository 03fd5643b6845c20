#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the seed corpus of fuzz_fair_mesh into corpus/ (next to this script).

Each seed is an ASCII OFF file followed by 4 parameter bytes (see
decode_parameters() in fuzz_fair_mesh.cpp). The default trailer "+4@@" means:
k_max 4, schedule {1, 1}, lambda 0.3, lambda_u 0.1, default theta_mov,
use_safety_constraints on, vertices 6, 14, ... constrained. "+4 !" (on
noisy_patch_unsafe.off) turns the safety constraints off and constrains the
vertices 0, 5, 8, 13, ...
"""
import math
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "corpus")
TRAILER = "+4@@"


def off(vertices, faces, header="OFF", comment=None):
    lines = []
    if comment:
        lines.append("# " + comment)
    lines.append(header)
    lines.append("%d %d 0" % (len(vertices), len(faces)))
    for v in vertices:
        lines.append(" ".join(c if isinstance(c, str) else repr(float(c)) for c in v))
    for f in faces:
        lines.append(" ".join(str(x) for x in [len(f)] + list(f)))
    return "\n".join(lines) + "\n"


def grid(n, z):
    v, f = [], []
    for j in range(n + 1):
        for i in range(n + 1):
            x, y = -1 + 2 * i / n, -1 + 2 * j / n
            v.append((x, y, z(i, j)))
    idx = lambda i, j: j * (n + 1) + i
    for j in range(n):
        for i in range(n):
            a, b, c, d = idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)
            if (i + j) % 2 == 0:
                f += [(a, b, c), (a, c, d)]
            else:
                f += [(a, b, d), (b, c, d)]
    return v, f


def main():
    os.makedirs(OUT, exist_ok=True)
    rng = random.Random(1)
    seeds = {}
    s = 1 / math.sqrt(3)
    seeds["tetrahedron.off"] = off([(s, s, s), (s, -s, -s), (-s, s, -s), (-s, -s, s)],
                                   [(0, 1, 2), (0, 2, 3), (0, 3, 1), (1, 3, 2)], comment="closed tetrahedron")
    v, f = grid(2, lambda i, j: 0.3 if (i, j) == (1, 1) else 0.0)
    seeds["open_square.off"] = off(v, f, comment="open square, one inner vertex")
    v, f = grid(4, lambda i, j: rng.gauss(0, 0.05))
    seeds["noisy_patch.off"] = off(v, f, comment="noisy open 4x4 patch")
    seeds["quad.off"] = off([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)], [(0, 1, 2, 3)],
                            comment="a quad: not a triangle mesh")
    ring = [(0, 0, 0)] + [(k, 0, 0) for k in range(1, 7)]
    seeds["degenerate_fan.off"] = off(ring, [(0, k, k % 6 + 1) for k in range(1, 7)],
                                      comment="closed fan whose vertices are colinear")
    seeds["octahedron_4off.off"] = off(
        [(2, 0, 0, 2), (-1, 0, 0, 1), (0, 1, 0, 1), (0, -3, 0, 3), (0, 0, 1, 1), (0, 0, -0.5, 0.5)],
        [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)],
        header="4OFF", comment="octahedron in homogeneous coordinates")
    seeds["infinite_coordinate.off"] = off([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, "1e999")],
                                           [(0, 1, 2), (0, 2, 3), (0, 3, 1), (1, 3, 2)],
                                           comment="tetrahedron with an infinite coordinate")
    seeds["nonmanifold_edge.off"] = off([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1)],
                                        [(0, 1, 2), (1, 0, 3), (0, 1, 4)],
                                        comment="three triangles on one edge")
    seeds["isolated_vertex.off"] = off([(0, 0, 0), (1, 0, 0), (0, 1, 0), (5, 5, 5)], [(0, 1, 2)],
                                       comment="one triangle and an isolated vertex")
    trailers = {name: TRAILER for name in seeds}
    seeds["noisy_patch_unsafe.off"] = seeds["noisy_patch.off"]
    trailers["noisy_patch_unsafe.off"] = "+4 !"
    for name, text in seeds.items():
        with open(os.path.join(OUT, name), "w", newline="\n") as fh:
            fh.write(text + trailers[name])


if __name__ == "__main__":
    main()
