#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The quality benchmark's tables, from the drivers' JSON in RESULTS_DIR:
summary.md (every table), targets.md (the targets of issue 4, met or
missed), diagnosis.md, and the CSV files the plots read (<set>_grid.csv,
<set>_minangle.csv, <set>_histograms.csv, <set>_history.csv).

usage: quality_tables.py RESULTS_DIR [--core TEXT]
  TEXT: the core commit the numbers are for, written under the titles."""
import datetime
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
from smf_tables import fixed, g6, load_all, md_table, num, sig, write, write_csv  # noqa: E402

DEFAULTS = "package defaults"
NO_SAFETY = "use_safety_constraints(false)"
# The sets in the order of the tables; raw scans after "histograms" share one fragment.
DENOISE_SETS = ["saddle", "vase", "bunny", "horse", "open_scan"]
FRAGMENTS = [("face_scan", ["face_scan"]), ("histograms", ["rangescan", "nicolo_scan", "dragon50k"])]
DIAGNOSIS_SETS = ["vase", "bunny", "horse", "open_scan", "rangescan"]

HEADER = ["method", "iterations", "time s", "mean d/E", "max d/E", "Hausdorff/E", "normal err °", "volume ratio",
          "area ratio", "boundary ratio", "edge CV", "<20° %", "flipped (at boundary)", "new folds", "K agr",
          "H agr", "shape agr"]


class Row:
    def __init__(self, method, iterations, seconds, record):
        self.method, self.iterations, self.seconds = method, iterations, seconds
        self.m = {k: (v if isinstance(v, list) else num(v)) for k, v in record["metrics"].items()}
        self.record = record


def rows_of(records, kind, config=None):
    return [r for r in records if r["kind"] == kind and (config is None or r["config"] == config)]


def first_minimum(rows, key):
    best = rows[0]
    for r in rows:
        if r.m[key] < best.m[key]:
            best = r
    return best


def metric_cells(r):
    m, closed = r.m, r.m["closed"]
    flipped = f"{m['flipped']:.0f}" + ("" if closed else f" ({m['flipped_boundary']:.0f})")
    return [r.method, r.iterations, fixed(r.seconds, 2), fixed(m["mean_dist"], 4), fixed(m["max_dist"], 3),
            fixed(m["hausdorff"], 3), fixed(m["normal_error_deg"], 2), fixed(m["volume_ratio"], 5) if closed else "—",
            fixed(m["area_ratio"], 4), "—" if closed else fixed(m["boundary_length_ratio"], 4),
            fixed(m["edge_cv"], 3), fixed(100. * m["thin_share"], 1), flipped, f"{m['new_folds']:.0f}",
            fixed(m["K_agreement"], 3), fixed(m["H_agreement"], 3), fixed(m["shape_agreement"], 3)]


def table(title, note, rows):
    return f"### {title}\n\n{note}\n\n" + md_table(HEADER, [metric_cells(r) for r in rows]) + "\n"


def skipped(d):
    """The fragment of a set that did not run ("") or whose mesh is missing."""
    return "" if d is None else f"### {d['set']['title']}\n\nSkipped: {d['set']['missing']}.\n\n"


def grid_text(rows):
    return ",".join(r.iterations for r in rows)


def check_targets(title, row, inp, peers, config):
    """The targets of issue 4 for one fair_mesh row; `peers` at their best count."""
    m, i = row.m, inp.m
    who = f"{row.method} {row.iterations}"
    t = []
    if peers:
        bd, bn = first_minimum(peers, "mean_dist"), first_minimum(peers, "normal_error_deg")
        t.append(("mean vertex-to-surface distance below every peer's best (" + who + ")",
                  fixed(m["mean_dist"], 4) + " E",
                  f"< {fixed(bd.m['mean_dist'], 4)} E ({bd.method} {bd.iterations})",
                  m["mean_dist"] < bd.m["mean_dist"]))
        t.append(("normal error within 10 % of the best peer", fixed(m["normal_error_deg"], 2) + "°",
                  f"≤ {fixed(1.1 * bn.m['normal_error_deg'], 2)}° (1.1 × {bn.method} {bn.iterations})",
                  m["normal_error_deg"] <= 1.1 * bn.m["normal_error_deg"]))
    if m["closed"]:
        t.append(("volume change (vs reference)", fixed(100. * (m["volume_ratio"] - 1.), 3) + " %", "abs(Δ) < 0.1 %",
                  abs(m["volume_ratio"] - 1.) < 1e-3))
    else:
        t.append(("area change (vs reference)", fixed(100. * (m["area_ratio"] - 1.), 3) + " %", "abs(Δ) < 1 %",
                  abs(m["area_ratio"] - 1.) < 1e-2))
    t.append(("edge-length CV better than the input", fixed(m["edge_cv"], 3),
              f"< {fixed(i['edge_cv'], 3)} (input; reference {fixed(m['edge_cv_reference'], 3)})",
              m["edge_cv"] < i["edge_cv"]))
    t.append(("share of triangles < 20° better than the input", fixed(100. * m["thin_share"], 1) + " %",
              f"< {fixed(100. * i['thin_share'], 1)} % "
              f"(input; reference {fixed(100. * m['thin_share_reference'], 1)} %)",
              m["thin_share"] < i["thin_share"]))
    t.append(("no flipped face (normal · reference normal < 0)",
              f"{m['flipped']:.0f} ({m['flipped_boundary']:.0f} at the boundary, "
              f"{m['flipped_creased']:.0f} at creases of the reference)",
              f"0 (input {i['flipped']:.0f})", m["flipped"] == 0))
    t.append(("no new fold (face against its neighbours' mean normal; information)", f"{m['new_folds']:.0f}",
              f"0 (input {i['new_folds']:.0f})", m["new_folds"] == 0))
    t.append(("shape-class agreement at salient vertices", fixed(m["shape_agreement"], 3),
              f"≥ 0.95 (K {fixed(m['K_agreement'], 3)} / {m['K_salient']:.0f}, "
              f"H {fixed(m['H_agreement'], 3)} / {m['H_salient']:.0f})",
              m["shape_agreement"] >= 0.95))
    return [(title, config) + x for x in t]


def fair_row(r):
    return Row(r["method"], str(r["iterations"]), r["seconds"], r)


def config_rows(records, primary):
    """The other configurations at the primary count, in the driver's order."""
    return [fair_row(r) for r in rows_of(records, "fair") if r["config"] != DEFAULTS and r["iterations"] == primary]


class Quality:
    def __init__(self, directory, core):
        self.dir = directory
        run = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
        self.provenance = f"Core {core}, run {run}.\n\n"
        self.data = {d: load_all(directory, d) for d in ("denoise", "raw_scan", "diagnosis", "history", "stability")}
        self.targets = []

    # -------------------------------------------------------------- denoising sets
    def present(self, driver, name):
        """The JSON of `driver` on the set `name` if it ran and found its mesh, else None."""
        d = self.data[driver].get(name)
        return None if d is None or d["set"]["missing"] else d

    def denoise(self, name):
        d = self.present("denoise", name)
        if d is None:
            return skipped(self.data["denoise"].get(name))
        s, records, primary = d["set"], d["records"], d["set"]["primary"]
        reference = Row("reference (clean)", "—", 0., rows_of(records, "reference")[0])
        noisy = Row("noisy input", "—", 0., rows_of(records, "input")[0])
        fair = sorted((fair_row(r) for r in rows_of(records, "fair", DEFAULTS)), key=lambda r: int(r.iterations))
        at = {int(r.iterations): r for r in fair}
        others = config_rows(records, primary)
        best = first_minimum(fair, "mean_dist")
        peers, grid_lines = [], [grid_line(name, "fair_mesh", r) for r in fair]
        for method in dict.fromkeys(r["method"] for r in rows_of(records, "peer")):
            grid = [fair_row(r) for r in rows_of(records, "peer") if r["method"] == method]
            b = first_minimum(grid, "mean_dist")
            peers.append(Row(method, f"{b.iterations} (best of {grid_text(grid)})", b.seconds, b.record))
            grid_lines += [grid_line(name, method, r) for r in grid]
        rows = [reference, noisy] + [at[k] for k in s["counts"]] + others
        rows.append(Row("fair_mesh, its best count (not the paper's)",
                        f"{best.iterations} (best of {grid_text(fair)})", best.seconds, best.record))
        rows += peers
        note = (f"{s['note']} Gaussian noise σ = {s['sigma']:g} E_avg per vertex and coordinate (seed {s['seed']}), "
                f"E_avg = {sig(s['mean_edge_length'], 4)}. Distances relative to the clean mesh's E_avg; metrics "
                "against the clean mesh. fair_mesh at λ = 0.1, λu = 0.01, default schedule; peers at their best "
                "iteration count (smallest mean distance) of the grid shown.")
        text = table(s["title"], note, rows)

        self.targets += check_targets(s["title"], at[primary], noisy, peers, DEFAULTS)
        for r in others:
            self.targets += check_targets(s["title"], r, noisy, peers, r.record["config"])
        write_csv(os.path.join(self.dir, name + "_grid.csv"),
                  ["set", "method", "iterations", "seconds", "mean_dist", "normal_error_deg", "hausdorff", "edge_cv",
                   "thin_share", "flipped", "volume_ratio", "area_ratio", "shape_agreement"],
                  grid_lines)
        columns = [("reference", reference), ("noisy", noisy), (f"fair_mesh_{primary}", at[primary])]
        columns += [(p.method, p) for p in peers]
        write_csv(os.path.join(self.dir, name + "_minangle.csv"), ["bin_deg"] + [c[0] for c in columns],
                  [[g6(5 * b + 2.5)] + [g6(c[1].m["min_angle_histogram"][b] / max(1., c[1].m["faces"]))
                                        for c in columns] for b in range(12)])
        if s["region_radius"] > 0:
            text += self.region(d, [noisy] + [at[k] for k in sorted(s["counts"])], others)
        text += self.history(name) + self.stability(name)
        return text

    def region(self, d, rows, others):
        s, reference = d["set"], rows_of(d["records"], "reference")[0]
        defect = lambda r: fixed(num(r["extra"]["region_angle_defect"]), 4)  # noqa: E731
        lines = [("clean", defect(reference)), ("noisy", defect(rows[0].record))]
        lines += [(f"fair_mesh {r.iterations} it", defect(r.record)) for r in rows[1:]]
        lines += [(f"fair_mesh {r.iterations} it, {r.record['config']}", defect(r.record))
                  for r in others if r.record["config"] == NO_SAFETY]
        return (f"Centre of the {s['name']} (the {d['region_vertices']} vertices with x² + y² < "
                f"{s['region_radius']:g}² on the clean patch): total angle defect (integrated Gaussian "
                "curvature; negative = hyperbolic).\n\n" + md_table(["mesh", "Σ angle defect (rad)"], lines))

    def history(self, name):
        d = self.present("history", name)
        if d is None:
            return ""
        runs = {r["config"]: r["reports"] for r in d["runs"]}
        on, off = runs["defaults"], runs["no_safety"]
        lines = []
        for i, h in enumerate(on):
            line = [h["iteration"], h["criterion"], g6(h["H_avg"]), g6(h["U_avg"]), g6(h["average_move"])]
            if i < len(off):
                line += [g6(off[i]["H_avg"]), g6(off[i]["U_avg"]), g6(off[i]["average_move"])]
            lines.append(line)
        write_csv(os.path.join(self.dir, name + "_history.csv"),
                  ["iteration", "criterion", "H_avg", "U_avg", "average_move", "H_avg_no_safety", "U_avg_no_safety",
                   "average_move_no_safety"], lines)
        return f"\nH_avg, U_avg per iteration: {name}_history.csv, plot {name}_history.png.\n\n"

    def stability(self, name):
        d = self.present("stability", name)
        if d is None:
            return ""
        def rows(key):
            return [Row(r["method"], str(r["iterations"]) if r["iterations"] else "—", r["seconds"], r) for r in d[key]]

        title = name.capitalize() + " stability (Fig. 6)"
        return (table(f"{title}: against the clean {name}", "", rows("against_clean")) +
                table(f"{title}: B against A (distances / E_avg of A)",
                      "How close the second fairing B comes back to the first result A.", rows("against_A")))

    # -------------------------------------------------------------- raw scans
    def raw_scan(self, name):
        d = self.present("raw_scan", name)
        if d is None:
            return skipped(self.data["raw_scan"].get(name))
        s, records, primary = d["set"], d["records"], d["set"]["primary"]
        reference = Row("raw input (= reference)", "—", 0., rows_of(records, "reference")[0])
        rows = [reference] + [fair_row(r) for r in rows_of(records, "fair")]
        stats = rows[1].record["extra"]["stats"]
        note = (f"{s['vertices']} vertices, {s['faces']} faces, {stats['boundary_loops']} boundary loops; no noise "
                "added, metrics against the raw input. Moves without admissible root: "
                f"{stats['no_root']}, degenerate: {stats['degenerate']}.")
        self.targets += check_targets(s["title"], rows[1], reference, [], DEFAULTS)
        for r in config_rows(records, primary):
            self.targets += check_targets(s["title"], r, reference, [], r.record["config"])
        h = d["histograms"]
        keys = ["edge_rel", "edges_before", "edges_after", "area_rel", "areas_before", "areas_after"]
        write_csv(os.path.join(self.dir, name + "_histograms.csv"), keys, [[g6(b[k]) for k in keys] for b in h])
        return (table(s["title"], note, rows) +
                f"Histograms of edge lengths and triangle areas before/after: {name}_histograms.png.\n\n")

    # -------------------------------------------------------------- diagnosis
    def diagnosis(self):
        lines = []
        for name in DIAGNOSIS_SETS:
            d = self.present("diagnosis", name)
            if d is None:
                continue
            s = d["set"]
            label = name + (" (raw)" if s["sigma"] == 0 else "")
            noisy = "raw" if s["sigma"] == 0 else f"noisy σ={sig(s['sigma'])}E"
            for r in d["records"]:
                row = Row(r["method"], str(r["iterations"]), r["seconds"], r)
                m = row.m
                if r["kind"] == "input":
                    k, no_root, undone = "—", "—", "—"
                else:
                    st = r["extra"]["stats"]
                    k, no_root, undone = row.iterations, str(st["no_root"]), f"{st['shortened']} / {st['undone']}"
                lines.append([label, "clean" if r["kind"] == "clean" else noisy, r["method"], k,
                              fixed(m["mean_dist"], 4), fixed(m["normal_error_deg"], 2),
                              fixed(m["volume_ratio"] if m["closed"] else m["area_ratio"], 5), fixed(m["edge_cv"], 3),
                              fixed(100. * m["thin_share"], 1),
                              f"{m['flipped']:.0f} ({m['flipped_boundary']:.0f})", f"{m['new_folds']:.0f}",
                              fixed(m["shape_agreement"], 3), no_root, undone])
        if not lines:
            return ""
        return ("### Diagnosis: schedule, λ, λu, iterations, step-4 guards (public parameters only)\n\n"
                "Same noisy inputs (and seeds) as above; `clean` runs fair the clean mesh itself (drift of the "
                "method). {nH,nU}: curvature iterations then irregularity iterations per cycle. `default` rows use "
                "the package's defaults; every {nH,nU}, λ, λu and guard variant runs with "
                "use_safety_constraints(false), i.e. the paper's algorithm as printed (compare with the "
                "use_safety_constraints(false) rows). Guards are smf_bench::Guarded_curvature_traits passed as "
                "`curvature_traits` (diagnosis only, see its header).\n\n" +
                md_table(["set", "input", "variant", "iterations", "mean d/E", "normal err °", "vol/area ratio",
                          "edge CV", "<20° %", "flipped (at boundary)", "new folds", "shape agr", "no-root moves",
                          "shortened / undone moves"], lines) + "\n")

    # -------------------------------------------------------------- files
    def write(self):
        fragments = [self.denoise(n) for n in DENOISE_SETS]
        fragments += ["".join(self.raw_scan(n) for n in names) for _, names in FRAGMENTS]
        diagnosis = self.diagnosis()
        fragments.append(diagnosis)
        write(os.path.join(self.dir, "summary.md"),
              "# Surface_mesh_fairing quality benchmark\n\n" + self.provenance +
              "Generated by run_quality_experiments.sh (drivers denoise, raw_scan, history, stability, diagnosis; "
              "quality_tables.py). d/E: distance relative to the reference mean edge length; normal err: mean "
              "face-normal angle to the reference; Hausdorff: symmetric, sampled at vertices (AABB both ways); K/H "
              "agr: share of the reference's salient vertices (|curvature| in the top 20 % and ≥ 0.1 × its 99th "
              "percentile, 2-ring discs away from the boundary) whose sign of Gaussian (angle defect) / mean "
              "(Steiner edge formula) curvature is kept; shape agr: both pooled. <20° %: share of triangles whose "
              "minimum angle is below 20°.\n\n" + "".join(f + "\n" for f in fragments if f))
        if diagnosis:
            write(os.path.join(self.dir, "diagnosis.md"), self.provenance + diagnosis)
        write(os.path.join(self.dir, "targets.md"), self.targets_md())

    def targets_md(self):
        text = ("# Targets at the paper's parameters (λ = 0.1, λu = 0.01), and at the documented options\n\n" +
                self.provenance +
                "`package defaults`: everything else at the package's defaults (whatever the core sets, e.g. its flip "
                "safety); `use_safety_constraints(false)`: the same without the core's flip safety, i.e. the "
                "paper's algorithm as printed; `option ...`: the parameter options of the manual (Choosing "
                "parameters), the one for noise on the noisy sets, the one for regularity on the raw scans, other "
                "parameters at the package defaults.\n\n")
        text += md_table(["set", "configuration", "target", "value", "threshold", "result"],
                         [t[:5] + ("met" if t[5] else "MISSED",) for t in self.targets])
        by_config = {}
        for t in self.targets:
            by_config.setdefault(t[1], [0, 0])[0 if t[5] else 1] += 1
        met = sum(c[0] for c in by_config.values())
        text += f"\n{met} met, {len(self.targets) - met} missed"
        text += "".join(f"; {c}: {v[0]} met, {v[1]} missed" for c, v in sorted(by_config.items())) + ".\n"
        return text


def grid_line(name, method, r):
    m = r.m
    return [name, method, r.iterations, g6(r.seconds), g6(m["mean_dist"]), g6(m["normal_error_deg"]),
            g6(m["hausdorff"]), g6(m["edge_cv"]), g6(m["thin_share"]), f"{m['flipped']:.0f}", g6(m["volume_ratio"]),
            g6(m["area_ratio"]), g6(m["shape_agreement"])]


if __name__ == "__main__":
    if len(sys.argv) not in (2, 4) or (len(sys.argv) == 4 and sys.argv[2] != "--core"):
        sys.exit(__doc__)
    Quality(sys.argv[1], sys.argv[3] if len(sys.argv) == 4 else "unknown").write()
