# Copyright (c) 2026 The Topological_simplification authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The Dask batch on a LocalCluster of two workers, one corrupt file among good ones."""

import csv
import json

import numpy as np
import pytest
import scipy.ndimage

distributed = pytest.importorskip("distributed")

import topological_simplification as ts
from topological_simplification.batch import simplify_files
from meshes import euler_and_components, torus
from oracles import mask_betti


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address="127.0.0.1:0") as cluster, distributed.Client(cluster) as c:
        yield c


def volumes(tmp_path):
    rng = np.random.default_rng(0)
    paths = []
    for k, ext in enumerate([".npy", ".nii.gz", ".nrrd"]):
        a = scipy.ndimage.gaussian_filter(rng.normal(size=(18, 16, 20)), 1.5)
        p = tmp_path / f"field{k}{ext}"
        if ext == ".npy":
            np.save(p, a)
        else:
            ts.write_volume(p, a, spacing=(1.0, 0.5, 2.0))
        paths.append(str(p))
    return paths


def test_batch_with_a_corrupt_file(tmp_path, client):
    paths = volumes(tmp_path)
    corrupt = tmp_path / "corrupt.nrrd"
    corrupt.write_bytes(b"NRRD0004\ntype: float\ndimension: 3\nsizes: 10 10 10\nencoding: raw\n\n1234")
    v, f = torus()
    ts.write_mesh(tmp_path / "torus.off", v, f)
    paths = paths[:2] + [str(corrupt)] + paths[2:] + [str(tmp_path / "torus.off")]
    out = tmp_path / "out"
    rows = simplify_files(paths, out, target=(1, 0, 0), client=client)
    assert [r["path"] for r in rows] == paths
    bad = rows[2]
    assert not bad["ok"] and "corrupt.nrrd" in bad["error"] and "OSError" in bad["error"]
    for r in rows[:2] + rows[3:]:
        assert r["ok"], r["error"]
        assert r["betti_out"] == [1, 0, 0] and r["success"]
    for r in rows[:2] + rows[3:4]:
        mask, meta = ts.read_volume(r["outputs"][0])
        assert mask_betti(mask, 6) == (1, 0, 0)
    vo, fo = ts.read_mesh(rows[4]["outputs"][0])
    assert euler_and_components(vo, fo) == (2, 1)
    # The table, both ways.
    assert json.loads((out / "reports.json").read_text()) == rows
    with open(out / "reports.csv") as fh:
        table = list(csv.DictReader(fh))
    assert len(table) == 5 and table[2]["ok"] == "False" and table[0]["betti_out"] == "[1, 0, 0]"


def test_batch_on_its_own_local_cluster(tmp_path):
    paths = volumes(tmp_path)[:2]
    rows = simplify_files(paths, tmp_path / "out", target=(1, 0, 0), n_workers=2, mesh=True)
    assert all(r["ok"] and r["betti_out"] == [1, 0, 0] for r in rows)
    assert all(any(o.endswith(".ply") for o in r["outputs"]) for r in rows)
