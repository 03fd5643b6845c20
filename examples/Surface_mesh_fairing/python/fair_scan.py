#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Fairs a scanned mesh (PLY) with surface_mesh_fairing: the noise preset,
feature curves detected (as fair-mesh --preset noise --features auto), and the
scanner's per-vertex confidence as rigidity (as --rigidity confidence), so
that the vertices the scanner trusts most move least. The point data of the
file (confidence, intensity, colours, ...) are written back with the faired
positions.

  fair_scan.py INPUT.ply OUTPUT.ply [--confidence NAME]
"""
import argparse

import meshio
import numpy as np

import surface_mesh_fairing as smf


def rigidity_of(confidence):
    """The confidence mapped to [0, 1], the most confident vertices exactly 1 (they stay in place)."""
    c = np.asarray(confidence, dtype=np.float64)
    low, high = c.min(), c.max()
    return np.zeros_like(c) if high == low else (c - low) / (high - low)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("input")
    parser.add_argument("output")
    parser.add_argument("--confidence", default="confidence", help="the vertex property read as rigidity")
    a = parser.parse_args()

    scan = meshio.read(a.input)
    faces = scan.cells_dict["triangle"]
    confidence = scan.point_data.get(a.confidence)
    rigidity = None if confidence is None else rigidity_of(confidence)

    points, stats = smf.fair_mesh(scan.points, faces, preset="noise", features="auto", rigidity=rigidity)
    print(stats)

    meshio.write(a.output, meshio.Mesh(points, [("triangle", faces)], point_data=scan.point_data), binary=True)


if __name__ == "__main__":
    main()
