#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""VMTK's test aorta against VMTK's own centerline, at CenterlineVote's defaults.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/realdata/aorta.py \
        [--vmtk VMTK_PYTHON] [--kimimaro KIMIMARO_PYTHON] [DATA] [name=value ...]

DATA is the folder of VMTK's test data (default ../shared/data/vmtk, see its
SOURCE.md; never copied into the project): its closed surface, its open one, and the
level-set image they came from (given to the composite as an image). Scores, in units of the local radius of
VMTK's centerline (its MaximumInscribedSphereRadius at the nearest point):
  p95 / max   distance from our vertices to VMTK's centerline;
  p95 within  the same over the vertices alongside VMTK's lines, not beyond their
              ends (the rims score the ends there);
  p95 along   the p95 of the distance over points along our edges (each edge cut
              in 20), not only at the vertices: a graph's straight edges cut the
              corners of a curved line, which its vertices do not show;
  rims        on a surface with open ends: the distance from each rim's centre (its
              boundary loop's centroid) to the nearest end vertex, in units of the
              rim's mean radius; the largest over the rims (issue 14: within 0.1);
  off centre  the median distance from the line to the centre of its cross-section
              (vtkCenterlineGeometry's CenterlineSectionOffset over the section's radius,
              the line resampled every 0.5 mm, closed sections only), and the largest at
              the lines' free ends: a score that needs no reference, given for VMTK's line
              too (under the table);
  cover       share of VMTK's centerline points within one radius of our graph;
  ends, junc  degree-1 and degree-3+ vertices (the aorta: 3 ends, 1 junction).
Under the table, for each surface: the five vertices farthest from VMTK's line (they
set the p95), and in the plane across our line at each, how far our vertex and VMTK's
line are from the section's centre (whose line is off centre there); for a surface
with open ends: how far VMTK's centerline passes from
each rim's centre, in its local radius (VMTK's line ends near the rims but beside
their centres: a graph whose end vertices are at the centres is that far from it).
Extra arguments after DATA are passed to extract_centerline as name=value. With
--vmtk (the Python of a venv with `pip install vmtk`, see ../shared/TOOLCHAIN.md),
VMTK's seedless network centerlines (bench/realdata/vmtk_centerlines.py) are scored
the same way, live; with --kimimaro (a venv with `pip install kimimaro`), kimimaro's
TEASAR skeleton of the level set's inside (bench/realdata/kimimaro_skeleton.py). Appends its table to bench/results/aorta.md
and draws the closed surface with our line (coloured by section area) and VMTK's (black) in
bench/results/aorta.png.
"""
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOGeometry import vtkSTLReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import centerlinevote as cv

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "accuracy"))
import run as accuracy  # noqa: E402  (graph_topology)
import geometry  # noqa: E402  (measure, array, lines_of: vtkCenterlineGeometry's output)


def read(path):
    if path.endswith(".mha"):
        # An image: the composite finds its surface. VMTK made its surface and
        # centerline in the image's voxel frame from the origin -Offset in x and y
        # (the file's TransformMatrix is diag(-1, -1, 1), which VTK 9.1's reader does
        # not read): put the image there, as VMTK's tools did.
        image = cv.read_surface(path)
        o = image.GetOrigin()
        image.SetOrigin(-o[0], -o[1], o[2])
        return image
    reader = vtkSTLReader() if path.endswith(".stl") else vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def segments(poly, ends=None):
    """Points and segments (a, b) of the lines; `ends`, when given, gets each line's
    end points with the direction out of the line there ({point: direction})."""
    points = vtk_to_numpy(poly.GetPoints().GetData()).astype(float)
    lines = poly.GetLines()
    off = vtk_to_numpy(lines.GetOffsetsArray())
    con = vtk_to_numpy(lines.GetConnectivityArray())
    a, b = [], []
    for c in range(lines.GetNumberOfCells()):
        chain = con[off[c] : off[c + 1]]
        a.extend(chain[:-1])
        b.extend(chain[1:])
        if ends is not None and len(chain) > 1:
            for end, inner in ((chain[0], chain[1:]), (chain[-1], chain[-2::-1])):
                u = points[end] - points[inner]  # (VMTK's lines repeat points)
                u = u[np.linalg.norm(u, axis=1) > 0]
                if len(u):
                    ends[int(end)] = u[0] / np.linalg.norm(u[0])
    return points, np.array(a, int), np.array(b, int)


def rims_of(surface):
    """The surface's open rims (loops of its boundary edges): their centres (the loops'
    centroids) and mean radii; empty for a closed surface."""
    from vtkmodules.vtkFiltersCore import vtkFeatureEdges, vtkPolyDataConnectivityFilter

    edges = vtkFeatureEdges()
    edges.SetInputData(surface)
    edges.BoundaryEdgesOn()
    edges.FeatureEdgesOff()
    edges.NonManifoldEdgesOff()
    edges.ManifoldEdgesOff()
    loops = vtkPolyDataConnectivityFilter()
    loops.SetInputConnection(edges.GetOutputPort())
    loops.SetExtractionModeToAllRegions()
    loops.ColorRegionsOn()
    loops.Update()
    found = loops.GetOutput()
    if found.GetNumberOfPoints() == 0:
        return []
    points = vtk_to_numpy(found.GetPoints().GetData()).astype(float)
    region = vtk_to_numpy(found.GetPointData().GetArray("RegionId"))
    rims = []
    for r in np.unique(region):
        loop = points[region == r]
        centre = loop.mean(axis=0)
        rims.append((centre, np.linalg.norm(loop - centre, axis=1).mean()))
    return rims


def rim_error(surface, ends):
    """The largest, over the surface's open rims, of the distance from the rim's centre to
    the nearest of the graph's `ends` (their points), in rim radii; None for a closed surface."""
    rims = rims_of(surface)
    if not rims:
        return None
    return max(np.linalg.norm(ends - centre, axis=1).min() / radius for centre, radius in rims)


def reference_at_rims(surface, reference):
    """The distances from the surface's rim centres to VMTK's centerline, in units of
    its local radius (sorted; empty for a closed surface): how far a graph whose ends
    are at the rims' centres must be from VMTK's line there."""
    rp, ra, rb = segments(reference)
    radius = vtk_to_numpy(reference.GetPointData().GetArray("MaximumInscribedSphereRadius"))
    found = []
    for centre, _ in rims_of(surface):
        d, _, _, r = nearest_on_reference(rp, ra, rb, radius, centre)
        found.append(d / r)
    return sorted(found)


def off_centre(lines, surface):
    """How far the lines run from the centres of the surface's sections by their normal
    planes, in section radii (resampled every 0.5 mm, closed sections only): the median over
    the lines (a plane through a junction cuts two tubes at once, a section off its centre
    for any line: a tenth of the sections), and the largest at their free ends (where fewer than three line ends meet),
    each end at its first closed section."""
    out = geometry.measure(lines, surface, Spacing=0.5)
    points = vtk_to_numpy(out.GetPoints().GetData()).astype(float)
    share = geometry.array(out, "CenterlineSectionOffset") / np.maximum(
        geometry.array(out, "CenterlineSectionRadius"), 1e-300
    )
    closed = geometry.array(out, "CenterlineSectionClosed") == 1
    chains = geometry.lines_of(out)
    ends = [chain for c in chains for chain in (c, c[::-1])]
    meeting = lambda e: sum(np.array_equal(points[e], points[c[0]]) for c in ends)
    at_ends = []
    for chain in ends:
        first = [q for q in chain if closed[q]]
        if first and meeting(chain[0]) < 3:
            at_ends.append(share[first[0]])
    return float(np.median(share[closed])), float(max(at_ends))


def nearest_on(points, a, b, q):
    """Distance from q to the segments (points[a], points[b]) and the parameter on the nearest."""
    pa, pb = points[a], points[b]
    d = pb - pa
    dd = np.maximum(np.einsum("ij,ij->i", d, d), 1e-300)
    t = np.clip(np.einsum("ij,ij->i", q - pa, d) / dd, 0, 1)
    dist = np.linalg.norm(pa + t[:, None] * d - q, axis=1)
    k = int(np.argmin(dist))
    return dist[k], k, t[k]


def nearest_on_reference(points, a, b, radius, q):
    """nearest_on, and the reference's local radius there (interpolated along the segment)."""
    d, k, t = nearest_on(points, a, b, q)
    return d, k, t, (1 - t) * radius[a[k]] + t * radius[b[k]]


def score(graph, reference, surface=None):
    terminal = {}
    rp, ra, rb = segments(reference, terminal)
    radius = vtk_to_numpy(reference.GetPointData().GetArray("MaximumInscribedSphereRadius"))
    gp, ga, gb = segments(graph)
    errors, within, along = [], [], []
    for a, b in zip(ga, gb):
        for t in np.arange(20) / 20:
            q = (1 - t) * gp[a] + t * gp[b]
            d, _, _, r = nearest_on_reference(rp, ra, rb, radius, q)
            along.append(d / r)
    for q in gp:
        d, k, t, r = nearest_on_reference(rp, ra, rb, radius, q)
        errors.append(d / r)
        end = ra[k] if t == 0 else rb[k] if t == 1 else -1
        u = terminal.get(int(end))
        if u is None or (q - rp[end]) @ u <= 1e-9 * r:
            within.append(d / r)
    covered = (
        [nearest_on(gp, ga, gb, q)[0] <= r for q, r in zip(rp, radius)] if len(ga) else [False]
    )
    _, degree, _ = accuracy.graph_topology(graph)
    rims = rim_error(surface, gp[degree == 1]) if surface is not None and len(gp) else None
    centred = off_centre(graph, surface) if surface is not None and len(gp) else (None, None)
    return {
        "off_centre": centred,
        "p95": float(np.percentile(errors, 95)),
        "p95_within": float(np.percentile(within, 95)),
        "p95_along": float(np.percentile(along, 95)) if along else float("nan"),
        "rims": rims,
        "max": float(np.max(errors)),
        "cover": float(np.mean(covered)),
        "ends": int((degree == 1).sum()),
        "junc": int((degree >= 3).sum()),
        "vertices": len(gp),
    }


def section_centre(surface, x, normal):
    """The centre (area centroid) and radius (of the disc of its area) of the closed
    section of `surface` by the plane through `x` across `normal`, the loop nearest
    `x`; None where that loop is open."""
    from vtkmodules.vtkCommonDataModel import vtkPlane
    from vtkmodules.vtkFiltersCore import vtkCutter, vtkPolyDataConnectivityFilter, vtkStripper

    plane = vtkPlane()
    plane.SetOrigin(*x)
    plane.SetNormal(*normal)
    cut = vtkCutter()
    cut.SetInputData(surface)
    cut.SetCutFunction(plane)
    nearest = vtkPolyDataConnectivityFilter()
    nearest.SetInputConnection(cut.GetOutputPort())
    nearest.SetExtractionModeToClosestPointRegion()
    nearest.SetClosestPoint(*x)
    loops = vtkStripper()
    loops.SetInputConnection(nearest.GetOutputPort())
    loops.Update()
    found = loops.GetOutput()
    if found.GetNumberOfLines() != 1:
        return None
    ids = vtk_to_numpy(found.GetLines().GetConnectivityArray())
    if ids[0] != ids[-1]:
        return None  # an open arc
    loop = vtk_to_numpy(found.GetPoints().GetData()).astype(float)[ids[:-1]]
    origin = loop.mean(axis=0)
    area, moment = 0.0, np.zeros(3)
    for p, q in zip(loop - origin, np.roll(loop, -1, axis=0) - origin):
        a = np.cross(p, q) @ normal / 2
        area += a
        moment += a * (p + q) / 3
    return origin + moment / area, np.sqrt(abs(area) / np.pi)


def setting_the_p95(graph, reference, surface, count=5):
    """The `count` vertices farthest from VMTK's line (those that set the p95), each
    with its distance (local radii), and in the plane across our line there (along the
    chord of its neighbours, or from its one neighbour), how far our vertex and VMTK's
    line are from the centre of the section, in section radii: whose line is off centre
    there. (None where the section is open, or at a junction, which has no section.)"""
    rp, ra, rb = segments(reference)
    radius = vtk_to_numpy(reference.GetPointData().GetArray("MaximumInscribedSphereRadius"))
    gp, ga, gb = segments(graph)
    around = {}
    for a, b in zip(ga, gb):
        around.setdefault(a, set()).add(b)
        around.setdefault(b, set()).add(a)
    found = []
    for v, q in enumerate(gp):
        d, _, _, r = nearest_on_reference(rp, ra, rb, radius, q)
        found.append((d / r, v))
    rows = []
    for distance, v in sorted(found, reverse=True)[:count]:
        near = sorted(around.get(v, ()))
        ours = theirs = None
        if len(near) in (1, 2):
            normal = gp[near[-1]] - gp[near[0]] if len(near) == 2 else gp[v] - gp[near[0]]
            normal = normal / np.linalg.norm(normal)
            section = section_centre(surface, gp[v], normal)
            if section is not None:
                centre, size = section
                crossings = []  # VMTK's line through the plane, the point nearest ours
                for a, b in zip(ra, rb):
                    da, db = (rp[a] - gp[v]) @ normal, (rp[b] - gp[v]) @ normal
                    if da * db <= 0 and da != db:
                        crossings.append(rp[a] + (rp[b] - rp[a]) * da / (da - db))
                if crossings:
                    line = min(crossings, key=lambda p: np.linalg.norm(p - gp[v]))
                    ours = np.linalg.norm(gp[v] - centre) / size
                    theirs = np.linalg.norm(line - centre) / size
        kind = {1: "end", 2: "vertex"}.get(len(near), "junction")
        rows.append((kind, distance, ours, theirs))
    return rows


def row(surface, tool, s, seconds):
    """A line of the results table."""
    return "| %s | %s | %.3f | %.3f | %.3f | %.3f | %s | %s | %.3f | %d | %d | %d | %.1f |" % (
        surface,
        tool,
        s["p95"],
        s["max"],
        s["p95_within"],
        s["p95_along"],
        "-" if s["rims"] is None else "%.3f" % s["rims"],
        "-" if s["off_centre"][0] is None else "%.3f / %.3f" % s["off_centre"],
        s["cover"],
        s["ends"],
        s["junc"],
        s["vertices"],
        seconds,
    )


def vmtk_network(python, surface_path):
    """VMTK's network centerlines of the surface, and the seconds they took."""
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "c.vtp")
        run = subprocess.run(
            [python, os.path.join(HERE, "vmtk_centerlines.py"), surface_path, out],
            capture_output=True,
            text=True,
            check=True,
        )
        return read(out), float(run.stdout.strip().splitlines()[-1])


def kimimaro_skeleton(python, image):
    """kimimaro's TEASAR skeleton of the level set's inside (bench/realdata/kimimaro_skeleton.py,
    run with `python`, a venv with kimimaro), as polylines in world units, and its seconds."""
    dims = image.GetDimensions()
    values = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(dims[::-1])  # z, y, x
    return kimimaro_of_mask(python, np.transpose(values < 0, (2, 1, 0)), image)


def kimimaro_of_mask(python, mask, image):
    """kimimaro's skeleton of `mask` (x, y, z order) on `image`'s grid: a polydata of its edges
    in world units with its radii (point data "Radius"), and the seconds it took."""
    from vtkmodules.vtkCommonCore import vtkFloatArray, vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

    with tempfile.TemporaryDirectory() as tmp:
        mask_path, out = os.path.join(tmp, "mask.npz"), os.path.join(tmp, "skeleton.npz")
        np.savez(mask_path, mask=mask, spacing=np.array(image.GetSpacing()))
        run = subprocess.run(
            [python, os.path.join(HERE, "kimimaro_skeleton.py"), mask_path, out],
            capture_output=True,
            text=True,
            check=True,
        )
        skeleton = np.load(out)
        vertices = skeleton["vertices"] + np.array(image.GetOrigin())
        edges, radius = skeleton["edges"], skeleton["radius"]
    points = vtkPoints()
    for p in vertices:
        points.InsertNextPoint(*p)
    lines = vtkCellArray()
    for a, b in edges:
        lines.InsertNextCell(2, [int(a), int(b)])
    poly = vtkPolyData()
    poly.SetPoints(points)
    poly.SetLines(lines)
    radii = vtkFloatArray()
    radii.SetName("Radius")
    for value in radius:
        radii.InsertNextValue(float(value))
    poly.GetPointData().AddArray(radii)
    return poly, float(run.stdout.strip().splitlines()[-1])


def main():
    args = sys.argv[1:]
    vmtk = kimimaro = None
    while args[:1] in (["--vmtk"], ["--kimimaro"]):
        if args[0] == "--vmtk":
            vmtk = args[1]
        else:
            kimimaro = args[1]
        args = args[2:]
    data = (
        args[0]
        if args and "=" not in args[0]
        else os.path.join(HERE, "..", "..", "..", "shared", "data", "vmtk")
    )
    extra = accuracy.overrides(args)
    reference = read(os.path.join(data, "aorta-centerline.vtp"))
    rows = [
        "| surface | tool | p95 | max | p95 within | p95 along | rims | off centre (median / ends) | cover | ends | junctions | vertices | seconds |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    notes = []
    for name in ("aorta-surface.vtp", "aorta-surface-open-ends.stl", "aorta-final-levelset.mha"):
        path = os.path.join(data, name)
        surface = read(path)
        start = time.perf_counter()
        graph, image, extract = cv.extract_centerline(surface, **extra)
        seconds = time.perf_counter() - start
        s = score(graph, reference, None if name.endswith(".mha") else surface)
        if name == "aorta-surface.vtp":
            # Ours coloured by section area, VMTK's line in black beside it.
            geometry.picture(
                surface,
                geometry.measure(graph, surface, Spacing=0.5),
                os.path.join(HERE, "..", "results", "aorta.png"),
                others=[(reference, (0, 0, 0))],
            )
        tool = "CenterlineVote (R %.1f, voxel %.2f)" % (
            extract.GetEffectiveAccumulationDistance(),
            image.GetSpacing()[0],
        )
        rows.append(row(name, tool, s, seconds))
        print(rows[-1], flush=True)
        if kimimaro and name.endswith(".mha"):
            lines, seconds = kimimaro_skeleton(kimimaro, surface)
            s = score(lines, reference)
            rows.append(row(name, "kimimaro (TEASAR, of the mask < 0)", s, seconds))
            print(rows[-1], flush=True)
        if vmtk and not name.endswith(".mha"):
            lines, seconds = vmtk_network(vmtk, path)
            s = score(lines, reference, surface)
            rows.append(row(name, "VMTK vmtkCenterlinesNetwork", s, seconds))
            print(rows[-1], flush=True)
        if not name.endswith(".mha"):
            median, ends = off_centre(reference, surface)
            notes.append(
                "%s: VMTK's centerline runs off its sections' centres by a median %.3f of"
                " their radius, its free ends by up to %.3f" % (name, median, ends)
            )
            print(notes[-1], flush=True)
        if not name.endswith(".mha"):
            notes.append(
                "%s: the vertices farthest from VMTK's line, which set the p95 (local radii;"
                " in brackets, ours / VMTK's line off the centre of the section across our line"
                " there, in section radii): %s"
                % (
                    name,
                    "; ".join(
                        "%s %.3f%s" % (kind, d, "" if o is None else " (%.3f / %.3f)" % (o, t))
                        for kind, d, o, t in setting_the_p95(graph, reference, surface)
                    ),
                )
            )
            print(notes[-1], flush=True)
        offsets = reference_at_rims(surface, reference) if not name.endswith(".mha") else []
        if offsets:
            notes.append(
                "%s: VMTK's centerline passes %s local radius from the rims' centres"
                % (name, ", ".join("%.2f" % d for d in offsets))
            )
            print(notes[-1], flush=True)
    results = os.path.join(HERE, "..", "results", "aorta.md")
    with open(results, "a") as f:
        f.write(
            "\n## %s\n\n%s\n%s"
            % (
                " ".join("%s=%s" % kv for kv in extra.items()) or "defaults",
                "\n".join(rows),
                "".join("\n%s\n" % n for n in notes),
            )
        )


if __name__ == "__main__":
    main()
