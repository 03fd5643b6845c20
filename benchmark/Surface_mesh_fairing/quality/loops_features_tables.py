#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The tables of issue 10 from the JSON of the drivers loops and features in
RESULTS_DIR (loops.json, features.json): loops.md (the enclosed area and mean
radius of the boundary loops by loop size, and the targets of item 4) and
features.md (noisy CAD meshes: fair_mesh with and without feature curves
against Taubin and bilateral normal filtering, and the targets of item 6).

usage: loops_features_tables.py RESULTS_DIR [--core TEXT]
  TEXT: the core commit the numbers are for, written under the titles."""
import json
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
from smf_tables import fixed, md_table, tables_main  # noqa: E402

BUCKETS = [("3", 3, 3), ("4–7", 4, 7), ("8–19", 8, 19), ("≥ 20", 20, 10 ** 9)]
MESHES = {"rangescan": "raw range scan bun000 (reference: the input)",
          "open_bunny": "open Stanford bunny bun_zipper, σ = 0.2 E (reference: the clean bunny)"}


def mean(xs):
    return sum(xs) / len(xs)


def ratio_cells(loops):
    a = [l["area_ratio"] for l in loops]
    r = [l["radius_ratio"] for l in loops]
    return [len(loops), fixed(mean(a), 3), fixed(min(a), 3), fixed(mean(r), 3), fixed(min(r), 3),
            sum(l["degenerate_created"] for l in loops)]


def check(name, value, threshold, ok):
    return [name, value, threshold, "met" if ok else "MISSED"]


def loop_targets(r):
    """Item 4's targets on one record (20 iterations)."""
    loops = r["loops"]
    large = [l for l in loops if l["vertices"] >= 20]
    worst_area = min(loops, key=lambda l: l["area_ratio"])
    rad = max((abs(1 - l["radius_ratio"]) for l in large), default=0.)
    area = max((abs(1 - l["area_ratio"]) for l in large), default=0.)
    return [check("no loop below 0.9 of its enclosed area",
                  f"smallest {worst_area['area_ratio']:.3f} ({worst_area['vertices']} vertices)", "≥ 0.9",
                  worst_area["area_ratio"] >= 0.9),
            check("loops of ≥ 20 vertices within 2 % in radius", f"{100 * rad:.1f} % ({len(large)} loops)", "≤ 2 %",
                  rad <= 0.02),
            check("loops of ≥ 20 vertices within 4 % in area", f"{100 * area:.1f} %", "≤ 4 %", area <= 0.04),
            check("no degenerate triangle created at a loop (area < 1e-12 E², or min angle < 1°)",
                  str(r["degenerate_created"]), "0", r["degenerate_created"] == 0)]


def loops_md(d, provenance):
    text = ("# Boundary loops keep their size (issue 10, item 4)\n\n" + provenance +
            "Driver `loops` (`benchmark/Surface_mesh_fairing/quality/loops.cpp`), metrics `smf_bench/loops.h`. "
            "fair_mesh() at the package defaults (λ = 0.1, λu = 0.01), with `preserve_curve_area` (the default) "
            "and without. Each boundary loop (a border cycle of the halfedge graph, as fair_mesh() fairs it) against "
            "the same vertices of the reference: enclosed vector area |½ Σ (p_i − c) × (p_{i+1} − c)| and mean "
            "radius (mean distance to the loop's centroid c), ratios; *degenerate*: triangles with a vertex on a "
            "loop of the bucket that have an area below 1e-12 E² or a minimum angle below 1° and did not in the "
            "reference.\n\n")
    rows, targets = [], []
    for r in d["records"]:
        for label, lo, hi in BUCKETS:
            loops = [l for l in r["loops"] if lo <= l["vertices"] <= hi]
            if loops:
                rows.append([r["mesh"], r["method"], r["iterations"], label] + ratio_cells(loops))
        if r["iterations"] == 20:
            targets += [[r["mesh"], r["method"]] + t for t in loop_targets(r)]
    text += md_table(["mesh", "method", "iterations:", "loop size (vertices)", "loops:", "area mean:",
                      "area min:", "radius mean:", "radius min:", "degenerate created:"], rows)
    text += "\nMeshes: " + "; ".join(f"`{k}`: {v}" for k, v in MESHES.items()) + ".\n"
    text += "\n## Targets after 20 iterations\n\n"
    text += md_table(["mesh", "method", "target", "value", "threshold", "result"], targets)
    created = [c for r in d["records"] if r["iterations"] == 20 and r["method"] == "default" for c in r["created"]]
    if created:
        text += ("\nThe degenerate triangles created at the defaults: minimum angle " +
                 ", ".join(f"{c['min_angle_before']:.0f}° → {c['min_angle_after']:.2f}°" for c in created) +
                 " (area / E² down to " + f"{min(c['area_after'] for c in created):.1e}" + ").\n")
    return text


# ------------------------------------------------------------------ features
FAIR_FEATURES = [("clean", "fair_mesh, the clean model's sharp edges (a)"),
                 ("detected", "fair_mesh, curves of detect_feature_curves() (b)"),
                 ("none", "fair_mesh, no features (c)")]


BILATERAL = ("bilateral normal filtering", "bilateral normal filtering, repeated passes")


def best(rows, key="normal_error_deg"):
    return min(rows, key=lambda r: (r["metrics"][key], r["iterations"]))


def setting_of(r):
    if r["kind"] == "fair_cad":
        return f"presets::cad(), stopped at {r['iterations']} it."
    if r["kind"] == "fair":
        s = "λ = 0.1, λu = 0.01" if r["config"] == "paper" else "presets::noise() (λ = 0.3, λu = 0.1)"
        return f"{s}, {r['iterations']} it."
    if r["kind"] == "peer":
        return f"{r['setting']}, {r['iterations']} it."
    return "—"


def method_rows(records):
    """(label, rows of the grid) per method, in the order of the table."""
    out = [("noisy input", [r for r in records if r["kind"] == "input"])]
    for key, label in FAIR_FEATURES:
        out.append((label, [r for r in records if r["kind"] == "fair" and r["method"].endswith(": " + key)]))
    out.append(("presets::cad(), curves (b), its own stop", [r for r in records if r["kind"] == "fair_cad"]))
    for peer in ("Taubin",) + BILATERAL:
        out.append((peer, [r for r in records if r["kind"] == "peer" and r["method"] == peer]))
    return out


def features_md(d, provenance):
    text = ("# Feature curves on noisy CAD meshes (issue 10, item 6)\n\n" + provenance +
            "Driver `features` (`benchmark/Surface_mesh_fairing/quality/features.cpp`). Noise σ = 0.3 E per "
            "coordinate (seed 3), every result against the clean model: normal err = mean angle between the face "
            "normals, d/E = mean vertex-to-clean-surface distance over the clean mean edge length. Each method at "
            "its best setting (smallest normal error) over its grid: fair_mesh over 10, 20, 50, 100, 200, 400 "
            "iterations (the stop rule may end a run before) × {λ = 0.1, presets::noise()}; Taubin (λ = 0.5, "
            "μ = −0.53) over 1 … 200 iterations; bilateral normal filtering (`smf_bench/bilateral.h`, Zheng et al. "
            "2011) over σ_s ∈ {0.2, 0.35, 0.5} × normal iterations ∈ {5, 10, 20} × vertex iterations ∈ {10, 20}, "
            "as published (one pass), and in 10, 20, 40, 80 repeated passes of 1 normal and 10 vertex iterations "
            "(normals from the previous pass's mesh) × the same σ_s; the targets compare with the better of the two. "
            "*best d/E*: the smallest distance over the same grid, at any setting. Features: (a) "
            "`PMP::detect_sharp_edges` on the clean model at 60°; (b) `detect_feature_curves()` on the noisy mesh "
            "at its defaults (60°; the tool's `--features auto`), its precision and recall against (a). "
            "presets::cad() with (b) is one run to its own stop (`fair-mesh --preset cad`).\n\n")
    text += md_table(["mesh", "vertices:", "sharp edges, clean (60°):", "detected (b):",
                      "of them sharp on the clean model:", "precision:", "recall:"],
                     [[f["mesh"], f["vertices"], f["clean_sharp_edges"], f["detected_sharp_edges"],
                       f["detected_of_clean"], fixed(f.get("precision", 0.), 3), fixed(f.get("recall", 0.), 3)]
                      for f in d["features"]])
    targets, detection = [], []
    for f in d["features"]:
        records = [r for r in d["records"] if r["extra"]["mesh"] == f["mesh"]]
        text += f"\n## {f['mesh']}\n\n"
        rows, at_best = [], {}
        for label, grid in method_rows(records):
            if not grid:
                continue
            b = best(grid)
            at_best[label] = b
            rows.append([label, setting_of(b), fixed(b["metrics"]["normal_error_deg"], 2),
                         fixed(b["metrics"]["mean_dist"], 4), fixed(best(grid, "mean_dist")["metrics"]["mean_dist"], 4),
                         b["metrics"]["flipped"]])
        text += md_table(["method", "best setting", "normal err °:", "d/E:", "best d/E:", "flipped:"], rows)
        a = at_best.get(FAIR_FEATURES[0][1])
        peers = [at_best[p] for p in BILATERAL if p in at_best]
        if a and peers:
            peer = best(peers)
            ea, ep = a["metrics"]["normal_error_deg"], peer["metrics"]["normal_error_deg"]
            da, dp = a["metrics"]["mean_dist"], peer["metrics"]["mean_dist"]
            targets.append([f["mesh"], "(a) normal error within 20 % of the bilateral peer's best",
                            f"{ea:.2f}° ({100 * (ea / ep - 1):+.0f} %)", f"≤ {1.2 * ep:.2f}° (1.2 × {ep:.2f}°)",
                            "met" if ea <= 1.2 * ep else "MISSED"])
            targets.append([f["mesh"], "(a) mean distance within 25 % of the bilateral peer's (at its best)",
                            f"{da:.4f} E ({100 * (da / dp - 1):+.0f} %)", f"≤ {1.25 * dp:.4f} E (1.25 × {dp:.4f})",
                            "met" if da <= 1.25 * dp else "MISSED"])
        b, c = at_best.get(FAIR_FEATURES[1][1]), at_best.get(FAIR_FEATURES[2][1])
        if a and b and c and peers:
            eb, db, dc = b["metrics"]["normal_error_deg"], b["metrics"]["mean_dist"], c["metrics"]["mean_dist"]
            detection.append(check(f"{f['mesh']}: (b) normal error at most 1.15 × (a)'s", f"{eb:.2f}° ({eb / ea:.2f} ×)",
                                   f"≤ {1.15 * ea:.2f}°", eb <= 1.15 * ea))
            detection.append(check(f"{f['mesh']}: (b) normal error at most the bilateral peer's best", f"{eb:.2f}°",
                                   f"≤ {ep:.2f}°", eb <= ep))
            detection.append(check(f"{f['mesh']}: (b) mean distance no worse than (c)'s", f"{db:.4f} E",
                                   f"≤ {dc:.4f} E", db <= dc))
            if f["mesh"] in ("fandisk", "block"):
                detection.append(check(f"{f['mesh']}: precision and recall of (b) against (a)",
                                       f"{f.get('precision', 0.):.3f} / {f.get('recall', 0.):.3f}", "≥ 0.9 / 0.9",
                                       f.get("precision", 0.) >= 0.9 and f.get("recall", 0.) >= 0.9))
    text += "\n## Targets\n\n" + md_table(["mesh", "target", "value", "threshold", "result"], targets)
    text += ("\n## Targets of the detected curves\n\n" +
             md_table(["target", "value", "threshold", "result"], detection))
    text += ("\nThe targets are relative to this implementation of the peer at its best over the grid. At σ = 0.3 E "
             "the published single pass keeps much of the noise (the noisy normals differ from their neighbours by "
             "more than σ_s, so they are kept as features); repeated passes do better, and their best is often at "
             "the grid's largest count. Neither reaches the ≈ 3° that issue 10 quotes for feature-preserving "
             "denoisers; on the same fandisk with σ = 0.1 E one pass reaches about 1.5°.\n")
    return text + organic_md()


def organic_md():
    """The organic check of features_organic.json (`features --organic`), if there."""
    path = os.path.join(sys.argv[1], "features_organic.json")
    if not os.path.exists(path):
        return ""
    with open(path) as f:
        sets = json.load(f)["sets"]
    rows = []
    for s in sets:
        change = 100 * (s["mean_dist_features"] / s["mean_dist_none"] - 1)
        rows.append([s["title"], s["iterations"], s["detected_edges"], fixed(s["mean_dist_none"], 4),
                     fixed(s["mean_dist_features"], 4), f"{change:+.2f} %", "met" if abs(change) < 2 else "MISSED"])
    return ("\n## Organic meshes: --features auto against no features\n\n"
            "Driver `features --organic`: each set as the quality benchmark makes it (noise and seed of "
            "`smf_bench/sets.h`, the raw scan as it is), fair_mesh at its defaults and the set's primary count, "
            "with the curves detect_feature_curves() finds at its defaults and without; target: the mean distance "
            "changes by less than 2 %.\n\n" +
            md_table(["set", "iterations:", "edges detected:", "d/E, no features:", "d/E, --features auto:",
                      "change:", "result"], rows))


if __name__ == "__main__":
    tables_main(__doc__, (("loops", loops_md), ("features", features_md)))
