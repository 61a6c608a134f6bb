#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Accuracy benchmark: tubular shapes with known centerlines, in the variants real
scans come in, scored against the truth.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/accuracy/run.py [--quick] \
        [name=value ...]

Every case runs vtkCenterlineExtraction with default parameters except the
accumulation distance (1.5 times the largest radius, what a user who knows the
shape would set). Scores, distances in units of the local radius:
  p95 / mean   distance from the graph vertices to the true axis;
  cover        share of the true axis within one radius of the graph;
  comp, ends, junc   connected components, degree-1 and degree-3+ vertices, against the truth;
  radius       median relative error of the vertices' radius;
  end error    the largest distance from a true end (a round cap's centre) to the
               nearest end vertex (reported, not a pass criterion).
A case passes when p95 <= 0.25, cover >= 0.95, comp, ends and junc are exact and the
radius error is <= 0.10. The noisy one-sided clouds run again with three other
noise seeds (not with --quick). Writes bench/results/accuracy.md and accuracy.json.
With name=value arguments (extract_centerline's parameters in snake case, e.g.
sampling_density=2), every case runs with them too, and the results go to
accuracy-NAME-VALUE.md and .json instead, beside the defaults'.
"""
import json
import math
import os
import sys

import numpy as np

import centerlinevote as cv
from centerlinevote import parameters as cv_parameters

# The test shapes live with the tests (Testing/Python/shapes.py), not in the package.
sys.path.insert(
    0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Testing", "Python")
)
import shapes  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "..", "results")
LIMITS = {"p95": 0.25, "cover": 0.95, "radius": 0.10}


# ---------------------------------------------------------------- the shapes
def polyline(points, radius):
    r = radius if callable(radius) else (lambda t: radius)
    n = len(points) - 1
    return [(tuple(points[k]), tuple(points[k + 1]), r(k / n), r((k + 1) / n)) for k in range(n)]


def bent(radius=5.0):
    """A straight run, a 90-degree bend of radius 25, another straight run."""
    pts = [(0.0, -30.0, 0.0), (0.0, 0.0, 0.0)]
    for k in range(1, 25):
        a = math.pi / 2 * k / 24
        pts.append((25 - 25 * math.cos(a), 25 * math.sin(a), 0.0))
    pts.append((55.0, 25.0, 0.0))
    return polyline(pts, radius)


def helix(radius=3.0):
    pts = [
        (15 * math.cos(t), 15 * math.sin(t), 20 * t / (2 * math.pi))
        for t in np.linspace(0, 4 * math.pi, 97)
    ]
    return polyline(pts, radius)


def torus(radius=4.0):
    pts = [(20 * math.cos(t), 20 * math.sin(t), 0.0) for t in np.linspace(0, 2 * math.pi, 97)]
    return polyline(pts, radius)


# name: (axis, view direction of the partial scans: across the tubes)
SHAPES = {
    "straight": (lambda: shapes.straight(5.0, 60.0), (0, 1, 0)),
    "bent": (bent, (0, 0, 1)),
    "helix": (helix, (1, 0, 0)),
    "Y": (lambda: shapes.y_branch(5.0, 30.0), (0, 0, 1)),
    "tree": (lambda: shapes.tree(5.0, 40.0, 2, taper=0.75), (0, 0, 1)),
    "thin tree": (lambda: shapes.tree(2.5, 30.0, 3, taper=0.7), (0, 0, 1)),
    "loop": (torus, (0, 0, 1)),
}


# ---------------------------------------------------------------- the truth
class Truth:
    def __init__(self, axis):
        self.a = np.array([s[0] for s in axis])
        self.b = np.array([s[1] for s in axis])
        self.ra = np.array([s[2] for s in axis])
        self.rb = np.array([s[3] for s in axis])
        keys = {}
        degree = {}
        parent = {}

        def key(p):
            return tuple(np.round(p, 6))

        def find(k):
            while parent[k] != k:
                k = parent[k]
            return k

        for s in axis:
            for p in (s[0], s[1]):
                k = key(p)
                keys.setdefault(k, len(keys))
                degree[k] = degree.get(k, 0) + 1
                parent.setdefault(k, k)
            ka, kb = find(key(s[0])), find(key(s[1]))
            parent[ka] = kb
        self.ends = sum(1 for d in degree.values() if d == 1)
        # The ends' points (the centre of a round cap) and the radius there.
        radius_at = {}
        for s in axis:
            radius_at.setdefault(key(s[0]), s[2])
            radius_at.setdefault(key(s[1]), s[3])
        self.end_points = [(np.array(k), radius_at[k]) for k, d in degree.items() if d == 1]
        self.junctions = sum(1 for d in degree.values() if d >= 3)
        self.components = len({find(k) for k in parent})
        self.max_radius = float(max(self.ra.max(), self.rb.max()))

    def nearest(self, p):
        """Distance from p to the axis and the radius there."""
        d = self.b - self.a
        t = np.clip(np.einsum("ij,ij->i", p - self.a, d) / np.einsum("ij,ij->i", d, d), 0, 1)
        q = self.a + t[:, None] * d
        dist = np.linalg.norm(p - q, axis=1)
        k = int(np.argmin(dist))
        return dist[k], self.ra[k] + t[k] * (self.rb[k] - self.ra[k])

    def samples(self, step_in_radii=0.25):
        out = []
        for a, b, ra, rb in zip(self.a, self.b, self.ra, self.rb):
            length = np.linalg.norm(b - a)
            n = max(1, int(length / (step_in_radii * min(ra, rb))))
            for t in (np.arange(n) + 0.5) / n:
                out.append((a + t * (b - a), ra + t * (rb - ra)))
        return out


# ---------------------------------------------------------------- the variants
def keep_faces(mesh, keep):
    points, triangles = shapes.arrays(mesh)
    triangles = triangles[keep]
    used = np.unique(triangles)
    remap = np.full(len(points), -1)
    remap[used] = np.arange(len(used))
    return shapes.polydata(points[used], remap[triangles])


def face_normals(mesh):
    points, triangles = shapes.arrays(mesh)
    n = np.cross(
        points[triangles[:, 1]] - points[triangles[:, 0]],
        points[triangles[:, 2]] - points[triangles[:, 0]],
    )
    return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300), points, triangles


def arc(mesh, degrees, view, truth):
    """An arc of `degrees` of every cross-section: the faces whose normal, seen in the
    plane across the local axis, is within degrees/2 of the view direction (turned
    into that plane; where the axis runs along the view, another direction across it)."""
    n, points, triangles = face_normals(mesh)
    centres = points[triangles].mean(axis=1)
    view = np.asarray(view, float)
    keep = np.zeros(len(triangles), bool)
    d = truth.b - truth.a
    for f, (c, normal) in enumerate(zip(centres, n)):
        t = np.clip(np.einsum("ij,ij->i", c - truth.a, d) / np.einsum("ij,ij->i", d, d), 0, 1)
        k = int(np.argmin(np.linalg.norm(truth.a + t[:, None] * d - c, axis=1)))
        axis = d[k] / np.linalg.norm(d[k])
        local = view - (view @ axis) * axis
        if np.linalg.norm(local) < 0.3:
            local = np.cross(axis, [1.0, 0.0, 0.0] if abs(axis[0]) < 0.9 else [0.0, 1.0, 0.0])
        local /= np.linalg.norm(local)
        across = normal - (normal @ axis) * axis
        norm = np.linalg.norm(across)
        keep[f] = norm > 0 and across @ local / norm > math.cos(math.radians(degrees / 2))
    return keep_faces(mesh, keep)


def one_sided(mesh, view):
    """What a scanner looking along -view sees: the faces turned towards it."""
    n, _, _ = face_normals(mesh)
    return keep_faces(mesh, n @ np.asarray(view, float) > 0)


def holes(mesh, share, truth, seed=3):
    """Remove round holes (radius: the local tube radius) until `share` of the faces are gone."""
    rng = np.random.default_rng(seed)
    _, points, triangles = face_normals(mesh)
    centres = points[triangles].mean(axis=1)
    keep = np.ones(len(triangles), bool)
    while 1 - keep.mean() < share:
        c = centres[rng.integers(len(centres))]
        _, r = truth.nearest(c[None, :])
        keep &= np.linalg.norm(centres - c, axis=1) > r
    return keep_faces(mesh, keep)


def noise(mesh, share, truth, seed=5):
    """Vertex noise of `share` times the local radius."""
    rng = np.random.default_rng(seed)
    points, triangles = shapes.arrays(mesh)
    sigma = np.array([truth.nearest(p[None, :])[1] for p in points]) * share
    return shapes.polydata(points + rng.normal(size=points.shape) * sigma[:, None], triangles)


def reversed_faces(mesh, share, seed=7):
    rng = np.random.default_rng(seed)
    points, triangles = shapes.arrays(mesh)
    flip = rng.random(len(triangles)) < share
    triangles = triangles.copy()
    triangles[flip] = triangles[flip][:, ::-1]
    return shapes.polydata(points, triangles)


def decimated(mesh, keep=0.05):
    from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkQuadricDecimation

    # Coincident points merged first, as one would before decimating: where the
    # contour passes through a grid point it leaves several vertices there (the bent
    # pipe's 7 126 points stand at 6 954 places), and vtkQuadricDecimation collapsed
    # the bent pipe's first straight run along them into a sheet that missed the tube
    # by 10.8 radii (the other shapes: within 0.08 either way, as now for all).
    clean = vtkCleanPolyData()
    clean.SetInputData(mesh)
    clean.Update()
    d = vtkQuadricDecimation()
    d.SetInputConnection(clean.GetOutputPort())
    d.SetTargetReduction(1 - keep)
    d.Update()
    points, triangles = shapes.arrays(d.GetOutput())
    return shapes.polydata(points, triangles)


def point_cloud(mesh):
    from vtkmodules.util import numpy_support
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData

    n, points, triangles = face_normals(mesh)
    cloud = vtkPolyData()
    p = vtkPoints()
    p.SetData(numpy_support.numpy_to_vtk(points[triangles].mean(axis=1), deep=True))
    cloud.SetPoints(p)
    normals = numpy_support.numpy_to_vtk(n.astype(np.float32), deep=True)
    normals.SetName("Normals")
    cloud.GetPointData().SetNormals(normals)
    return cloud


def shape_case(name):
    """Shape `name` of SHAPES as the benchmark meshes it: (surface, truth, view)."""
    make, view = SHAPES[name]
    axis = make()
    truth = Truth(axis)
    edge = min(0.8, 0.2 * min(min(s[2], s[3]) for s in axis))
    return shapes.tube_surface(axis, edge), truth, view


def noisy_cloud(surface, truth, view, seed=5):
    """The noisy one-sided oriented point cloud of a surface (noise of 10% of the radius)."""
    return point_cloud(noise(one_sided(surface, view), 0.1, truth, seed=seed))


def variants(surface, truth, view):
    """(name, input, scale): scale is the unit factor of the input (metres: 0.001)."""
    yield "closed", surface, 1.0
    yield "one-sided", one_sided(surface, view), 1.0
    yield "arc 126", arc(surface, 126, view, truth), 1.0
    yield "arc 90", arc(surface, 90, view, truth), 1.0
    yield "30% holes", holes(surface, 0.3, truth), 1.0
    yield "noise 10%", noise(surface, 0.1, truth), 1.0
    yield "20% reversed", reversed_faces(surface, 0.2), 1.0
    from vtkmodules.vtkCommonTransforms import vtkTransform
    from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter

    t = vtkTransform()
    t.Scale(0.001, 0.001, 0.001)
    f = vtkTransformPolyDataFilter()
    f.SetTransform(t)
    f.SetInputData(surface)
    f.SetOutputPointsPrecision(1)  # double
    f.Update()
    yield "metres", f.GetOutput(), 0.001
    yield "decimated 5%", decimated(surface), 1.0
    cloud = noisy_cloud(surface, truth, view)
    yield "noisy one-sided cloud", cloud, 1.0
    from vtkmodules.vtkCommonDataModel import vtkPolyData

    bare = vtkPolyData()
    bare.ShallowCopy(cloud)
    bare.GetPointData().SetNormals(None)  # the points alone: normals estimated from them
    bare.GetPointData().RemoveArray("Normals")
    yield "bare noisy one-sided cloud", bare, 1.0


# ---------------------------------------------------------------- scoring
def graph_topology(graph):
    from vtkmodules.util.numpy_support import vtk_to_numpy

    n = graph.GetNumberOfPoints()
    parent = list(range(n))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    edges = set()
    lines = graph.GetLines()
    if lines.GetNumberOfCells():
        off = vtk_to_numpy(lines.GetOffsetsArray())
        con = vtk_to_numpy(lines.GetConnectivityArray())
        for c in range(lines.GetNumberOfCells()):
            chain = con[off[c] : off[c + 1]]
            for a, b in zip(chain, chain[1:]):
                edges.add((min(a, b), max(a, b)))
    degree = np.zeros(n, int)
    for a, b in edges:
        degree[a] += 1
        degree[b] += 1
        parent[find(a)] = find(b)
    return edges, degree, len({find(i) for i in range(n)})


def failed_score(**extra):
    """The scores of a case without a graph."""
    return {
        "p95": math.inf,
        "mean": math.inf,
        "cover": 0.0,
        "comp": 0,
        "ends": 0,
        "junc": 0,
        "radius": math.inf,
        **extra,
    }


def score(graph, truth, scale):
    from vtkmodules.util.numpy_support import vtk_to_numpy

    if graph.GetNumberOfPoints() == 0:
        return failed_score()
    points = vtk_to_numpy(graph.GetPoints().GetData()) / scale
    radius = vtk_to_numpy(graph.GetPointData().GetArray("Radius")) / scale
    errors, radius_errors = [], []
    for p, r in zip(points, radius):
        d, rt = truth.nearest(p[None, :])
        errors.append(d / rt)
        radius_errors.append(abs(r - rt) / rt)
    edges, degree, components = graph_topology(graph)
    a = np.array([points[i] for i, j in edges]) if edges else points[:1]
    b = np.array([points[j] for i, j in edges]) if edges else points[:1]
    covered = 0
    samples = truth.samples()
    for q, rq in samples:
        d = b - a
        dd = np.maximum(np.einsum("ij,ij->i", d, d), 1e-300)
        t = np.clip(np.einsum("ij,ij->i", q - a, d) / dd, 0, 1)
        covered += np.min(np.linalg.norm(a + t[:, None] * d - q, axis=1)) <= rq
    # Ends: each true end's distance to the nearest end vertex, in radii there (reported, not a
    # criterion: issue 14's target is 0.1).
    tips = points[degree == 1] if (degree == 1).any() else points[:0]
    end_errors = [
        (np.min(np.linalg.norm(tips - q, axis=1)) / rq if len(tips) else math.inf)
        for q, rq in truth.end_points
    ]
    return {
        "end": float(max(end_errors)) if end_errors else 0.0,
        "p95": float(np.percentile(errors, 95)),
        "mean": float(np.mean(errors)),
        "cover": covered / len(samples),
        "comp": components,
        "ends": int((degree == 1).sum()),
        "junc": int((degree >= 3).sum()),
        "radius": float(np.median(radius_errors)),
    }


def passes(s, truth):
    return bool(
        s["p95"] <= LIMITS["p95"]
        and s["cover"] >= LIMITS["cover"]
        and s["comp"] == truth.components
        and s["ends"] == truth.ends
        and s["junc"] == truth.junctions
        and s["radius"] <= LIMITS["radius"]
    )


# Parameters set on every case besides the ray length (name=value arguments).
OVERRIDES = {}


def overrides(args):
    """The name=value arguments among `args`: extract_centerline's keyword arguments, each
    read as its parameter's type (an int parameter's setter refuses a float)."""
    kinds = {cv_parameters.snake_case(p.name): p.kind for p in cv_parameters.parameters()}
    return {
        name: int(value) if kinds.get(name) == "int" else float(value)
        for name, value in (a.split("=") for a in args if "=" in a)
    }


def run_case(surface, truth, scale):
    graph, _, _ = cv.extract_centerline(surface, 1.5 * truth.max_radius * scale, **OVERRIDES)
    return score(graph, truth, scale)


# Noise is random: the noisy one-sided cloud again with other seeds than variants' (5),
# enough of them (15 a shape) that a change is judged by its failures over a hundred
# clouds, not by one seed's (a cloud's pass or fail turns on where its noise falls).
CLOUD_SEEDS = tuple(range(11, 26))


def main():
    quick = "--quick" in sys.argv
    settings = [a for a in sys.argv[1:] if "=" in a]
    OVERRIDES.update(overrides(settings))
    suffix = "".join("-" + a.replace("=", "-") for a in settings)
    os.makedirs(RESULTS, exist_ok=True)
    rows = []
    seeded = []
    for name in SHAPES:
        surface, truth, view = shape_case(name)
        for seed in () if quick else CLOUD_SEEDS:
            s = run_case(noisy_cloud(surface, truth, view, seed), truth, 1.0)
            s.update(shape=name, seed=seed, passed=passes(s, truth))
            seeded.append(s)
            print(
                "%-10s cloud, noise seed %d   p95 %5.2f comp %d ends %d junc %d  %s"
                % (
                    name,
                    seed,
                    s["p95"],
                    s["comp"],
                    s["ends"],
                    s["junc"],
                    "pass" if s["passed"] else "FAIL",
                ),
                flush=True,
            )
        for variant, data, scale in variants(surface, truth, view):
            if quick and variant not in ("closed", "one-sided"):
                continue
            try:
                s = run_case(data, truth, scale)
            except RuntimeError as error:
                s = failed_score(error=str(error))
            s.update(
                shape=name,
                variant=variant,
                truth={"comp": truth.components, "ends": truth.ends, "junc": truth.junctions},
                passed=passes(s, truth),
            )
            rows.append(s)
            print(
                "%-10s %-22s p95 %5.2f mean %5.2f cover %4.2f comp %d/%d ends %d/%d junc %d/%d radius %5.2f  %s"
                % (
                    name,
                    variant,
                    s["p95"],
                    s["mean"],
                    s["cover"],
                    s["comp"],
                    truth.components,
                    s["ends"],
                    truth.ends,
                    s["junc"],
                    truth.junctions,
                    s["radius"],
                    "pass" if s["passed"] else "FAIL",
                ),
                flush=True,
            )
    with open(os.path.join(RESULTS, "accuracy%s.json" % suffix), "w") as f:
        json.dump({"cases": rows, "seeded_clouds": seeded}, f, indent=1)
    passed = sum(r["passed"] for r in rows)
    lines = [
        "# Accuracy" + ("".join(", %s = %g" % kv for kv in OVERRIDES.items())),
        "",
        "`bench/accuracy/run.py`: %d cases, %d pass. Distances in local radii; "
        "limits: p95 <= %.2f, cover >= %.2f, components, ends and junctions exact, radius error <= %.2f."
        % (len(rows), passed, LIMITS["p95"], LIMITS["cover"], LIMITS["radius"]),
        "",
        "| shape | variant | p95 | mean | cover | components | ends | junctions | radius error | end error | result |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|",
    ]
    for r in rows:
        t = r["truth"]
        lines.append(
            "| %s | %s | %.2f | %.2f | %.2f | %d / %d | %d / %d | %d / %d | %.2f | %.2f | %s |"
            % (
                r["shape"],
                r["variant"],
                r["p95"],
                r["mean"],
                r["cover"],
                r["comp"],
                t["comp"],
                r["ends"],
                t["ends"],
                r["junc"],
                t["junc"],
                r["radius"],
                r.get("end", math.inf),
                "pass" if r["passed"] else "**fail**",
            )
        )
    if seeded:
        lines += [
            "",
            "The noisy one-sided point cloud of every shape again, with noise seeds %d to %d "
            "(the table's: 5): %d of %d pass, median p95 %.3f."
            % (
                CLOUD_SEEDS[0],
                CLOUD_SEEDS[-1],
                sum(s["passed"] for s in seeded),
                len(seeded),
                float(np.median([s["p95"] for s in seeded])),
            ),
            "",
            "| shape | seed | p95 | cover | components | ends | junctions | radius error | result |",
            "|---|---:|---:|---:|---:|---:|---:|---:|---|",
        ]
        for s in seeded:
            lines.append(
                "| %s | %d | %.2f | %.2f | %d | %d | %d | %.2f | %s |"
                % (
                    s["shape"],
                    s["seed"],
                    s["p95"],
                    s["cover"],
                    s["comp"],
                    s["ends"],
                    s["junc"],
                    s["radius"],
                    "pass" if s["passed"] else "**fail**",
                )
            )
    with open(os.path.join(RESULTS, "accuracy%s.md" % suffix), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("%d of %d cases pass" % (passed, len(rows)))


if __name__ == "__main__":
    main()
