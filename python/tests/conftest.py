# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared meshes of the tests: small ones made here, CGAL's bunny00 through the
C++ reference program (smf_python_reference), which also gives fair_mesh()'s
result on the Surface_mesh it read."""
import os
import subprocess

import numpy as np
import pytest

import surface_mesh_fairing as smf


def grid(n=12, noise=0.02, seed=1):
    """An open n x n patch of a paraboloid with noise: one boundary loop."""
    rng = np.random.default_rng(seed)
    u, v = np.meshgrid(np.linspace(-1, 1, n), np.linspace(-1, 1, n), indexing="ij")
    z = 0.3 * (u * u + v * v) + noise * rng.standard_normal(u.shape)
    vertices = np.column_stack([u.ravel(), v.ravel(), z.ravel()])
    faces = []
    for i in range(n - 1):
        for j in range(n - 1):
            a, b, c, d = i * n + j, (i + 1) * n + j, (i + 1) * n + j + 1, i * n + j + 1
            faces += [(a, b, c), (a, c, d)]
    return vertices, np.array(faces, dtype=np.int64)


def noisy_sphere(subdivisions=3, noise=0.02, seed=2):
    """A closed icosphere with noise."""
    t = (1 + 5 ** 0.5) / 2
    vertices = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
                (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
             (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11),
             (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    vertices = [np.array(p, float) / np.linalg.norm(p) for p in vertices]
    for _ in range(subdivisions):
        middle = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in middle:
                p = vertices[a] + vertices[b]
                vertices.append(p / np.linalg.norm(p))
                middle[key] = len(vertices) - 1
            return middle[key]

        faces = [g for a, b, c in faces
                 for g in ((a, mid(a, b), mid(c, a)), (b, mid(b, c), mid(a, b)), (c, mid(c, a), mid(b, c)),
                           (mid(a, b), mid(b, c), mid(c, a)))]
    rng = np.random.default_rng(seed)
    v = np.array(vertices) * (1 + noise * rng.standard_normal((len(vertices), 1)))
    return v, np.array(faces, dtype=np.int32)


@pytest.fixture
def patch():
    return grid()


@pytest.fixture
def sphere():
    return noisy_sphere()


class Reference:
    """fair_mesh() in C++ on a mesh file read into a Surface_mesh: its arrays and its result."""

    def __init__(self, mesh, directory, iterations=20, rate=0.1, irregularity_rate=0.01, features="none"):
        program = os.environ.get("SMF_PYTHON_REFERENCE")
        if not program:
            pytest.skip("SMF_PYTHON_REFERENCE is not set (ctest sets it)")
        subprocess.run([program, mesh, str(directory), str(iterations), repr(rate), repr(irregularity_rate),
                        features], check=True)
        self.vertices = np.fromfile(directory / "vertices.f64").reshape(-1, 3)
        self.faces = np.fromfile(directory / "faces.i64", dtype=np.int64).reshape(-1, 3)
        self.faired = np.fromfile(directory / "faired.f64").reshape(-1, 3)
        fields = (directory / "stats.txt").read_text().split()
        self.iterations, self.last_average_move, self.mean_edge_length = int(fields[0]), float(fields[1]), float(
            fields[2])


def cgal_data(name):
    root = os.environ.get("CGAL_DATA_DIR")
    if not root or not os.path.exists(os.path.join(root, name)):
        pytest.skip("CGAL's data set is not found (CGAL_DATA_DIR)")
    return os.path.join(root, name)
