# Copyright (c) 2026 The Topological_simplification authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""ts.simplify() against topo_simplify on the same field, in the same run.

    PYTHONPATH=build/python python3 benchmark/Topological_simplification/python_benchmark.py \
        build/examples/Topological_simplification/topo_simplify [N] [ROUNDS]

The field is smooth noise of scale 4 (N^3 float32, default 192), saved as .npy for the tool.
Both do the same work: the pipeline, the mesh and its checks, the simplified mask on the input
grid; the tool also reads the .npy and writes the mask (.npy) and the mesh (.ply), which the
module hands back in memory. Each run is a process of its own, so its peak RSS is its own;
the rounds alternate, and the medians are compared. Bars of the Python issue: time at most
1.05x the tool's, peak memory at most the tool's plus one copy of the output mask (N^3 bytes).
"""

import json
import os
import statistics
import subprocess
import sys
import tempfile

import numpy as np


MODULE_RUN = r"""
import json, resource, sys, time
import numpy as np
import topological_simplification as ts
a = np.load(sys.argv[1], mmap_mode=None)
base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
t = time.perf_counter()
r = ts.simplify(a, target=(1, 0, 0))
seconds = time.perf_counter() - t
v, f, l = r.mesh()
print(json.dumps({"seconds": seconds, "peak": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024,
                  "base": base, "betti": list(r.betti_out), "faces": int(len(f)), "success": r.report["success"],
                  "grid": r.volume_grid}))
"""


def smooth_noise(n, scale=4, seed=1):
    """Noise on a grid of n / scale, trilinearly upsampled: features of about `scale` voxels."""
    rng = np.random.default_rng(seed)
    m = n // scale + 2
    coarse = rng.normal(size=(m, m, m))
    x = np.arange(n) / scale
    i = np.minimum(x.astype(int), m - 2)
    w = x - i
    out = coarse
    for axis in range(3):
        lo = np.take(out, i, axis=axis)
        hi = np.take(out, i + 1, axis=axis)
        shape = [1, 1, 1]
        shape[axis] = n
        out = lo * (1 - w.reshape(shape)) + hi * w.reshape(shape)
    return out.astype(np.float32)


def run_tool(tool, npy, out_dir):
    report = os.path.join(out_dir, "r.json")
    subprocess.run([tool, npy, "--target", "1,0,0", "-o", os.path.join(out_dir, "m.ply"), "-o",
                    os.path.join(out_dir, "mask.npy"), "--report", report, "-q"], check=True)
    with open(report) as f:
        r = json.load(f)
    return {"seconds": r["timings"]["total"], "peak": r["peak_memory_bytes"], "betti": r["achieved"]["betti"],
            "faces": r["mesh"]["faces"], "success": r["success"], "grid": r["volume"]["grid"]}


def run_module(npy):
    out = subprocess.run([sys.executable, "-c", MODULE_RUN, npy], check=True, capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main():
    tool = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 192
    rounds = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    with tempfile.TemporaryDirectory() as d:
        npy = os.path.join(d, "field.npy")
        np.save(npy, smooth_noise(n))
        tool_runs, module_runs = [], []
        for k in range(rounds):
            tool_runs.append(run_tool(tool, npy, d))
            module_runs.append(run_module(npy))
            print(f"round {k + 1}: tool {tool_runs[-1]['seconds']:.2f} s {tool_runs[-1]['peak'] / 2**20:.0f} MiB, "
                  f"module {module_runs[-1]['seconds']:.2f} s {module_runs[-1]['peak'] / 2**20:.0f} MiB",
                  flush=True)
    for t, m in zip(tool_runs, module_runs):
        assert t["betti"] == m["betti"] and t["faces"] == m["faces"], (t, m)
    ts_ = statistics.median(r["seconds"] for r in tool_runs)
    ms = statistics.median(r["seconds"] for r in module_runs)
    tp = statistics.median(r["peak"] for r in tool_runs)
    mp = statistics.median(r["peak"] for r in module_runs)
    mask = n ** 3
    print(f"{n}^3 float32 smooth noise, target (1, 0, 0), {rounds} rounds, medians:")
    print(f"  time:   topo_simplify {ts_:.2f} s (read, pipeline, write), ts.simplify {ms:.2f} s: {ms / ts_:.3f}x "
          f"(bar 1.05x)")
    print(f"  memory: topo_simplify {tp / 2**20:.0f} MiB, python process {mp / 2**20:.0f} MiB; "
          f"excess {(mp - tp) / 2**20:.0f} MiB against one mask {mask / 2**20:.0f} MiB "
          f"({'within' if mp <= tp + mask else 'over'} the bar)")
    print(f"  same result: Betti {module_runs[0]['betti']}, {module_runs[0]['faces']} faces, grid {module_runs[0]['grid']}")


if __name__ == "__main__":
    main()
