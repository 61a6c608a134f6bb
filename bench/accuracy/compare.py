#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Optional: the accuracy benchmark's mesh cases through skeletor, side by side with
CenterlineVote, scored the same way. Not part of CI.

    /usr/bin/python3 -m venv --system-site-packages /tmp/skel
    /tmp/skel/bin/pip install "numpy<2" "pandas<2.3" skeletor
    PYTHONPATH=build/lib/python3/dist-packages /tmp/skel/bin/python bench/accuracy/compare.py

skeletor (PyPI; wavefront skeletonisation, radii from the mesh by ray casting) needs
a mesh, so point clouds are left out. VMTK's vmtkCenterlinesNetwork is not compared:
the vmtk wheels on PyPI need Python 3.12, and Debian 12 has 3.11. Writes
bench/results/compare.md.
"""
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import run as accuracy  # noqa: E402  (the shapes, variants and scorer)

WAVES = int(os.environ.get("WAVES", "1"))  # skeletor's own example; 5 gives thousands of twigs
VARIANTS = ("closed", "one-sided", "arc 126", "arc 90", "30% holes", "noise 10%")


def skeletor_graph(surface):
    """skeletor's skeleton of a vtkPolyData as a graph vtkPolyData (lines, Radius)."""
    import skeletor
    import trimesh
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

    points, triangles = accuracy.shapes.arrays(surface)
    mesh = trimesh.Trimesh(points, triangles, process=True)
    mesh = skeletor.pre.fix_mesh(mesh, remove_disconnected=0, inplace=False)
    skeleton = skeletor.skeletonize.by_wavefront(mesh, waves=WAVES, step_size=1, progress=False)
    skeleton = skeletor.post.clean_up(skeleton, mesh)
    skeletor.post.radii(skeleton, method="knn")
    graph = vtkPolyData()
    p = vtkPoints()
    p.SetData(numpy_to_vtk(np.ascontiguousarray(skeleton.vertices, dtype=float), deep=True))
    graph.SetPoints(p)
    lines = vtkCellArray()
    for a, b in skeleton.edges:
        lines.InsertNextCell(2, [int(a), int(b)])
    graph.SetLines(lines)
    radius = np.asarray(skeleton.swc.sort_values("node_id").radius, dtype=float)
    if len(radius) != graph.GetNumberOfPoints():
        radius = np.zeros(graph.GetNumberOfPoints())
    r = numpy_to_vtk(radius, deep=True)
    r.SetName("Radius")
    graph.GetPointData().AddArray(r)
    return graph


def main():
    import centerlinevote as cv

    rows = []
    for name in accuracy.SHAPES:
        surface, truth, view = accuracy.shape_case(name)
        for variant, data, scale in accuracy.variants(surface, truth, view):
            if variant not in VARIANTS:
                continue
            ours = accuracy.run_case(data, truth, scale)
            try:
                theirs = accuracy.score(skeletor_graph(data), truth, scale)
            except Exception as error:  # skeletor refuses some inputs: that is a result
                theirs = {"p95": math.inf, "cover": 0.0, "error": type(error).__name__}
            for tool, s in (("CenterlineVote", ours), ("skeletor", theirs)):
                s.update(passed=accuracy.passes(s, truth) if "error" not in s else False)
            rows.append((name, variant, ours, theirs))
            print(
                "%-10s %-10s  CenterlineVote p95 %5.2f cover %4.2f %s   skeletor p95 %5.2f cover %4.2f %s"
                % (
                    name,
                    variant,
                    ours["p95"],
                    ours["cover"],
                    "pass" if ours["passed"] else "FAIL",
                    theirs["p95"],
                    theirs["cover"],
                    theirs.get("error", "pass" if theirs["passed"] else "FAIL"),
                ),
                flush=True,
            )
    ok_ours = sum(r[2]["passed"] for r in rows)
    ok_theirs = sum(r[3]["passed"] for r in rows)
    lines = [
        "# CenterlineVote and skeletor",
        "",
        "`bench/accuracy/compare.py` (optional, not in CI): the mesh cases of the accuracy benchmark "
        "(%s), scored the same way (p95 and cover in local radii; pass as in accuracy.md). skeletor %s, "
        "wavefront skeleton (waves=%d, step_size=1), clean_up with the mesh, radii by knn. CenterlineVote passes %d "
        "of %d, skeletor %d."
        % (
            ", ".join(VARIANTS),
            __import__("skeletor").__version__,
            WAVES,
            ok_ours,
            len(rows),
            ok_theirs,
        ),
        "",
        "| shape | variant | CenterlineVote p95 | cover | result | skeletor p95 | cover | result |",
        "|---|---|---:|---:|---|---:|---:|---|",
    ]
    for name, variant, a, b in rows:
        lines.append(
            "| %s | %s | %.2f | %.2f | %s | %.2f | %.2f | %s |"
            % (
                name,
                variant,
                a["p95"],
                a["cover"],
                "pass" if a["passed"] else "FAIL",
                b["p95"],
                b["cover"],
                b.get("error", "pass" if b["passed"] else "FAIL"),
            )
        )
    with open(os.path.join(accuracy.RESULTS, "compare.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines[:3]))


if __name__ == "__main__":
    main()
