# Copyright (c) 2026 The Topological_simplification authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Meshes for the tests, and their topology counted here (Euler characteristic, components)."""

import numpy as np
import scipy.sparse
import scipy.sparse.csgraph


def torus(R=1.0, r=0.35, nu=40, nv=20):
    """A closed torus: vertices (nu nv, 3), outward faces (2 nu nv, 3)."""
    u, v = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    a, b = 2 * np.pi * u / nu, 2 * np.pi * v / nv
    vertices = np.stack([(R + r * np.cos(b)) * np.cos(a), (R + r * np.cos(b)) * np.sin(a), r * np.sin(b)],
                        axis=-1).reshape(-1, 3)
    idx = lambda i, j: (i % nu) * nv + (j % nv)
    faces = []
    for i in range(nu):
        for j in range(nv):
            p, q, s, t = idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)
            faces += [[p, q, s], [p, s, t]]
    return vertices, np.array(faces, dtype=np.int64)


def euler_and_components(vertices, faces):
    """(V - E + F, connected components) of a triangle mesh."""
    edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    unique_edges = np.unique(edges, axis=0)
    n = len(vertices)
    g = scipy.sparse.coo_matrix((np.ones(len(unique_edges)), (unique_edges[:, 0], unique_edges[:, 1])), shape=(n, n))
    used = np.unique(faces)
    count, labels = scipy.sparse.csgraph.connected_components(g, directed=False)
    return len(used) - len(unique_edges) + len(faces), len(np.unique(labels[used]))
