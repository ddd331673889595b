# Copyright (c) 2026 The Topological_simplification authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Prescribed topological simplification of shapes in numpy arrays.

The shape of an array ``a`` is ``{a < iso}`` (``inside='below'``) or ``{a > iso}``
(``inside='above'``). Its topology is simplified to prescribed Betti numbers (b0 components,
b1 handles or loops, b2 voids) by cutting and filling as little as possible, ranked by
persistent homology (Rong & Ju, "Persistence-guided Prescribed Topological Simplification")::

    import topological_simplification as ts
    r = ts.simplify(mask, target=(1, 0, 0))   # one component, no handle, no void
    r.volume                                  # the simplified mask, a.shape, uint8
    r.betti_out, r.report["success"]

Conventions, as numpy and scikit-image users expect:

- Any array works: every integer type, bool, float32 and float64, C or Fortran order,
  slices and read-only arrays, without a copy. Axes keep numpy's order: indices, spacing,
  origin and mesh coordinates are given per array axis (``a[i, j, k]`` is at
  ``origin + (i, j, k) * spacing``).
- ``connectivity`` is 6 (the default: samples joined through faces; 4 in 2D, 8 in 4D) or 26
  (through faces, edges and corners; 8 in 2D, 80 in 4D); the background gets the other one.
  The 2D and 4D numbers are accepted too.
- A two-valued array (a binary mask) is ranked by the signed distance to its boundary, and
  without ``iso`` its shape is the voxels of its higher value (``filtration='auto'``); an
  array of one value is all shape if the value is not 0, empty if it is 0.
- Every function takes arrays of 1 to 4 dimensions (``simplify`` too: a 4D array, such as a
  3D mask over time, is simplified in 4D, with Betti numbers b0 to b3 and no mesh).
- The GIL is released while the C++ code runs; ``progress`` is called with one line per
  phase, and Ctrl-C stops a run at the next phase with ``KeyboardInterrupt``.
- Bad input raises ``ValueError`` (``TypeError`` for a wrong type), and what a file or the
  file system refuses raises ``OSError``, with the library's message. A target that asks for
  more features than the shape has is lowered to what it has with a ``UserWarning``, and the
  report lists it in ``failures`` (``success`` false), as the tool exits 3.
"""

import json
import warnings

import numpy as np

from . import _core

__all__ = [
    "betti_numbers",
    "persistence",
    "simplify",
    "simplify_mesh",
    "Result",
    "MeshResult",
    "read_volume",
    "write_volume",
    "read_mesh",
    "write_mesh",
]

__version__ = "0.1.0"


def _array(a, name="a"):
    """``a`` as an ndarray, the same object when it is one (no copy)."""
    if isinstance(a, np.ndarray):
        return a
    try:
        return np.asarray(a)
    except Exception as e:  # ragged lists and the like
        raise ValueError(f"{name}: not an array ({e})") from None


def _top_cells(connectivity, ndim):
    """True for the full adjacency (top-cell construction), False for faces only."""
    if ndim < 1 or ndim > 4:
        raise ValueError(f"a: an array of 1 to 4 dimensions is needed ({ndim} given)")
    face = {1: (6, 2), 2: (6, 4), 3: (6,), 4: (6, 8)}
    full = {1: (26,), 2: (26, 8), 3: (26,), 4: (26, 80)}
    if ndim in face and connectivity in face[ndim]:
        return False
    if ndim in full and connectivity in full[ndim]:
        return True
    raise ValueError(f"connectivity: {connectivity!r} is not one of 6, 26 (or the {ndim}D numbers "
                     f"{face.get(ndim, ())[1:] + full.get(ndim, ())[1:]})")


def _inside(inside):
    if inside not in ("below", "above"):
        raise ValueError(f"inside: {inside!r}, not 'below' or 'above'")
    return inside


def betti_numbers(a, iso=0.0, inside="below", connectivity=6):
    """The Betti numbers (b0, ..., b_{D-1}) of the shape of a 1D to 4D array."""
    a = _array(a)
    top = _top_cells(connectivity, a.ndim)
    return tuple(_core._persistence(a, float(iso), _inside(inside), top, True)["betti"])


def persistence(a, iso=0.0, inside="below", connectivity=6):
    """The persistence diagram of the sublevel filtration of ``a - iso`` (1D to 4D).

    With ``inside='above'`` it is the superlevel filtration: values then decrease from birth
    to death. Returns a structured array, one row per pair of positive persistence and per
    essential class, with the fields ``dim``, ``birth``, ``death`` (``inf``, or ``-inf``
    above, for an essential class), ``birth_index`` and ``death_index`` (the index into ``a``
    of the sample whose value is the birth or death, ``-1`` for none) and ``active`` (the
    class lives in the shape and dies outside it: one of the Betti numbers).
    """
    a = _array(a)
    top = _top_cells(connectivity, a.ndim)
    d = _core._persistence(a, float(iso), _inside(inside), top, False)
    n = a.ndim
    out = np.empty(len(d["dim"]), dtype=[("dim", np.int8), ("birth", np.float64), ("death", np.float64),
                                          ("birth_index", np.int64, (n,)), ("death_index", np.int64, (n,)),
                                          ("active", np.bool_)])
    for field in ("dim", "birth", "death", "birth_index", "death_index", "active"):
        out[field] = d[field]
    return out


class _Run:
    """What a pipeline did: ``betti_in``, ``betti_out``, ``maximal``, ``report``, ``mesh()``."""

    def __init__(self, d):
        self.betti_in = d["betti_in"]
        self.betti_out = d["betti_out"]
        self.maximal = d["maximal"]
        self.report = json.loads(d["report"])
        self._mesh = d["mesh"]

    def _warn(self):
        # What the tool prints as "warning:" (a target above the input's Betti numbers, which
        # the report then lists as a failure), as Python warnings at the line that called
        # simplify() or simplify_mesh().
        for w in self.report.get("warnings", []):
            warnings.warn(w, UserWarning, stacklevel=3)
        return self

    def mesh(self):
        """The closed, manifold, outward surface of the result: ``(vertices float64 (n, 3),
        faces int64 (m, 3), labels uint8 (m,))``, labels 0 on the input's surface, 1 on cuts, 2 on
        fills."""
        if self._mesh is None:
            raise ValueError("mesh: a mesh is made for 3D arrays only (and not with mesh=False)")
        return self._mesh

    def __repr__(self):
        return (f"<{type(self).__name__} betti {self.betti_in} -> {self.betti_out}, maximal={self.maximal}, "
                f"success={self.report.get('success')}>")


class Result(_Run):
    """What ``simplify()`` did.

    Attributes:
        volume: the simplified mask, uint8, 1 in the shape; of ``a.shape`` when
            ``volume_grid == 'input'`` (the rule), else on the doubled grid (2n - 1 samples per
            axis; 3D for a 1D to 3D array, 4D for a 4D one), the exact fallback the report
            names.
        changes: per sample, 0 unchanged, 1 cut (left the shape), 2 filled (joined it).
        betti_in, betti_out: Betti numbers of the input shape and of the result.
        maximal: the target was reached (no pair left that it asks to remove).
        report: the run as a dict, in the words of ``topo_simplify --report``.

    ``mesh()`` is in numpy's axis order, 3D arrays only.
    """

    def __init__(self, d):
        super().__init__(d)
        self.volume = d["volume"]
        self.changes = d["changes"]
        self.volume_grid = d["volume_grid"]


def _target(target, keep_persistence, keep_percent, ndim):
    given = [x is not None for x in (target, keep_persistence, keep_percent)]
    if sum(given) != 1:
        raise ValueError("give exactly one of target, keep_persistence and keep_percent")
    if target is not None:
        try:
            values = [float(x) for x in target]
        except TypeError:
            raise ValueError(f"target: a sequence of {ndim} Betti numbers is needed, not {target!r}") from None
        return "betti", values
    if keep_persistence is not None:
        return "persistence", [float(keep_persistence)]
    return "percent", [float(keep_percent)]


def simplify(a, target=None, *, keep_persistence=None, keep_percent=None, iso=None, inside=None,
             connectivity=6, measure="time", filtration="auto", protect=None, max_iterations=1000,
             progress=None, spacing=None, origin=None, direction=None, mesh=True, smooth=True, max_memory=None):
    """Simplifies the topology of the shape of an array of 1 to 4 dimensions.

    Args:
        a: the array (any number type, any layout; read in place).
        target: the Betti numbers to reach, one per axis: ``(b0, b1, b2)`` in 3D, ``(b0, b1, b2,
            b3)`` in 4D.
        keep_persistence: instead, keep the features of persistence >= this.
        keep_percent: instead, keep this percentage of the most persistent features.
        iso, inside: the shape, ``{a < iso}`` or ``{a > iso}``; default 0 and 'below', or for a
            two-valued array its higher value.
        connectivity: 6 or 26 (see the package's help).
        measure: the cost of cuts and fills: 'time' (the paper's, equal times broken by size),
            'size', 'prefer-cut', 'prefer-fill', or a callable ``cost(kind, cells, birth, death)``
            returning a number >= 0: ``kind`` is 'cut' or 'fill', ``cells`` the candidate's cells as
            positions in ``a`` (float64, one row per cell, one column per axis; a cell between
            samples has .5 where it spans two), ``birth`` and ``death`` the times of its pair
            (``value - iso``, or ``iso - value`` above).
        filtration: 'auto', 'values' or 'distance' (the signed distance to the shape's voxels).
        protect: an array of ``a.shape``, nonzero where nothing may change.
        max_iterations: of the algorithm.
        progress: called with one line per phase.
        spacing, origin: per array axis (1D to 3D; a 4D array's samples are a unit apart);
            direction: a 3x3 matrix whose column k is the unit vector of array axis k (3D).
        mesh: extract and check the surface (3D).
        smooth: smooth the mesh's cuts and fills and a ring around them, each vertex on its grid
            edge (the mesh still bounds the same cells; False: as contoured).
        max_memory: 3D and 4D: the most bytes the run may add; before allocating, a run whose
            estimated peak is larger raises ``MemoryError`` with the estimate and a grid that
            would fit. Default: the memory available.

    Returns:
        a ``Result``.
    """
    a = _array(a)
    kind, values = _target(target, keep_persistence, keep_percent, a.ndim)
    top = _top_cells(connectivity, a.ndim)
    if inside is not None:
        _inside(inside)
    measure_callable = None
    if callable(measure):
        measure, measure_callable = "time", measure
    elif not isinstance(measure, str):
        raise TypeError("measure: a name ('time', 'size', 'prefer-cut', 'prefer-fill') or a callable is needed")
    if progress is not None and not callable(progress):
        raise TypeError("progress: a callable is needed")
    if protect is not None:
        protect = _array(protect, "protect")
    if isinstance(max_iterations, bool) or not isinstance(max_iterations, (int, np.integer)) or max_iterations < 1:
        raise ValueError("max_iterations: a whole number >= 1 is needed")
    if max_memory is not None and (isinstance(max_memory, bool) or not isinstance(max_memory, (int, np.integer))
                                   or not 0 < max_memory < 2**64 - 1):
        raise ValueError("max_memory: a whole number of bytes > 0 is needed")
    d = _core._simplify(a, kind, values, None if iso is None else float(iso), inside, 26 if top else 6,
                        measure, measure_callable, filtration, protect, int(max_iterations), progress, spacing, origin, direction,
                        bool(mesh), bool(smooth), 0 if max_memory is None else int(max_memory))
    return Result(d)._warn()


class MeshResult(_Run):
    """What ``simplify_mesh()`` did: ``betti_in``, ``betti_out``, ``maximal``, ``report`` and
    ``mesh()``, the simplified closed surface in the input's coordinates."""


def simplify_mesh(vertices, faces, target=None, *, keep_persistence=None, keep_percent=None,
                  complex="default", resolution=0, measure="time", max_iterations=1000, progress=None):
    """Simplifies the topology of the solid that a triangle mesh bounds (a soup: it is
    repaired first, and inside is decided by the generalized winding number).

    Args:
        vertices: (n, 3) coordinates; faces: (m, 3) vertex indices.
        target, keep_persistence, keep_percent: as in ``simplify()``; target is (b0, b1, b2).
        complex: 'tetrahedral' (TetGen, the default when the library has it) or 'cubical' (a
            signed distance grid).
        resolution: the sampling along the longest side of the box (0: the complex's default).

    Returns:
        a ``MeshResult``.
    """
    kind, values = _target(target, keep_persistence, keep_percent, 3)
    if progress is not None and not callable(progress):
        raise TypeError("progress: a callable is needed")
    if isinstance(max_iterations, bool) or not isinstance(max_iterations, (int, np.integer)) or max_iterations < 1:
        raise ValueError("max_iterations: a whole number >= 1 is needed")
    return MeshResult(_core._simplify_mesh(_array(vertices, "vertices"), _array(faces, "faces"), kind, values,
                                           complex, float(resolution), measure, int(max_iterations),
                                           progress))._warn()


def read_volume(path):
    """Reads a volume (.nrrd .nhdr .mha .mhd .npy .mrc .vti .vtk .nii .nii.gz .tif .slc ...).

    Returns ``(array, meta)``: the samples in their file type, in numpy's axis order (the
    file's x axis last), and ``meta`` with ``spacing``, ``origin`` (per array axis),
    ``direction`` (3x3, columns per array axis) and ``type``.
    """
    return _core._read_volume(str(path))


def write_volume(path, a, spacing=None, origin=None, direction=None):
    """Writes a 2D or 3D array in the format of the extension, in its sample type when the
    format has it. Returns the files written."""
    return _core._write_volume(str(path), _array(a), spacing, origin, direction)


def read_mesh(path):
    """Reads a triangle mesh (.off .obj .ply .stl): ``(vertices (n, 3), triangles (m, 3))``."""
    return _core._read_mesh(str(path))


def write_mesh(path, vertices, faces, labels=None):
    """Writes a manifold triangle mesh (.off .obj .ply .stl); ``labels`` (0, 1 cut, 2 filled)
    colour PLY faces and fill STL attributes."""
    return _core._write_mesh(str(path), _array(vertices, "vertices"), _array(faces, "faces"), labels)
