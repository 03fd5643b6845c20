# SPDX-License-Identifier: GPL-3.0-or-later
"""fair_triangle_soup() on a Moebius strip, fair_polyline() in 2D and 3D."""
import numpy as np
import pytest

import surface_mesh_fairing as smf


def moebius(n=40, m=5, noise=0.01, seed=4):
    rng = np.random.default_rng(seed)
    points = []
    for i in range(n):
        t = 2 * np.pi * i / n
        for j in range(m):
            s = -0.3 + 0.6 * j / (m - 1)
            points.append(((1 + s * np.cos(t / 2)) * np.cos(t), (1 + s * np.cos(t / 2)) * np.sin(t), s * np.sin(t / 2)))
    triangles = []
    for i in range(n):
        for j in range(m - 1):
            a, b = i * m + j, i * m + j + 1
            if i + 1 < n:
                c, d = (i + 1) * m + j, (i + 1) * m + j + 1
            else:  # the half twist: the strip closes upside down
                c, d = m - 1 - j, m - 2 - j
            triangles += [(a, c, b), (b, c, d)]
    return np.array(points) + noise * rng.standard_normal((n * m, 3)), np.array(triangles)


def test_moebius_strip():
    p, t = moebius()
    with pytest.raises(ValueError, match="non-manifold or inconsistently oriented"):
        smf.fair_mesh(p, t)
    out, stats = smf.fair_triangle_soup(p, t)
    assert out.shape == p.shape and stats.number_of_boundary_loops == 1
    assert stats.number_of_moving_inner_vertices > 0 and not np.array_equal(out, p)
    mask = np.zeros(len(p), bool)
    mask[:10] = True
    fixed, _ = smf.fair_triangle_soup(p, t, constrained=mask)
    assert np.array_equal(fixed[mask], p[mask])
    rigid, _ = smf.fair_triangle_soup(p, t, rigidity=mask.astype(float))
    assert np.array_equal(rigid, fixed)


def test_soup_features():
    p, t = moebius()
    edges = np.array([(t[k][0], t[k][2]) for k in range(0, 40, 2)])  # edges across the strip
    out, stats = smf.fair_triangle_soup(p, t, features=edges)
    assert not np.array_equal(out, smf.fair_triangle_soup(p, t)[0]) and stats.number_of_curves > 1


def test_polyline_2d_closed_and_open():
    rng = np.random.default_rng(5)
    a = np.linspace(0, 2 * np.pi, 50, endpoint=False)
    circle = np.column_stack([np.cos(a), np.sin(a)]) + 0.02 * rng.standard_normal((50, 2))
    out, stats = smf.fair_polyline(circle, closed=True)
    assert out.shape == (50, 2) and stats.number_of_curves == 1
    radius = np.linalg.norm(out, axis=1)
    assert radius.std() < np.linalg.norm(circle, axis=1).std()
    opened, _ = smf.fair_polyline(circle)
    assert np.array_equal(opened[[0, -1]], circle[[0, -1]]) and not np.array_equal(opened, out)


def test_polyline_3d_float32_constrained():
    rng = np.random.default_rng(6)
    s = np.linspace(0, 1, 30)
    line = (np.column_stack([s, s * s, np.sin(3 * s)]) + 0.01 * rng.standard_normal((30, 3))).astype(np.float32)
    mask = np.zeros(30, bool)
    mask[10] = True
    out, _ = smf.fair_polyline(line, constrained=mask)
    assert out.dtype == np.float32 and out[10].tobytes() == line[10].tobytes() and not np.array_equal(out, line)
