#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Performance benchmark: time per stage and peak memory against the number of faces.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/performance/run.py

Meshes: a branching tree (trunk radius 5, 15 branches down to radius 1.7,
Testing/Python/shapes.py's tree), contoured at edge 1.0, then linearly subdivided, so
that the surface and the grid stay the same while the faces grow from 14 500 to
3.7 million; and the same tree at edge 0.71 subdivided twice (465 000 faces, like
the 468 000-face branching tree the original implementation takes 9.4 s on).
Every (mesh, threads) runs in a fresh process: read the OFF file, then the three
filters, each timed, median of 5 runs; peak memory is the process's peak resident
size above what it held after reading. Writes bench/results/performance.md,
performance.json and performance.png (time and memory against faces).
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
# The test shapes live with the tests (Testing/Python/shapes.py), not in the package.
sys.path.insert(0, os.path.join(HERE, "..", "..", "Testing", "Python"))
RESULTS = os.path.join(HERE, "..", "results")
DACC = 8.0
REPEATS = 5


def status_kib(key):
    """VmRSS (now) or VmHWM (peak) of this process. Not getrusage's ru_maxrss: on Linux
    that keeps the parent's peak across fork and exec."""
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(key + ":"):
                return int(line.split()[1])
    return 0


def three_filters(surface, dacc, voxel=0.0):
    """The three filters chained on `surface` (nothing run yet)."""
    import centerlinevote as cv

    accumulate = cv.vtkNormalAccumulation()
    accumulate.SetInputData(surface)
    accumulate.SetAccumulationDistance(dacc)
    accumulate.SetVoxelSize(voxel)
    vote = cv.vtkAccumulationConfidence()
    vote.SetInputConnection(accumulate.GetOutputPort())
    vote.SetSurfaceData(surface)
    graph = cv.vtkGeodesicCenterlineGraph()
    graph.SetInputConnection(vote.GetOutputPort())
    graph.SetSurfaceData(surface)
    return accumulate, vote, graph


def worker(path, threads, dacc=DACC, voxel=0.0):
    from vtkmodules.vtkCommonCore import vtkSMPTools

    import centerlinevote as cv

    vtkSMPTools.Initialize(threads)
    t = time.perf_counter()
    reader = cv.vtkOFFReader()
    reader.SetFileName(path)
    reader.Update()
    read = time.perf_counter() - t
    surface = reader.GetOutput()
    base = status_kib("VmRSS")
    accumulate, vote, graph = three_filters(surface, dacc, voxel)
    # Peak memory of one pass (later passes would also count the previous pass's
    # outputs, which the next filter still holds while the first re-executes).
    graph.Update()
    peak = status_kib("VmHWM")
    times = {"accumulation": [], "confidence": [], "graph": []}
    for _ in range(REPEATS):
        accumulate.Modified()
        t0 = time.perf_counter()
        accumulate.Update()
        t1 = time.perf_counter()
        vote.Update()
        t2 = time.perf_counter()
        graph.Update()
        t3 = time.perf_counter()
        times["accumulation"].append(t1 - t0)
        times["confidence"].append(t2 - t1)
        times["graph"].append(t3 - t2)
    dims = accumulate.GetOutput().GetDimensions()
    fd = accumulate.GetOutput().GetFieldData()
    rays = fd.GetAbstractArray("RayAlongNormal").GetNumberOfTuples()
    blocks = fd.GetAbstractArray("AccumulationBlocks")  # a grid too large to hold whole
    held = fd.GetAbstractArray("Accumulation").GetNumberOfTuples() if blocks else 0
    result = {
        "faces": surface.GetNumberOfPolys(),
        "threads": vtkSMPTools.GetEstimatedNumberOfThreads(),
        "backend": vtkSMPTools.GetBackend(),
        "read": read,
        "voxels": dims[0] * dims[1] * dims[2],
        "held_voxels": held if blocks else dims[0] * dims[1] * dims[2],
        "peak_mib": peak / 1024.0,
        "rays": rays,
        "graph_vertices": graph.GetOutput().GetNumberOfPoints(),
        "peak_mib_above_input": (peak - base) / 1024.0,
    }
    for stage, values in times.items():
        result[stage] = statistics.median(values)
    result["total"] = result["accumulation"] + result["confidence"] + result["graph"]
    print(json.dumps(result))


def open_pipe(length, radius, around, along):
    """An open cylinder along the diagonal (1, 1, 1) from the origin: 2 x around x along faces."""
    import numpy as np

    import shapes  # Testing/Python/shapes.py

    d = np.ones(3) / np.sqrt(3)
    u = np.array([1.0, -1.0, 0.0]) / np.sqrt(2)
    v = np.cross(d, u)
    t = np.linspace(0, length, along + 1)
    a = np.linspace(0, 2 * np.pi, around, endpoint=False)
    ring = radius * (np.cos(a)[:, None] * u + np.sin(a)[:, None] * v)
    points = (t[:, None, None] * d + ring[None, :, :]).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(along), np.arange(around), indexing="ij")
    p00 = i * around + j
    p01 = i * around + (j + 1) % around
    p10 = p00 + around
    p11 = p01 + around
    triangles = np.concatenate(
        [np.stack([p00, p01, p11], -1).reshape(-1, 3), np.stack([p00, p11, p10], -1).reshape(-1, 3)]
    )
    return shapes.polydata(points, triangles)


def make_meshes(folder):
    from vtkmodules.vtkFiltersModeling import vtkLinearSubdivisionFilter

    import shapes  # Testing/Python/shapes.py

    meshes = []
    tree = shapes.tree(5.0, 40.0, 3)

    def subdivided(mesh, levels):
        if levels == 0:
            return mesh
        f = vtkLinearSubdivisionFilter()
        f.SetInputData(mesh)
        f.SetNumberOfSubdivisions(levels)
        f.Update()
        return f.GetOutput()

    coarse = shapes.tube_surface(tree, 1.0)
    for levels in range(5):
        meshes.append(("tree, edge 1.0 / %d" % (2**levels), subdivided(coarse, levels)))
    meshes.append(("tree, edge 0.71 / 4", subdivided(shapes.tube_surface(tree, 0.71), 2)))
    # Memory per voxel: few faces, a large grid. A pipe 400 mm long along the
    # diagonal, radius 10 mm, voxels of 1 mm (rays of 15 mm): 22 million voxels.
    diagonal = [((0.0, 0.0, 0.0), (231.0, 231.0, 231.0), 10.0, 10.0)]
    meshes.append(("diagonal pipe, 1 mm voxels", shapes.tube_surface(diagonal, 2.0)))
    # A grid that does not fit: the same pipe 2 m long, 2 million faces, 1.7
    # billion voxels (6.2 GiB of counts alone): held in blocks where rays go.
    meshes.append(("diagonal pipe 2 m, 1 mm voxels", open_pipe(2000.0, 10.0, 160, 6250)))
    paths = []
    for name, mesh in meshes:
        path = os.path.join(folder, "%d.off" % mesh.GetNumberOfPolys())
        shapes.write_off(mesh, path)
        paths.append((name, path, mesh.GetNumberOfPolys()))
    return paths


def cli_time(path):
    """The command line tool end to end (Python start, reading, writing), median of 3."""
    command = [
        sys.executable,
        "-m",
        "centerlinevote",
        path,
        "-o",
        path + ".vtp",
        "-R",
        str(DACC),
        "-q",
    ]
    times = []
    for _ in range(3):
        t = time.perf_counter()
        subprocess.run(command, check=True)
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def plot(rows, path):
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for threads, style in ((1, "o-"), (2, "s--")):
        sel = sorted(
            (r for r in rows if r["threads"] == threads and r["series"] == "subdivided"),
            key=lambda r: r["faces"],
        )
        faces = [r["faces"] for r in sel]
        for stage in ("read", "accumulation", "confidence", "graph"):
            left.plot(
                faces,
                [r[stage] for r in sel],
                style,
                label="%s, %d thread%s" % (stage, threads, "s" * (threads > 1)),
            )
        if threads == 1:
            right.plot(
                faces, [r["peak_mib_above_input"] for r in sel], "o-", label="peak above the input"
            )
    left.set_xscale("log")
    left.set_yscale("log")
    left.set_xlabel("faces")
    left.set_ylabel("seconds (median of %d)" % REPEATS)
    left.set_title("time per stage, same tree and grid")
    left.legend(fontsize=7)
    right.set_xscale("log")
    right.set_xlabel("faces")
    right.set_ylabel("MiB")
    right.set_title("peak memory of the three filters")
    right.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    return True


def main():
    if len(sys.argv) >= 4 and sys.argv[1] == "--worker":
        worker(sys.argv[2], int(sys.argv[3]), *[float(x) for x in sys.argv[4:6]])
        return
    os.makedirs(RESULTS, exist_ok=True)
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        meshes = make_meshes(folder)
        for name, path, faces in meshes:
            extra = ["15", "1"] if name.startswith("diagonal") else []
            for threads in (1, 2):
                if name.startswith("diagonal pipe 2 m") and threads == 2:
                    continue  # one run: it is there for its memory
                out = subprocess.run(
                    [sys.executable, __file__, "--worker", path, str(threads)] + extra,
                    check=True,
                    capture_output=True,
                    text=True,
                ).stdout
                row = json.loads(out.strip().splitlines()[-1])
                row["mesh"] = name
                row["series"] = "subdivided" if name.startswith("tree, edge 1.0") else "other"
                rows.append(row)
                print(
                    "%-22s %8d faces, %d thread(s): read %.3f  acc %.3f  conf %.3f  graph %.3f  total %.3f s  peak +%.0f MiB"
                    % (
                        name,
                        faces,
                        row["threads"],
                        row["read"],
                        row["accumulation"],
                        row["confidence"],
                        row["graph"],
                        row["total"],
                        row["peak_mib_above_input"],
                    ),
                    flush=True,
                )
        target = [p for n, p, f in meshes if n.startswith("tree, edge 0.71")][0]
        cli = cli_time(target)
    with open(os.path.join(RESULTS, "performance.json"), "w") as f:
        json.dump({"rows": rows, "cli_465k": cli}, f, indent=1)
    lines = [
        "# Performance",
        "",
        "`bench/performance/run.py`, on %s (%d cores), VTK's %s backend. Times are medians of %d runs;"
        " the accumulation distance is %g (voxel 1, the tree's trunk radius is 5; the diagonal pipe:"
        " 15 and 1). Peak memory is the process's peak resident size above what it held once the"
        " mesh was read, so it counts the images, the rays and the graph; 'held' is the voxels"
        " the maps hold (all of the grid, or the blocks where rays go when it is over"
        " MaximumNumberOfVoxels)."
        % (os.uname().nodename, os.cpu_count(), rows[0]["backend"], REPEATS, DACC),
        "",
        "| mesh | faces | threads | read s | accumulation s | confidence s | graph s | filters s | voxels | held | rays | peak MiB | bytes/held voxel | process peak MiB |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(
            "| %s | %d | %d | %.3f | %.3f | %.3f | %.3f | %.3f | %d | %d | %d | %.0f | %.1f | %.0f |"
            % (
                r["mesh"],
                r["faces"],
                r["threads"],
                r["read"],
                r["accumulation"],
                r["confidence"],
                r["graph"],
                r["total"],
                r["voxels"],
                r["held_voxels"],
                r["rays"],
                r["peak_mib_above_input"],
                r["peak_mib_above_input"] * 2**20 / r["held_voxels"],
                r["peak_mib"],
            )
        )
    lines += [
        "",
        "Command line tool on the 465 000-face tree, Python start, reading and writing included: "
        "%.2f s (median of 3)." % cli,
    ]
    speedups = []
    for r1 in rows:
        both = [r for r in rows if r["mesh"] == r1["mesh"] and r["threads"] == 2]
        if r1["threads"] == 1 and both:
            r2 = both[0]
            speedups.append(
                "%s: accumulation %.2fx, confidence %.2fx"
                % (
                    r1["mesh"],
                    r1["accumulation"] / r2["accumulation"],
                    r1["confidence"] / r2["confidence"],
                )
            )
    lines += ["", "Speed-up on 2 threads:", ""] + ["- " + s for s in speedups]
    if plot(rows, os.path.join(RESULTS, "performance.png")):
        lines += ["", "![time and memory against faces](performance.png)"]
    with open(os.path.join(RESULTS, "performance.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines[-len(speedups) - 3 :]))


if __name__ == "__main__":
    main()
