# SPDX-License-Identifier: BSD-3-Clause
"""Tubular shapes whose centerline is known: for tests, benchmarks and samples.

An axis is a list of segments ((x0, y0, z0), (x1, y1, z1), r0, r1); the surface is
the union of the round-capped tubes around them, contoured from their distance
field with VTK's flying edges, triangles about `edge` long, wound outward.
"""
import math

import numpy as np


def straight(radius, length):
    return [((0.0, 0.0, 0.0), (0.0, 0.0, float(length)), radius, radius)]


def y_branch(radius, arm):
    ends = [
        (
            arm * math.cos(math.pi / 2 + 2 * math.pi * k / 3),
            arm * math.sin(math.pi / 2 + 2 * math.pi * k / 3),
            0.0,
        )
        for k in range(3)
    ]
    return [((0.0, 0.0, 0.0), e, radius, radius) for e in ends]


def tree(radius=5.0, length=40.0, levels=3, spread=0.6, taper=0.7):
    """A binary tree in the plane z = 0: a trunk along +y that splits `levels` times."""
    segments = []

    def grow(start, angle, r, l, level):
        end = (start[0] + l * math.cos(angle), start[1] + l * math.sin(angle), 0.0)
        segments.append((start, end, r, r * taper if level == levels else r))
        if level < levels:
            for side in (-1, 1):
                grow(end, angle + side * spread, r * taper, l * 0.75, level + 1)

    grow((0.0, 0.0, 0.0), math.pi / 2, radius, length, 0)
    return segments


def _segment_field(points, segment):
    a, b, ra, rb = np.array(segment[0]), np.array(segment[1]), segment[2], segment[3]
    d = b - a
    t = np.clip(((points - a) @ d) / max(d @ d, 1e-300), 0.0, 1.0)
    return np.linalg.norm(points - a - t[:, None] * d, axis=1) - (ra + t * (rb - ra))


def tube_surface(axis, edge):
    """The closed surface around `axis` (a vtkPolyData of triangles, outward winding)."""
    from vtkmodules.util import numpy_support
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D, vtkPolyDataNormals

    lo = np.min([np.minimum(s[0], s[1]) - max(s[2], s[3]) for s in axis], axis=0) - 2 * edge
    hi = np.max([np.maximum(s[0], s[1]) + max(s[2], s[3]) for s in axis], axis=0) + 2 * edge
    dims = np.ceil((hi - lo) / edge).astype(int) + 1
    field = np.full(int(np.prod(dims)), np.inf, dtype=np.float32)
    # Slab by slab along z, so that large grids fit in memory.
    xs, ys = lo[0] + edge * np.arange(dims[0]), lo[1] + edge * np.arange(dims[1])
    gy, gx = np.meshgrid(ys, xs, indexing="ij")
    plane = np.stack([gx.ravel(), gy.ravel(), np.zeros(gx.size)], axis=1)
    n = dims[0] * dims[1]
    for k in range(dims[2]):
        plane[:, 2] = lo[2] + edge * k
        slab = np.full(n, np.inf)
        for s in axis:
            slab = np.minimum(slab, _segment_field(plane, s))
        field[k * n : (k + 1) * n] = slab
    image = vtkImageData()
    image.SetDimensions(*[int(v) for v in dims])
    image.SetOrigin(*lo)
    image.SetSpacing(edge, edge, edge)
    image.GetPointData().SetScalars(numpy_support.numpy_to_vtk(field, deep=True))
    contour = vtkFlyingEdges3D()
    contour.SetInputData(image)
    contour.SetValue(0, 0.0)
    contour.ComputeNormalsOff()
    contour.ComputeGradientsOff()
    contour.ComputeScalarsOff()
    contour.Update()
    mesh = contour.GetOutput()
    points = numpy_support.vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    triangles = numpy_support.vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    volume = np.einsum(
        "ij,ij->i",
        points[triangles[:, 0]],
        np.cross(points[triangles[:, 1]], points[triangles[:, 2]]),
    ).sum()
    if volume < 0:
        triangles = triangles[:, ::-1]
    return polydata(points, triangles)


def polydata(points, triangles):
    """A vtkPolyData from an (n, 3) array of points and an (m, 3) array of triangles."""
    from vtkmodules.util import numpy_support
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

    out = vtkPolyData()
    p = vtkPoints()
    p.SetData(numpy_support.numpy_to_vtk(np.ascontiguousarray(points, dtype=float), deep=True))
    out.SetPoints(p)
    cells = vtkCellArray()
    offsets = np.arange(0, 3 * len(triangles) + 1, 3, dtype=np.int64)
    cells.SetData(
        numpy_support.numpy_to_vtkIdTypeArray(offsets, deep=True),
        numpy_support.numpy_to_vtkIdTypeArray(
            np.ascontiguousarray(triangles, dtype=np.int64).ravel(), deep=True
        ),
    )
    out.SetPolys(cells)
    return out


def arrays(mesh):
    """(points, triangles) numpy arrays of a triangle vtkPolyData."""
    from vtkmodules.util import numpy_support

    points = numpy_support.vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    triangles = numpy_support.vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return points, triangles


def one_sided(mesh, direction):
    """What a scanner looking along -direction sees: faces whose normal points to it."""
    points, triangles = arrays(mesh)
    normals = np.cross(
        points[triangles[:, 1]] - points[triangles[:, 0]],
        points[triangles[:, 2]] - points[triangles[:, 0]],
    )
    keep = triangles[normals @ np.asarray(direction, dtype=float) > 0]
    used = np.unique(keep)
    remap = np.full(len(points), -1)
    remap[used] = np.arange(len(used))
    return polydata(points[used], remap[keep])


def add_noise(mesh, sigma, seed=1):
    points, triangles = arrays(mesh)
    rng = np.random.default_rng(seed)
    return polydata(points + rng.normal(0.0, sigma, points.shape), triangles)


def write_off(mesh, path, comment=""):
    points, triangles = arrays(mesh)
    with open(path, "w") as f:
        f.write("OFF\n")
        if comment:
            f.write("# %s\n" % comment)
        f.write("%d %d 0\n" % (len(points), len(triangles)))
        np.savetxt(f, points, fmt="%.4f")
        np.savetxt(f, np.hstack([np.full((len(triangles), 1), 3), triangles]), fmt="%d")
