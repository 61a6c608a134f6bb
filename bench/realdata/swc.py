# SPDX-License-Identifier: BSD-3-Clause
"""A graph against a traced SWC skeleton: the scores of bench/realdata/neurons.py,
in numpy and scipy alone, so that a peer's skeleton is scored by the same lines in its own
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


#: The columns of score(), as both tables print them.
COLUMNS = (
    "trace contacts | cover, one radius | cover, one edge | pieces | loops | loops at a contact"
)


def cells(s):
    """score()'s values for a table row, in the order of COLUMNS."""
    return "%d | %.3f | %.3f | %d | %d | %d" % (
        s["contacts"],
        s["cover_radius"],
        s["cover_edge"],
        s["pieces"],
        s["loops"],
        s["loops_at_contacts"],
    )


def score(points, edges, xyz, radius, parent, edge):
    """The graph (`points`, `edges`) against the skeleton (`xyz`, `radius`,
    `parent`) of a mesh whose median edge is `edge`: the shares of the resolvable
    nodes (not on twigs shorter than three mesh edges) within one SWC radius and
    within one mesh edge (or the radius where it is larger) of the graph, the
    graph's pieces and loops, the trace's contacts closer than one mesh edge (more
    than six apart along it) and the loops through one."""
    keep = resolvable(xyz, parent, 3 * edge)
    pieces, loops = pieces_and_loops(len(points), edges)
    touching = contacts(xyz, parent, edge, 6 * edge)
    return {
        "contacts": places(0.5 * (xyz[touching[:, 0]] + xyz[touching[:, 1]]), edge),
        "loops_at_contacts": loops_at(points, sorted(set(edges)), xyz, touching, edge),
        "cover_radius": cover(points, edges, xyz[keep], radius[keep]),
        "cover_edge": cover(points, edges, xyz[keep], np.maximum(radius[keep], edge)),
        "pieces": pieces,
        "loops": loops,
    }


def contacts(xyz, parent, reach, apart):
    """Pairs of trace nodes closer than `reach` in space but more than `apart` along
    the trace: two branches that touch, or pass closer than a mesh of edge `reach`
    can keep apart. A surface made at that resolution may well join them there, and
    a loop of the graph through such a place is then the surface's, not an error."""
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import dijkstra
    from scipy.spatial import cKDTree

    n = len(xyz)
    child = np.array([k for k in range(n) if parent[k] >= 0], int)
    length = np.linalg.norm(xyz[child] - xyz[parent[child]], axis=1)
    tree = csr_matrix((length, (child, parent[child])), shape=(n, n))
    pairs = np.array(sorted(cKDTree(xyz).query_pairs(reach)), int).reshape(-1, 2)
    if not len(pairs):
        return pairs
    ends = np.unique(pairs[:, 0])
    along = dijkstra(tree, directed=False, indices=ends, limit=apart)
    row = np.searchsorted(ends, pairs[:, 0])
    return pairs[along[row, pairs[:, 1]] > apart]


def places(points, reach):
    """The clusters of `points` (single linkage at `reach`)."""
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree

    if not len(points):
        return 0
    pairs = np.array(sorted(cKDTree(points).query_pairs(reach)), int).reshape(-1, 2)
    linked = csr_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(len(points),) * 2)
    return connected_components(linked, directed=False)[0]


def loops_at(points, edges, xyz, touching, reach):
    """How many of the graph's independent loops (one per edge outside a
    breadth-first spanning forest, with the tree path that closes it) pass within
    `reach` of both nodes of one of the `touching` pairs (contacts())."""
    from collections import deque

    from scipy.spatial import cKDTree

    n = len(points)
    around = [[] for _ in range(n)]
    for a, b in edges:
        around[a].append(b)
        around[b].append(a)
    up, depth, spanning = [-1] * n, [-1] * n, set()
    for root in range(n):
        if depth[root] >= 0:
            continue
        depth[root] = 0
        queue = deque([root])
        while queue:
            u = queue.popleft()
            for v in around[u]:
                if depth[v] < 0:
                    depth[v], up[v] = depth[u] + 1, u
                    spanning.add((min(u, v), max(u, v)))
                    queue.append(v)
    found = 0
    for a, b in edges:
        if (min(a, b), max(a, b)) in spanning:
            continue
        cycle, u, v = {a, b}, a, b
        while u != v:
            if depth[u] >= depth[v]:
                u = up[u]
            else:
                v = up[v]
            cycle.update((u, v))
        if len(touching):
            near = cKDTree(points[sorted(cycle)])
            da, _ = near.query(xyz[touching[:, 0]])
            db, _ = near.query(xyz[touching[:, 1]])
            found += bool(np.any((da < reach) & (db < reach)))
    return found
