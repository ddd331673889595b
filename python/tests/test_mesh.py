# Copyright (c) 2026 The Topological_simplification authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""simplify_mesh() on numpy meshes; the output's topology counted here."""

import numpy as np
import pytest

import topological_simplification as ts
from meshes import euler_and_components, torus


@pytest.mark.parametrize("complex", ["cubical", "default"])
def test_torus_handle_filled_or_cut(complex):
    v, f = torus()
    assert euler_and_components(v, f) == (0, 1)  # genus 1
    r = ts.simplify_mesh(v, f, target=(1, 0, 0), complex=complex, resolution=40 if complex == "cubical" else 0)
    assert r.betti_in == (1, 1, 0) and r.betti_out == (1, 0, 0) and r.maximal
    assert r.report["success"], r.report["failures"]
    vo, fo, labels = r.mesh()
    assert euler_and_components(vo, fo) == (2, 1)  # a sphere
    assert (labels != 0).any()
    # The surface keeps the input's coordinates (no axis reversal for meshes).
    assert np.abs(vo[:, 2]).max() < 0.6 and np.abs(vo[:, 0]).max() > 1.2


def test_bad_meshes():
    v, f = torus()
    with pytest.raises(ValueError, match="vertex index"):
        ts.simplify_mesh(v, f + 10**6, target=(1, 0, 0))
    with pytest.raises(ValueError, match=r"\(n, 3\)"):
        ts.simplify_mesh(v[:, :2], f, target=(1, 0, 0))
    bad = v.copy()
    bad[3, 1] = np.nan
    with pytest.raises(ValueError, match="not finite"):
        ts.simplify_mesh(bad, f, target=(1, 0, 0))
    with pytest.raises(ValueError, match="complex"):
        ts.simplify_mesh(v, f, target=(1, 0, 0), complex="voxel")
