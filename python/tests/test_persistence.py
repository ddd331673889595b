# Copyright (c) 2026 The Topological_simplification authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Betti numbers and diagrams of 1D to 4D arrays against GUDHI and scipy."""

import numpy as np
import pytest
import scipy.ndimage

import topological_simplification as ts
from oracles import gudhi_betti, gudhi_diagram

SHAPES = [(9,), (8, 7), (6, 5, 7), (4, 3, 4, 3)]


def diagram(a, connectivity, **kw):
    d = ts.persistence(a, connectivity=connectivity, **kw)
    return sorted((int(r["dim"]), float(r["birth"]), float(r["death"])) for r in d)


@pytest.mark.parametrize("shape", SHAPES)
@pytest.mark.parametrize("connectivity", [6, 26])
def test_diagrams_equal_gudhi(shape, connectivity):
    rng = np.random.default_rng(len(shape) * 100 + connectivity)
    for trial in range(4):
        a = rng.normal(size=shape)
        if trial % 2:
            a = np.round(a * 2)  # ties, as integer volumes have them
        assert diagram(a, connectivity) == gudhi_diagram(a, connectivity)


@pytest.mark.parametrize("shape", SHAPES)
@pytest.mark.parametrize("connectivity", [6, 26])
def test_betti_numbers_equal_gudhi(shape, connectivity):
    rng = np.random.default_rng(7 + len(shape))
    for trial in range(4):
        a = np.round(rng.normal(size=shape) * 3)
        iso = float(trial) - 1.5
        assert ts.betti_numbers(a, iso=iso, connectivity=connectivity) == gudhi_betti(a, iso, connectivity)


def test_components_equal_scipy_labelling():
    rng = np.random.default_rng(3)
    face = scipy.ndimage.generate_binary_structure(3, 1)
    full = scipy.ndimage.generate_binary_structure(3, 3)
    for trial in range(6):
        a = rng.normal(size=(12, 10, 11))
        shape = a < -0.3
        assert ts.betti_numbers(a, iso=-0.3, connectivity=6)[0] == scipy.ndimage.label(shape, face)[1]
        assert ts.betti_numbers(a, iso=-0.3, connectivity=26)[0] == scipy.ndimage.label(shape, full)[1]


def test_indices_point_at_the_birth_and_death_samples():
    rng = np.random.default_rng(11)
    for shape in SHAPES:
        a = rng.normal(size=shape)
        for connectivity in (6, 26):
            d = ts.persistence(a, connectivity=connectivity)
            assert d["birth_index"].shape == (len(d), a.ndim)
            for r in d:
                assert a[tuple(r["birth_index"])] == r["birth"]
                if np.isfinite(r["death"]):
                    assert a[tuple(r["death_index"])] == r["death"]
                else:
                    assert (r["death_index"] == -1).all()


def test_active_pairs_are_the_betti_numbers():
    rng = np.random.default_rng(5)
    a = rng.normal(size=(10, 9, 8))
    d = ts.persistence(a, iso=0.2)
    counts = tuple(int(((d["dim"] == k) & d["active"]).sum()) for k in range(3))
    assert counts == ts.betti_numbers(a, iso=0.2)


def test_inside_above_is_the_superlevel_filtration():
    rng = np.random.default_rng(8)
    a = rng.normal(size=(7, 8, 6))
    above = sorted((k, -b, -e) for k, b, e in diagram(a, 6, inside="above"))
    assert above == diagram(-a, 6)
    assert ts.betti_numbers(a, iso=0.5, inside="above") == ts.betti_numbers(-a, iso=-0.5)


def test_essential_class_and_structured_fields():
    a = np.zeros((3, 3))
    d = ts.persistence(a)
    assert d.dtype.names == ("dim", "birth", "death", "birth_index", "death_index", "active")
    assert len(d) == 1 and d["death"][0] == np.inf and d["dim"][0] == 0
