# SPDX-License-Identifier: BSD-3-Clause
"""A graph against a traced SWC skeleton: the scores of bench/realdata/neurons.py,
in numpy alone, so that a peer's skeleton is scored by the same lines in its own
virtual environment (neurons_skeletor.py)."""
import numpy as np


def read_swc(path):
    rows = [line.split() for line in open(path) if line.strip() and not line.startswith("#")]
    ids = {int(r[0]): k for k, r in enumerate(rows)}
    xyz = np.array([[float(v) for v in r[2:5]] for r in rows])
    radius = np.array([float(r[5]) for r in rows])
    parent = np.array([ids.get(int(r[6]), -1) for r in rows])
    return xyz, radius, parent


def median_edge(obj):
    v = np.array([[float(x) for x in l.split()[1:4]] for l in open(obj) if l.startswith("v ")])
    f = np.array(
        [
            [int(x.split("/")[0]) - 1 for x in l.split()[1:4]]
            for l in open(obj)
            if l.startswith("f ")
        ]
    )
    return float(np.median(np.linalg.norm(v[f[:, 0]] - v[f[:, 1]], axis=1)))


def resolvable(xyz, parent, shortest):
    """Nodes not on twigs (a branch point to a tip) shorter than `shortest`."""
    n = len(xyz)
    children = [[] for _ in range(n)]
    for k, p in enumerate(parent):
        if p >= 0:
            children[p].append(k)
    keep = np.ones(n, bool)
    for tip in (k for k in range(n) if not children[k]):
        chain, k, length = [tip], tip, 0.0
        while parent[k] >= 0 and len(children[parent[k]]) == 1:
            length += np.linalg.norm(xyz[k] - xyz[parent[k]])
            k = parent[k]
            chain.append(k)
        if parent[k] >= 0:
            length += np.linalg.norm(xyz[k] - xyz[parent[k]])
            if length < shortest:
                keep[chain] = False
    return keep


def pieces_and_loops(n, edges):
    """Connected pieces of a graph of `n` vertices and its independent cycles."""
    parent = list(range(n))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    edges = {(min(a, b), max(a, b)) for a, b in edges if a != b}
    for a, b in edges:
        parent[find(a)] = find(b)
    pieces = len({find(i) for i in range(n)})
    return pieces, len(edges) - n + pieces


def cover(points, edges, xyz, reach):
    """Share of the nodes `xyz` within `reach` (one per node) of the graph's edges."""
    if not len(edges):
        return 0.0
    a = points[[e[0] for e in edges]]
    d = points[[e[1] for e in edges]] - a
    dd = np.maximum(np.einsum("ij,ij->i", d, d), 1e-300)
    hit = 0
    for q, r in zip(xyz, reach):
        t = np.clip(np.einsum("ij,ij->i", q - a, d) / dd, 0, 1)
        hit += np.min(np.linalg.norm(a + t[:, None] * d - q, axis=1)) <= r
    return hit / len(xyz)


def score(points, edges, xyz, radius, parent, edge):
    """The graph (`points`, `edges`) against the skeleton (`xyz`, `radius`,
    `parent`) of a mesh whose median edge is `edge`: the shares of the resolvable
    nodes (not on twigs shorter than three mesh edges) within one SWC radius and
    within one mesh edge (or the radius where it is larger) of the graph, and the
    graph's pieces and loops."""
    keep = resolvable(xyz, parent, 3 * edge)
    pieces, loops = pieces_and_loops(len(points), edges)
    return {
        "cover_radius": cover(points, edges, xyz[keep], radius[keep]),
        "cover_edge": cover(points, edges, xyz[keep], np.maximum(radius[keep], edge)),
        "pieces": pieces,
        "loops": loops,
    }
