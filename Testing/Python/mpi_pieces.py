# SPDX-License-Identifier: BSD-3-Clause
"""The filters on a surface split among MPI processes give the graph of the whole.

    mpiexec -np 2 python3 Testing/Python/mpi_pieces.py

Every process builds the same branching, partial sample (a one-sided scan of a
7-branch tree, so that the accumulation distance estimate and every stage run),
takes its piece of it (several uneven ways of cutting it, one leaving a process
empty) and runs the composite filter (also with its maps held in blocks) and the
three filters chained, with the global controller. Process 0 compares with the whole surface run alone
(controller None): same vertices (to rounding), same edges. A process with a
NaN point must make every process fail with the same message, not hang.
Exits non-zero on any difference.
"""
import sys

from mpi4py import MPI  # noqa: F401  (initialises MPI for VTK's controller)
import numpy as np
from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkParallelCore import vtkMultiProcessController
from vtkmodules.vtkParallelMPI import vtkMPIController

import centerlinevote as cv
import shapes  # Testing/Python

controller = vtkMPIController()
controller.Initialize()
vtkMultiProcessController.SetGlobalController(controller)
rank = controller.GetLocalProcessId()
size = controller.GetNumberOfProcesses()
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print(f"rank {rank}: FAIL {message}", flush=True)


surface = shapes.one_sided(
    shapes.add_noise(shapes.tube_surface(shapes.tree(), 0.7), 0.1), (0, 0, 1)
)
points, triangles = shapes.arrays(surface)
centres = points[triangles].mean(axis=1)


def piece(keep):
    """This process's faces (listed backwards, each from another vertex) and their points."""
    mine = np.roll(triangles[keep][::-1], 1, axis=1)
    used = np.unique(mine)
    remap = np.full(len(points), -1)
    remap[used] = np.arange(len(used))
    return shapes.polydata(points[used], remap[mine])


def composite(mesh, controller, maximum_voxels=None):
    f = cv.vtkCenterlineExtraction()
    f.SetController(controller)
    f.SetInputData(mesh)
    if maximum_voxels:
        f.SetMaximumNumberOfVoxels(maximum_voxels)
    log = cv.ErrorLog(f)
    f.Update()
    composite.image_points = f.GetConfidenceImage().GetNumberOfPoints()
    return f.GetOutput(), log


def three_filters(mesh, controller):
    accumulate = cv.vtkNormalAccumulation()
    vote = cv.vtkAccumulationConfidence()
    graph = cv.vtkGeodesicCenterlineGraph()
    for f in (accumulate, vote, graph):
        f.SetController(controller)
    accumulate.SetInputData(mesh)
    accumulate.SetAccumulationDistance(7.5)
    vote.SetInputConnection(0, accumulate.GetOutputPort())
    vote.SetSurfaceData(mesh)
    graph.SetInputConnection(vote.GetOutputPort())
    graph.SetSurfaceData(mesh)
    graph.Update()
    return graph.GetOutput()


def edges(graph):
    lines = graph.GetLines()
    out = set()
    ids = vtkIdList()
    lines.InitTraversal()
    while lines.GetNextCell(ids):
        for k in range(ids.GetNumberOfIds() - 1):
            a, b = ids.GetId(k), ids.GetId(k + 1)
            out.add((min(a, b), max(a, b)))
    return out


def same_graph(name, got, want, voxel):
    check(
        got.GetNumberOfPoints() == want.GetNumberOfPoints(),
        f"{name}: {got.GetNumberOfPoints()} vertices, alone {want.GetNumberOfPoints()}",
    )
    if got.GetNumberOfPoints() != want.GetNumberOfPoints():
        return
    a = np.array([got.GetPoint(i) for i in range(got.GetNumberOfPoints())])
    b = np.array([want.GetPoint(i) for i in range(want.GetNumberOfPoints())])
    moved = float(np.abs(a - b).max()) / voxel if len(a) else 0.0
    check(moved < 1e-6, f"{name}: vertices differ by {moved:.3g} voxel")
    check(edges(got) == edges(want), f"{name}: the edges differ")
    if rank == 0:
        print(
            f"{name}: {len(a)} vertices, {len(edges(got))} edges, "
            f"largest difference {moved:.2g} voxel",
            flush=True,
        )


# The whole surface, on this process alone.
alone, _ = composite(surface, None)
grid_voxels = composite.image_points
check(alone.GetNumberOfPoints() > 20, "the whole surface gives a graph")
voxel = 7.5 / 8  # the estimate on this sample is about 7.5; differences are tiny anyway
rng = np.random.default_rng(7)
hashed = rng.random(len(triangles))
cuts = {
    "interleaved 70/30": hashed < 0.7 if rank == 0 else hashed >= 0.7,
    "two slabs 80/20": (centres[:, 1] < np.quantile(centres[:, 1], 0.8)) == (rank == 0),
    "all on process 0": np.full(len(triangles), rank == 0),
}
for name, keep in cuts.items():
    mesh = piece(keep)
    graph, log = composite(mesh, controller)
    check(not log.messages, f"{name}: errors {log.messages}")
    if rank == 0:
        same_graph(name, graph, alone, voxel)
    else:
        check(graph.GetNumberOfPoints() == 0, f"{name}: process {rank} hands out no graph")

# The grid held in blocks (a limit just under its size: this compact tree touches
# most of its blocks): the blocks any process needs
# are held by all, and the graph is still the whole surface's.
graph, log = composite(piece(cuts["interleaved 70/30"]), controller, grid_voxels - 1)
check(not log.messages, f"blocks: errors {log.messages}")
if rank == 0:
    same_graph("interleaved 70/30, maps in blocks", graph, alone, voxel)

# The three filters chained, with the global controller they take by default.
mine = three_filters(
    piece(cuts["interleaved 70/30"]), vtkMultiProcessController.GetGlobalController()
)
if rank == 0:
    same_graph("three filters, interleaved", mine, three_filters(surface, None), voxel)

# A NaN on one process only: every process fails with the message, none hangs.
bad = piece(hashed < 0.5 if rank == 0 else hashed >= 0.5)
if rank == size - 1:
    bad.GetPoints().SetPoint(0, float("nan"), 0.0, 0.0)
graph, log = composite(bad, controller)
check("non-finite" in " ".join(log.messages), f"NaN on the last process: errors {log.messages}")
check(graph.GetNumberOfPoints() == 0, "NaN: empty output")

print(f"rank {rank}: {'FAILED' if failures else 'ok'}", flush=True)
controller.Barrier()
sys.exit(1 if failures else 0)
