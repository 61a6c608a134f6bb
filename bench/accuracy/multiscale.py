#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Multi-scale accuracy benchmark: shapes whose tubes span many radii, at default parameters.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/accuracy/multiscale.py

bench/accuracy/run.py sets the ray length to 1.5 times the largest radius; this one
sets nothing (issue 13: a user should not have to know the radius range). The
shapes, with their truth on paper:
  Murray tree     asymmetric bifurcations (r^3 = r1^3 + r2^3, side branch 0.47 r) over
                  4 generations: radius 5 down to 0.24 (1/20);
  neuron-like     branches of radius 1 (tapering to 0.7) over an extent of 2000;
  close forks     two side branches 1.5 trunk radii apart on a trunk of radius 2;
  twin arms       a trunk tapering from radius 6 to 1 ending in a U of two arms of
                  radius 1 whose surfaces are 1 apart (two tubes side by side that
                  the trunk's voxel does not part);
  wide cap        a can: radius 10, length 16, flat caps (one end vertex at each cap).
Each tube is meshed on its own (rings of 24 vertices, so every tube has the same
faces per radius whatever its size), and the faces inside another tube are
dropped: the junctions keep seams about a face wide, as scans of branching shapes
do. A contoured grid would need a voxel of a fifth of the thinnest radius over the
whole extent. Variants: closed, one-sided (half the faces, those facing a view
direction), noise (10% of the local radius on every vertex). Scores and pass
criteria are run.py's, with its end error (the largest distance from a true end, a
round cap's centre or a flat one's, to the nearest end vertex, in radii: reported,
not a criterion). Writes bench/results/multiscale.md.
"""
import math
import os
import sys
import time

import numpy as np

import centerlinevote as cv

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import run  # noqa: E402  (Truth, score, passes, one_sided, noise; shapes)


# ---------------------------------------------------------------- the axes
def murray_tree(radius=5.0, generations=4, side=0.47):
    """Each segment ends in a fork: a continuation (Murray's law) and a side branch."""
    main = (1 - side**3) ** (1 / 3)
    axis = []

    def grow(p, direction, r, depth, normal):
        length = 8 * r + 4
        q = p + length * direction
        axis.append((tuple(p), tuple(q), r, r))
        if depth == generations:
            return
        # Two children in the plane of direction and normal, turning away from each
        # other; the next fork's plane is turned 90 degrees about the child.
        for share, angle in ((main, 20.0), (side, -55.0)):
            a = math.radians(angle)
            child = math.cos(a) * direction + math.sin(a) * normal
            child /= np.linalg.norm(child)
            turned = np.cross(child, normal)
            grow(q, child, r * share, depth + 1, turned / np.linalg.norm(turned))

    grow(np.zeros(3), np.array([0.0, 0.0, 1.0]), radius, 0, np.array([1.0, 0.0, 0.0]))
    return axis


def neuron_like():
    """A 1000-long trunk of radius 1 that forks into three 500-long branches, each once more."""
    axis = []

    def branch(p, direction, length, r0, r1, pieces=8):
        pts = [p + length * k / pieces * direction for k in range(pieces + 1)]
        for k in range(pieces):
            ra = r0 + (r1 - r0) * k / pieces
            rb = r0 + (r1 - r0) * (k + 1) / pieces
            axis.append((tuple(pts[k]), tuple(pts[k + 1]), ra, rb))
        return pts[-1]

    tip = branch(np.zeros(3), np.array([1.0, 0, 0]), 1000, 1.0, 0.9)
    for angle in (-40, 0, 40):
        a = math.radians(angle)
        d = np.array([math.cos(a), math.sin(a), 0.3 * math.sin(2 * a)])
        end = branch(tip, d / np.linalg.norm(d), 500, 0.9, 0.8)
        for turn in (-30, 30):
            b = math.radians(turn)
            e = np.array(
                [
                    d[0] * math.cos(b) - d[1] * math.sin(b),
                    d[0] * math.sin(b) + d[1] * math.cos(b),
                    d[2],
                ]
            )
            branch(end, e / np.linalg.norm(e), 250, 0.8, 0.7, pieces=4)
    return axis


def close_forks():
    """Side branches of radius 1.2 leaving a trunk of radius 2 at 1.5 trunk radii apart."""
    trunk = [(0.0, 0.0, z) for z in (0.0, 20.0, 23.0, 45.0)]
    axis = run.polyline(trunk, 2.0)
    axis.append(((0.0, 0.0, 20.0), (14.0, 0.0, 30.0), 1.2, 1.2))
    axis.append(((0.0, 0.0, 23.0), (-14.0, 0.0, 33.0), 1.2, 1.2))
    return axis


def twin_arms():
    """A trunk tapering from radius 6 to 1 that ends in a U: two arms of radius 1 whose
    surfaces are 1 apart (closer than the trunk's voxel), side by side over 30."""
    gap, r = 1.0, 1.0
    d = 2 * r + gap
    bottom = [
        (d / 2 - d / 2 * math.cos(math.pi * k / 24), -d / 2 * math.sin(math.pi * k / 24), 0.0)
        for k in range(25)
    ]
    axis = run.polyline(bottom, r)
    axis.append(((0.0, 0.0, 0.0), (0.0, 30.0, 0.0), r, r))
    axis.append(((d, 0.0, 0.0), (d, 30.0, 0.0), r, r))
    axis.append(((d / 2, -d / 2, 0.0), (d / 2, -d / 2 - 36.0, 0.0), r, 6.0))
    return axis


def wide_cap():
    return [((0.0, 0.0, 0.0), (0.0, 0.0, 16.0), 10.0, 10.0)]


# name: (axis, view direction of the one-sided variant, flat caps)
SHAPES = {
    "Murray tree": (murray_tree, (1, 0, 0), False),
    "neuron-like": (neuron_like, (0, 0, 1), False),
    "close forks": (close_forks, (0, 1, 0), False),
    "twin arms": (twin_arms, (0, 0, 1), False),
    "wide cap": (wide_cap, (1, 0, 0), True),
}


# ---------------------------------------------------------------- the meshes
def frame(d):
    u = np.cross(d, [1.0, 0, 0] if abs(d[0]) < 0.9 else [0, 1.0, 0])
    u /= np.linalg.norm(u)
    return u, np.cross(d, u)


def tube(a, b, ra, rb, caps, around=24):
    """Rings of `around` vertices from a to b, with hemispheres (or flat disks) at the ends."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    length = np.linalg.norm(b - a)
    d = (b - a) / length
    u, v = frame(d)
    theta = 2 * math.pi * np.arange(around) / around
    ring = np.cos(theta)[:, None] * u + np.sin(theta)[:, None] * v
    step = 3 * 2 * math.pi * min(ra, rb) / around  # faces three times longer than wide
    # (centre, radius) of each ring: the end caps' rings, then the tube's
    centres, radii = [], []
    quarter = max(2, around // 4)
    for k in range(quarter, 0, -1):  # the cap at a: from the pole to the equator
        phi = math.pi / 2 * k / quarter
        if caps == "flat":
            centres.append(a)
            radii.append(ra * (1 - k / quarter))
        else:
            centres.append(a - ra * math.sin(phi) * d)
            radii.append(ra * math.cos(phi))
    n = max(1, int(math.ceil(length / step)))
    for k in range(n + 1):
        t = k / n
        centres.append(a + t * (b - a))
        radii.append(ra + t * (rb - ra))
    for k in range(1, quarter + 1):
        phi = math.pi / 2 * k / quarter
        if caps == "flat":
            centres.append(b)
            radii.append(rb * (1 - k / quarter))
        else:
            centres.append(b + rb * math.sin(phi) * d)
            radii.append(rb * math.cos(phi))
    points = np.concatenate([c + r * ring for c, r in zip(centres, radii)])
    tris = []
    for k in range(len(centres) - 1):
        for j in range(around):
            p, q = k * around + j, k * around + (j + 1) % around
            tris += [(p, q, q + around), (p, q + around, p + around)]
    tris = np.array(tris)
    # Rings of radius 0 (the poles) make faces of no area: the sampling skips them.
    return points, tris


def mesh(axis, flat):
    """The tubes of `axis`, each meshed alone, without the faces inside another tube."""
    all_points, all_tris, offset = [], [], 0
    for i, (a, b, ra, rb) in enumerate(axis):
        points, tris = tube(a, b, ra, rb, "flat" if flat else "round")
        centroids = points[tris].mean(axis=1)
        inside = np.zeros(len(tris), bool)
        for j, (c, e, rc, re) in enumerate(axis):
            if j != i:  # within 99.9% of the other tube's radius
                inside |= run.shapes._segment_field(centroids, (c, e, 0.999 * rc, 0.999 * re)) < 0
        all_points.append(points)
        all_tris.append(tris[~inside] + offset)
        offset += len(points)
    return run.shapes.polydata(np.concatenate(all_points), np.concatenate(all_tris))


def variants(surface, truth, view):
    yield "closed", surface
    yield "one-sided", run.one_sided(surface, view)
    yield "noise 10%", run.noise(surface, 0.1, truth)


def main():
    rows = [
        "| shape | radii | faces | variant | p95 | cover | comp | ends | junc | radius | end error | dacc | seconds | result |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    passed = total = 0
    refusals = []
    for name, (make, view, flat) in SHAPES.items():
        axis = make()
        truth = run.Truth(axis)
        surface = mesh(axis, flat)
        radii = [r for s in axis for r in s[2:]]
        for variant, data in variants(surface, truth, view):
            start = time.time()
            try:
                graph, accumulation, _ = cv.extract_centerline(data)
            except RuntimeError as e:  # refused: a failed case, with the reason below the table
                refusals.append("%s, %s: %s" % (name, variant, e))
                graph = accumulation = None
            seconds = time.time() - start
            s = run.score(graph, truth, 1.0) if graph else run.failed_score()
            ok = graph is not None and run.passes(s, truth)
            dacc = accumulation.GetFieldData().GetArray("AccumulationDistance") if graph else None
            passed += ok
            total += 1
            rows.append(
                "| %s | %.2g-%.2g | %d | %s | %.2f | %.2f | %d/%d | %d/%d | %d/%d | %.2f | %.2f | %s | %.1f | %s |"
                % (
                    name,
                    min(radii),
                    max(radii),
                    data.GetNumberOfCells(),
                    variant,
                    s["p95"],
                    s["cover"],
                    s["comp"],
                    truth.components,
                    s["ends"],
                    truth.ends,
                    s["junc"],
                    truth.junctions,
                    s["radius"],
                    s.get("end", math.inf),
                    "%.3g" % dacc.GetValue(0) if dacc else "-",
                    seconds,
                    "pass" if ok else "FAIL",
                )
            )
            print(rows[-1], flush=True)
    rows.append("")
    rows += ["Refused: " + r for r in refusals] + [""] if refusals else []
    rows.append("%d of %d cases pass (run.py's criteria), at default parameters." % (passed, total))
    with open(os.path.join(HERE, "..", "results", "multiscale.md"), "w") as f:
        f.write("# Multi-scale shapes at default parameters\n\n")
        f.write("`bench/accuracy/multiscale.py` (see its docstring); scores as bench/accuracy.\n\n")
        f.write("\n".join(rows) + "\n")
    print(rows[-1])


if __name__ == "__main__":
    main()
