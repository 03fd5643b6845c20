# SPDX-License-Identifier: GPL-3.0-or-later
"""examples/Surface_mesh_fairing/python/fair_scan.py on a PLY with a confidence."""
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import noisy_sphere


def test_fair_scan(tmp_path):
    meshio = pytest.importorskip("meshio")
    example = os.path.join(os.environ.get("SMF_EXAMPLES_DIR", ""), "python", "fair_scan.py")
    if not os.path.exists(example):
        pytest.skip("SMF_EXAMPLES_DIR is not set (ctest sets it)")
    v, f = noisy_sphere(3)
    confidence = np.linspace(0, 1, len(v)).astype(np.float32)
    intensity = np.arange(len(v), dtype=np.float32)
    meshio.write(tmp_path / "scan.ply", meshio.Mesh(v, [("triangle", f)],
                                                      point_data={"confidence": confidence, "intensity": intensity}))
    run = subprocess.run([sys.executable, example, str(tmp_path / "scan.ply"), str(tmp_path / "faired.ply")],
                         capture_output=True, text=True, check=True)
    assert "iterations: 20" in run.stdout
    faired = meshio.read(tmp_path / "faired.ply")
    assert np.array_equal(faired.point_data["intensity"], intensity)
    assert np.array_equal(faired.point_data["confidence"], confidence)
    assert np.array_equal(faired.cells_dict["triangle"], f)
    moved = np.linalg.norm(faired.points - v, axis=1)
    assert moved[-1] == 0 and moved[: len(v) // 2].mean() > moved[len(v) // 2:].mean() > 0
