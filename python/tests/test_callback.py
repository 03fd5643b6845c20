# SPDX-License-Identifier: GPL-3.0-or-later
"""The callback, the time limit and Ctrl-C (a real SIGINT to a child interpreter)."""
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import surface_mesh_fairing as smf


def test_callback_reports_and_stops(sphere):
    v, f = sphere
    reports, positions = [], []

    def callback(report):
        reports.append((report.iteration, report.criterion, report.H_avg, report.U_avg, report.average_move))
        positions.append(report.position(0))
        return report.iteration < 3

    out, stats = smf.fair_mesh(v, f, callback=callback, iterations=10)
    assert [r[0] for r in reports] == [1, 2, 3] and stats.stop_reason == "visitor_request"
    assert [r[1] for r in reports] == ["curvature", "irregularity", "curvature"]
    assert all(r[2] > 0 and r[3] > 0 for r in reports)  # both criteria with a callback
    assert np.array_equal(out, smf.fair_mesh(v, f, iterations=3)[0])
    assert np.allclose(positions[-1], out[0], rtol=0, atol=1e-15) and not np.allclose(positions[0], v[0])


def test_report_outlives_no_callback(sphere):
    v, f = sphere
    kept = []
    smf.fair_mesh(v, f, iterations=2, callback=kept.append)
    assert kept[0].iteration == 1
    with pytest.raises(ValueError, match="during the callback"):
        kept[0].position(0)


def test_callback_exception_propagates_inputs_untouched(sphere):
    v, f = sphere
    v0 = v.copy()

    def fail(report):
        raise RuntimeError("from the callback")

    with pytest.raises(RuntimeError, match="from the callback"):
        smf.fair_mesh(v, f, callback=fail)
    assert np.array_equal(v, v0)


def test_time_limit(sphere):
    v, f = sphere

    def slow(report):
        time.sleep(0.05)

    _, stats = smf.fair_mesh(v, f, iterations=1000, min_decrease=0, min_move=0, time_limit=0.2, callback=slow)
    assert stats.stop_reason == "maximum_running_time" and 1 <= stats.number_of_iterations < 20


def test_keyboard_interrupt_in_a_child():
    """Ctrl-C during a long run: KeyboardInterrupt after the current iteration, the input untouched."""
    child = textwrap.dedent("""
        import sys, numpy as np, surface_mesh_fairing as smf
        sys.path.insert(0, %r)
        from conftest import noisy_sphere
        v, f = noisy_sphere(5)
        v0 = v.copy()
        print("ready", flush=True)
        try:
            smf.fair_mesh(v, f, iterations=100000, min_decrease=0, min_move=0)
            print("finished")
        except KeyboardInterrupt:
            print("interrupted", np.array_equal(v, v0))
    """ % os.path.dirname(__file__))
    p = subprocess.Popen([sys.executable, "-c", child], stdout=subprocess.PIPE, text=True, env=os.environ)
    assert p.stdout.readline().strip() == "ready"
    time.sleep(1.5)
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=60)
    assert out.strip() == "interrupted True"
