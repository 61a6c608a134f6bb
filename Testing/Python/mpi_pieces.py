# SPDX-License-Identifier: BSD-3-Clause
"""The filters on a surface split among MPI processes give the graph of the whole.

    mpiexec -np 2 python3 Testing/Python/mpi_pieces.py   (or -np 3)

Every process builds the same branching, partial sample (a one-sided scan of a
7-branch tree, so that the accumulation distance estimate and every stage run),
takes its piece of it (several uneven ways of cutting it, one leaving a process
empty) and runs the composite filter (also with a lower voxel limit) and the
three filters chained, with the global controller. Process 0 compares with the
whole surface run alone (controller None): same vertices (to rounding), same
edges. The maps are distributed: each process holds the blocks its own rays
cross, no more (on slabs, less than the whole), with the values one process
alone finds there, and vtkExtractAccumulationMaps gives each process its piece of
them as point data. A process with a NaN point must make every process fail
with the same message, not hang. Exits non-zero on any difference.
"""
import sys

from mpi4py import MPI  # (also initialises MPI for VTK's controller)
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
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
    composite.image = f.GetConfidenceImage()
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


def held(image):
    """The blocks an image holds and its maps there (field data), or None if held whole."""
    fields = image.GetFieldData()
    if not fields.GetArray("AccumulationBlocks"):
        return None
    return {
        name: vtk_to_numpy(fields.GetArray(name)).reshape(-1)
        for name in ("AccumulationBlocks", "Accumulation", "Confidence", "Radius")
    }


def distributed(name, image, whole):
    """Each process holds the blocks its rays cross, with the values alone gives there."""
    mine = held(image)
    check(mine is not None, f"{name}: under MPI the maps are held in blocks")
    if mine is None:
        return
    blocks = mine["AccumulationBlocks"]
    every = MPI.COMM_WORLD.allgather(blocks)
    union = np.unique(np.concatenate(every))
    check(
        np.array_equal(union, whole["AccumulationBlocks"]),
        f"{name}: the processes' blocks together are {len(union)}, alone "
        f"{len(whole['AccumulationBlocks'])}",
    )
    at = np.searchsorted(whole["AccumulationBlocks"], blocks)
    found = at < len(whole["AccumulationBlocks"])
    found[found] = whole["AccumulationBlocks"][at[found]] == blocks[found]
    check(found.all(), f"{name}: process {rank} holds blocks alone holds not")
    if not found.all():
        return
    per = len(whole["Accumulation"]) // len(whole["AccumulationBlocks"])  # voxels a block
    slots = (at[:, None] * per + np.arange(per)).reshape(-1)
    for array, tolerance in (("Accumulation", 0), ("Confidence", 0), ("Radius", 1e-5)):
        got, want = mine[array].astype(float), whole[array][slots].astype(float)
        worst = float(np.abs(got - want).max()) if len(got) else 0.0
        check(
            worst <= tolerance * max(1.0, float(np.abs(want).max(initial=0))),
            f"{name}: {array} differs from alone's by {worst:.3g} on process {rank}",
        )
    if rank == 0:
        print(
            f"{name}: blocks held per process {[len(b) for b in every]}, " f"all {len(union)}",
            flush=True,
        )
    distributed.counts = [len(b) for b in every], len(union)


def pieces_of_maps(name, image, alone_image):
    """vtkExtractAccumulationMaps under MPI: each process gives the piece of the grid
    the pipeline asks of it (UpdatePiece), from the blocks every process holds; the
    pieces cover the grid and hold the maps alone gives there."""
    f = cv.vtkExtractAccumulationMaps()
    f.SetController(controller)
    f.SetInputData(image)
    log = cv.ErrorLog(f)
    f.UpdatePiece(rank, size, 0)
    check(not log.messages, f"{name}, maps as pieces: errors {log.messages}")
    out = f.GetOutput()
    extent = out.GetExtent()
    counts = MPI.COMM_WORLD.allgather(out.GetNumberOfPoints())
    dims = alone_image.GetDimensions()
    covered = np.zeros(dims[::-1], bool)
    for e in MPI.COMM_WORLD.allgather(extent):
        covered[e[4] : e[5] + 1, e[2] : e[3] + 1, e[0] : e[1] + 1] = True
    # (Image pieces share the points on their boundaries, as VTK cuts them.)
    check(
        covered.all() and min(counts) > 0 and sum(counts) < 1.1 * covered.size,
        f"{name}, maps as pieces: {counts} voxels, the grid {covered.size}, "
        f"{int(covered.sum())} covered",
    )
    for array, tolerance in (("Accumulation", 0), ("Confidence", 0), ("Radius", 1e-5)):
        got = out.GetPointData().GetArray(array)
        check(got is not None, f"{name}, maps as pieces: no {array}")
        if got is None:
            continue
        want = vtk_to_numpy(alone_image.GetPointData().GetArray(array)).reshape(
            dims[2], dims[1], dims[0]
        )[extent[4] : extent[5] + 1, extent[2] : extent[3] + 1, extent[0] : extent[1] + 1]
        got = vtk_to_numpy(got).reshape(want.shape).astype(float)
        worst = float(np.abs(got - want).max()) if got.size else 0.0
        check(
            worst <= tolerance * max(1.0, float(np.abs(want).max(initial=0))),
            f"{name}, maps as pieces: {array} differs from alone's by {worst:.3g} on {rank}",
        )
    if rank == 0:
        print(f"{name}: maps as pieces of {counts} voxels", flush=True)


# The whole surface, on this process alone (held whole, and in blocks).
alone, _ = composite(surface, None)
alone_image = composite.image
grid_voxels = composite.image.GetNumberOfPoints()
check(alone.GetNumberOfPoints() > 20, "the whole surface gives a graph")
_, _ = composite(surface, None, grid_voxels - 1)
whole = held(composite.image)
check(whole is not None, "alone, with a limit under the grid's size, the maps are in blocks")
voxel = 7.5 / 8  # the estimate on this sample is about 7.5; differences are tiny anyway
rng = np.random.default_rng(7)
hashed = rng.random(len(triangles))
# Uneven shares (70/30 for 2 processes, 50/30/20 for 3, ...): rank r takes
# the share between bounds[r] and bounds[r + 1], interleaved or as a slab along y.
shares = np.array([0.7, 0.3] if size == 2 else [2.0**-r for r in range(size)])
bounds = np.concatenate([[0.0], np.cumsum(shares / shares.sum())])
bounds[-1] = 1.0 + 1e-9
along_y = (np.argsort(np.argsort(centres[:, 1])) + 0.5) / len(centres)  # ranks in [0, 1)
cuts = {
    "interleaved, uneven": (hashed >= bounds[rank]) & (hashed < bounds[rank + 1]),
    "slabs along y, uneven": (along_y >= bounds[rank]) & (along_y < bounds[rank + 1]),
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
    pieces_of_maps(name, composite.image, alone_image)
    if whole is not None:
        distributed(name, composite.image, whole)
        if name.startswith("slabs"):
            # A slab's rays cross its own blocks and a halo: not all of them.
            per, union = distributed.counts
            check(max(per) < union, f"{name}: a process holds every block ({per} of {union})")

# A voxel limit at the grid's size (held whole alone) is not a limit on the
# blocks under MPI (always held in blocks there): a thin straight tube, cut in
# slabs, at the limit of its grid gives its graph with no error.
tube = shapes.tube_surface([((0.0, 0.0, 0.0), (20.0, 0.0, 0.0), 1.0, 1.0)], 0.25)
tube_alone, _ = composite(tube, None)
tube_voxels = composite.image.GetNumberOfPoints()
tube_points, tube_triangles = shapes.arrays(tube)
mine = tube_triangles[
    np.array_split(np.argsort(tube_points[tube_triangles].mean(axis=1)[:, 0]), size)[rank]
]
used = np.unique(mine)
remap = np.full(len(tube_points), -1)
remap[used] = np.arange(len(used))
graph, log = composite(shapes.polydata(tube_points[used], remap[mine]), controller, tube_voxels)
check(not log.messages, f"tube, limit at the grid's size: errors {log.messages}")
check(held(composite.image) is not None, "tube under MPI: held in blocks")
if rank == 0:
    same_graph("tube, limit at the grid's size", graph, tube_alone, 0.25)

# An open tube (its caps cut off) with its faces dealt at random among the
# processes: its rims are the loops of the surface's boundary edges, which every
# piece has only in part, among the seams between pieces. The ends are at the
# rims' centres, as alone.
tube = shapes.tube_surface([((-5.0, 0.0, 0.0), (25.0, 0.0, 0.0), 1.0, 1.0)], 0.25)
tube_points, tube_triangles = shapes.arrays(tube)
x = tube_points[tube_triangles].mean(axis=1)[:, 0]
tube_triangles = tube_triangles[(x > 0.0) & (x < 20.0)]
used = np.unique(tube_triangles)
remap = np.full(len(tube_points), -1)
remap[used] = np.arange(len(used))
tube_points, tube_triangles = tube_points[used], remap[tube_triangles]
open_alone, _ = composite(shapes.polydata(tube_points, tube_triangles), None)
dealt = np.random.default_rng(3).integers(0, size, len(tube_triangles)) == rank
used = np.unique(tube_triangles[dealt])
remap = np.full(len(tube_points), -1)
remap[used] = np.arange(len(used))
graph, log = composite(shapes.polydata(tube_points[used], remap[tube_triangles[dealt]]), controller)
check(not log.messages, f"open tube: errors {log.messages}")
if rank == 0:
    same_graph("open tube, faces dealt at random", graph, open_alone, 0.25)
    ends = np.array([open_alone.GetPoint(i) for i in range(open_alone.GetNumberOfPoints())])
    for rim in (0.0, 20.0):
        nearest = np.linalg.norm(ends - [rim, 0.0, 0.0], axis=1).min()
        check(nearest < 0.05, f"open tube: no end within 0.05 radius of the rim at x = {rim}")

# A lower voxel limit (just under the grid's size) changes nothing under MPI.
graph, log = composite(piece(cuts["interleaved, uneven"]), controller, grid_voxels - 1)
check(not log.messages, f"limit under the grid: errors {log.messages}")
if rank == 0:
    same_graph("interleaved, limit under the grid", graph, alone, voxel)

# The three filters chained, with the global controller they take by default.
mine = three_filters(
    piece(cuts["interleaved, uneven"]), vtkMultiProcessController.GetGlobalController()
)
if rank == 0:
    same_graph("three filters, interleaved", mine, three_filters(surface, None), voxel)

# An accumulation made by each process alone (its grid held whole, not its
# blocks) is refused by the vote under MPI, on every process, with no hang.
mesh = piece(cuts["interleaved, uneven"])
alone_accumulation = cv.vtkNormalAccumulation()
alone_accumulation.SetController(None)
alone_accumulation.SetInputData(mesh)
alone_accumulation.SetAccumulationDistance(7.5)
vote = cv.vtkAccumulationConfidence()
vote.SetController(controller)
vote.SetInputConnection(alone_accumulation.GetOutputPort())
vote.SetSurfaceData(mesh)
log = cv.ErrorLog(vote)
vote.Update()
check(
    "holds its whole grid" in " ".join(log.messages),
    f"a whole grid under MPI: errors {log.messages}",
)
check(vote.GetOutput().GetNumberOfPoints() == 0, "a whole grid under MPI: empty output")

# A NaN on one process only: every process fails with the message, none hangs.
bad = piece(cuts["interleaved, uneven"])
if rank == size - 1:
    bad.GetPoints().SetPoint(0, float("nan"), 0.0, 0.0)
graph, log = composite(bad, controller)
check("non-finite" in " ".join(log.messages), f"NaN on the last process: errors {log.messages}")
check(graph.GetNumberOfPoints() == 0, "NaN: empty output")

print(f"rank {rank}: {'FAILED' if failures else 'ok'}", flush=True)
controller.Barrier()
sys.exit(1 if failures else 0)
