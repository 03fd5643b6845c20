#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The table of issue 10 item 5 (a stop that stops) from the JSON of the
driver stopping in RESULTS_DIR (stopping.json): stopping.md, where the stop
rule ends a run of 400 allowed iterations against the smallest mean distance
to the clean surface over those 400 iterations, and where the raw scans stop.

usage: stopping_tables.py RESULTS_DIR [--core TEXT]
  TEXT: the core commit the numbers are for, written under the title."""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
from smf_tables import fixed, md_table, tables_main  # noqa: E402


def denoising_rows(records):
    rows = []
    for r in records:
        d = r["distances"]
        k = r["stop_iteration"]
        rows.append([f"{r['mesh']}, σ = {r['sigma']:g} E", f"`{r['config']}`" if "::" in r["config"] else r["config"],
                     fixed(r["input_distance"], 4), f"{fixed(r['best_distance'], 4)} ({r['best_iteration']})",
                     k, r["stop_reason"], fixed(r["distance_at_stop"], 4),
                     f"{100 * (r['distance_at_stop'] / r['best_distance'] - 1):.1f} %",
                     fixed(d[-1], 4)])
    return rows


def stopping_md(d, provenance):
    allowed = d["allowed_iterations"]
    text = ("# A stop that stops (issue 10, item 5)\n\n" + provenance +
            "Driver `stopping` (`benchmark/Surface_mesh_fairing/quality/stopping.cpp`). fair_mesh() with "
            f"{allowed} iterations allowed, at the package defaults (λ = 0.1, λu = 0.01, "
            "`minimal_move_decrease` 0.1) and with `presets::noise()` (λ = 0.3, λu = 0.1, 0.2), on the "
            "denoising sets of `smf_bench/sets.h` (Gaussian noise, fixed seeds). *Stops at*: the run with the "
            "stop rule (step 10 and the convergence rule); *smallest distance*: the same run with "
            f"`minimal_move_decrease(0)` over all {allowed} iterations, the mean vertex distance to the clean "
            "surface (/ E of the clean mesh) after every iteration, its minimum and where. The stop rule does "
            "not change the moves, so both runs agree up to the stop.\n\n")
    text += md_table(["input", "parameters", "noisy input", "smallest distance (at iteration)",
                      "stops at:", "why", "distance there:", "above the smallest:", f"after {allowed}:"],
                     denoising_rows(d["records"]))
    if d["raw_scans"]:
        text += ("\nThe raw scans (no reference: the stop iteration only), at the package defaults:\n\n" +
                 md_table(["scan", "vertices:", "stops at:", "why"],
                          [[r["set"], r["vertices"], r["stop_iteration"], r["stop_reason"]]
                           for r in d["raw_scans"]]))
    for m in d["missing"]:
        text += f"\nSkipped {m['set']}: {m['missing']}.\n"
    return text


if __name__ == "__main__":
    tables_main(__doc__, (("stopping", stopping_md),))
