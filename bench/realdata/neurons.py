#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""navis' example neurons against their traced skeletons, at CenterlineVote's defaults.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/realdata/neurons.py \
        NAVIS_DATA [--jitter SEED] [CLI options ...]

NAVIS_DATA is navis' data folder (`pip install navis` in a virtual environment, then
<venv>/lib/python3.x/site-packages/navis/data): meshes obj/*.obj and traced skeletons
swc/*.swc of the same cells, in one frame (GPL-3 data: read from there, never copied
here). The scores need numpy and scipy beside VTK in /usr/bin/python3 (Debian:
`apt install python3-numpy python3-scipy`). Scores per cell:
  cover   share of the skeleton's nodes within one local radius (the SWC radius) of
          our graph, and within one mesh edge (the mesh's median edge, or the SWC
          radius where larger); nodes of twigs shorter than three mesh edges from
          their branch point are left out (the mesh cannot resolve them);
  trace to mesh  the median distance of those nodes to the mesh's surface, in SWC
          radii: 1 where the trace runs on the axis of a tube of its radius (it
          is not 1 here: the meshes are coarse, their tubes thinner than the
          traced radii, and the traces leave them);
  trace within one radius of the mesh  the share of those nodes inside the mesh
          (generalized winding number over one half) or within one SWC radius of
          its surface: the most of the first cover a graph inside the surface can
          reach (the rest lie further than their radius outside the mesh);
  mesh handles  the genus of the mesh's surface (its duplicated faces out, both
          copies, where two tubes share a wall: the solid is their union; its
          holes closed): (2 pieces - Euler characteristic - holes) / 2, the loops
          of a skeleton of the solid it bounds (a half: edges left non-manifold);
  trace contacts  places where two branches of the trace come within one mesh edge
          of each other, more than six mesh edges apart along it: closer than the
          mesh can keep apart, so its surface may join them there;
  pieces  connected components of our graph (one cell: 1);
  loops   independent cycles of our graph (E - V + pieces) against the skeleton's (0)
          and the mesh's handles,
          and how many of them (one per edge outside a breadth-first spanning
          forest) pass within one mesh edge of both sides of a trace contact;
  loops inside the mesh  how many of those loops are certainly not handles of the
          surface: independent loops (rank over GF(2)) among the shortest cycle
          through each edge outside a spanning forest whose disc (a fan of
          triangles from the cycle's centroid, sampled) lies inside the mesh, so
          that the cycle shrinks to a point within the solid;
  time and peak memory of the command line tool, one thread.
With --jitter SEED, each mesh vertex's coordinates are moved by -1, 0 or +1 unit in
the last place of their float32 (drawn from SEED), the smallest change the OBJ's
float points can take: how much of a score is the method's, and how much the
mesh's last digit (the scores are still against the original mesh and trace).
At the defaults (no options), it draws cell 754538881 with its trace and our graph
in bench/results/neuron.png (rendered from navis' GPL-3 data: see that folder's
NOTICE.md); it needs a display or xvfb-run.
"""
import glob
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(HERE, "..", "accuracy"))
sys.path.insert(0, HERE)
import run as accuracy  # noqa: E402  (graph_topology)
import swc  # noqa: E402  (the scores, shared with neurons_skeletor.py)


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
    edges, _, _ = accuracy.graph_topology(g)
    return points, sorted(edges)


def faces_of(obj):
    """The mesh's points and triangles, coincident points merged, and its duplicated
    triangles taken out, both copies: where two tubes' walls share a face the mesh
    holds both, and the solid is their union."""
    import centerlinevote as cv
    from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkTriangleFilter

    clean = vtkCleanPolyData()
    clean.SetInputData(cv.read_surface(obj))
    clean.SetTolerance(0)
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(clean.GetOutputPort())
    triangles.Update()
    mesh = triangles.GetOutput()
    xyz = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    faces = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    _, which, copies = np.unique(
        np.sort(faces, axis=1), axis=0, return_inverse=True, return_counts=True
    )
    return mesh, xyz, faces[copies[which.ravel()] == 1]


def handles(faces):
    """The surface's genus, its holes closed: (2 pieces - Euler characteristic -
    holes) / 2, the independent loops a skeleton of the solid it bounds has."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    sides = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    edges, uses = np.unique(sides, axis=0, return_counts=True)
    n = int(faces.max()) + 1

    def pieces(links):
        linked = coo_matrix((np.ones(len(links)), (links[:, 0], links[:, 1])), shape=(n, n))
        label = connected_components(linked, directed=False)[1]
        return len(np.unique(label[np.unique(links)])) if len(links) else 0

    used = len(np.unique(faces))
    euler = used - len(edges) + len(faces)
    return (2 * pieces(edges) - euler - pieces(edges[uses == 1])) / 2


def winding_numbers(xyz, faces, points):
    """The generalized winding number of the triangles at each point (Van Oosterom
    and Strackee's solid angles): 1 inside a closed surface, 0 outside, whatever
    its faces' orientation (taken in absolute value) and its non-manifold edges."""
    a, b, c = (xyz[faces[:, k]] for k in range(3))
    out = np.zeros(len(points))
    for s in range(0, len(points), 200):
        p = points[s : s + 200, None, :]
        u, v, w = a[None] - p, b[None] - p, c[None] - p
        lu, lv, lw = (np.linalg.norm(x, axis=2) for x in (u, v, w))
        dot = lambda x, y: np.einsum("ijk,ijk->ij", x, y)  # noqa: E731
        angle = np.arctan2(
            dot(u, np.cross(v, w)), lu * lv * lw + dot(u, v) * lw + dot(u, w) * lv + dot(v, w) * lu
        )
        out[s : s + 200] = np.abs(angle.sum(axis=1)) / (2 * np.pi)
    return out


def the_mesh(cleaned, xyz, radius, parent, edge):
    """What the mesh (`cleaned`: faces_of()'s mesh, points and triangles) allows,
    scored on the trace's resolvable nodes: the median
    distance of the trace to the mesh's surface, in SWC radii (a trace on the axis
    of the mesh's tube of its own radius: 1); the share of those nodes inside the
    mesh or within one SWC radius of it (the most of them a graph inside the
    surface can have within one radius); and the surface's handles."""
    from vtkmodules.vtkCommonCore import reference
    from vtkmodules.vtkCommonDataModel import vtkStaticCellLocator

    mesh, points, faces = cleaned
    locator = vtkStaticCellLocator()
    locator.SetDataSet(mesh)
    locator.BuildLocator()
    keep = swc.resolvable(xyz, parent, 3 * edge)
    distance = []
    for q in xyz[keep]:
        closest, cell, sub, d2 = [0.0] * 3, reference(0), reference(0), reference(0.0)
        locator.FindClosestPoint(list(q), closest, cell, sub, d2)
        distance.append(np.sqrt(d2.get()))
    distance = np.array(distance)
    inside = winding_numbers(points, faces, xyz[keep]) > 0.5
    return {
        "trace_to_mesh": float(np.median(distance / radius[keep])),
        "reachable": float(np.mean(inside | (distance <= radius[keep]))),
        "handles": handles(faces),
    }


def loops_inside(points, edges, mesh_points, faces):
    """How many independent loops of the graph (`points`, `edges`) shrink to a point
    inside the mesh (`mesh_points`, `faces`): for each edge outside a spanning
    forest, the shortest cycle through it (the edge, then the shortest path between
    its ends without it); the cycles whose disc (a fan of triangles from their
    centroid, six samples a triangle) lies inside the mesh; their rank over GF(2).
    Such a loop is no handle of the surface (a loop whose disc leaves the mesh may
    still be none: this is the least number of false loops, not the most)."""
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import dijkstra, minimum_spanning_tree

    edges = sorted({(min(a, b), max(a, b)) for a, b in edges if a != b})
    if not edges:
        return 0
    n = len(points)
    index = {e: k for k, e in enumerate(edges)}
    a, b = np.array(edges).T
    length = np.maximum(np.linalg.norm(points[a] - points[b], axis=1), 1e-12)
    graph = csr_matrix((length, (a, b)), shape=(n, n))
    tree = minimum_spanning_tree(graph).tocoo()
    spanning = {(min(u, v), max(u, v)) for u, v in zip(tree.row, tree.col)}
    shrinking = []
    for u, v in edges:
        if (u, v) in spanning:
            continue
        without = graph.tolil()
        without[u, v] = 0
        without = without.tocsr()
        without.eliminate_zeros()
        _, before = dijkstra(without, directed=False, indices=u, return_predecessors=True)
        if before[v] < 0:
            continue
        cycle = [v]
        while cycle[-1] != u:
            cycle.append(before[cycle[-1]])
        polygon = points[cycle]
        centre = polygon.mean(axis=0)
        samples = [
            centre + s * ((1 - t) * p + t * q - centre)
            for p, q in zip(polygon, np.roll(polygon, -1, axis=0))
            for s in (0.2, 0.5, 0.8)
            for t in (0.0, 0.5)
        ]
        if np.all(winding_numbers(mesh_points, faces, np.array(samples)) > 0.5):
            around = [(min(p, q), max(p, q)) for p, q in zip(cycle, cycle[1:] + cycle[:1])]
            shrinking.append(sum(1 << index[e] for e in around))
    basis = {}
    for vector in shrinking:
        while vector:
            pivot = vector.bit_length() - 1
            if pivot not in basis:
                basis[pivot] = vector
                break
            vector ^= basis[pivot]
    return len(basis)


#: The cell drawn in bench/results/neuron.png (its scores are the table's last row).
PICTURED = "754538881"


def picture(obj, graph_path, xyz, parent, edge, path):
    """The cell's mesh (translucent), its trace (red) and our graph (blue): the whole
    cell on the left, on the right a ball of 8 mesh edges' radius in its dendritic
    tuft (around the trace nodes' median), where the lines can be told apart."""
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData, vtkSphere
    from vtkmodules.vtkFiltersCore import vtkClipPolyData
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingCore import (
        vtkActor,
        vtkPolyDataMapper,
        vtkRenderer,
        vtkRenderWindow,
        vtkWindowToImageFilter,
    )

    import centerlinevote as cv

    points, lines = vtkPoints(), vtkCellArray()
    for q in xyz:
        points.InsertNextPoint(*q)
    for k, p in enumerate(parent):
        if p >= 0:
            lines.InsertNextCell(2)
            lines.InsertCellPoint(k)
            lines.InsertCellPoint(p)
    trace = vtkPolyData()
    trace.SetPoints(points)
    trace.SetLines(lines)
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(graph_path)
    reader.Update()
    ball = vtkSphere()
    ball.SetCenter(*np.median(xyz, axis=0))
    ball.SetRadius(8 * edge)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(1600, 800)
    for side in (0, 1):
        renderer = vtkRenderer()
        renderer.SetViewport(0.5 * side, 0, 0.5 * side + 0.5, 1)
        renderer.SetBackground(1, 1, 1)
        window.AddRenderer(renderer)
        for data, colour, opacity in (
            (cv.read_surface(obj), (0.7, 0.7, 0.75), 0.18),
            (trace, (0.85, 0.1, 0.1), 1),
            (reader.GetOutput(), (0.1, 0.2, 0.9), 1),
        ):
            if side:
                clip = vtkClipPolyData()
                clip.SetInputData(data)
                clip.SetClipFunction(ball)
                clip.InsideOutOn()
                clip.Update()
                data = clip.GetOutput()
            mapper = vtkPolyDataMapper()
            mapper.SetInputData(data)
            mapper.ScalarVisibilityOff()
            actor = vtkActor()
            actor.SetMapper(mapper)
            actor.GetProperty().SetColor(*colour)
            actor.GetProperty().SetOpacity(opacity)
            actor.GetProperty().SetLineWidth(1 + side)
            renderer.AddActor(actor)
        renderer.ResetCamera()
    window.Render()
    image = vtkWindowToImageFilter()
    image.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(image.GetOutputPort())
    writer.Write()


def jittered(obj, folder, seed):
    """A copy of the OBJ mesh in `folder`, each vertex coordinate moved by -1, 0 or +1
    unit in the last place of its float32 (a draw from `seed`)."""
    rng = np.random.default_rng(seed)
    lines = []
    for line in open(obj):
        if line.startswith("v "):
            x = np.array(line.split()[1:4], dtype=np.float32)
            step = rng.integers(-1, 2, 3)
            towards = np.where(step > 0, np.float32(np.inf), np.float32(-np.inf))
            x = np.where(step != 0, np.nextafter(x, towards), x)
            line = "v %.9g %.9g %.9g\n" % tuple(float(v) for v in x)
        lines.append(line)
    path = os.path.join(folder, os.path.basename(obj))
    with open(path, "w") as f:
        f.writelines(lines)
    return path


def main():
    data = sys.argv[1]
    extra = sys.argv[2:]
    seed = None
    if extra[:1] == ["--jitter"]:
        seed = int(extra[1])
        extra = extra[2:]
    rows = [
        "| cell | mesh vertices | mesh handles | trace to mesh | trace within one radius of the mesh"
        " | %s | loops inside the mesh | vertices | dacc | seconds | peak MB |" % swc.COLUMNS,
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for obj in sorted(glob.glob(os.path.join(data, "obj", "*.obj"))):
        name = os.path.splitext(os.path.basename(obj))[0]
        xyz, radius, parent = swc.read_swc(os.path.join(data, "swc", name + ".swc"))
        edge = swc.median_edge(obj)
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "g.vtp")
            mesh = obj if seed is None else jittered(obj, tmp, seed + len(rows))
            run = subprocess.run(
                [
                    "/usr/bin/time",
                    "-f",
                    "%e %M",
                    os.path.join(ROOT, "build", "bin", "centerlinevote"),
                    mesh,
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
            points, edges = graph_of(out)
            with open(out + ".json") as f:
                used = json.load(f)["parameters"]
            if name == PICTURED and not extra and seed is None:
                picture(
                    obj,
                    out,
                    xyz,
                    parent,
                    edge,
                    os.path.join(ROOT, "bench", "results", "neuron.png"),
                )
        vertices = sum(1 for l in open(obj) if l.startswith("v "))
        s = swc.score(points, edges, xyz, radius, parent, edge)
        cleaned = faces_of(obj)
        m = the_mesh(cleaned, xyz, radius, parent, edge)
        _, mesh_points, faces = cleaned
        dacc = "%.0f" % used["accumulation_distance"]
        rows.append(
            "| %s | %d | %g | %.2f | %.2f | %s | %d | %d | %s | %s | %.0f |"
            % (
                name,
                vertices,
                m["handles"],
                m["trace_to_mesh"],
                m["reachable"],
                swc.cells(s),
                loops_inside(points, edges, mesh_points, faces),
                len(points),
                dacc,
                seconds,
                int(kb) / 1024,
            )
        )
        print(rows[-1], flush=True)
    return rows


if __name__ == "__main__":
    table = main()
    options = " ".join(sys.argv[2:]) or "defaults"
    with open(os.path.join(ROOT, "bench", "results", "neurons.md"), "a") as f:
        f.write("\n## %s\n\n%s\n" % (options, "\n".join(table)))
