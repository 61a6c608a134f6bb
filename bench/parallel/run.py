#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""MPI benchmark: time and peak memory per process for 1 and 2 processes.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/parallel/run.py

The largest mesh of bench/performance (the branching tree contoured at edge 1.0 and
subdivided to 3.7 million faces) is cut into slabs along its height, one per
process, with as many faces each, as a distributed reader would hand them out; each
process reads its slab (not timed) and runs the three filters on one thread, with
the global MPI controller. Times are the slowest process's, medians of 3 runs; peak
memory is each process's peak resident size above what it held once its slab was
read. For comparison, one process on two threads. Needs mpiexec (openmpi-bin) and
mpi4py. Writes bench/results/parallel.md and parallel.json.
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
REPEATS = 3


def worker(folder, threads):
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
    accumulate, vote, graph = three_filters(surface, DACC)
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
    row = {
        "rank": rank,
        "faces": surface.GetNumberOfPolys(),
        "rays": image.GetFieldData().GetAbstractArray("RayAlongNormal").GetNumberOfTuples(),
        "voxels": dims[0] * dims[1] * dims[2],
        "peak_mib_above_input": (peak - base) / 1024.0,
        "peak_mib": peak / 1024.0,
        "graph_vertices": graph.GetOutput().GetNumberOfPoints(),
    }
    for stage, values in times.items():
        row[stage] = statistics.median(values)
    rows = comm.gather(row, root=0)
    if rank == 0:
        print(json.dumps(rows))


def make_pieces(folder):
    import numpy as np
    from vtkmodules.vtkFiltersModeling import vtkLinearSubdivisionFilter
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

    sys.path.insert(
        0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Testing", "Python")
    )
    import shapes  # the test shapes (Testing/Python/shapes.py)

    f = vtkLinearSubdivisionFilter()
    f.SetInputData(shapes.tube_surface(shapes.tree(5.0, 40.0, 3), 1.0))
    f.SetNumberOfSubdivisions(4)
    f.Update()
    points, triangles = shapes.arrays(f.GetOutput())
    order = np.argsort(points[triangles].mean(axis=1)[:, 1], kind="stable")
    for size in (1, 2):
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
    if len(sys.argv) == 4 and sys.argv[1] == "--worker":
        worker(sys.argv[2], int(sys.argv[3]))
        return
    env = dict(
        os.environ,
        OMPI_ALLOW_RUN_AS_ROOT="1",
        OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
        OMPI_MCA_rmaps_base_oversubscribe="1",
        # One process may run two threads: do not pin it to one core.
        OMPI_MCA_hwloc_base_binding_policy="none",
    )
    runs = []
    with tempfile.TemporaryDirectory() as folder:
        faces = make_pieces(folder)
        for processes, threads in ((1, 1), (1, 2), (2, 1)):
            out = subprocess.run(
                [
                    "mpiexec",
                    "-n",
                    str(processes),
                    sys.executable,
                    __file__,
                    "--worker",
                    folder,
                    str(threads),
                ],
                check=True,
                capture_output=True,
                text=True,
                env=env,
            ).stdout
            ranks = json.loads(out.strip().splitlines()[-1])
            run = {"processes": processes, "threads": threads, "ranks": ranks}
            for stage in ("accumulation", "confidence", "graph"):
                run[stage] = max(r[stage] for r in ranks)
            run["total"] = run["accumulation"] + run["confidence"] + run["graph"]
            runs.append(run)
            print(
                "%d process(es) x %d thread(s): acc %.3f  conf %.3f  graph %.3f  total %.3f s; peak per process %s MiB"
                % (
                    processes,
                    threads,
                    run["accumulation"],
                    run["confidence"],
                    run["graph"],
                    run["total"],
                    ", ".join("+%.0f" % r["peak_mib_above_input"] for r in ranks),
                ),
                flush=True,
            )
    one = runs[0]
    vertices = {r["ranks"][0]["graph_vertices"] for r in runs}
    os.makedirs(RESULTS, exist_ok=True)
    with open(os.path.join(RESULTS, "parallel.json"), "w") as f:
        json.dump({"faces": faces, "runs": runs}, f, indent=1)
    lines = [
        "# Parallel (MPI)",
        "",
        "`bench/parallel/run.py`, on %s (%d cores): the %d-face tree of bench/performance, cut into "
        "slabs of equal face counts, one per process; accumulation distance %g (voxel 1). Times are "
        "the slowest process's, medians of %d runs; peak memory is each process's peak resident size "
        "above what it held once its slab was read. Every run gives the same graph (%s vertices)."
        % (
            os.uname().nodename,
            os.cpu_count(),
            faces,
            DACC,
            REPEATS,
            " = ".join(str(v) for v in sorted(vertices)),
        ),
        "",
        "| processes x threads | faces per process | rays per process | voxels per process | "
        "accumulation s | confidence s | graph s | filters s | speed-up | peak MiB per process |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for run in runs:
        ranks = run["ranks"]
        lines.append(
            "| %d x %d | %s | %s | %d | %.3f | %.3f | %.3f | %.3f | %.2fx | %s |"
            % (
                run["processes"],
                run["threads"],
                " / ".join(str(r["faces"]) for r in ranks),
                " / ".join(str(r["rays"]) for r in ranks),
                ranks[0]["voxels"],
                run["accumulation"],
                run["confidence"],
                run["graph"],
                run["total"],
                one["total"] / run["total"],
                " / ".join("%.0f" % r["peak_mib_above_input"] for r in ranks),
            )
        )
    with open(os.path.join(RESULTS, "parallel.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
