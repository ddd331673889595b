# Copyright (c) 2026 The Topological_simplification authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad input raises the right exception with the library's message, and never crashes."""

import numpy as np
import pytest

import topological_simplification as ts


def test_nan_empty_and_dimensions():
    a = np.zeros((4, 4, 4))
    a[1, 2, 3] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        ts.betti_numbers(a)
    with pytest.raises(ValueError, match="NaN"):
        ts.simplify(a, target=(1, 0, 0))
    with pytest.raises(ValueError, match="empty"):
        ts.betti_numbers(np.zeros((3, 0, 2)))
    with pytest.raises(ValueError, match="1 to 4 dimensions"):
        ts.persistence(np.zeros((2,) * 5))
    with pytest.raises(ValueError, match="1 to 4 dimensions"):
        ts.betti_numbers(np.float64(3))
    with pytest.raises(ValueError, match="1 to 4 dimensions"):
        ts.simplify(np.zeros((3,) * 5), target=(1, 0, 0, 0, 0))
    with pytest.raises(ValueError, match="spacing: for arrays of 1 to 3 axes"):
        ts.simplify(np.zeros((3, 3, 3, 3)), target=(1, 0, 0, 0), spacing=(1, 1, 1, 1))


def test_bad_arguments():
    a = np.random.default_rng(0).normal(size=(6, 6, 6))
    with pytest.raises(ValueError, match="target: 2 Betti numbers"):
        ts.simplify(a, target=(1, 0))
    with pytest.raises(ValueError, match="whole number"):
        ts.simplify(a, target=(1, -1, 0))
    with pytest.raises(ValueError, match="exactly one"):
        ts.simplify(a)
    with pytest.raises(ValueError, match="exactly one"):
        ts.simplify(a, target=(1, 0, 0), keep_percent=10)
    with pytest.raises(ValueError, match="measure"):
        ts.simplify(a, target=(1, 0, 0), measure="cheapest")
    with pytest.raises(ValueError, match="connectivity"):
        ts.betti_numbers(a, connectivity=18)
    with pytest.raises(ValueError, match="inside"):
        ts.betti_numbers(a, inside="left")
    with pytest.raises(ValueError, match="filtration"):
        ts.simplify(a, target=(1, 0, 0), filtration="smooth")
    with pytest.raises(ValueError, match="protect"):
        ts.simplify(a, target=(1, 0, 0), protect=np.zeros((5, 6, 6)))
    with pytest.raises(ValueError, match="spacing"):
        ts.simplify(a, target=(1, 0, 0), spacing=(1, 1))
    with pytest.raises(ValueError, match="spacing"):
        ts.simplify(a, target=(1, 0, 0), spacing=(1, 0, 1))
    with pytest.raises(ValueError, match="iso"):
        ts.betti_numbers(a, iso=np.inf)
    with pytest.raises(ValueError, match="not a number type"):
        ts.betti_numbers(np.array([["a", "b"]]))
    with pytest.raises(ValueError, match="float16"):
        ts.betti_numbers(np.zeros((3, 3), dtype=np.float16))
    with pytest.raises(ValueError, match="big-endian"):
        ts.betti_numbers(np.zeros((3, 3), dtype=">f8"))
    with pytest.raises(TypeError):
        ts.simplify(a, target=(1, 0, 0), progress=3)


def test_files(tmp_path):
    with pytest.raises(OSError, match="missing.nrrd"):
        ts.read_volume(tmp_path / "missing.nrrd")
    bad = tmp_path / "bad.nrrd"
    bad.write_bytes(b"NRRD0004\ntype: float\n")
    with pytest.raises(OSError, match="bad.nrrd"):
        ts.read_volume(bad)
    with pytest.raises(OSError):
        ts.read_mesh(tmp_path / "missing.off")
    with pytest.raises(ValueError, match="unknown volume format"):
        ts.write_volume(tmp_path / "x.xyz", np.zeros((3, 3, 3)))
    with pytest.raises(OSError):
        ts.write_volume(tmp_path / "no" / "such" / "dir.nrrd", np.zeros((3, 3, 3)))
    with pytest.raises(ValueError, match="vertex index"):
        ts.write_mesh(tmp_path / "m.off", np.zeros((3, 3)), np.array([[0, 1, 5]]))


def test_memory_refusal():
    """A run whose estimated peak exceeds max_memory is refused before allocating."""
    a = np.random.default_rng(3).normal(size=(20, 24, 28))
    with pytest.raises(MemoryError, match="needs about .* allowed; the largest grid of this kind that would fit"):
        ts.simplify(a, target=(1, 0, 0), max_memory=100_000)
    for bad in (0, -5, 1.5, True, "8G"):
        with pytest.raises(ValueError, match="max_memory"):
            ts.simplify(a, target=(1, 0, 0), max_memory=bad)
    r = ts.simplify(a, target=(1, 0, 0), max_memory=2**31)
    assert r.betti_out == (1, 0, 0)
