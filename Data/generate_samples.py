#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Generate the sample shapes of Data/ (run from anywhere; needs VTK's Python).

y-branch-partial.off: a Y of three tubes of radius 5 and arm length 30 (arms in
the plane z = 0, from the origin, at 90, 210 and 330 degrees), as a scanner
looking down the z axis sees it: only the faces turned towards +z, with vertex
noise of 2% of the radius. Its centerline is the three segments from the origin.
"""
import math
import os
import random

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D

HERE = os.path.dirname(os.path.abspath(__file__))
RADIUS, ARM, EDGE = 5.0, 30.0, 0.6


def y_field():
    ends = [(ARM * math.cos(math.pi / 2 + 2 * math.pi * k / 3),
             ARM * math.sin(math.pi / 2 + 2 * math.pi * k / 3), 0.0) for k in range(3)]
    lo = np.array([-ARM - RADIUS - 2 * EDGE] * 2 + [-RADIUS - 2 * EDGE])
    hi = -lo
    dims = np.ceil((hi - lo) / EDGE).astype(int) + 1
    z, y, x = np.meshgrid(*(lo[a] + EDGE * np.arange(dims[a]) for a in (2, 1, 0)), indexing="ij")
    p = np.stack([x, y, z], axis=-1)
    field = np.full(x.shape, np.inf)
    for e in ends:
        d = np.array(e)
        t = np.clip((p @ d) / (d @ d), 0, 1)
        field = np.minimum(field, np.linalg.norm(p - t[..., None] * d, axis=-1) - RADIUS)
    image = vtkImageData()
    image.SetDimensions(*dims)
    image.SetOrigin(*lo)
    image.SetSpacing(EDGE, EDGE, EDGE)
    image.GetPointData().SetScalars(numpy_support.numpy_to_vtk(field.ravel(), deep=True))
    return image


def main():
    contour = vtkFlyingEdges3D()
    contour.SetInputData(y_field())
    contour.SetValue(0, 0.0)
    contour.ComputeNormalsOff()
    contour.Update()
    mesh = contour.GetOutput()
    pts = numpy_support.vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    tri = numpy_support.vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    n = np.cross(pts[tri[:, 1]] - pts[tri[:, 0]], pts[tri[:, 2]] - pts[tri[:, 0]])
    # Outward winding (the contour's may be either): orient by the signed volume.
    if np.einsum("ij,ij->i", pts[tri[:, 0]], np.cross(pts[tri[:, 1]], pts[tri[:, 2]])).sum() < 0:
        tri = tri[:, ::-1]
        n = -n
    tri = tri[n[:, 2] > 0]  # what a scanner above sees
    used = np.unique(tri)
    remap = np.full(len(pts), -1)
    remap[used] = np.arange(len(used))
    rng = random.Random(1)
    noisy = pts[used] + np.array([[rng.gauss(0, 0.02 * RADIUS) for _ in range(3)] for _ in used])
    path = os.path.join(HERE, "y-branch-partial.off")
    with open(path, "w") as f:
        f.write("OFF\n# One-sided noisy scan of a Y of tubes, radius 5, arms 30: "
                "see Data/README.md\n")
        f.write(f"{len(used)} {len(tri)} 0\n")
        for x, y, z in noisy:
            f.write(f"{x:.4f} {y:.4f} {z:.4f}\n")
        for a, b, c in remap[tri]:
            f.write(f"3 {a} {b} {c}\n")
    print(f"wrote {path}: {len(used)} vertices, {len(tri)} faces")


if __name__ == "__main__":
    main()
