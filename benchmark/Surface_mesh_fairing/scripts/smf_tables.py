# SPDX-License-Identifier: GPL-3.0-or-later
"""What the table scripts share: reading the drivers' JSON, the number
formats of the tables, Markdown and CSV writing."""
import datetime
import json
import math
import os
import sys


def load(path):
    """A driver's JSON (null stands for a non-finite value)."""
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def load_all(directory, driver):
    """{set or mesh name: JSON} of the files <driver>_<name>.json in directory."""
    found = {}
    prefix = driver + "_"
    for f in sorted(os.listdir(directory)):
        if f.startswith(prefix) and f.endswith(".json"):
            found[f[len(prefix):-len(".json")]] = load(os.path.join(directory, f))
    return found


def num(x):
    return float("nan") if x is None else float(x)


def finite(x):
    return x is not None and math.isfinite(x)


def fixed(x, decimals):
    """x with a fixed number of decimals, '—' if not finite."""
    return f"{x:.{decimals}f}" if finite(x) else "—"


def sig(x, digits=3):
    """x with `digits` significant digits (printf's %g), '—' if not finite."""
    return f"{x:.{digits}g}" if finite(x) else "—"


def g6(x):
    """A C++ stream's default format, for the CSV files of the plots."""
    x = num(x)
    return "nan" if math.isnan(x) else f"{x:g}"


def md_table(header, rows):
    """A Markdown table; header cells ending in ':' are right-aligned."""
    out = "| " + " | ".join(h.rstrip(":") for h in header) + " |\n"
    out += "|" + "|".join("--:" if h.endswith(":") else "---" for h in header) + "|\n"
    for r in rows:
        out += "| " + " | ".join(str(c) for c in r) + " |\n"
    return out


def write(path, text):
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def write_csv(path, header, rows):
    """Comma-separated, for gnuplot: cells are written as given."""
    write(path, ",".join(header) + "\n" + "".join(",".join(str(c) for c in r) + "\n" for r in rows))


def tables_main(usage, makers):
    """The command line RESULTS_DIR [--core TEXT] of a table script: each
    (name, make) of `makers` turns RESULTS_DIR/name.json, if there, into
    name.md, make(json, provenance) naming the core commit and the run."""
    if len(sys.argv) not in (2, 4) or (len(sys.argv) == 4 and sys.argv[2] != "--core"):
        sys.exit(usage)
    directory = sys.argv[1]
    core = sys.argv[3] if len(sys.argv) == 4 else "unknown"
    run = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    provenance = f"Core {core}, run {run}.\n\n"
    for name, make in makers:
        path = os.path.join(directory, name + ".json")
        if os.path.exists(path):
            write(os.path.join(directory, name + ".md"), make(load(path), provenance))
