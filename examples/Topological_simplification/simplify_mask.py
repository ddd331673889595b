# Copyright (c) 2026 The Topological_simplification authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Repairs the topology of a segmentation mask from Python.

    python3 simplify_mask.py [MASK.nii.gz [B0,B1,B2]]

Reads a binary mask (any volume format; without one, makes a noisy torus mask with specks,
holes and a void), simplifies it to the target (default 1,1,0: one component and one handle),
and writes the corrected mask, the changes (1 cut, 2 filled) and the surface with cuts and
fills coloured, beside the input or into the current folder.
"""

import os
import sys

import numpy as np

import topological_simplification as ts


def noisy_torus_mask(n=64, seed=3):
    rng = np.random.default_rng(seed)
    z, y, x = np.mgrid[0:n, 0:n, 0:n] - (n - 1) / 2
    q = np.sqrt(x**2 + y**2) - 0.3 * n
    torus = np.sqrt(q**2 + z**2) < 0.12 * n
    noise = rng.random((n, n, n))
    return (torus ^ (noise < 0.004)).astype(np.uint8)  # specks outside, holes and voids inside


def main():
    if len(sys.argv) > 1:
        path = sys.argv[1]
        mask, meta = ts.read_volume(path)
        stem = os.path.splitext(os.path.splitext(path)[0])[0]
    else:
        mask, meta = noisy_torus_mask(), {"spacing": (1.0, 1.0, 1.0), "origin": (0.0, 0.0, 0.0), "direction": None}
        stem = "simplify_mask_demo"
    target = tuple(int(b) for b in sys.argv[2].split(",")) if len(sys.argv) > 2 else (1, 1, 0)

    r = ts.simplify(mask, target=target, spacing=meta["spacing"], origin=meta["origin"],
                    direction=meta["direction"], progress=lambda line: print("  " + line))
    print(f"Betti numbers {r.betti_in} -> {r.betti_out}; {(r.changes == 1).sum()} voxels cut, "
          f"{(r.changes == 2).sum()} filled; verified: {r.report['success']}")
    frame = dict(spacing=meta["spacing"], origin=meta["origin"], direction=meta["direction"])
    ts.write_volume(stem + "_simplified.nii.gz", r.volume, **frame)
    ts.write_volume(stem + "_changes.nii.gz", r.changes, **frame)
    ts.write_mesh(stem + "_simplified.ply", *r.mesh())
    return 0 if r.report["success"] else 3


if __name__ == "__main__":
    sys.exit(main())
