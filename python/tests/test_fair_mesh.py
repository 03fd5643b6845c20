# SPDX-License-Identifier: GPL-3.0-or-later
"""smf.fair_mesh(): shapes and dtypes, the result of C++ bit for bit, the
keywords of the mesh (features, rigidity, constrained, region), threads."""
import numpy as np
import pytest

import surface_mesh_fairing as smf
from conftest import Reference, cgal_data, grid


def test_shapes_and_dtypes(sphere):
    v, f = sphere
    for dtype in (np.float64, np.float32):
        out, stats = smf.fair_mesh(v.astype(dtype), f, iterations=3)
        assert out.dtype == dtype and out.shape == v.shape and out.flags.c_contiguous
        assert stats.number_of_iterations == 3 and not np.array_equal(out, v.astype(dtype))
    for index in (np.int8, np.uint16, np.int32, np.uint32, np.int64, np.uint64):
        if len(v) <= np.iinfo(index).max:
            out, _ = smf.fair_mesh(v, f.astype(index), iterations=2)
            assert np.array_equal(out, smf.fair_mesh(v, f, iterations=2)[0])


def test_inputs_unmodified_and_any_strides(sphere):
    v, f = sphere
    v0, f0 = v.copy(), f.copy()
    expected, _ = smf.fair_mesh(v, f, iterations=4)
    assert np.array_equal(v, v0) and np.array_equal(f, f0)
    fortran = np.asfortranarray(v)
    sliced = np.hstack([v, np.zeros((len(v), 1))])[:, :3]  # non-contiguous rows
    assert not sliced.flags.c_contiguous and not fortran.flags.c_contiguous
    for vertices, faces in ((fortran, f), (sliced, f), (v, np.asfortranarray(f)), (v.tolist(), f.tolist())):
        out, _ = smf.fair_mesh(vertices, faces, iterations=4)
        assert np.array_equal(out, expected)


def test_bit_identical_to_cpp_on_bunny00(tmp_path):
    ref = Reference(cgal_data("meshes/bunny00.off"), tmp_path)
    out, stats = smf.fair_mesh(ref.vertices, ref.faces)
    assert out.tobytes() == ref.faired.tobytes()
    assert not np.array_equal(out, ref.vertices)
    assert stats.number_of_iterations == ref.iterations
    assert stats.last_average_move == ref.last_average_move and stats.mean_edge_length == ref.mean_edge_length


@pytest.mark.parametrize("mesh", ["meshes/mech-holes-shark.off", "meshes/elephant-with-holes.off"])
def test_bit_identical_to_cpp_with_boundaries(tmp_path, mesh):
    ref = Reference(cgal_data(mesh), tmp_path, iterations=10, rate=0.3, irregularity_rate=0.1)
    out, stats = smf.fair_mesh(ref.vertices, ref.faces, iterations=10, curvature_rate=0.3, irregularity_rate=0.1)
    assert stats.number_of_boundary_loops > 0
    assert out.tobytes() == ref.faired.tobytes() and stats.mean_edge_length == ref.mean_edge_length


def test_bit_identical_to_cpp_with_features(tmp_path):
    ref = Reference(cgal_data("meshes/fandisk.off"), tmp_path, rate=0.3, irregularity_rate=0.1, features="auto")
    out, stats = smf.fair_mesh(ref.vertices, ref.faces, features="auto", curvature_rate=0.3, irregularity_rate=0.1)
    assert stats.number_of_curves > 0
    assert out.tobytes() == ref.faired.tobytes()


def test_features_auto_angle_edges():
    v, f = grid(10, noise=0.0)
    v[:, 2] = np.abs(v[:, 0] - 1 / 9)  # a crease along a row of vertices
    v[:, 2] += 0.01 * np.random.default_rng(3).standard_normal(len(v))
    edges = smf.detect_feature_curves(v, f, angle=30)
    assert edges.ndim == 2 and edges.shape[1] == 2 and len(edges) > 0 and (edges[:, 0] < edges[:, 1]).all()
    by_auto = smf.fair_mesh(v, f, features=30)
    by_edges = smf.fair_mesh(v, f, features=edges)
    none = smf.fair_mesh(v, f)
    assert np.array_equal(by_auto[0], by_edges[0]) and by_auto[1].number_of_curves > none[1].number_of_curves
    assert not np.array_equal(by_auto[0], none[0])
    assert smf.fair_mesh(v, f, features="auto")[0].tobytes() == smf.fair_mesh(v, f, features=60.0)[0].tobytes()


def test_constrained_and_constrain_boundary(patch):
    v, f = patch
    mask = np.zeros(len(v), bool)
    mask[::3] = True
    out, _ = smf.fair_mesh(v, f, constrained=mask)
    assert np.array_equal(out[mask], v[mask]) and not np.array_equal(out[~mask], v[~mask])
    out, stats = smf.fair_mesh(v, f, constrain_boundary=True)
    border = np.zeros(len(v), bool)
    n = 12
    border[:n] = border[-n:] = border[::n] = border[n - 1::n] = True
    assert np.array_equal(out[border], v[border]) and stats.number_of_moving_curve_vertices == 0
    assert not np.array_equal(smf.fair_mesh(v, f)[0][border], v[border])


def test_rigidity(patch):
    v, f = patch
    r = np.zeros(len(v))
    r[: len(v) // 2] = 1.0
    out, _ = smf.fair_mesh(v, f, rigidity=r)
    assert np.array_equal(out[: len(v) // 2], v[: len(v) // 2])
    assert not np.array_equal(out[len(v) // 2:], v[len(v) // 2:])
    assert np.array_equal(smf.fair_mesh(v, f, rigidity=np.zeros(len(v)))[0], smf.fair_mesh(v, f)[0])
    half = smf.fair_mesh(v, f, rigidity=np.full(len(v), 0.5), iterations=1)[0]
    free = smf.fair_mesh(v, f, iterations=1)[0]
    assert np.abs(half - v).sum() < np.abs(free - v).sum()


def test_arrays_read_as_their_surface_mesh(tmp_path):
    """The whole mesh without features is read straight from the arrays; a region of all faces goes through a
    Surface_mesh: held, rigid and boundary vertices, boundaries and an isolated vertex give the same bits."""
    ref = Reference(cgal_data("meshes/elephant-with-holes.off"), tmp_path, iterations=1)
    v = np.vstack([ref.vertices, [[0.0, 0.0, 0.0]]])  # an isolated vertex last
    f = ref.faces
    rng = np.random.default_rng(4)
    mask = rng.random(len(v)) < 0.1
    r = np.where(rng.random(len(v)) < 0.2, 1.0, rng.random(len(v)))
    every_face = np.arange(len(f))
    for keywords in ({}, {"constrained": mask}, {"rigidity": r}, {"constrain_boundary": True},
                     {"constrained": mask, "rigidity": r, "constrain_boundary": True, "features": False}):
        arrays, stats = smf.fair_mesh(v, f, iterations=6, curvature_rate=0.3, irregularity_rate=0.1, **keywords)
        mesh, mesh_stats = smf.fair_mesh(v, f, iterations=6, curvature_rate=0.3, irregularity_rate=0.1,
                                         region=every_face, **keywords)
        assert arrays.tobytes() == mesh.tobytes() and not np.array_equal(arrays, v), keywords
        for field in ("number_of_iterations", "last_average_move", "mean_edge_length", "number_of_boundary_loops",
                      "number_of_moving_curve_vertices"):
            assert getattr(stats, field) == getattr(mesh_stats, field), (field, keywords)
        assert stats.number_of_boundary_loops > 0


def test_region(patch):
    v, f = patch
    region = np.arange(len(f) // 2)
    out, _ = smf.fair_mesh(v, f, region=region)
    inside = np.unique(f[region])
    outside = np.setdiff1d(np.arange(len(v)), inside)
    assert np.array_equal(out[outside], v[outside]) and not np.array_equal(out[inside], v[inside])
    border_faired, _ = smf.fair_mesh(v, f, region=region, fair_region_border=True)
    assert not np.array_equal(border_faired, out)


def test_threads_identical(sphere):
    v, f = sphere
    one, s1 = smf.fair_mesh(v, f, threads=1)
    two, s2 = smf.fair_mesh(v, f, threads=2)
    default, _ = smf.fair_mesh(v, f)
    assert one.tobytes() == two.tobytes() == default.tobytes()
    assert s1.last_average_move == s2.last_average_move


def test_presets(sphere):
    v, f = sphere
    assert list(smf.presets) == ["paper", "noise", "regularity", "accurate", "cad"]
    assert smf.presets["noise"]["curvature_rate"] == 0.3 and smf.presets["cad"]["iterations"] == 200
    assert smf.presets["accurate"]["curvature_traits"] == "Laplacian_curvature_traits"
    noise = smf.fair_mesh(v, f, preset="noise", iterations=5)[0]
    same = smf.fair_mesh(v, f, iterations=5, curvature_rate=0.3, irregularity_rate=0.1, min_decrease=0.2)[0]
    assert np.array_equal(noise, same) and not np.array_equal(noise, smf.fair_mesh(v, f, iterations=5)[0])
    accurate = smf.fair_mesh(v, f, preset="accurate", iterations=5)[0]
    assert not np.array_equal(accurate, smf.fair_mesh(v, f, iterations=5, curvature_rate=0.5,
                                                      irregularity_rate=0.1)[0])
    assert smf.fair_mesh(v, f, preset="paper")[0].tobytes() == smf.fair_mesh(v, f)[0].tobytes()


def test_normal_guidance(sphere):
    """The cad preset fairs along the normal field; features turn it off unless it is asked for."""
    v, f = sphere
    assert smf.presets["cad"]["normal_guidance"] and not smf.presets["noise"]["normal_guidance"]
    cad, s = smf.fair_mesh(v, f, preset="cad", iterations=5)
    assert s.number_of_normal_field_iterations > 0
    assert s.number_of_iterations == s.number_of_normal_field_iterations + 5
    same, _ = smf.fair_mesh(v, f, iterations=5, curvature_rate=0.3, irregularity_rate=0.28, min_decrease=0.2,
                            normal_guidance=True)
    assert cad.tobytes() == same.tobytes()
    off, s_off = smf.fair_mesh(v, f, preset="cad", iterations=5, normal_guidance=False)
    assert s_off.number_of_normal_field_iterations == 0 and not np.array_equal(off, cad)
    beside, s_beside = smf.fair_mesh(v, f, preset="cad", iterations=5, features=30.)
    assert s_beside.number_of_normal_field_iterations == 0
    kept, s_kept = smf.fair_mesh(v, f, preset="cad", iterations=5, features=30., normal_guidance=True)
    assert s_kept.number_of_normal_field_iterations > 0
    seen = []
    smf.fair_mesh(v, f, preset="cad", iterations=2, callback=lambda r: seen.append(r.criterion))
    assert seen[0] == "normal_field" and seen[-1] in ("curvature", "irregularity")
    with pytest.raises(ValueError):
        smf.fair_mesh(v, f, normal_guidance=True, normal_filter_sigma=0.)


def test_statistics(sphere):
    v, f = sphere
    _, s = smf.fair_mesh(v, f, iterations=4, measure_criteria=True)
    assert s.number_of_iterations == 4 and s.stop_reason == "maximum_number_of_iterations"
    assert s.criteria_after.H_avg < s.criteria_before.H_avg and s.criteria_before.number_of_moving_vertices == len(v)
    text = repr(s)
    assert "iterations: 4" in text and "stopped because: the iteration limit was reached" in text
    with pytest.raises(AttributeError):
        s.number_of_iterations = 3
    _, s = smf.fair_mesh(v, f, iterations=1000, min_move=0.1)
    assert s.stop_reason in ("minimal_average_move", "converged") and s.number_of_iterations < 1000


def test_float32_as_the_tool_on_a_float_ply(tmp_path, sphere):
    import os
    import subprocess
    tool = os.environ.get("SMF_FAIR_MESH_TOOL")
    if not tool:
        pytest.skip("SMF_FAIR_MESH_TOOL is not set (ctest sets it)")
    v, f = sphere
    v = v.astype(np.float32)
    header = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
              "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n"
              % (len(v), len(f)))
    faces = np.zeros(len(f), dtype=[("n", "u1"), ("i", "<i4", 3)])
    faces["n"], faces["i"] = 3, f
    with open(tmp_path / "in.ply", "wb") as out:
        out.write(header.encode())
        out.write(v.astype("<f4").tobytes())
        out.write(faces.tobytes())
    subprocess.run([tool, str(tmp_path / "in.ply"), str(tmp_path / "out.ply"), "--threads", "1", "--quiet"],
                   check=True)
    data = (tmp_path / "out.ply").read_bytes()
    body = data[data.index(b"end_header\n") + len(b"end_header\n"):]
    by_tool = np.frombuffer(body[: 12 * len(v)], dtype="<f4").reshape(-1, 3)
    out, _ = smf.fair_mesh(v, f)
    assert out.dtype == np.float32 and out.tobytes() == by_tool.astype(np.float32).tobytes()


def write_off(path, v, f):
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(v), len(f)))
        out.writelines("%r %r %r\n" % tuple(p) for p in v.tolist())
        out.writelines("3 %d %d %d\n" % tuple(t) for t in f.tolist())


def test_bit_identical_to_cpp_where_boundaries_touch(tmp_path):
    """Two patches sharing one corner: where add_face()'s structure depends on the order, the module adds
    the faces one by one as C++ does; elsewhere it links them at once, to the same structure."""
    v, f = grid(8)
    w = v.copy()
    w[:, :2] += v[-1, :2] - v[0, :2]  # the second patch's first corner on the first's last
    both_v = np.vstack([v, w[1:]])
    g = np.where(f == 0, len(v) - 1, f + len(v) - 1)
    both_f = np.vstack([f, g])
    for name, (vertices, faces) in {"pinched": (both_v, both_f), "open": (v, f)}.items():
        write_off(tmp_path / (name + ".off"), vertices, faces)
        ref = Reference(str(tmp_path / (name + ".off")), tmp_path, iterations=8, rate=0.3, irregularity_rate=0.1)
        assert np.array_equal(ref.vertices, vertices) and np.array_equal(ref.faces, faces)
        out, stats = smf.fair_mesh(vertices, faces, iterations=8, curvature_rate=0.3, irregularity_rate=0.1)
        assert out.tobytes() == ref.faired.tobytes() and not np.array_equal(out, vertices)
        assert stats.number_of_boundary_loops == (2 if name == "pinched" else 1)
