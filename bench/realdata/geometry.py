#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""vtkCenterlineGeometry against VMTK's own measures of its test aorta, and its speed.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/realdata/geometry.py \
        [--vmtk VMTK_PYTHON] [DATA]

DATA is the folder of VMTK's test data (default ../shared/data/vmtk, see its
SOURCE.md; never copied into the project). Three parts, written to
bench/results/geometry.md:
  1. VMTK's centerline of the aorta measured by vtkCenterlineGeometry (default
     parameters: no smoothing, no resampling) against VMTK's expected outputs of
     vmtkcenterlinegeometry and vmtkcenterlineattributes (its test suite's
     reference files), array by array; with --vmtk (the Python of a venv with `pip
     install vmtk`, ../shared/TOOLCHAIN.md) also against vmtkcenterlinesections run
     live on the same centerline and surface.
  2. CenterlineVote's own centerline of the same surface, measured: its branches, and
     its inlet-to-outlet paths against VMTK's two centerlines.
  3. Speed: geometry and sections of a 100 000-point centerline on a 500 000-face
     tube (a helix), one process, all cores, median of 3.
"""
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import centerlinevote as cv

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "..", "results", "geometry.md")


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def lines_of(poly):
    lines = poly.GetLines()
    off = vtk_to_numpy(lines.GetOffsetsArray())
    con = vtk_to_numpy(lines.GetConnectivityArray())
    return [con[off[c] : off[c + 1]] for c in range(lines.GetNumberOfCells())]


def measure(centerline, surface=None, **parameters):
    g = cv.vtkCenterlineGeometry()
    g.SetInputData(centerline)
    if surface is not None:
        g.SetSurfaceData(surface)
    for name, value in parameters.items():
        getattr(g, "Set" + name)(value)
    errors = cv.ErrorLog(g)
    g.Update()
    if errors.messages:
        raise RuntimeError(errors.messages[0])
    return g.GetOutput()


def array(poly, name, cells=False):
    data = poly.GetCellData() if cells else poly.GetPointData()
    a = data.GetArray(name)
    return None if a is None else vtk_to_numpy(a).astype(float)


def angle(a, b):
    """Degrees between the unit vectors of rows a and b."""
    c = np.clip(np.sum(a * b, axis=1), -1, 1)
    return np.degrees(np.arccos(c))


def stats(x):
    x = np.abs(np.asarray(x, float))
    x = x[np.isfinite(x)]
    return np.median(x), np.percentile(x, 95), x.max()


def vs_vmtk(data, vmtk_python, out):
    """Part 1: our measures of VMTK's centerline against VMTK's."""
    centerline = read(os.path.join(data, "aorta-centerline.vtp"))
    surface = read(os.path.join(data, "aorta-surface.vtp"))
    geometry = read(os.path.join(data, "aorta-centerline-geometry.vmtk-reference.vtp"))
    attributes = read(os.path.join(data, "aorta-centerline-abscissas.vmtk-reference.vtp"))
    live = None
    if vmtk_python:
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "vmtk.vtp")
            seconds = subprocess.run(
                [
                    vmtk_python,
                    os.path.join(HERE, "vmtk_geometry.py"),
                    os.path.join(data, "aorta-centerline.vtp"),
                    os.path.join(data, "aorta-surface.vtp"),
                    path,
                ],
                check=True,
                capture_output=True,
                text=True,
            ).stdout.split()[-1]
            live = read(path)
    start = time.perf_counter()
    ours = measure(centerline, surface)
    our_seconds = time.perf_counter() - start
    # Our point k of line l is the input's k-th point of that line that is not a repeat of
    # the one before (VMTK's lines repeat a few).
    coords = vtk_to_numpy(centerline.GetPoints().GetData()).astype(float)
    kept = []
    for chain in lines_of(centerline):
        keep = [chain[0]]
        for i in chain[1:]:
            if np.any(coords[i] != coords[keep[-1]]):
                keep.append(i)
        kept.append(np.array(keep))
    order = np.concatenate(kept)
    repeats = sum(len(c) for c in lines_of(centerline)) - len(order)
    assert ours.GetNumberOfPoints() == len(order)
    ends = np.zeros(len(order), bool)
    first = 0
    for chain in kept:
        ends[first] = ends[first + len(chain) - 1] = True
        first += len(chain)
    inner = ~ends

    def ref(poly, name):
        return vtk_to_numpy(poly.GetPointData().GetArray(name)).astype(float)[order]

    rows = []
    k_vmtk = ref(geometry, "Curvature")
    k_ours = array(ours, "Curvature")
    scale = np.median(k_vmtk[inner])
    d = stats(k_ours[inner] - k_vmtk[inner])
    rows.append(("Curvature (1/mm)", "%.4f" % scale, d, "%.1f%%" % (100 * d[0] / scale)))
    t_vmtk = ref(geometry, "Torsion")
    t_ours = array(ours, "Torsion")
    tscale = np.median(np.abs(t_vmtk[inner]))
    d = stats(t_ours[inner] - t_vmtk[inner])
    rows.append(("Torsion (1/mm)", "%.4f" % tscale, d, "%.0f%%" % (100 * d[0] / tscale)))
    for name in ("FrenetTangent", "FrenetNormal", "FrenetBinormal"):
        d = stats(angle(array(ours, name)[inner], ref(geometry, name)[inner]))
        rows.append((name + " (degrees)", "-", d, "-"))
    s_vmtk = ref(attributes, "Abscissas")
    s_ours = array(ours, "Abscissas")
    # VMTK's abscissas start where its line starts, ours too: compare from each line's start.
    d = stats(s_ours - s_vmtk)
    rows.append(("Abscissas (mm)", "%.1f" % s_vmtk.max(), d, "-"))
    # Parallel transport: both frames turn without twist, from their own first normal; the
    # angle between them about the tangent is then constant along each line.
    u_vmtk = ref(attributes, "ParallelTransportNormals")
    u_ours = array(ours, "ParallelTransportNormals")
    tangent = array(ours, "FrenetTangent")
    twist = []
    first = 0
    for chain in kept:
        sl = slice(first, first + len(chain))
        a = np.arctan2(
            np.sum(np.cross(u_vmtk[sl], u_ours[sl]) * tangent[sl], axis=1),
            np.sum(u_vmtk[sl] * u_ours[sl], axis=1),
        )
        a = np.degrees(np.unwrap(a))
        twist.extend(a - np.median(a))
        first += len(chain)
    rows.append(("ParallelTransportNormals, twist between them (degrees)", "-", stats(twist), "-"))
    lengths = []
    for name in ("Length", "Tortuosity"):
        v = vtk_to_numpy(geometry.GetCellData().GetArray(name)).astype(float)
        o = array(ours, name, cells=True)
        lengths.append((name, v, o))
    if live is not None:
        area_v = vtk_to_numpy(live.GetPointData().GetArray("CenterlineSectionArea")).astype(float)[
            order
        ]
        closed_v = vtk_to_numpy(live.GetPointData().GetArray("CenterlineSectionClosed"))[order]
        area_o = array(ours, "CenterlineSectionArea")
        closed_o = array(ours, "CenterlineSectionClosed")
        both = (closed_v == 1) & (closed_o == 1)
        d = stats((area_o[both] - area_v[both]) / area_v[both])
        rows.append(
            (
                "CenterlineSectionArea, relative (%d of %d points closed in both)"
                % (both.sum(), len(order)),
                "%.1f mm^2" % np.median(area_v[both]),
                d,
                "%.2f%%" % (100 * d[0]),
            )
        )
        for name in ("CenterlineSectionMinSize", "CenterlineSectionMaxSize"):
            v = vtk_to_numpy(live.GetPointData().GetArray(name)).astype(float)[order]
            o = array(ours, name)
            d = stats((o[both] - v[both]) / v[both])
            rows.append(
                (name + ", relative", "%.2f mm" % np.median(v[both]), d, "%.2f%%" % (100 * d[0]))
            )
        agree = np.mean(closed_v == closed_o)
        rows.append(("CenterlineSectionClosed, same value", "-", (agree, agree, agree), "-"))
    r_in = vtk_to_numpy(centerline.GetPointData().GetArray("MaximumInscribedSphereRadius"))[order]
    r_sec = array(ours, "CenterlineSectionRadius")
    ratio = r_sec / r_in

    out.append("## 1. VMTK's centerline of its aorta, measured by both\n")
    out.append(
        "Input: `aorta-centerline.vtp` (2 polylines, 409 points, inlet to each outlet) and "
        "`aorta-surface.vtp`. VMTK: its test suite's expected outputs of "
        "vmtkcenterlinegeometry and vmtkcenterlineattributes (default parameters)%s. Ours: "
        "vtkCenterlineGeometry at its defaults (no smoothing, no resampling), %.3f s with "
        "the sections. Differences over the points inside the lines (VMTK sets 0 at a "
        "line's ends; ours takes the neighbour's value); VMTK's lines repeat %d points, "
        "which ours drops, and the comparison skips.\n"
        % (
            ", and vmtkcenterlinesections run live (%s s)" % seconds if live is not None else "",
            our_seconds,
            repeats,
        )
    )
    out.append("| array | VMTK's median | difference: median | p95 | max | median / VMTK's |")
    out.append("|---|---|---|---|---|---|")
    for name, scale, d, rel in rows:
        out.append("| %s | %s | %.3g | %.3g | %.3g | %s |" % (name, scale, d[0], d[1], d[2], rel))
    out.append("")
    out.append("| line | Length VMTK | ours | difference | Tortuosity VMTK | ours | difference |")
    out.append("|---|---|---|---|---|---|---|")
    (_, lv, lo), (_, tv, to) = lengths
    for c in range(len(lv)):
        out.append(
            "| %d | %.3f | %.3f | %.3f%% | %.5f | %.5f | %.3f%% |"
            % (
                c,
                lv[c],
                lo[c],
                100 * (lo[c] - lv[c]) / lv[c],
                tv[c],
                to[c],
                100 * (to[c] - tv[c]) / tv[c],
            )
        )
    out.append("")
    out.append(
        "Our section radius (sqrt(area / pi)) over VMTK's MaximumInscribedSphereRadius: median "
        "%.3f, 5th-95th percentile %.3f-%.3f (the inscribed sphere touches the nearest wall; "
        "the section's equivalent radius is larger where the section is not round).\n"
        % (np.median(ratio), np.percentile(ratio, 5), np.percentile(ratio, 95))
    )
    return centerline, surface


def picture(surface, measured, path, others=()):
    """The surface, translucent, and the measured centerline as tubes coloured by section area;
    `others`, (polydata, rgb) pairs, as thinner tubes of one colour."""
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
    from vtkmodules.vtkFiltersCore import vtkTubeFilter
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
    from vtkmodules.vtkRenderingCore import (
        vtkActor,
        vtkPolyDataMapper,
        vtkRenderer,
        vtkRenderWindow,
        vtkWindowToImageFilter,
    )

    renderer = vtkRenderer()
    renderer.SetBackground(1, 1, 1)

    def add(mapper):
        """The actor of `mapper`, in the renderer."""
        actor = vtkActor()
        actor.SetMapper(mapper)
        renderer.AddActor(actor)
        return actor

    def tubes(lines, radius, sides):
        """A mapper of `lines` drawn as tubes."""
        tube = vtkTubeFilter()
        tube.SetInputData(lines)
        tube.SetRadius(radius)
        tube.SetNumberOfSides(sides)
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(tube.GetOutputPort())
        return mapper

    mapper = vtkPolyDataMapper()
    mapper.SetInputData(surface)
    mapper.ScalarVisibilityOff()
    actor = add(mapper)
    actor.GetProperty().SetColor(0.75, 0.75, 0.8)
    actor.GetProperty().SetOpacity(0.25)
    measured.GetPointData().SetActiveScalars("CenterlineSectionArea")
    mapper = tubes(measured, 0.8, 12)
    mapper.SetScalarModeToUsePointData()
    area = vtk_to_numpy(measured.GetPointData().GetArray("CenterlineSectionArea"))
    mapper.SetScalarRange(np.percentile(area, 2), np.percentile(area, 98))
    lut = mapper.GetLookupTable()
    lut.SetHueRange(0.667, 0.0)
    add(mapper)
    for lines, colour in others:
        other = tubes(lines, 0.4, 8)
        other.ScalarVisibilityOff()
        add(other).GetProperty().SetColor(*colour)
    bar = vtkScalarBarActor()
    bar.SetLookupTable(lut)
    bar.SetTitle("section area (mm^2)")
    bar.GetTitleTextProperty().SetColor(0, 0, 0)
    bar.GetLabelTextProperty().SetColor(0, 0, 0)
    bar.SetNumberOfLabels(5)
    bar.SetWidth(0.12)
    bar.SetHeight(0.5)
    renderer.AddActor2D(bar)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    window.SetSize(800, 900)
    # Across the vessel's plane (it runs along y, its bifurcation spreads along x).
    b = surface.GetBounds()
    centre = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(centre)
    camera.SetPosition(centre[0], centre[1], centre[2] - 300)
    camera.SetViewUp(0, -1, 0)
    renderer.ResetCamera()
    camera.Zoom(1.2)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


def own_centerline(centerline, surface, out):
    """Part 2: CenterlineVote's centerline of the same surface, measured."""
    graph, _, _ = cv.extract_centerline(surface)
    ours = measure(graph, surface, Spacing=0.5)
    picture(surface, ours, os.path.join(HERE, "..", "results", "geometry.png"))
    lengths = array(ours, "Length", cells=True)
    tort = array(ours, "Tortuosity", cells=True)
    mean_r = array(ours, "MeanRadius", cells=True)
    ids = array(ours, "BranchId", cells=True)
    sec = array(ours, "CenterlineSectionRadius")
    closed = array(ours, "CenterlineSectionClosed")
    out.append("## 2. CenterlineVote's own centerline of the aorta, measured\n")
    out.append("![the aorta's centerline coloured by section area](geometry.png)\n")
    out.append(
        "`extract_centerline(aorta-surface.vtp)` at defaults, then vtkCenterlineGeometry with "
        "Spacing 0.5 mm and the surface. Sections closed at %.1f%% of the points.\n"
        % (100 * closed.mean())
    )
    out.append(
        "| branch | Length (mm) | Tortuosity | MeanRadius (mm, graph's) | mean section radius (mm) |"
    )
    out.append("|---|---|---|---|---|")
    ranges = lines_of(ours)
    for c, chain in enumerate(ranges):
        out.append(
            "| %d | %.2f | %.4f | %.2f | %.2f |"
            % (ids[c], lengths[c], tort[c], mean_r[c], np.mean(sec[chain]))
        )
    # Inlet-to-outlet paths: the branch nearest VMTK's (shared) start, then each other branch.
    vmtk_lines = lines_of(centerline)
    vp = vtk_to_numpy(centerline.GetPoints().GetData()).astype(float)
    start = vp[vmtk_lines[0][0]]
    op = vtk_to_numpy(ours.GetPoints().GetData()).astype(float)
    far_ends = [
        min(np.linalg.norm(op[ch[0]] - start), np.linalg.norm(op[ch[-1]] - start)) for ch in ranges
    ]
    trunk = int(np.argmin(far_ends))
    out.append("")
    out.append(
        "Inlet to outlet: our trunk (branch %d) plus each iliac branch, against VMTK's two "
        "centerlines (VMTK's lines end at the centre of the last inscribed sphere, a radius "
        "or so inside each cap; ours at the cap's centre).\n" % ids[trunk]
    )
    out.append("| path | VMTK (mm) | ours (mm) | difference (mm) |")
    out.append("|---|---|---|---|")
    for c, chain in enumerate(ranges):
        if c == trunk:
            continue
        end = op[chain[-1]]
        # The VMTK line whose far end is nearest this branch's far end.
        best = min(
            range(len(vmtk_lines)), key=lambda k: np.linalg.norm(vp[vmtk_lines[k][-1]] - end)
        )
        v = vp[vmtk_lines[best]]
        vlen = np.sum(np.linalg.norm(np.diff(v, axis=0), axis=1))
        mine = lengths[trunk] + lengths[c]
        out.append("| %d | %.2f | %.2f | %+.2f |" % (best, vlen, mine, mine - vlen))
    out.append("")


def helix_tube(faces=500000, points=100000):
    """A tube of radius 1 around a helix (radius 10, pitch 2 pi 4, 10 turns), triangulated
    with `faces` faces, and its axis sampled at `points` points."""
    around = 50
    along = faces // (2 * around)
    turns = 10
    t = np.linspace(0, 2 * np.pi * turns, along + 1)

    def axis(t):
        return np.stack([10 * np.cos(t), 10 * np.sin(t), 4 * t], axis=1)

    c = axis(t)
    d = np.stack([-10 * np.sin(t), 10 * np.cos(t), 4 * np.ones_like(t)], axis=1)
    d /= np.linalg.norm(d, axis=1)[:, None]
    n = np.stack([-np.cos(t), -np.sin(t), np.zeros_like(t)], axis=1)
    b = np.cross(d, n)
    a = np.linspace(0, 2 * np.pi, around, endpoint=False)
    ring = (
        c[:, None, :]
        + np.cos(a)[None, :, None] * n[:, None, :]
        + np.sin(a)[None, :, None] * b[:, None, :]
    )
    pts = ring.reshape(-1, 3)
    i = np.arange(along)[:, None]
    j = np.arange(around)[None, :]
    p00 = i * around + j
    p01 = i * around + (j + 1) % around
    p10 = p00 + around
    p11 = p01 + around
    tris = np.concatenate(
        [np.stack([p00, p10, p11], -1).reshape(-1, 3), np.stack([p00, p11, p01], -1).reshape(-1, 3)]
    )
    surface = polydata(pts, tris, 3)
    s = np.linspace(0.02, 2 * np.pi * turns - 0.02, points)
    line = polydata(axis(s), np.arange(points)[None, :], points)
    return surface, line


def polydata(points, cells, size):
    vp = vtkPoints()
    vp.SetData(numpy_to_vtk(np.ascontiguousarray(points, float), deep=1))
    ca = vtkCellArray()
    offsets = np.arange(0, cells.size + 1, size, dtype=np.int64)
    ca.SetData(
        numpy_to_vtkIdTypeArray(offsets, deep=1),
        numpy_to_vtkIdTypeArray(cells.ravel().astype(np.int64), deep=1),
    )
    pd = vtkPolyData()
    pd.SetPoints(vp)
    if size == 3:
        pd.SetPolys(ca)
    else:
        pd.SetLines(ca)
    return pd


def speed(out):
    surface, line = helix_tube()
    times = {}
    for label, surf in (("geometry", None), ("geometry and sections", surface)):
        runs = []
        for _ in range(3):
            start = time.perf_counter()
            result = measure(line, surf)
            runs.append(time.perf_counter() - start)
        times[label] = (np.median(runs), result)
    sec = array(times["geometry and sections"][1], "CenterlineSectionRadius")
    k = array(times["geometry"][1], "Curvature")
    out.append("## 3. Speed\n")
    out.append(
        "A tube of radius 1 around a helix (radius 10, 10 turns), %d faces; its axis at %d "
        "points. One process, %s threads, median of 3 (in-process, the filter alone):\n"
        % (surface.GetNumberOfPolys(), line.GetNumberOfPoints(), os.cpu_count())
    )
    out.append("| measures | seconds |")
    out.append("|---|---|")
    for label, (seconds, _) in times.items():
        out.append("| %s | %.3f |" % (label, seconds))
    out.append(
        "\nChecks: section radius median %.4f (true 1, the inscribed polygon of 50 sides: "
        "%.4f), curvature median %.5f (true %.5f).\n"
        % (
            np.median(sec),
            np.sqrt(50 * np.sin(2 * np.pi / 50) / (2 * np.pi)),
            np.median(k),
            10 / (100 + 16),
        )
    )


def main():
    args = sys.argv[1:]
    vmtk_python = None
    if "--vmtk" in args:
        i = args.index("--vmtk")
        vmtk_python = args[i + 1]
        del args[i : i + 2]
    data = args[0] if args else os.path.join(HERE, "..", "..", "..", "shared", "data", "vmtk")
    out = [
        "# vtkCenterlineGeometry: agreement with VMTK, and speed\n",
        "`bench/realdata/geometry.py` (see its docstring).\n",
    ]
    centerline, surface = vs_vmtk(data, vmtk_python, out)
    own_centerline(centerline, surface, out)
    speed(out)
    text = "\n".join(out)
    with open(RESULTS, "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
