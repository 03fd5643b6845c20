#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The speed benchmark's tables, from the drivers' JSON in RESULTS_DIR
(iteration_cost_<mesh>.json): speed.md, speed.csv, the plot's data and
gnuplot script (speed_series.dat, speed_meshes.dat, speed.gp).

usage: speed_tables.py RESULTS_DIR [--quick] [--core TEXT] [--order MESH,MESH,...]
  --order: the order of the meshes in the tables (the run's)."""
import datetime
import math
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
from smf_tables import finite, g6, load, load_all, md_table, num, write  # noqa: E402

TARGET_MESH = "patch_927_1.7M"  # the 1.7M-triangle mesh of the 70 ms target
SMOOTH_SHAPE_MESH = "bunny00"
NAN = float("nan")


def fmt(x, significant=3):
    """Few significant digits, no exponent."""
    if not finite(x):
        return "—"
    decimals = max(0, significant - 1 - math.floor(math.log10(abs(x)))) if x != 0 else 0
    return f"{x:.{min(decimals, 6)}f}"


def thousands(n):
    return f"{int(n):,}"


def median(v):
    v = sorted(v)
    m = len(v) // 2
    return v[m] if len(v) % 2 else 0.5 * (v[m - 1] + v[m])


class Mesh:
    def __init__(self, j):
        for k in ("fair_one_time_ms", "heap_peak_bytes", "heap_visitor_bytes", "mesh_bytes", "peak_rss_mib",
                  "load_average"):
            setattr(self, k, NAN)
        self.__dict__.update({k: (num(v) if v is None or isinstance(v, float) else v) for k, v in j["mesh"].items()})
        self.rows = [{k: (num(v) if k.endswith("ms") else v) for k, v in r.items()} for r in j.get("rows", [])]

    def find(self, id_, tag="seq"):
        for r in self.rows:
            if r["id"] == id_ and r["tag"] == tag and finite(r["ms"]):
                return r
        return None

    def reference(self, id_, tag):
        """The row a ratio refers to: same concurrency if there is one, else sequential."""
        return self.find(id_, tag) or self.find(id_)

    def ratio(self, r, id_):
        ref = self.reference(id_, r["tag"])
        return r["ms"] / ref["ms"] if ref else NAN

    def per_vertex(self, v):
        return v * 1e6 / self.vertices


def cpu_model():
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    return "unknown"


def targets(meshes):
    out = ["## Targets (issue 3)\n\nWall-time figures first, CPU-time figures in brackets (sequential rows: the CPU "
           "time does not count the time the process waited for a core).\n\n"]
    value = lambda r, cpu: r["cpu_ms"] if cpu else r["ms"]  # noqa: E731

    def ratio_range(id_, cpu):
        lo, hi, lo_n, hi_n = math.inf, 0., "", ""
        for c in meshes:
            fl, f = c.find("floor"), c.find(id_)
            if not fl or not f:
                continue
            q = value(f, cpu) / value(fl, cpu)
            if not finite(q):
                continue
            if q < lo:
                lo, lo_n = q, c.name
            if q > hi:
                hi, hi_n = q, c.name
        return hi, (f"{fmt(lo)}× ({lo_n}) to {fmt(hi)}× ({hi_n})" if hi > 0 else "—")

    for crit in ("curvature", "irregularity"):
        id_ = "fair_" + crit
        a, ac, b, bc = ratio_range(id_, False), ratio_range(id_, True), ratio_range(id_ + "_nv", False), \
            ratio_range(id_ + "_nv", True)
        out.append(f"- one {crit} iteration ≤ 6× floor, single thread: default visitor {b[1]} [{bc[1]}]; "
                   f"visitor-timed {a[1]} [{ac[1]}] → **{'met' if 0 < bc[0] <= 6 else 'not met'}**\n")
    for c in meshes:
        ss, fc, fn = c.find("smooth_shape"), c.find("fair_curvature"), c.find("fair_curvature_nv")
        if c.name == SMOOTH_SHAPE_MESH and ss and fc and fn:
            out.append(f"- ≥ 100× faster than smooth_shape on {c.name} (one iteration each): smooth_shape "
                       f"{fmt(ss['ms'])} ms [{fmt(ss['cpu_ms'])}], fair_mesh curvature {fmt(fn['ms'])} ms "
                       f"[{fmt(fn['cpu_ms'])}] default visitor, {fmt(fc['ms'])} ms [{fmt(fc['cpu_ms'])}] "
                       f"visitor-timed: {fmt(ss['ms'] / fn['ms'])}× [{fmt(ss['cpu_ms'] / fn['cpu_ms'])}×] / "
                       f"{fmt(ss['ms'] / fc['ms'])}× [{fmt(ss['cpu_ms'] / fc['cpu_ms'])}×] → "
                       f"**{'met' if ss['cpu_ms'] / fn['cpu_ms'] >= 100 else 'not met'}**\n")
    both = lambda r: f"{fmt(r['ms'])} ms [{fmt(r['cpu_ms'])}]" if r else "—"  # noqa: E731
    for c in meshes:
        if c.name == TARGET_MESH:
            fp = c.find("fair_curvature", "par")
            out.append(f"- ≤ 70 ms per curvature iteration on the {thousands(c.faces)}-triangle mesh with 2 threads: "
                       f"sequential {both(c.find('fair_curvature_nv'))} default visitor, "
                       f"{both(c.find('fair_curvature'))} visitor-timed; parallel "
                       + (f"{fmt(fp['ms'])} ms → **{'met' if fp['ms'] <= 70 else 'not met'}**" if fp
                          else "not measured (no parallel rows)") + "\n")
    for id_ in ("fair_curvature_nv", "fair_irregularity_nv", "fair_curvature", "fair_irregularity"):
        line, met_cpu = "", False
        for cpu in (False, True):
            ns, vs = [], []
            for c in meshes:
                r = c.find(id_) if c.series else None
                if r and finite(value(r, cpu)):
                    ns.append(c.per_vertex(value(r, cpu)))
                    vs.append(c.vertices)
            if len(ns) < 2:
                break
            med = median(ns)
            dev = max(abs(x / med - 1.) for x in ns)
            span = f"{fmt(min(ns))} to {fmt(max(ns))} ns/V, at most {fmt(100. * dev, 2)}% from the median"
            sizes = f"{thousands(min(vs))} → {thousands(max(vs))} V ({len(ns)} sizes)"
            line += f" [{span}]" if cpu else f"{sizes}: {span}"
            met_cpu = dev <= 0.2
        if line:
            verdict = "met" if met_cpu else "not met"
            out.append(f"- ns/V of {id_} within ±20% over the series {line} → **{verdict}**\n")
    peak = max(meshes, key=lambda c: c.heap_peak_bytes / c.vertices)
    held = max(meshes, key=lambda c: c.heap_visitor_bytes / c.vertices)
    worst = peak.heap_peak_bytes / peak.vertices
    out.append(f"- ≤ 200 extra bytes per vertex: at most {fmt(worst)} B/V at the peak of the call ({peak.name}), "
               f"{fmt(held.heap_visitor_bytes / held.vertices)} B/V while iterating ({held.name}) → "
               f"**{'met' if worst <= 200 else 'not met'}**\n\n"
               "\"met\" is judged on the default-visitor rows (what a user pays) and on CPU time where it applies.\n\n")
    return "".join(out)


def method_text(env):
    return (
        "## Method\n\n"
        "- **fair_mesh (visitor-timed)**: one call with schedule {1,0} (curvature) or {0,1} (irregularity), "
        "minimal_average_move(0) and 1 + reps iterations; a visitor stamps the clock after each iteration, "
        "iteration k costs stamp k − stamp k−1 for k ≥ 2 (the one-time extraction into flat arrays and the "
        "write-back are outside). Caveat: with any visitor other than Fairing_visitor_base the engine also "
        "computes the other criterion's average for the report (U_avg in a curvature iteration, the curvature "
        "estimate for H_avg in an irregularity iteration), so these rows overstate what a user without visitor pays.\n"
        "- **fair_mesh (default visitor)**: (T(1+K iterations) − T(1 iteration)) / K of whole calls on fresh "
        "copies, K = 2 max(reps, 2), after one warm-up call, median over reps pairs (alternating which call "
        "runs first): the per-iteration cost of the plain call, noisier than the visitor rows because the "
        "one-time extraction is in both calls.\n"
        "- **fair_mesh one-time ms**: in the visitor-timed curvature call, (first stamp − call start) + "
        "(call end − last stamp) − the median iteration: extraction, checks, copies, write-back.\n"
        "- **floor**: one Jacobi uniform-Laplacian pass (y = x/2 + mean(neighbours)/2) over CSR arrays "
        "(uint32 neighbour lists, double[3] positions), every vertex, no branches besides the ring loop.\n"
        "- **Taubin**: λ = 0.5 then μ = −0.53, uniform weights, written on Surface_mesh with "
        "halfedges_around_target, the point property map and a Vector_3 delta property map (two sweeps per step; "
        "smf_bench/umbrella.h, also the quality benchmark's Taubin and Laplacian peers).\n"
        f"- **CGAL PMP** (CGAL {env['cgal']} headers, the peers of smf_bench/peers.h): `smooth_shape(mesh, 1e-4, "
        "number_of_iterations(1))` with border vertices constrained (time step and constraint of CGAL's "
        f"shape_smoothing_example.cpp), run only up to {thousands(env['smooth_shape_max_vertices'])} vertices; "
        "`tangential_relaxation(mesh, number_of_iterations(1))`; `angle_and_area_smoothing(mesh, "
        "number_of_iterations(1).use_area_smoothing(false))` (5.5.1 has angle_and_area_smoothing.h; smooth_mesh.h "
        "is its deprecated alias). Its defaults are do_project = true (an AABB tree of the input is built per call) "
        "and use_safety_constraints = true in the 5.5.1 code (the doc says false). Each run starts from a fresh copy "
        "of the mesh, the copy is not timed.\n"
        "- **Memory**: *extra heap B/V (peak, operator new)*: the benchmark replaces the global operator new/delete "
        "and, during one fair_mesh call (schedule {1,1}, 2 iterations), follows the live bytes "
        "(malloc_usable_size) relative to the start of the call; the peak, divided by V, includes the "
        "transients of the extraction. *in visitor, mallinfo2*: glibc's bytes in use (uordblks + hblkhd, all "
        "arenas) read in the visitor after each iteration minus the value before the call: what stays allocated "
        "while iterating. The mesh exists before the call, so neither counts it; *mesh heap B/V* is the heap a "
        "copy of the Surface_mesh takes, for scale. *peak RSS*: ru_maxrss of the run of iteration_cost for that "
        "mesh (one process per mesh: generation or reading, all methods).\n\n")


def speed_md(meshes, skipped, failed, env, quick, core):
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    threads = env["parallel_threads"]
    md = ["# fair_mesh speed benchmark\n\n",
          f"Run {now} on {cpu_model()} ({env['logical_cpus']} logical CPUs, shared; load average at the end "
          f"{fmt(os.getloadavg()[0])}), core {core}, CGAL {env['cgal']}, {env['compiler']}"
          + (", NDEBUG" if env["ndebug"] else ", **assertions on (not a Release build)**")
          + (f", TBB {env['tbb']} linked" if "tbb" in env else "") + (", **--quick mode**" if quick else "") + ".\n",
          "Parallel rows: " + (f"on ({threads} threads)" if threads else
                               "off (configure with -DSMF_SPEED_BENCHMARK_PARALLEL=ON, needs TBB)") + ".\n\n",
          "Every time is the median of the repetitions given in the table (5, 3 above "
          f"{thousands(env['large_mesh_vertices'])} vertices, 1 in --quick) of one iteration (on small meshes the "
          "floor and Taubin average a batch of iterations per sample, see the notes), on the same mesh in the same "
          "process (one process per mesh). ns/V = ms per iteration / number of vertices. × floor and × fair curv. "
          "are the ratios to the floor and to the visitor-timed fair_mesh curvature iteration of the same mesh and "
          "concurrency, all from wall times. CPU ms is the median CPU time of the process (all threads) over the "
          "same runs: for a sequential row, CPU ms well below ms/iter means the process was preempted (the machine "
          "is shared); best ms is the fastest run (not given for the default-visitor rows, which are differences)."
          "\n\n## Meshes and memory\n\n"]
    md.append(md_table(
        ["mesh", "description", "V:", "F:", "boundary loops:", "reps:", "fair_mesh one-time ms:",
         "extra heap B/V (peak, operator new):", "extra heap B/V (in visitor, mallinfo2):", "mesh heap B/V:",
         "peak RSS MiB:", "load avg at start:"],
        [[c.name, c.description, thousands(c.vertices), thousands(c.faces), c.boundary_loops, c.reps,
          fmt(c.fair_one_time_ms), fmt(c.heap_peak_bytes / c.vertices), fmt(c.heap_visitor_bytes / c.vertices),
          fmt(c.mesh_bytes / c.vertices), fmt(c.peak_rss_mib), fmt(c.load_average, 2)] for c in meshes]))
    md.append("\n## Time per iteration\n\n")
    md.append(md_table(
        ["mesh", "V:", "method", "conc.", "ms/iter:", "CPU ms:", "best ms:", "ns/V:", "× floor:", "× fair curv.:",
         "note"],
        [[c.name, thousands(c.vertices), r["method"], r["tag"] + (f" ×{r['threads']}" if r["tag"] == "par" else ""),
          fmt(r["ms"]), fmt(r["cpu_ms"]), fmt(r["best_ms"]), fmt(c.per_vertex(r["ms"])),
          fmt(c.ratio(r, "floor")), fmt(c.ratio(r, "fair_curvature")), r["note"]] for c in meshes for r in c.rows]))
    md.append("\n" + targets(meshes) + method_text(env))
    if skipped:
        md.append("Skipped meshes:" + "".join(f" {s};" for s in skipped) + "\n\n")
    if failed:
        md.append("**Failed meshes:**" + "".join(f" {s};" for s in failed) + "\n\n")
    md.append("Files: speed.md (this), speed.csv, speed_ns_per_vertex.png (speed.gp, speed_series.dat, "
              "speed_meshes.dat); the drivers' iteration_cost_<mesh>.json.\n")
    return "".join(md)


def speed_csv(meshes):
    cell = lambda x: f"{x:f}" if finite(x) else ""  # noqa: E731
    lines = ["mesh,description,series,vertices,faces,boundary_loops,method_id,method,concurrency,threads,reps,"
             "ms_per_iteration,cpu_ms_per_iteration,best_ms_per_iteration,ns_per_vertex,ratio_to_floor,"
             "ratio_to_fair_curvature,note,fair_one_time_ms,fair_extra_heap_peak_bytes_per_vertex,"
             "fair_extra_heap_visitor_bytes_per_vertex,mesh_heap_bytes_per_vertex,peak_rss_mib,load_average_at_start\n"]
    for c in meshes:
        for r in c.rows:
            lines.append(",".join([
                c.name, f'"{c.description}"', str(int(c.series)), str(c.vertices), str(c.faces), str(c.boundary_loops),
                r["id"], f'"{r["method"]}"', r["tag"], str(r["threads"]), str(r["reps"]), cell(r["ms"]),
                cell(r["cpu_ms"]), cell(r["best_ms"]), cell(c.per_vertex(r["ms"])), cell(c.ratio(r, "floor")),
                cell(c.ratio(r, "fair_curvature")), f'"{r["note"]}"', cell(c.fair_one_time_ms),
                cell(c.heap_peak_bytes / c.vertices), cell(c.heap_visitor_bytes / c.vertices),
                cell(c.mesh_bytes / c.vertices), cell(c.peak_rss_mib), cell(c.load_average)]) + "\n")
    return "".join(lines)


def plot_files(meshes, directory):
    """One column per (method, concurrency): the size series as lines, the other meshes as dots."""
    columns = {}
    for c in meshes:
        for r in c.rows:
            columns.setdefault(r["id"] + "_" + r["tag"],
                               r["method"] + (f" ({r['threads']} threads)" if r["tag"] == "par" else ""))
    keys = list(columns)
    for name, series in (("speed_series.dat", True), ("speed_meshes.dat", False)):
        lines = ["# vertices " + " ".join(keys) + " mesh\n"]
        for c in sorted((c for c in meshes if c.series == series), key=lambda c: c.vertices):
            cells = []
            for k in keys:
                v = NAN
                for r in c.rows:
                    if r["id"] + "_" + r["tag"] == k and finite(r["ms"]):
                        v = c.per_vertex(r["ms"])
                cells.append(f"{v:f}" if finite(v) else "NaN")
            lines.append(f"{c.vertices} " + " ".join(cells) + f" {c.name}\n")
        write(os.path.join(directory, name), "".join(lines))
    vs = [c.vertices for c in meshes]
    colours = ["#000000", "#d62728", "#ff7f0e", "#9467bd", "#e377c2", "#1f77b4", "#2ca02c", "#8c564b", "#17becf",
               "#bcbd22", "#7f7f7f", "#393b79"]
    gp = ["set terminal pngcairo size 1100,900\nset output 'speed_ns_per_vertex.png'\n",
          f"set xrange [{min(vs) / 1.4:g}:{max(vs) * 1.8:g}]\n",
          "set title 'One iteration per vertex (lines: generated patch series; filled dots: other meshes)'\n"
          "set xlabel 'number of vertices'\nset ylabel 'ns per vertex per iteration'\n"
          "set logscale xy\nset grid\nset key outside below left Left reverse maxrows 5\nset datafile missing 'NaN'\n"
          "set termoption noenhanced\n"
          "set xtics ('1k' 1e3, '3k' 3e3, '10k' 1e4, '30k' 3e4, '100k' 1e5, '300k' 3e5, '1M' 1e6, '3M' 3e6)\n"
          "plot \\\n"]
    for i, k in enumerate(keys):
        style = f"lc rgb '{colours[i % 12]}' lw 2 dt {1 + i // 12}"
        title = columns[k].replace("'", " ")
        gp.append(f"  'speed_series.dat' using 1:{i + 2} with linespoints {style} pt 6 title '{title}', \\\n"
                  f"  'speed_meshes.dat' using 1:{i + 2} with points {style} pt 7 ps 1.3 notitle, \\\n")
    label = keys.index("fair_curvature_seq") + 2 if "fair_curvature_seq" in keys else 2
    gp.append(f"  'speed_meshes.dat' using 1:{label}:{len(keys) + 2} with labels left offset 1,0 font ',9' notitle\n")
    write(os.path.join(directory, "speed.gp"), "".join(gp))


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    directory, quick = argv[1], "--quick" in argv
    core = argv[argv.index("--core") + 1] if "--core" in argv else "unknown"
    meshes, skipped, failed, env = [], [], [], None
    for name, j in load_all(directory, "iteration_cost").items():
        m = j["mesh"]
        if "skipped" in m:
            skipped.append(f"{m['name']} ({m['skipped']})")
        elif "failed" in m:
            failed.append(f"{m['name']}: {m['failed']}")
        else:
            meshes.append(Mesh(j))
            env = env or j["environment"]
    order = {n: i for i, n in enumerate(argv[argv.index("--order") + 1].split(","))} if "--order" in argv else {}
    meshes.sort(key=lambda c: order.get(c.name, len(order)))
    if meshes:
        write(os.path.join(directory, "speed.md"), speed_md(meshes, skipped, failed, env, quick, core))
        write(os.path.join(directory, "speed.csv"), speed_csv(meshes))
        plot_files(meshes, directory)
    return 0 if meshes and not failed else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
