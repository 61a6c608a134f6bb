#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""MPI benchmark: time and peak memory per process for 1 and 2 processes.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/parallel/run.py [--forest]

The largest mesh of bench/performance (the branching tree contoured at edge 1.0 and
subdivided to 3.7 million faces) is cut into slabs along its height, one per
process, with as many faces each, as a distributed reader would hand them out; each
process reads its slab (not timed) and runs the three filters on one thread, with
the global MPI controller. Times are the slowest process's, medians of 3 runs; peak
memory is each process's peak resident size above what it held once its slab was
read. For comparison, one process on two threads. Needs mpiexec (openmpi-bin) and
mpi4py. Writes bench/results/parallel.md and parallel.json.

`--forest`: a synthetic forest plot instead, 100 trees (a trunk of radius 1 that
splits twice, lying in a wide flat box 300 x 300 x 2, each turned at random), cut
into slabs along x for 1, 2, 4 and 8 processes of one thread (oversubscribed on
this machine: time is not the point, memory is). Reports the maps' memory per
process (the arrays of the accumulation and confidence images, as held: each
process holds the blocks its own rays cross) beside the peak. Writes
bench/results/parallel-forest.md and parallel-forest.json.

Both report the bytes each process sends, as OpenMPI's monitoring component
counts them (point to point and inside collectives: `--mca pml_monitoring_enable
2`), over the whole run divided by the pipeline's runs (the first and REPEATS
timed ones).
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def _performance():
    """bench/performance/run.py, for its pipeline and memory helpers."""
    import importlib.util

    spec = importlib.util.spec_from_file_location(
        "performance_run", os.path.join(HERE, "..", "performance", "run.py")
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


_PERFORMANCE = _performance()
status_kib = _PERFORMANCE.status_kib
three_filters = _PERFORMANCE.three_filters
RESULTS = os.path.join(HERE, "..", "results")
DACC = 8.0
FOREST_DACC, FOREST_VOXEL = 1.5, 0.25
REPEATS = 3


def worker(folder, threads, dacc, voxel):
    from mpi4py import MPI
    from vtkmodules.vtkCommonCore import vtkSMPTools
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    from vtkmodules.vtkParallelCore import vtkMultiProcessController
    from vtkmodules.vtkParallelMPI import vtkMPIController

    comm = MPI.COMM_WORLD
    controller = vtkMPIController()
    controller.Initialize()
    vtkMultiProcessController.SetGlobalController(controller)
    rank, size = comm.Get_rank(), comm.Get_size()
    vtkSMPTools.Initialize(threads)
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(folder, "%d-of-%d.vtp" % (rank, size)))
    reader.Update()
    surface = reader.GetOutput()
    base = status_kib("VmRSS")
    accumulate, vote, graph = three_filters(surface, dacc, voxel)
    graph.Update()
    peak = status_kib("VmHWM")
    times = {"accumulation": [], "confidence": [], "graph": []}

    def timed(algorithm):
        comm.Barrier()
        t = time.perf_counter()
        algorithm.Update()
        comm.Barrier()
        return time.perf_counter() - t

    for _ in range(REPEATS):
        accumulate.Modified()
        times["accumulation"].append(timed(accumulate))
        times["confidence"].append(timed(vote))
        times["graph"].append(timed(graph))
    image = accumulate.GetOutput()
    dims = image.GetDimensions()
    blocks = image.GetFieldData().GetAbstractArray("AccumulationBlocks")
    held = (
        image.GetFieldData().GetAbstractArray("Accumulation").GetNumberOfTuples() if blocks else 0
    )
    per_block = held // blocks.GetNumberOfTuples() if blocks and blocks.GetNumberOfTuples() else 0

    def held_kib(*images):
        """KiB of the images' arrays, each once (the confidence passes the accumulation's on)."""
        arrays = {}
        for data in images:
            for attributes in (data.GetFieldData(), data.GetPointData()):
                for k in range(attributes.GetNumberOfArrays()):
                    array = attributes.GetAbstractArray(k)
                    arrays[array.__this__] = array.GetActualMemorySize()
        return sum(arrays.values())

    row = {
        "rank": rank,
        "faces": surface.GetNumberOfPolys(),
        "rays": image.GetFieldData().GetAbstractArray("RayAlongNormal").GetNumberOfTuples(),
        "voxels": dims[0] * dims[1] * dims[2],
        "voxels_held": held if blocks else dims[0] * dims[1] * dims[2],
        "peak_mib_above_input": (peak - base) / 1024.0,
        "peak_mib": peak / 1024.0,
        "graph_vertices": graph.GetOutput().GetNumberOfPoints(),
        "graph_edges": graph.GetOutput().GetNumberOfLines(),
        "maps_mib": held_kib(image, vote.GetOutput()) / 1024.0,
    }
    for stage, values in times.items():
        row[stage] = statistics.median(values)
    # How many of the blocks held are held by more than one process (the halo).
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy

    every = comm.gather(vtk_to_numpy(blocks) if blocks else None, root=0)
    rows = comm.gather(row, root=0)
    if rank == 0:
        if all(b is not None for b in every):
            rows[0]["distinct_voxels"] = int(len(np.unique(np.concatenate(every)))) * per_block
        print(json.dumps(rows))


def _shapes():
    sys.path.insert(
        0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Testing", "Python")
    )
    import shapes  # the test shapes (Testing/Python/shapes.py)

    return shapes


def tree_mesh():
    """The largest mesh of bench/performance: (points, triangles), cut along y."""
    from vtkmodules.vtkFiltersModeling import vtkLinearSubdivisionFilter

    shapes = _shapes()
    f = vtkLinearSubdivisionFilter()
    f.SetInputData(shapes.tube_surface(shapes.tree(5.0, 40.0, 3), 1.0))
    f.SetNumberOfSubdivisions(4)
    f.Update()
    points, triangles = shapes.arrays(f.GetOutput())
    return points, triangles, 1


def forest_mesh(trees=100, spacing=30.0, seed=3):
    """A forest plot: `trees` copies of one tree on a square grid, each turned about z."""
    import numpy as np

    shapes = _shapes()
    points, triangles = shapes.arrays(shapes.tube_surface(shapes.tree(1.0, 10.0, 2), 0.5))
    points = points - points.mean(axis=0)
    rng = np.random.default_rng(seed)
    side = int(round(np.sqrt(trees)))
    all_points, all_triangles = [], []
    for k in range(side * side):
        a = rng.uniform(0, 2 * np.pi)
        turn = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
        shift = np.array([spacing * (k % side), spacing * (k // side), 0.0])
        all_triangles.append(triangles + sum(len(p) for p in all_points))
        all_points.append(points @ turn.T + shift)
    return np.concatenate(all_points), np.concatenate(all_triangles), 0


def make_pieces(folder, mesh, sizes):
    """Slabs of equal face counts along the mesh's axis `cut`, for each number of processes."""
    import numpy as np
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

    shapes = _shapes()
    points, triangles, cut = mesh
    order = np.argsort(points[triangles].mean(axis=1)[:, cut], kind="stable")
    for size in sizes:
        for rank, part in enumerate(np.array_split(order, size)):
            mine = triangles[np.sort(part)]
            used = np.unique(mine)
            remap = np.full(len(points), -1)
            remap[used] = np.arange(len(used))
            w = vtkXMLPolyDataWriter()
            w.SetInputData(shapes.polydata(points[used], remap[mine]))
            w.SetFileName(os.path.join(folder, "%d-of-%d.vtp" % (rank, size)))
            w.SetDataModeToAppended()
            w.Write()
    return len(triangles)


def main():
    if len(sys.argv) == 6 and sys.argv[1] == "--worker":
        worker(sys.argv[2], int(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5]))
        return
    forest = "--forest" in sys.argv[1:]
    if forest:
        name, dacc, voxel = "parallel-forest", FOREST_DACC, FOREST_VOXEL
        configurations = ((1, 1), (2, 1), (4, 1), (8, 1))
    else:
        name, dacc, voxel = "parallel", DACC, 0.0
        configurations = ((1, 1), (1, 2), (2, 1))
    env = dict(
        os.environ,
        OMPI_ALLOW_RUN_AS_ROOT="1",
        OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
        OMPI_MCA_rmaps_base_oversubscribe="1",
        # One process may run two threads: do not pin it to one core.
        OMPI_MCA_hwloc_base_binding_policy="none",
    )
    runs = []

    def sent_mib(folder, processes):
        """Per process, MiB sent point to point and in collectives, per run (OpenMPI
        monitoring: its E lines are explicit sends, its I lines those inside collectives)."""
        sent = []
        for rank in range(processes):
            total = {"E": 0, "I": 0}
            with open(os.path.join(folder, "traffic.%d.prof" % rank)) as f:
                for line in f:
                    fields = line.split("\t")
                    if fields[0] in total:
                        total[fields[0]] += int(fields[3].split()[0])
            runs = (REPEATS + 1) * 2**20
            sent.append((total["E"] / runs, total["I"] / runs))
        return sent

    with tempfile.TemporaryDirectory() as folder:
        faces = make_pieces(
            folder,
            forest_mesh() if forest else tree_mesh(),
            sorted({p for p, _ in configurations}),
        )
        for processes, threads in configurations:
            out = subprocess.run(
                [
                    "mpiexec",
                    "-n",
                    str(processes),
                    "--mca",
                    "pml_monitoring_enable",
                    "2",
                    "--mca",
                    "pml_monitoring_enable_output",
                    "3",
                    "--mca",
                    "pml_monitoring_filename",
                    os.path.join(folder, "traffic"),
                    sys.executable,
                    __file__,
                    "--worker",
                    folder,
                    str(threads),
                    str(dacc),
                    str(voxel),
                ],
                check=True,
                capture_output=True,
                text=True,
                env=env,
            ).stdout
            ranks = json.loads(out.strip().splitlines()[-1])
            for r, (pairs, collectives) in zip(ranks, sent_mib(folder, processes)):
                r["sent_mib"] = pairs + collectives
                r["sent_pairs_mib"], r["sent_collectives_mib"] = pairs, collectives
            run = {"processes": processes, "threads": threads, "ranks": ranks}
            for stage in ("accumulation", "confidence", "graph"):
                run[stage] = max(r[stage] for r in ranks)
            run["total"] = run["accumulation"] + run["confidence"] + run["graph"]
            runs.append(run)
            print(
                "%d process(es) x %d thread(s): acc %.3f  conf %.3f  graph %.3f  total %.3f s; peak per process %s MiB; maps %s MiB; sent %s MiB"
                % (
                    processes,
                    threads,
                    run["accumulation"],
                    run["confidence"],
                    run["graph"],
                    run["total"],
                    ", ".join("+%.0f" % r["peak_mib_above_input"] for r in ranks),
                    ", ".join("%.1f" % r["maps_mib"] for r in ranks),
                    ", ".join("%.1f" % r["sent_mib"] for r in ranks),
                ),
                flush=True,
            )
    one = runs[0]
    graphs = {(r["ranks"][0]["graph_vertices"], r["ranks"][0]["graph_edges"]) for r in runs}
    os.makedirs(RESULTS, exist_ok=True)
    with open(os.path.join(RESULTS, name + ".json"), "w") as f:
        json.dump({"faces": faces, "runs": runs}, f, indent=1)
    shape = (
        "a synthetic forest plot of 100 trees (trunk radius 1), %d faces, cut into slabs along x"
        if forest
        else "the %d-face tree of bench/performance, cut into slabs along its height"
    ) % faces
    lines = [
        "# Parallel (MPI)" + (": a forest plot" if forest else ""),
        "",
        "`bench/parallel/run.py%s`, on %s (%d cores): %s, of equal face counts, one per process; "
        "accumulation distance %g (voxel %g). Times are the slowest process's, medians of %d "
        "runs; peak memory is each process's peak resident size above what it held once its slab "
        "was read; maps: the accumulation and confidence images' arrays as each process holds "
        "them (the blocks its own rays cross); sent: the MiB each process sends for one run "
        "of the three filters, point to point + inside collectives (OpenMPI's monitoring). "
        "%s (%s vertices and edges)."
        % (
            " --forest" if forest else "",
            os.uname().nodename,
            os.cpu_count(),
            shape,
            dacc,
            voxel or dacc / 8,
            REPEATS,
            "Every run gives the same graph" if len(graphs) == 1 else "The graphs differ",
            ", ".join("%d / %d" % g for g in sorted(graphs)),
        ),
        "",
        "| processes x threads | faces per process | rays per process | voxels held per process | "
        "accumulation s | confidence s | graph s | filters s | speed-up | peak MiB per process | "
        "maps MiB per process | MiB sent per process | voxels held together / distinct |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for run in runs:
        ranks = run["ranks"]
        lines.append(
            "| %d x %d | %s | %s | %s | %.3f | %.3f | %.3f | %.3f | %.2fx | %s | %s | %s | %s |"
            % (
                run["processes"],
                run["threads"],
                " / ".join(str(r["faces"]) for r in ranks),
                " / ".join(str(r["rays"]) for r in ranks),
                " / ".join(str(r["voxels_held"]) for r in ranks),
                run["accumulation"],
                run["confidence"],
                run["graph"],
                run["total"],
                one["total"] / run["total"],
                " / ".join("%.0f" % r["peak_mib_above_input"] for r in ranks),
                " / ".join("%.1f" % r["maps_mib"] for r in ranks),
                " / ".join(
                    "%.1f + %.1f" % (r["sent_pairs_mib"], r["sent_collectives_mib"]) for r in ranks
                ),
                (
                    "%.3f" % (sum(r["voxels_held"] for r in ranks) / ranks[0]["distinct_voxels"])
                    if "distinct_voxels" in ranks[0]
                    else "(whole)"
                ),
            )
        )
    with open(os.path.join(RESULTS, name + ".md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
