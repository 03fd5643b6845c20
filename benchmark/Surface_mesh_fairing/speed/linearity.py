#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The linearity table of linearity.sh from its JSON files (argument: their folder)."""
import glob
import json
import os
import statistics
import sys

keys = [("default {1,1}", "default_seq"), ("curvature {1,0}", "curvature_seq"), ("irregularity {0,1}", "irregularity_seq")]
# Per mesh, in the order of the files, the best of the rounds (the least disturbed on a shared machine).
by_mesh = {}
for f in sorted(glob.glob(os.path.join(sys.argv[1], "*.json"))):
    j = json.load(open(f))
    best = by_mesh.setdefault(j["mesh"], dict(j))
    for k in ["floor_seq"] + [k for _, k in keys]:
        best[k] = min(best[k], j[k])
runs = list(by_mesh.values())


print("# Engine linearity (issue 11)\n")
print("engine_cost --sequential, one process per mesh and round: sequential CPU time per iteration in ns per "
      "vertex (best of the repetitions and rounds). Δ: the mesh's ns/V over the median of all meshes, minus 1; the target is "
      "±10 % from 10k to 2.5M triangles, subdivided meshes included. The floor runs in the mesh's own vertex "
      "order, fair_mesh() in its Morton order.\n")
medians = {k: statistics.median(r[k] for r in runs) for _, k in keys}
print("| mesh | V | floor ns/V | " + " | ".join(f"{label} ns/V (Δ)" for label, _ in keys) + " |")
print("|---|--:|--:|" + "--:|" * len(keys))
for r in runs:
    cells = " | ".join(f"{r[k]:.0f} ({100 * (r[k] / medians[k] - 1):+.0f} %)" for _, k in keys)
    print(f"| {r['mesh']} | {r['vertices']:,} | {r['floor_seq']:.1f} | {cells} |")
print()
for label, k in keys:
    lo, hi = min(r[k] for r in runs), max(r[k] for r in runs)
    print(f"- {label}: {lo:.0f} to {hi:.0f} ns/V, max / min {hi / lo:.2f}, "
          f"{100 * (lo / medians[k] - 1):+.0f} % to {100 * (hi / medians[k] - 1):+.0f} % of the median")
