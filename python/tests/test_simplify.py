# Copyright (c) 2026 The Topological_simplification authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""simplify() reaches its target on random fields; the output masks are counted by GUDHI."""

import warnings

import numpy as np
import pytest
import scipy.ndimage

import topological_simplification as ts
from oracles import mask_betti


def smooth_field(shape, seed, sigma=1.5):
    rng = np.random.default_rng(seed)
    return scipy.ndimage.gaussian_filter(rng.normal(size=shape), sigma)


@pytest.mark.parametrize("connectivity", [6, 26])
@pytest.mark.parametrize("seed", [1, 2, 3])
def test_3d_targets_reached_and_masks_exact(connectivity, seed):
    a = smooth_field((24, 22, 20), seed)
    before = ts.betti_numbers(a, connectivity=connectivity)
    assert before[0] > 1 or before[1] > 0  # something to simplify
    for target in [(1, 0, 0), (1, 1, 0)]:
        r = ts.simplify(a, target=target, connectivity=connectivity)
        assert r.maximal and r.betti_out == target and r.betti_in == before
        assert r.report["success"], r.report["failures"]
        assert r.volume.shape == a.shape and r.volume.dtype == np.uint8 and r.volume_grid == "input"
        assert mask_betti(r.volume, connectivity) == target
        inside = a < 0
        assert np.array_equal(r.changes == 1, inside & (r.volume == 0))
        assert np.array_equal(r.changes == 2, ~inside & (r.volume == 1))
        # Least change: a few percent of the voxels at most.
        assert (r.changes != 0).sum() < 0.05 * a.size


@pytest.mark.parametrize("seed", [4, 5])
def test_2d_and_1d(seed):
    a = smooth_field((40, 36), seed, 1.2)
    for connectivity in (4, 8):
        r = ts.simplify(a, target=(1, 0), connectivity=connectivity)
        assert r.betti_out == (1, 0) and r.volume.shape == a.shape
        assert mask_betti(r.volume, 6 if connectivity == 4 else 26) == (1, 0)
    line = smooth_field((60,), seed, 1.0)
    r = ts.simplify(line, target=(1,))
    assert r.betti_out == (1,)
    assert scipy.ndimage.label(r.volume)[1] == 1
    with pytest.raises(ValueError, match="3D arrays only"):
        r.mesh()


@pytest.mark.parametrize("connectivity", [6, 26, 8, 80])
@pytest.mark.parametrize("seed", [6, 7])
def test_4d_targets_reached_and_masks_exact(connectivity, seed):
    # A 3D shape over time, simplified in 4D: b0 to b3 counted by GUDHI on the result.
    a = smooth_field((9, 10, 8, 7), seed, 1.0)
    oracle = 6 if connectivity in (6, 8) else 26
    before = ts.betti_numbers(a, connectivity=connectivity)
    assert before == mask_betti(a < 0, oracle) and before != (1, 0, 0, 0)
    for target in [(1, 0, 0, 0), (1, 1, 0, 0)]:
        r = ts.simplify(a, target=target, connectivity=connectivity)
        assert r.maximal and r.betti_out == target and r.betti_in == before
        assert r.report["success"], r.report["failures"]
        assert r.volume.shape == a.shape and r.volume.dtype == np.uint8 and r.volume_grid == "input"
        assert mask_betti(r.volume, oracle) == target
        inside = a < 0
        assert np.array_equal(r.changes == 1, inside & (r.volume == 0))
        assert np.array_equal(r.changes == 2, ~inside & (r.volume == 1))
        assert (r.changes != 0).sum() < 0.1 * a.size
        assert r.report["volume"]["size"] == list(a.shape[::-1])
    with pytest.raises(ValueError, match="3D arrays only"):
        r.mesh()


def test_4d_mask_void_cut_filled_and_protected():
    # A hollow 4D box: one component and one 3-dimensional void (b3 = 1), ranked by the
    # distance filtration. The least change is a tunnel of 2 voxels through the wall (in 4D a
    # void opens to the outside along a path); filling it is 16 voxels.
    m = np.zeros((8, 8, 8, 8), dtype=np.uint8)
    m[1:7, 1:7, 1:7, 1:7] = 1
    m[3:5, 3:5, 3:5, 3:5] = 0
    void = np.zeros(m.shape, dtype=bool)
    void[3:5, 3:5, 3:5, 3:5] = True
    assert mask_betti(m, 6) == (1, 0, 0, 1) == ts.betti_numbers(m, iso=0.5, inside="above")
    r = ts.simplify(m, target=(1, 0, 0, 0))
    assert r.report["filtration"]["kind"] == "signed distance"
    assert r.betti_in == (1, 0, 0, 1) and r.betti_out == (1, 0, 0, 0) and r.volume_grid == "input"
    assert mask_betti(r.volume, 6) == (1, 0, 0, 0)
    assert (r.changes == 1).sum() == 2 and (r.changes == 2).sum() == 0
    tunnel = np.argwhere(r.changes == 1)
    assert np.abs(np.diff(tunnel, axis=0)).sum() == 1  # two face-adjacent voxels of the wall
    # Filling instead: exactly the void's 2^4 voxels.
    r = ts.simplify(m, target=(1, 0, 0, 0), measure="prefer-fill")
    assert r.betti_out == (1, 0, 0, 0) and mask_betti(r.volume, 6) == (1, 0, 0, 0)
    assert np.array_equal(r.changes == 2, void) and (r.changes == 1).sum() == 0
    # With the wall's outer layer protected (a tunnel must cross it; the fill's cells touch
    # the void and the inner layer only), the fill is the only way.
    inner = np.zeros(m.shape, dtype=bool)
    inner[2:6, 2:6, 2:6, 2:6] = True
    outer = (m == 1) & ~inner
    r = ts.simplify(m, target=(1, 0, 0, 0), protect=outer)
    assert r.betti_out == (1, 0, 0, 0) and mask_betti(r.volume, 6) == (1, 0, 0, 0)
    assert not r.changes[outer].any() and np.array_equal(r.changes == 2, void)


def test_4d_callable_measure_sees_4_columns():
    a = smooth_field((7, 8, 6, 6), 8, 1.0)
    seen = []

    def cost(kind, cells, birth, death):
        assert cells.shape[1] == 4
        assert (cells >= -0.5).all() and (cells <= np.array(a.shape) - 0.5).all()
        vertices = cells[(cells == np.round(cells)).all(axis=1)].astype(int)
        values = a[tuple(vertices.T)]
        assert (values < 0).all() if kind == "cut" else (values >= 0).all()
        seen.append(kind)
        return float(len(cells))

    r = ts.simplify(a, target=(1, 0, 0, 0), measure=cost)
    assert r.betti_out == (1, 0, 0, 0) and mask_betti(r.volume, 6) == (1, 0, 0, 0) and seen


def test_mesh_is_closed_outward_and_in_numpy_order():
    a = smooth_field((20, 24, 28), 9)
    r = ts.simplify(a, target=(1, 0, 0), spacing=(1.0, 2.0, 0.5))
    v, f, labels = r.mesh()
    assert v.shape[1] == 3 and f.shape[1] == 3 and len(labels) == len(f)
    assert r.report["mesh"]["closed"] and r.report["mesh"]["oriented_outward"]
    # numpy order: axis 0 spans 20 samples of spacing 1, axis 1 24 of 2, axis 2 28 of 0.5;
    # the surface stays before the padding, one spacing beyond the last sample.
    assert v.min() > -2 and v[:, 0].max() < 20 and v[:, 1].max() > 25 and v[:, 2].max() < 14
    # Outward: the signed volume is positive.
    p = v[f]
    volume = np.einsum("ij,ij->i", p[:, 0], np.cross(p[:, 1], p[:, 2])).sum() / 6
    assert volume > 0
    assert set(np.unique(labels)) <= {0, 1, 2}


def test_smoothing_moves_only_vertices_and_only_along_a_grid_step():
    a = smooth_field((22, 22, 22), 5)
    smooth = ts.simplify(a, target=(1, 0, 0))
    plain = ts.simplify(a, target=(1, 0, 0), smooth=False)
    assert smooth.report["success"] and plain.report["success"]
    assert "smoothing" not in plain.report
    s = smooth.report["smoothing"]
    assert s["moved_vertices"] > 0 and not s["undone_after_failed_check"]
    assert s["moved_vertices_off_their_cell_edges"] == 0
    assert s["changed_roughness_degrees"]["after"] < s["changed_roughness_degrees"]["before"]
    (v1, f1, l1), (v0, f0, l0) = smooth.mesh(), plain.mesh()
    assert np.array_equal(f1, f0) and np.array_equal(l1, l0)
    moved = np.abs(v1 - v0).max(axis=1)
    assert 0 < np.count_nonzero(moved) == s["moved_vertices"]
    # Along an edge of the (refined) grid of spacing 1: less than a step.
    assert moved.max() < 1
    assert np.array_equal(smooth.volume, plain.volume)


def test_keep_persistence_and_measures():
    a = smooth_field((20, 20, 20), 6)
    r = ts.simplify(a, keep_persistence=0.1)
    assert r.maximal
    for measure in ("size", "prefer-cut", "prefer-fill"):
        assert ts.simplify(a, target=(1, 0, 0), measure=measure).betti_out == (1, 0, 0)


def test_protected_voxels_are_unchanged():
    a = smooth_field((22, 22, 22), 7)
    free = ts.simplify(a, target=(1, 0, 0))
    protect = free.changes != 0
    r = ts.simplify(a, target=(1, 0, 0), protect=protect)
    assert not (r.changes[protect] != 0).any()


def test_progress_and_interrupt():
    a = smooth_field((20, 20, 20), 8)
    lines = []
    ts.simplify(a, target=(1, 0, 0), progress=lines.append)
    assert len(lines) >= 3 and all(isinstance(x, str) for x in lines)

    def stop(line):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        ts.simplify(a, target=(1, 0, 0), progress=stop)
    # The module still works after an interrupted run.
    assert ts.simplify(a, target=(1, 0, 0)).betti_out == (1, 0, 0)


def test_ctrl_c_stops_a_long_run():
    import os
    import signal
    import threading
    import time

    a = smooth_field((64, 64, 64), 10, 1.0)
    fired = []

    def interrupt():
        fired.append(time.perf_counter())
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(0.3, interrupt)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            for _ in range(100):
                ts.simplify(a, target=(1, 0, 0))
        assert time.perf_counter() - fired[0] < 2.0  # stopped at the next phase
    finally:
        timer.cancel()


def test_callable_measure():
    a = smooth_field((20, 18, 16), 12)
    by_size = ts.simplify(a, target=(1, 0, 0), measure="size")
    same = ts.simplify(a, target=(1, 0, 0), measure=lambda kind, cells, birth, death: float(len(cells)))
    assert np.array_equal(same.volume, by_size.volume) and same.betti_out == (1, 0, 0)
    # The cells are positions in the array: a cut's vertices are samples of the shape, a
    # fill's are samples outside it.
    seen = {"cut": 0, "fill": 0}

    def check(kind, cells, birth, death):
        assert cells.ndim == 2 and cells.shape[1] == 3 and cells.dtype == np.float64
        assert birth < 0 <= death or not np.isfinite(death)
        vertices = cells[(cells == np.round(cells)).all(axis=1)].astype(int)
        values = a[tuple(vertices.T)]
        assert (values < 0).all() if kind == "cut" else (values >= 0).all()
        seen[kind] += 1
        return abs(birth) if kind == "cut" else abs(death)

    assert ts.simplify(a, target=(1, 0, 0), measure=check).betti_out == (1, 0, 0)
    assert seen["cut"] > 0 and seen["fill"] > 0

    def broken(kind, cells, birth, death):
        raise RuntimeError("my measure broke")

    with pytest.raises(RuntimeError, match="my measure broke"):
        ts.simplify(a, target=(1, 0, 0), measure=broken)
    with pytest.raises(TypeError, match="number"):
        ts.simplify(a, target=(1, 0, 0), measure=lambda *args: "cheap")
    with pytest.raises(ValueError, match="finite and >= 0"):
        ts.simplify(a, target=(1, 0, 0), measure=lambda *args: -1.0)


def test_target_above_the_input_warns_and_fails():
    # An empty mask cannot gain the component the target asks for: the target is lowered with
    # a warning at the caller's line, and the report lists it as a failure (the tool exits 3).
    a = np.zeros((8, 8, 8), dtype=np.uint8)
    with pytest.warns(UserWarning, match="clamped") as caught:
        r = ts.simplify(a, target=(1, 0, 0))
    assert caught[0].filename == __file__
    assert r.betti_out == (0, 0, 0)
    assert r.report["success"] is False
    assert any("not reachable as asked" in f for f in r.report["failures"])
    # A target the input can meet: no warning, success.
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        full = ts.simplify(a + 1, target=(1, 0, 0))  # one value, not 0: all foreground
        assert full.betti_in == (1, 0, 0) and full.report["success"] is True
        assert ts.simplify(np.full((8, 8, 8), -1.0), target=(1, 0, 0), iso=0).report["success"] is True
