# SPDX-License-Identifier: GPL-3.0-or-later
"""Topology of a triangle mesh from its arrays alone (independent of the library's report)."""

import numpy as np


def components(faces, vertex_count):
    parent = np.arange(vertex_count)

    def find(v):
        while parent[v] != v:
            parent[v] = parent[parent[v]]
            v = parent[v]
        return v

    for a, b, c in faces:
        ra, rb, rc = find(a), find(b), find(c)
        parent[rb] = ra
        parent[find(rc)] = ra
    used = np.unique(faces)
    return len({find(v) for v in used})


def closed_genus(vertices, faces):
    """(closed and consistently oriented, components, total genus) of the mesh."""
    directed = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    # Closed and oriented: every directed edge once, and its reverse once.
    unique_directed = np.unique(directed, axis=0)
    reverse = {tuple(e) for e in unique_directed[:, ::-1]}
    closed = (len(unique_directed) == len(directed)
              and all(tuple(e) in reverse for e in unique_directed))
    edges = len(directed) // 2
    used = len(np.unique(faces))
    c = components(faces, len(vertices))
    chi = used - edges + len(faces)
    return closed, c, (2 * c - chi) // 2
