#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Regenerate the README's pictures made by the command line tool, and print the
figures the README quotes about them.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Data/pictures/generate.py

y-branch-partial.png: the README's main command on Data/y-branch-partial.off.
tree-partial-noisy.png: the 7-branch tapering tree of bench/accuracy, scanned from
above only, vertex noise of 2% of the trunk radius.
murray-tree.png: bench/accuracy/multiscale.py's Murray tree (radius 5 down to 0.24),
closed, at default parameters (the octaves). (The ParaView screenshot,
paraview-y-branch.png, is made by the GUI test: build-paraview/Testing/ParaView.)
"""
import os
import subprocess
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

# The test shapes live with the tests (Testing/Python/shapes.py), not in the package.
sys.path.insert(
    0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Testing", "Python")
)
import shapes  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.dirname(HERE)


def run(surface_path, dacc, png, folder):
    """The command line tool on the surface, with ray length dacc (None: the defaults)."""
    out = os.path.join(folder, os.path.basename(png) + ".vtp")
    subprocess.run(
        [
            sys.executable,
            "-m",
            "centerlinevote",
            surface_path,
            *(["-R", str(dacc)] if dacc else []),
            "-o",
            out,
            "--png",
            png,
            "-q",
        ],
        check=True,
    )
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(out)
    reader.Update()
    graph = reader.GetOutput()
    points = vtk_to_numpy(graph.GetPoints().GetData())
    radius = vtk_to_numpy(graph.GetPointData().GetArray("Radius"))
    degree = vtk_to_numpy(graph.GetPointData().GetArray("Degree"))
    return points, radius, degree


def segment_distance(p, a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    t = np.clip((p - a) @ (b - a) / ((b - a) @ (b - a)), 0, 1)
    return np.linalg.norm(p - (a + t[:, None] * (b - a)), axis=1), t


def main():
    with tempfile.TemporaryDirectory() as folder:
        # The Y: three arms of 30 from the origin, radius 5.
        points, radius, degree = run(
            os.path.join(DATA, "y-branch-partial.off"),
            8,
            os.path.join(HERE, "y-branch-partial.png"),
            folder,
        )
        arms = [np.array([np.cos(a), np.sin(a), 0.0]) * 30 for a in np.radians([90, 210, 330])]
        d = np.min([segment_distance(points, (0, 0, 0), arm)[0] for arm in arms], axis=0) / 5
        junction = points[degree >= 3]
        print(
            "Y: %d vertices, mean %.2f R, p95 %.2f R, worst %.2f R (degree %d); junction %.2f R from "
            "the meeting point; radii %.1f to %.1f, median %.2f"
            % (
                len(points),
                d.mean(),
                np.percentile(d, 95),
                d.max(),
                degree[np.argmax(d)],
                np.linalg.norm(junction, axis=1).min() / 5 if len(junction) else float("nan"),
                radius.min(),
                radius.max(),
                np.median(radius),
            )
        )

        # The tree: trunk radius 5, two levels of branches, taper 0.75.
        axis = shapes.tree(5.0, 40.0, 2, taper=0.75)
        scan = shapes.add_noise(shapes.one_sided(shapes.tube_surface(axis, 0.8), (0, 0, 1)), 0.1)
        path = os.path.join(folder, "tree.off")
        shapes.write_off(scan, path)
        points, radius, degree = run(
            path, 7.5, os.path.join(HERE, "tree-partial-noisy.png"), folder
        )
        nearest = np.argmin([segment_distance(points, a, b)[0] for a, b, _, _ in axis], axis=0)
        level = np.array([0, 1, 2, 2, 1, 2, 2])  # depth-first order of shapes.tree
        medians = [np.median(radius[level[nearest] == k]) for k in range(3)]
        print(
            "tree: %d ends, %d junctions; median radius by level %s"
            % ((degree == 1).sum(), (degree >= 3).sum(), ", ".join("%.2f" % m for m in medians))
        )

        # The Murray tree, at defaults: its twigs come from the finer octaves.
        sys.path.insert(0, os.path.join(DATA, "..", "bench", "accuracy"))
        import multiscale  # noqa: E402

        murray = multiscale.murray_tree()
        path = os.path.join(folder, "murray.off")
        shapes.write_off(multiscale.mesh(murray, False), path)
        points, radius, degree = run(path, None, os.path.join(HERE, "murray-tree.png"), folder)
        print(
            "Murray tree: %d ends, %d junctions, radii %.2f to %.2f"
            % ((degree == 1).sum(), (degree >= 3).sum(), radius.min(), radius.max())
        )


if __name__ == "__main__":
    main()
