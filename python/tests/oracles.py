# Copyright (c) 2026 The Topological_simplification authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Independent oracles for the tests: GUDHI's cubical complexes and scipy's labelling.

GUDHI 3.7 builds a cubical complex from its top cells only (a sample is a closed cube, the
"T-construction": 26-connectivity in 3D). The samples-at-vertices complex ("V-construction",
6-connectivity) is the T-construction of the doubled array whose cell at doubled index x gets
the largest value of the samples at its corners: every cell of the V-complex becomes one
top cell of the doubled grid, with the time the lower-star filtration gives it.
"""

import numpy as np
import gudhi


def doubled_max(a):
    """The doubled array (2n - 1 per axis) of the largest corner value of each cell."""
    cur = np.asarray(a, dtype=np.float64)
    for ax in range(cur.ndim):
        shape = list(cur.shape)
        shape[ax] = 2 * shape[ax] - 1
        nxt = np.empty(shape)
        even = [slice(None)] * cur.ndim
        odd = [slice(None)] * cur.ndim
        lo = [slice(None)] * cur.ndim
        hi = [slice(None)] * cur.ndim
        even[ax], odd[ax], lo[ax], hi[ax] = slice(0, None, 2), slice(1, None, 2), slice(0, -1), slice(1, None)
        nxt[tuple(even)] = cur
        nxt[tuple(odd)] = np.maximum(cur[tuple(lo)], cur[tuple(hi)])
        cur = nxt
    return cur


def gudhi_diagram(a, connectivity):
    """Sorted (dim, birth, death) of the pairs of positive persistence of a's sublevel sets."""
    cells = doubled_max(a) if connectivity == 6 else np.asarray(a, dtype=np.float64)
    cc = gudhi.CubicalComplex(top_dimensional_cells=cells)
    cc.compute_persistence()
    return sorted((int(d), float(b), float(e)) for d, (b, e) in cc.persistence() if e > b)


def gudhi_betti(a, iso, connectivity):
    """Betti numbers of {a < iso}: the intervals that hold every time just below iso."""
    cells = doubled_max(a) if connectivity == 6 else np.asarray(a, dtype=np.float64)
    cc = gudhi.CubicalComplex(top_dimensional_cells=cells)
    cc.compute_persistence()
    betti = [0] * np.ndim(a)
    for d, (b, e) in cc.persistence():
        if b < iso and e >= iso and d < len(betti):
            betti[d] += 1
    return tuple(betti)


def mask_betti(mask, connectivity):
    """Betti numbers of the voxels of a 0/1 mask (GUDHI, on -mask: the voxels come first)."""
    m = np.asarray(mask, dtype=np.float64)
    return gudhi_betti(-m, -0.5, connectivity)
