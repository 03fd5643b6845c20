#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The overhead of the Python module: smf.fair_mesh() on numpy arrays against
the C++ fair_mesh() on a Surface_mesh of the same mesh, in the same run,
sequential, in rounds (C++, Python, C++, ...), medians of the rounds. The C++
side is python/tests/reference.cpp (smf_python_reference of the build), which
reads the mesh file, writes its arrays and times REPEATS fair_mesh() calls on
copies of the mesh in one process (the median); the Python side times REPEATS
whole calls in this process, conversions in and out included (the median).
Both sides run warm, in a process that already fairs: a fresh process' first
call is faster than a later one by page and cache effects, not by its code.

  overhead.py --reference BUILD/python/smf_python_reference [--repeats 5] [--rounds 3] [--iterations 20] MESH...
"""
import argparse
import pathlib
import statistics
import subprocess
import tempfile
import time

import numpy as np

import surface_mesh_fairing as smf


def cpp_seconds(reference, mesh, directory, iterations, repeats):
    subprocess.run([reference, mesh, directory, str(iterations), "0.1", "0.01", "none", str(repeats)], check=True)
    return float((pathlib.Path(directory) / "stats.txt").read_text().split()[3])


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--reference", required=True)
    parser.add_argument("--repeats", type=int, default=5, help="calls a round, on each side")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--iterations", type=int, default=20)
    parser.add_argument("meshes", nargs="+")
    a = parser.parse_args()
    print("| mesh | vertices | C++ fair_mesh() s | smf.fair_mesh() s | overhead | bit-identical |")
    print("|---|---:|---:|---:|---:|---|")
    for mesh in a.meshes:
        with tempfile.TemporaryDirectory() as directory:
            cpp_seconds(a.reference, mesh, directory, a.iterations, 1)  # the arrays
            d = pathlib.Path(directory)
            v = np.fromfile(d / "vertices.f64").reshape(-1, 3)
            f = np.fromfile(d / "faces.i64", dtype=np.int64).reshape(-1, 3)
            faired = np.fromfile(d / "faired.f64").reshape(-1, 3)
            cpp, py = [], []
            for _ in range(a.rounds):
                cpp.append(cpp_seconds(a.reference, mesh, directory, a.iterations, a.repeats))
                calls = []
                for _ in range(a.repeats):
                    start = time.perf_counter()
                    out, _ = smf.fair_mesh(v, f, iterations=a.iterations, threads=1)
                    calls.append(time.perf_counter() - start)
                py.append(statistics.median(calls))
            c, p = statistics.median(cpp), statistics.median(py)
            print("| %s | %d | %.4f | %.4f | %+.1f %% | %s |" % (pathlib.Path(mesh).name, len(v), c, p,
                                                              100 * (p - c) / c, out.tobytes() == faired.tobytes()))


if __name__ == "__main__":
    main()
