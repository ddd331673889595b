# Copyright (c) 2026 The Topological_simplification authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# topo_simplify on segmentations, checked by independent code: the inputs are
# written and the outputs read by Debian's nibabel and tifffile, and the Betti
# numbers of every written mask are counted here with scipy.ndimage (components
# of the voxels and of the background, and the Euler characteristic of the
# voxels' cell complex counted with numpy), never by the tool's own code.
#
# usage: segmentation_oracle.py TOPO_SIMPLIFY WORK_DIR

import json
import os
import subprocess
import sys

import nibabel
import numpy as np
import scipy.ndimage as ndi
import tifffile


def betti(mask, connectivity):
    """(b0, b1, b2) of a 3D voxel set, beyond the border background."""
    p = np.pad(mask.astype(bool), 1)
    face = ndi.generate_binary_structure(3, 1)
    full = np.ones((3, 3, 3), dtype=bool)
    b0 = ndi.label(p, structure=face if connectivity == 6 else full)[1]
    b2 = ndi.label(~p, structure=full if connectivity == 6 else face)[1] - 1
    if connectivity == 6:  # the full subcomplex: voxels, and their edges, squares and cubes
        cells = [p]
        for axes in ([0], [1], [2], [0, 1], [0, 2], [1, 2], [0, 1, 2]):
            q = p.copy()
            for a in axes:
                q = q & np.roll(q, -1, a)
            cells.append(q)
        v = cells[0].sum()
        e = sum(c.sum() for c in cells[1:4])
        f = sum(c.sum() for c in cells[4:7])
        chi = v - e + f - cells[7].sum()
    else:  # the union of closed cubes: count the corners, edges and squares it covers
        def any_of(axes):
            q = p.copy()
            for a in axes:
                q = q | np.roll(q, 1, a)
            return q.sum()
        chi = any_of([0, 1, 2]) - (any_of([1, 2]) + any_of([0, 2]) + any_of([0, 1])) + \
            (any_of([0]) + any_of([1]) + any_of([2])) - p.sum()
    return [int(b0), int(b0 + b2 - chi), int(b2)]


def noisy_torus(n, seed):
    rng = np.random.default_rng(seed)
    z, y, x = np.mgrid[0:n, 0:n, 0:n].astype(float)
    c, big, small = (n - 1) / 2, 0.3 * n, 0.12 * n
    q = np.sqrt((x - c) ** 2 + (y - c) ** 2) - big
    noise = ndi.gaussian_filter(rng.normal(size=(n, n, n)), 2.0)
    noise *= 0.08 * n / noise.std() / 3
    return (np.sqrt(q ** 2 + (z - c) ** 2) - small + noise).astype(np.float32)


failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def run(tool, args):
    r = subprocess.run([tool] + args + ["-q"], capture_output=True, text=True)
    return r.returncode, r.stderr


def main():
    tool, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    os.chdir(work)
    # Arrays are z, y, x here; NIfTI stores x fastest, so transpose.
    field = noisy_torus(48, 3)
    mask = (field < 0).astype(np.uint8)
    flips = np.random.default_rng(11).random(mask.shape) < 0.004  # specks, pits and tiny handles
    mask[flips] ^= 1
    affine = np.array([[0.0, -0.7, 0, 12.5], [0.6, 0, 0, -3], [0, 0, 1.1, 40], [0, 0, 0, 1]])
    image = nibabel.Nifti1Image(mask.T, affine)
    image.header.set_qform(affine, code=1)
    image.header.set_sform(affine, code=2)
    nibabel.save(image, "mask.nii.gz")

    code, err = run(tool, ["mask.nii.gz", "--target", "1,1,0", "-o", "fixed.nii.gz", "-o", "fixed.tif",
                           "-o", "fixed.ply", "--changes", "changes.nii.gz", "--report", "r.json"])
    check(code == 0, "mask to (1,1,0): exit 0 (" + err.strip()[-200:] + ")")
    report = json.load(open("r.json"))
    check(report["filtration"]["kind"] == "signed distance", "a 0/1 mask gets the distance filtration")
    check(report["input"]["betti"] == betti(mask.T, 6), "input Betti numbers equal the oracle's")
    check(betti(mask.T, 6) != [1, 1, 0], "the input needs work: " + str(betti(mask.T, 6)))
    out = nibabel.load("fixed.nii.gz")
    fixed = np.asarray(out.dataobj)
    check(fixed.shape == mask.T.shape, "the mask is written on the input grid")
    check(np.allclose(out.affine, affine) and int(out.header["qform_code"]) == 1 and
          int(out.header["sform_code"]) == 2, "the frame and the qform/sform codes are kept")
    check(betti(fixed, 6) == [1, 1, 0], "the written mask has the Betti numbers (1, 1, 0): " + str(betti(fixed, 6)))
    check(report["volume"]["betti"] == betti(fixed, 6), "the report's volume Betti numbers are the oracle's")
    tif = tifffile.imread("fixed.tif")
    check(np.array_equal(tif, fixed.T), "the TIFF stack holds the same voxels")
    changes = np.asarray(nibabel.load("changes.nii.gz").dataobj)
    expected = np.where(fixed == mask.T, 0, np.where(fixed > 0, 2, 1))
    check(np.array_equal(changes, expected), "the changes volume is 0/1/2 of the differences")
    changed = int((changes > 0).sum())
    check(changed == report["volume"]["voxels_cut"] + report["volume"]["voxels_filled"],
          "the report counts the changed voxels (%d)" % changed)
    check(changed < 0.02 * mask.size, "few voxels change (%d of %d)" % (changed, mask.size))

    # A label map: only label 2 changes, into the background or from it.
    labels = np.zeros_like(mask, dtype=np.int16)
    labels[mask > 0] = 2
    labels[:, :, :6] = 7
    labels[labels == 0] = 0
    nibabel.save(nibabel.Nifti1Image(labels.T, np.eye(4)), "labels.nii")
    code, err = run(tool, ["labels.nii", "--label", "2", "--target", "1,1,0", "-o", "labels_fixed.nii",
                           "--report", "l.json"])
    check(code in (0, 3), "label map: the tool ran (" + err.strip()[-200:] + ")")
    if code == 0:
        out = np.asarray(nibabel.load("labels_fixed.nii").dataobj)
        before = labels.T
        check(out.dtype == before.dtype, "the label map keeps its sample type")
        untouched = (before != 2) & (out != 2)
        check(np.array_equal(out[untouched], before[untouched]), "other voxels keep their labels")
        check(set(np.unique(out[before != out]).tolist()) <= {0, 2}, "changed voxels become 0 or 2")
        check(betti(out == 2, 6) == [1, 1, 0], "label 2 has the Betti numbers (1, 1, 0)")

    # --labels all: blobs of four labels, each to (1, 0, 0), with the others protected.
    rng = np.random.default_rng(4)
    n = 48
    z, y, x = np.mgrid[0:n, 0:n, 0:n]
    blobs = np.zeros((n, n, n), np.int16)
    for label, (cx, cy, cz, r) in enumerate([(12, 12, 12, 7), (34, 15, 30, 8), (15, 34, 34, 6), (33, 35, 10, 6)], 1):
        f = np.sqrt((x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2) - r + ndi.gaussian_filter(rng.normal(size=(n, n, n)), 1.0) * 6
        blobs[(f < 0) & (blobs == 0)] = label
    nibabel.save(nibabel.Nifti1Image(blobs.T, np.eye(4)), "blobs.nii.gz")
    code, err = run(tool, ["blobs.nii.gz", "--labels", "all", "--target", "1,0,0", "--label-target", "3:1,*,0",
                           "-o", "blobs_fixed.nii.gz", "--report", "b.json"])
    check(code == 0, "--labels all: exit 0 (" + err.strip()[-200:] + ")")
    report = json.load(open("b.json"))
    out = np.asarray(nibabel.load("blobs_fixed.nii.gz").dataobj)
    before = blobs.T
    check(sorted(l["label"] for l in report["labels"]) == [1, 2, 3, 4], "every label is reported")
    for label in (1, 2, 3, 4):
        b_in, b_out = betti(before == label, 6), betti(out == label, 6)
        wanted = [1, b_in[1], 0] if label == 3 else [1, 0, 0]
        check(b_out == wanted, "label %d: %s -> %s (wanted %s)" % (label, b_in, b_out, wanted))
    moved = before != out
    check(np.all((before[moved] == 0) | (out[moved] == 0)), "no voxel goes from one label to another")
    # A label's run whose estimated peak exceeds --max-memory: exit 2, the file named, nothing written.
    code, err = run(tool, ["blobs.nii.gz", "--labels", "all", "--target", "1,0,0", "--max-memory", "100K", "-q",
                           "-o", "blobs_refused.nii.gz"])
    check(code == 2 and "blobs.nii.gz: this volume needs about" in err and not os.path.exists("blobs_refused.nii.gz"),
          "--labels with --max-memory 100K: exit 2 naming the file (" + err.strip()[-200:] + ")")

    # --protect: the hole of a solid torus kept, so (1, 0, 0) must come from cuts.
    clean = (noisy_torus(40, 8) < 0).astype(np.uint8)
    hole = np.zeros_like(clean)
    hole[:, 14:26, 14:26] = 1  # the column through the hole, every z
    nibabel.save(nibabel.Nifti1Image(clean.T, np.eye(4)), "torus.nii.gz")
    nibabel.save(nibabel.Nifti1Image(hole.T, np.eye(4)), "hole.nii.gz")
    code, err = run(tool, ["torus.nii.gz", "--target", "1,0,0", "--protect", "hole.nii.gz", "-o", "cut.nii.gz",
                           "--report", "p.json"])
    check(code == 0, "--protect the hole: exit 0 (" + err.strip()[-200:] + ")")
    cut = np.asarray(nibabel.load("cut.nii.gz").dataobj)
    check(betti(clean.T, 6)[1] >= 1 and betti(cut, 6) == [1, 0, 0], "the torus becomes a ball: " + str(betti(cut, 6)))
    check(np.array_equal(cut[hole.T > 0], clean.T[hole.T > 0]), "no protected voxel changed")
    hole[:] = 0
    hole[clean > 0] = 1  # everything protected: the handle cannot go
    nibabel.save(nibabel.Nifti1Image(hole.T, np.eye(4)), "all.nii.gz")
    code, err = run(tool, ["torus.nii.gz", "--target", "1,0,0", "--protect", "all.nii.gz", "-o", "same.nii.gz",
                           "--report", "q.json"])
    blocked = json.load(open("q.json"))["protected"]["blocked_pairs"]
    check(code == 3 and len(blocked) >= 1, "a protected handle is blocked: exit 3, listed (%d)" % len(blocked))

    # 26-connectivity: Betti numbers of the input as the oracle counts them.
    code, err = run(tool, ["mask.nii.gz", "--connectivity", "26", "--analyze", "--report", "a.json"])
    check(code == 0, "26-connectivity analysis runs")
    check(json.load(open("a.json"))["input"]["betti"] == betti(mask.T, 26), "26-connected Betti numbers equal the oracle's")
    code, err = run(tool, ["mask.nii.gz", "--connectivity", "26", "--target", "1,0,0", "-o", "fixed26.nii.gz",
                           "--report", "c.json"])
    check(code == 0, "26-connectivity to (1,0,0): exit 0 (" + err.strip()[-200:] + ")")
    report = json.load(open("c.json"))
    fixed26 = np.asarray(nibabel.load("fixed26.nii.gz").dataobj)
    check(report["volume"]["grid"] == "input" and fixed26.shape == mask.T.shape, "26: written on the input grid")
    check(betti(fixed26, 26) == [1, 0, 0], "26: the written mask has the Betti numbers (1, 0, 0) as closed cubes: " +
          str(betti(fixed26, 26)))
    changed = int((fixed26 != mask.T).sum())
    check(changed < 0.02 * mask.size, "26: few voxels change (%d of %d)" % (changed, mask.size))

    # Bad input: exit 2 with a message naming the option.
    code, err = run(tool, ["mask.nii.gz", "--target", "1,1,0", "-o", "x.xyz"])
    check(code == 2 and "x.xyz" in err, "an unknown output extension is refused")
    code, err = run(tool, ["mask.nii.gz", "--target", "1,1,0", "--label", "two", "-o", "x.nii"])
    check(code == 2 and "--label" in err, "a label that is not an integer is refused")
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
