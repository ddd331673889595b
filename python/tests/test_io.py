# Copyright (c) 2026 The Topological_simplification authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The tool's readers and writers from Python, against nibabel and tifffile."""

import nibabel
import numpy as np
import pytest
import tifffile

import topological_simplification as ts


def test_nifti_round_trip_against_nibabel(tmp_path):
    a = np.random.default_rng(0).integers(0, 1000, size=(5, 6, 7)).astype(np.int16)
    path = tmp_path / "v.nii.gz"
    files = ts.write_volume(path, a, spacing=(0.5, 1.0, 2.0), origin=(1.0, 2.0, 3.0))
    assert files
    b, meta = ts.read_volume(path)
    assert b.dtype == np.int16 and np.array_equal(a, b)
    assert meta["spacing"] == pytest.approx((0.5, 1.0, 2.0))
    assert meta["origin"] == pytest.approx((1.0, 2.0, 3.0))
    # nibabel's axes are the file's x, y, z: numpy's reversed.
    img = nibabel.load(str(path))
    assert np.array_equal(np.asarray(img.dataobj).transpose(2, 1, 0), a)
    assert img.header.get_zooms() == pytest.approx((2.0, 1.0, 0.5))


def test_tiff_and_npy_against_tifffile_and_numpy(tmp_path):
    a = np.random.default_rng(1).integers(0, 255, size=(4, 9, 8)).astype(np.uint8)
    ts.write_volume(tmp_path / "v.tif", a, spacing=(2.0, 0.5, 0.25))
    assert np.array_equal(tifffile.imread(str(tmp_path / "v.tif")), a)  # every page where it says
    b, meta = ts.read_volume(tmp_path / "v.tif")
    assert np.array_equal(a, b) and meta["spacing"] == pytest.approx((2.0, 0.5, 0.25))
    tifffile.imwrite(str(tmp_path / "w.tif"), a, photometric="minisblack")  # 4 pages, not RGBA
    b, meta = ts.read_volume(tmp_path / "w.tif")
    assert np.array_equal(a, b) and meta["type"] == "uint8"
    np.save(tmp_path / "x.npy", a.astype(np.float32))
    c, _ = ts.read_volume(tmp_path / "x.npy")
    assert c.dtype == np.float32 and np.array_equal(c, a)


def test_simplified_mask_written_and_mesh_round_trip(tmp_path):
    a = np.random.default_rng(2).normal(size=(16, 16, 16))
    r = ts.simplify(a, target=(1, 0, 0))
    ts.write_volume(tmp_path / "mask.nrrd", r.volume)
    m, meta = ts.read_volume(tmp_path / "mask.nrrd")
    assert np.array_equal(m, r.volume) and meta["type"] == "uint8"
    v, f, labels = r.mesh()
    ts.write_mesh(tmp_path / "s.ply", v, f, labels)
    v2, f2 = ts.read_mesh(tmp_path / "s.ply")
    assert np.allclose(v2, v) and np.array_equal(f2, f)
