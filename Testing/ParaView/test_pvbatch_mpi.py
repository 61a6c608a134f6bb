# SPDX-License-Identifier: BSD-3-Clause
"""The plugin in ParaView's parallel engine: pvbatch on 2 MPI processes.

usage: mpiexec -n 2 pvbatch --force-offscreen-rendering test_pvbatch_mpi.py PLUGIN SAMPLE BASELINE

The sample is cut unevenly among the processes (a Programmable Source: 70% of the
faces, interleaved, on process 0; the rest, listed backwards, on process 1), and
also read by the OFF reader (all of it on process 0), and spread by ParaView's
Redistribute DataSet. All must give the graph of
the whole surface on one process (Testing/Data's baseline), through the composite
and through the three filters. Fails (non-zero exit) when a check fails.
"""
import builtins
import math
import sys

from paraview.simple import *  # noqa: F403
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

plugin, sample, baseline = sys.argv[1:4]
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what, flush=True)
    if not condition:
        failures.append(what)


LoadPlugin(plugin, remote=False, ns=globals())
processes = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
check(processes == 2, "pvbatch runs 2 processes (got %d)" % processes)

# Each process reads the file and keeps its own, uneven, share of the faces.
PIECE_SCRIPT = (
    r"""
import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray
from vtkmodules.vtkParallelCore import vtkMultiProcessController
controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId()
words = [line.split('#')[0].split() for line in open(%r)]
words = [w for w in words if w][1:]
n_points, n_faces = int(words[0][0]), int(words[0][1])
points = np.array(words[1:1 + n_points], dtype=float)
faces = np.array([w[1:4] for w in words[1 + n_points:1 + n_points + n_faces]], dtype=np.int64)
share = (np.arange(n_faces) * 2654435761 %% 100) < 70
mine = faces[share] if rank == 0 else faces[~share][::-1]
used = np.unique(mine)
remap = np.full(n_points, -1)
remap[used] = np.arange(len(used))
out = self.GetPolyDataOutput()
p = vtkPoints()
p.SetData(numpy_support.numpy_to_vtk(points[used], deep=True))
out.SetPoints(p)
cells = vtkCellArray()
cells.SetData(numpy_support.numpy_to_vtkIdTypeArray(np.arange(0, 3 * len(mine) + 1, 3, dtype=np.int64), deep=True),
              numpy_support.numpy_to_vtkIdTypeArray(remap[mine].ravel().astype(np.int64), deep=True))
out.SetPolys(cells)
"""
    % sample
)
pieces = ProgrammableSource(
    OutputDataSetType="vtkPolyData",
    Script=PIECE_SCRIPT,
    ScriptRequestInformation="""
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm
self.GetExecutive().GetOutputInformation(0).Set(vtkAlgorithm.CAN_HANDLE_PIECE_REQUEST(), 1)
""",
)
whole = servermanager.Fetch(pieces)
check(
    whole.GetNumberOfPolys() == 12542,
    "the pieces hold the 12542 faces (got %d)" % whole.GetNumberOfPolys(),
)
counts = servermanager.Fetch(ProcessIdScalars(Input=pieces))
ranks = counts.GetPointData().GetArray("ProcessId")
on_zero = builtins.sum(1 for i in range(ranks.GetNumberOfTuples()) if ranks.GetValue(i) == 0)
check(
    0 < ranks.GetNumberOfTuples() - on_zero < on_zero,
    "the cut is uneven: %d points on process 0, %d on 1"
    % (on_zero, ranks.GetNumberOfTuples() - on_zero),
)

reader = vtkXMLPolyDataReader()
reader.SetFileName(baseline)
reader.Update()
expected = reader.GetOutput()


def same_as_baseline(graph, what):
    n = graph.GetNumberOfPoints()
    worst = (
        builtins.max(
            (math.dist(expected.GetPoint(i), graph.GetPoint(i)) for i in range(n)), default=math.inf
        )
        if n == expected.GetNumberOfPoints()
        else math.inf
    )
    check(
        worst < 1e-6,
        "%s: the graph of the whole surface (%d vertices, %d expected, largest difference %.2g)"
        % (what, n, expected.GetNumberOfPoints(), worst),
    )


same_as_baseline(
    servermanager.Fetch(CenterlineExtraction(Input=pieces, AccumulationDistance=8.0)),
    "composite on the uneven pieces",
)
accumulation = NormalAccumulation(Input=pieces, AccumulationDistance=8.0)
confidence = AccumulationConfidence(Input=accumulation, Surface=pieces)
same_as_baseline(
    servermanager.Fetch(GeodesicCenterlineGraph(Input=confidence, Surface=pieces)),
    "three filters on the uneven pieces",
)
# The maps as pieces (on the parallel server the grid is held in blocks, in field
# data): Extract Accumulation Maps gives each process its piece of the grid, with
# the axes' confidence, whichever process holds their blocks.
maps = ExtractAccumulationMaps(Input=confidence)
maps.UpdatePipeline()
info = maps.GetDataInformation()
grid = confidence.GetDataInformation().GetExtent()
grid_points = (grid[1] - grid[0] + 1) * (grid[3] - grid[2] + 1) * (grid[5] - grid[4] + 1)
check(
    grid_points <= info.GetNumberOfPoints() < 1.1 * grid_points,
    "Extract Accumulation Maps: the pieces hold the grid's %d voxels (got %d, boundaries shared)"
    % (grid_points, info.GetNumberOfPoints()),
)
check(
    maps.PointData["Confidence"].GetRange()[1] > 0.9,
    "Extract Accumulation Maps: the axes are confident (largest %.2f)"
    % maps.PointData["Confidence"].GetRange()[1],
)
owners = ProcessIdScalars(Input=maps)
owners.UpdatePipeline()
check(
    tuple(owners.PointData["ProcessId"].GetRange()) == (0.0, 1.0),
    "Extract Accumulation Maps: each process gives a piece (process ids %s)"
    % (owners.PointData["ProcessId"].GetRange(),),
)

same_as_baseline(
    servermanager.Fetch(CenterlineExtraction(Input=OpenDataFile(sample), AccumulationDistance=8.0)),
    "composite on the OFF reader (all on process 0)",
)
# ParaView's own way to spread a surface: Redistribute DataSet (kd-tree pieces,
# an unstructured grid), then Extract Surface for the polygonal input.
spread = ExtractSurface(Input=RedistributeDataSet(Input=OpenDataFile(sample)))
same_as_baseline(
    servermanager.Fetch(CenterlineExtraction(Input=spread, AccumulationDistance=8.0)),
    "composite on Redistribute DataSet + Extract Surface",
)

# Not sys.exit: under MPI it would leave the other processes waiting at the end.
if failures:
    raise RuntimeError("%d checks failed" % len(failures))
