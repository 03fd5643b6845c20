# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad input: ValueError or TypeError with a clear message, the inputs untouched."""
import numpy as np
import pytest

import surface_mesh_fairing as smf


def check_untouched(call, v, f, error, match):
    v0, f0 = np.array(v, copy=True), np.array(f, copy=True)
    with pytest.raises(error, match=match):
        call()
    assert np.array_equal(np.asarray(v), v0, equal_nan=True) and np.array_equal(np.asarray(f), f0)


def test_shapes(sphere):
    v, f = sphere
    check_untouched(lambda: smf.fair_mesh(v[:, :2], f), v, f, ValueError, r"vertices must be an array of shape \(n, 3\)")
    check_untouched(lambda: smf.fair_mesh(v, f[:, :2]), v, f, ValueError, r"faces must be an array of shape \(m, 3\)")
    check_untouched(lambda: smf.fair_mesh(v.ravel(), f), v, f, ValueError, "shape")


def test_dtypes(sphere):
    v, f = sphere
    check_untouched(lambda: smf.fair_mesh(v.astype(np.int64), f), v, f, TypeError, "float64 or float32")
    check_untouched(lambda: smf.fair_mesh(v, f.astype(float)), v, f, TypeError, "integers")


def test_non_finite(sphere):
    v, f = sphere
    v = v.copy()
    v[5, 1] = np.nan
    check_untouched(lambda: smf.fair_mesh(v, f), v, f, ValueError, "NaN or infinite")
    v[5, 1] = np.inf
    check_untouched(lambda: smf.fair_triangle_soup(v, f), v, f, ValueError, "NaN or infinite")


def test_indices_out_of_range(sphere):
    v, f = sphere
    bad = f.copy()
    bad[3, 2] = len(v)
    check_untouched(lambda: smf.fair_mesh(v, bad), v, bad, ValueError, r"faces\[3, 2\] = %d is not a vertex index" % len(v))
    bad[3, 2] = -1
    check_untouched(lambda: smf.fair_mesh(v, bad), v, bad, ValueError, "is not a vertex index")
    check_untouched(lambda: smf.fair_triangle_soup(v, bad), v, bad, ValueError, "is not a vertex index")


def test_non_manifold(sphere):
    v, f = sphere
    three = np.vstack([f, [[f[0][0], f[0][1], len(v) - 1]]])  # a third face on an edge
    check_untouched(lambda: smf.fair_mesh(v, three), v, three, ValueError, "non-manifold.*repair")
    flipped = f.copy()
    flipped[7] = flipped[7][::-1]
    check_untouched(lambda: smf.fair_mesh(v, flipped), v, flipped, ValueError, "inconsistently oriented")
    repeated = f.copy()
    repeated[2, 1] = repeated[2, 0]
    check_untouched(lambda: smf.fair_mesh(v, repeated), v, repeated, ValueError, "repeats a vertex")
    check_untouched(lambda: smf.fair_triangle_soup(v, three), v, three, ValueError, "more than two triangles")


def test_parameters(sphere):
    v, f = sphere
    for keywords, error, match in (({"curvature_rate": 1.5}, ValueError, "lambda must lie in"),
                                   ({"irregularity_rate": 0.0}, ValueError, "lambda_u"),
                                   ({"iterations": -1}, ValueError, "iterations must be >= 0"),
                                   ({"iterations": 2.5}, TypeError, "iterations must be an int"),
                                   ({"schedule": (0, 0)}, ValueError, "schedule"),
                                   ({"min_decrease": 1.0}, ValueError, "minimal decrease"),
                                   ({"time_limit": -1.0}, ValueError, "running time"),
                                   ({"min_move": -1.0}, ValueError, "theta_mov"),
                                   ({"preset": "Noise"}, ValueError, "preset must be one of paper, noise"),
                                   ({"threads": 0}, ValueError, "threads must be from 1"),
                                   ({"safety": 1}, TypeError, "True or False"),
                                   ({"callback": 3}, TypeError, "callable"),
                                   ({"constrained": np.zeros(3, bool)}, ValueError, r"constrained must be .* shape \(%d,\)" % len(v)),
                                   ({"rigidity": np.full(len(v), 2.0)}, ValueError, r"rigidity_map is not in \[0, 1\]"),
                                   ({"features": "sharp"}, ValueError, "features must be 'auto'"),
                                   ({"features": 200}, ValueError, "between 0 and 180"),
                                   ({"features": np.array([[0, len(v) - 1]])}, ValueError, "is not an edge"),
                                   ({"region": np.array([len(f)])}, ValueError, "region"),
                                   ({"iteratons": 3}, TypeError, "unexpected keyword argument 'iteratons'")):
        check_untouched(lambda: smf.fair_mesh(v, f, **keywords), v, f, error, match)


def test_polyline_errors():
    with pytest.raises(ValueError, match=r"\(n, 2\) or \(n, 3\)"):
        smf.fair_polyline(np.zeros((5, 4)))
    with pytest.raises(ValueError, match="at least 3 points"):
        smf.fair_polyline(np.zeros((2, 2)), closed=True)
    with pytest.raises(TypeError, match="unexpected keyword argument 'features'"):
        smf.fair_polyline(np.zeros((5, 2)), features="auto")


def test_docstrings():
    for function in (smf.fair_mesh, smf.fair_triangle_soup, smf.fair_polyline, smf.detect_feature_curves):
        assert function.__doc__ and len(function.__doc__) > 200
    for keyword in ("iterations", "curvature_rate", "constrained", "features", "rigidity", "region", "callback",
                    "threads", "time_limit", "preset"):
        assert keyword in smf.fair_mesh.__doc__
    assert smf.__version__.count(".") == 2
