#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""navis' example neurons against their traced skeletons, at CenterlineVote's defaults.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/realdata/neurons.py NAVIS_DATA

NAVIS_DATA is navis' data folder (`pip install navis` in a virtual environment, then
<venv>/lib/python3.x/site-packages/navis/data): meshes obj/*.obj and traced skeletons
swc/*.swc of the same cells, in one frame (GPL-3 data: read from there, never copied
here). Scores per cell:
  cover   share of the skeleton's nodes within one local radius (the SWC radius, at
          least the mesh's median edge) of our graph; nodes of twigs shorter than
          three mesh edges from their branch point are left out (the mesh cannot
          resolve them);
  pieces  connected components of our graph (one cell: 1);
  loops   independent cycles of our graph (E - V + pieces) against the skeleton's (0);
  time and peak memory of the command line tool, one thread.
"""
import glob
import json
import os
import resource
import subprocess
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(HERE, "..", "accuracy"))
import run as accuracy  # noqa: E402  (graph_topology)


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


def graph_of(path):
    """The graph in `path`: its points, edges and connected pieces."""
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    points = (
        vtk_to_numpy(g.GetPoints().GetData()).astype(float)
        if g.GetNumberOfPoints()
        else np.zeros((0, 3))
    )
    edges, _, pieces = accuracy.graph_topology(g)
    return points, sorted(edges), pieces


def cover(points, edges, xyz, reach):
    if not edges:
        return 0.0
    a = points[[e[0] for e in edges]]
    d = points[[e[1] for e in edges]] - a
    dd = np.maximum(np.einsum("ij,ij->i", d, d), 1e-300)
    hit = 0
    for q, r in zip(xyz, reach):
        t = np.clip(np.einsum("ij,ij->i", q - a, d) / dd, 0, 1)
        hit += np.min(np.linalg.norm(a + t[:, None] * d - q, axis=1)) <= r
    return hit / len(xyz)


def main():
    data = sys.argv[1]
    extra = sys.argv[2:]
    rows = [
        "| cell | mesh vertices | cover | pieces | loops | vertices | dacc | seconds | peak MB |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for obj in sorted(glob.glob(os.path.join(data, "obj", "*.obj"))):
        name = os.path.splitext(os.path.basename(obj))[0]
        xyz, radius, parent = read_swc(os.path.join(data, "swc", name + ".swc"))
        edge = median_edge(obj)
        keep = resolvable(xyz, parent, 3 * edge)
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "g.vtp")
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            run = subprocess.run(
                [
                    "/usr/bin/time",
                    "-f",
                    "%e %M",
                    os.path.join(ROOT, "build", "bin", "centerlinevote"),
                    obj,
                    "-o",
                    out,
                    "-q",
                    "--threads",
                    "1",
                    "--json",
                    out + ".json",
                    *extra,
                ],
                capture_output=True,
                text=True,
            )
            seconds, kb = run.stderr.strip().splitlines()[-1].split()
            if run.returncode != 0:
                rows.append("| %s | failed: %s |" % (name, run.stderr.strip().splitlines()[0]))
                continue
            points, edges, pieces = graph_of(out)
            with open(out + ".json") as f:
                used = json.load(f)["parameters"]
        vertices = sum(1 for l in open(obj) if l.startswith("v "))
        loops = len(edges) - len(points) + pieces
        c = cover(points, edges, xyz[keep], np.maximum(radius[keep], edge))
        dacc = "%.0f" % used["accumulation_distance"]
        rows.append(
            "| %s | %d | %.2f | %d | %d | %d | %s | %s | %.0f |"
            % (name, vertices, c, pieces, loops, len(points), dacc, seconds, int(kb) / 1024)
        )
        print(rows[-1], flush=True)
    return rows


if __name__ == "__main__":
    table = main()
    options = " ".join(sys.argv[2:]) or "defaults"
    with open(os.path.join(ROOT, "bench", "results", "neurons.md"), "a") as f:
        f.write("\n## %s\n\n%s\n" % (options, "\n".join(table)))
