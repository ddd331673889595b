# Copyright (c) 2026 The Topological_simplification authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Batches of files on Dask: one task per file, one table of reports.

    from topological_simplification.batch import simplify_files
    rows = simplify_files(paths, "out/", target=(1, 0, 0))              # a LocalCluster
    rows = simplify_files(paths, "out/", target=(1, 0, 0), client=c)    # any cluster

Each file is read, simplified and written by a task on a Dask worker (``distributed``,
Debian's ``python3-distributed``): a volume gives its simplified mask in the input's format
and frame (``<name>_simplified<ext>``), a mesh its simplified surface (``.ply``, cuts and fills
coloured); with ``mesh=True`` a volume gives its surface too. A file that fails is a row with
its error, and the others go on, even when it kills its worker. The rows are returned in the
order of ``paths`` and written to ``out_dir/reports.csv`` and ``out_dir/reports.json``.
"""

import csv
import json
import os
import time
from pathlib import Path

from . import read_mesh, read_volume, simplify, simplify_mesh, write_mesh, write_volume

MESH_EXTENSIONS = (".off", ".obj", ".ply", ".stl")
COLUMNS = ["path", "ok", "error", "kind", "betti_in", "betti_out", "maximal", "success", "cuts", "fills",
           "voxels_cut", "voxels_filled", "seconds", "outputs"]


def _output_name(path, out_dir, ext):
    name = Path(path).name
    for known in (".nii.gz", ".hdr.gz"):
        if name.lower().endswith(known):
            return str(Path(out_dir) / (name[: -len(known)] + "_simplified" + known))
    stem, old = os.path.splitext(name)
    return str(Path(out_dir) / (stem + "_simplified" + (ext or old)))


def simplify_one(path, out_dir, target=None, mesh=False, **options):
    """Simplifies one file and writes its results into ``out_dir``: a row of the table. Never
    raises: an error is the row's ``error``."""
    start = time.perf_counter()
    path = str(path)
    row = {"path": path, "ok": False, "error": None}
    try:
        os.makedirs(out_dir, exist_ok=True)
        if path.lower().endswith(MESH_EXTENSIONS):
            vertices, faces = read_mesh(path)
            r = simplify_mesh(vertices, faces, target, **options)
            out = _output_name(path, out_dir, ".ply")
            write_mesh(out, *r.mesh())
            row.update(kind="mesh", outputs=[out])
        else:
            a, meta = read_volume(path)
            r = simplify(a, target, spacing=meta["spacing"], origin=meta["origin"],
                         direction=meta["direction"] if a.ndim == 3 else None, mesh=mesh, **options)
            ext = None if path.lower().endswith((".nii.gz", ".hdr.gz")) else os.path.splitext(path)[1]
            if ext in (".slc", ".raw", ".map", ".ccp4", ".mrcs"):
                ext = ".nrrd"  # read, not written
            out = _output_name(path, out_dir, ext)
            outputs = write_volume(out, r.volume, spacing=meta["spacing"], origin=meta["origin"],
                                   direction=meta["direction"] if a.ndim == 3 else None)
            if mesh and a.ndim == 3:
                surface = _output_name(path, out_dir, ".ply")
                if surface.lower().endswith((".nii.gz", ".hdr.gz")):
                    surface = surface[: -len(".nii.gz")] + ".ply"
                write_mesh(surface, *r.mesh())
                outputs.append(surface)
            row.update(kind="volume", outputs=outputs,
                       voxels_cut=r.report["volume"]["voxels_cut"], voxels_filled=r.report["volume"]["voxels_filled"])
        row.update(ok=True, betti_in=list(r.betti_in), betti_out=list(r.betti_out), maximal=r.maximal,
                   success=r.report["success"], cuts=r.report["cuts"], fills=r.report["fills"])
    except Exception as e:  # one bad file is one row
        row["error"] = f"{type(e).__name__}: {e}"
    row["seconds"] = round(time.perf_counter() - start, 3)
    return row


def _write_table(rows, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    with open(Path(out_dir) / "reports.json", "w") as f:
        json.dump(rows, f, indent=2)
    with open(Path(out_dir) / "reports.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: (json.dumps(v) if isinstance(v, (list, dict)) else v) for k, v in r.items()})


def simplify_files(paths, out_dir, target=None, client=None, n_workers=2, mesh=False, **options):
    """Simplifies every file of ``paths`` as a task on Dask and returns the rows of the table.

    Args:
        paths: volume or mesh files.
        out_dir: where results and ``reports.csv`` / ``reports.json`` go.
        target: the Betti numbers to reach (or ``keep_persistence=`` / ``keep_percent=``).
        client: a ``distributed.Client`` of any cluster; None starts a ``LocalCluster`` of
            ``n_workers`` processes on this machine for the batch.
        mesh: also write the surface of each volume.
        options: the other arguments of ``simplify()`` / ``simplify_mesh()``.
    """
    from distributed import Client, LocalCluster, as_completed

    paths = [str(p) for p in paths]
    own = client is None
    cluster = None
    if own:
        cluster = LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                               dashboard_address="127.0.0.1:0")
        client = Client(cluster)
    try:
        futures = [client.submit(simplify_one, p, str(out_dir), target, mesh, pure=False, **options) for p in paths]
        index = {f.key: i for i, f in enumerate(futures)}
        rows = [None] * len(paths)
        for future in as_completed(futures):
            i = index[future.key]
            try:
                rows[i] = future.result()
            except Exception as e:  # the task's worker died (a crash), after Dask's retries
                rows[i] = {"path": paths[i], "ok": False, "error": f"{type(e).__name__}: {e}"}
    finally:
        if own:
            client.close()
            cluster.close()
    _write_table(rows, out_dir)
    return rows
