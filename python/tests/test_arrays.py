# Copyright (c) 2026 The Topological_simplification authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Arrays are read where they lie: every number type, C and Fortran order, slices, read-only."""

import shutil
import subprocess

import numpy as np
import pytest

import topological_simplification as ts
from oracles import mask_betti


def test_c_contiguous_float64_is_not_copied():
    a = np.random.default_rng(0).normal(size=(4, 5, 6))
    info = ts._core._view_info(a)
    assert info["data"] == a.__array_interface__["data"][0]
    assert info["size"] == [6, 5, 4]  # the view's axis 0 is numpy's last
    assert info["strides"] == [1, 6, 30]
    assert info["type"] == "float64"


def test_fortran_order_slices_and_read_only_are_read_in_place():
    a = np.random.default_rng(1).normal(size=(8, 9, 10))
    f = np.asfortranarray(a)
    info = ts._core._view_info(f)
    assert info["data"] == f.__array_interface__["data"][0]
    assert info["strides"] == [72, 8, 1]
    s = a[::2, 1:, ::-1]
    info = ts._core._view_info(s)
    assert info["data"] == s.__array_interface__["data"][0]
    assert info["strides"] == [-1, 10, 180]
    r = a.copy()
    r.flags.writeable = False
    assert ts._core._view_info(r)["data"] == r.__array_interface__["data"][0]
    # Same answers as a C-ordered copy.
    for view in (f, s, r):
        copy = np.ascontiguousarray(view)
        assert ts.betti_numbers(view) == ts.betti_numbers(copy)
        p, q = ts.persistence(view), ts.persistence(copy)
        assert np.array_equal(p, q)
        r1, r2 = ts.simplify(view, target=(1, 0, 0)), ts.simplify(copy, target=(1, 0, 0))
        assert np.array_equal(r1.volume, r2.volume) and np.array_equal(r1.changes, r2.changes)
        assert r1.betti_out == r2.betti_out == (1, 0, 0)


@pytest.mark.parametrize("dtype", [np.int8, np.uint8, np.int16, np.uint16, np.int32, np.uint32, np.int64, np.uint64,
                                   np.float32, np.float64])
def test_every_number_type(dtype):
    rng = np.random.default_rng(2)
    base = rng.integers(0, 100, size=(9, 8, 7))
    a = base.astype(dtype)
    assert ts._core._view_info(a)["type"] == np.dtype(dtype).name
    assert ts.betti_numbers(a, iso=50) == ts.betti_numbers(base.astype(np.float64), iso=50)


def test_bool_mask():
    m = np.zeros((9, 9, 9), dtype=bool)
    m[2:7, 2:7, 2:7] = True
    m[4, 4, 4] = False  # a void
    assert ts.betti_numbers(m, iso=0.5, inside="above") == (1, 0, 1)
    r = ts.simplify(m, target=(1, 0, 0))
    assert r.report["filtration"]["kind"] == "signed distance"
    assert mask_betti(r.volume, 6) == (1, 0, 0)
    # The void is filled (one voxel) or opened by a tunnel through the two-voxel wall.
    assert 1 <= (r.changes != 0).sum() <= 2


def test_module_keeps_its_allocator_to_itself():
    # The module replaces operator new for its own code (huge_pages.cpp); exported, it would
    # replace it for every extension loaded after it. Only the init function may leave.
    nm = shutil.which("nm")
    if nm is None:
        pytest.skip("nm (binutils) not installed")
    out = subprocess.run([nm, "-D", "--defined-only", ts._core.__file__], check=True, capture_output=True,
                         text=True).stdout
    exported = [line.split()[-1] for line in out.splitlines() if line.strip()]
    assert exported == ["PyInit__core"], exported
