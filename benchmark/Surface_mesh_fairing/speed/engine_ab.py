#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The before/after table of engine_ab.sh from its JSON files (argument: their folder)."""
import glob
import json
import os
import sys

folder = sys.argv[1]
runs = {}
for f in sorted(glob.glob(os.path.join(folder, "*.json"))):
    j = json.load(open(f))
    runs.setdefault(j["mesh"], {}).setdefault(j["label"], []).append(j)

rows = [("default {1,1}", "default"), ("curvature {1,0}", "curvature"), ("irregularity {0,1}", "irregularity")]


def best(js, key):
    return min(j[key] for j in js)


print("# Engine before/after (issue 11)\n")
before = os.environ.get("SMF_BEFORE", "an older checkout's headers")
after = os.environ.get("SMF_AFTER", "this checkout")
print(f"engine_cost, before ({before}) and after ({after}) in turns in one session; per mesh the best "
      "of the rounds of each binary. ns/V: sequential CPU time, 2 threads wall time; × floor: over the floor "
      "of the same binary's run. One-time: a call's cost besides its iterations, in curvature iterations.\n")
print("| mesh | V | quantity | before | after | after / before |")
print("|---|--:|---|--:|--:|--:|")
for mesh, by in runs.items():
    b, a = by.get("before", []), by.get("after", [])
    if not b or not a:
        continue
    v = b[0]["vertices"]
    fb, fa = best(b, "floor_seq"), best(a, "floor_seq")
    print(f"| {mesh} | {v:,} | floor (ns/V) | {fb:.1f} | {fa:.1f} | {fa / fb:.2f} |")
    for label, key in rows:
        for suffix, what in (("_seq", ""), ("_nosafety_seq", ", no safety")):
            xb, xa = best(b, key + suffix), best(a, key + suffix)
            print(f"| {mesh} | {v:,} | {label}{what}: ns/V (× floor) | {xb:.0f} ({xb / fb:.1f}×) | "
                  f"{xa:.0f} ({xa / fa:.1f}×) | {xa / xb:.2f} |")
    for label, key in rows:
        sb = best(b, key + "_seq") / best(b, key + "_nosafety_seq")
        sa = best(a, key + "_seq") / best(a, key + "_nosafety_seq")
        print(f"| {mesh} | {v:,} | {label}: safety on / off | {sb:.2f} | {sa:.2f} | |")
    cb = best(b, "curvature_seq")
    ca = best(a, "curvature_seq")
    ob, oa = best(b, "one_time_seq"), best(a, "one_time_seq")
    print(f"| {mesh} | {v:,} | one-time (curvature iterations) | {ob / cb:.1f} | {oa / ca:.1f} | |")
    for label, key in rows[:2]:
        pb = best(b, key + "_seq") / best(b, key + "_par")
        pa = best(a, key + "_seq") / best(a, key + "_par")
        print(f"| {mesh} | {v:,} | {label}: 2 threads speed-up | {pb:.2f} | {pa:.2f} | |")
    hb, ha = best(b, "heap_B_per_V"), best(a, "heap_B_per_V")
    print(f"| {mesh} | {v:,} | extra heap, peak (B/V) | {hb:.0f} | {ha:.0f} | {ha / hb:.2f} |")
