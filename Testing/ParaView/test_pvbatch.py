# SPDX-License-Identifier: BSD-3-Clause
"""The plugin in pvbatch, headless: the reader, the three filters, the composite.

usage: pvbatch --force-offscreen-rendering test_pvbatch.py PLUGIN SAMPLE BASELINE [THREADS]
Exits non-zero on the first failed check. THREADS, when given, is the number of
threads vtkSMPTools must report (set VTK_SMP_BACKEND_IN_USE=STDThread for more than 1).
"""
import math
import sys

from paraview.simple import *  # noqa: F403  (the plugin's proxies join these names)
from vtkmodules.vtkCommonCore import vtkSMPTools
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

plugin, sample, baseline = sys.argv[1:4]
threads = int(sys.argv[4]) if len(sys.argv) > 4 else None
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def topology(graph):
    degree = graph.GetPointData().GetArray("Degree")
    values = [int(degree.GetValue(i)) for i in range(graph.GetNumberOfPoints())]
    return values.count(1), sum(1 for v in values if v >= 3)


def arm_distance(p):
    best = math.inf
    for k in range(3):
        a = math.pi / 2 + 2 * math.pi * k / 3
        d = (30 * math.cos(a), 30 * math.sin(a), 0.0)
        t = max(0.0, min(1.0, sum(p[i] * d[i] for i in range(3)) / 900.0))
        best = min(best, math.dist(p, [t * x for x in d]))
    return best


LoadPlugin(plugin, remote=False, ns=globals())
if threads is not None:
    check(
        vtkSMPTools.GetEstimatedNumberOfThreads() == threads,
        "vtkSMPTools runs %d threads (backend %s)"
        % (vtkSMPTools.GetEstimatedNumberOfThreads(), vtkSMPTools.GetBackend()),
    )

# File > Open picks the plugin's reader for .off.
reader = OpenDataFile(sample)
check(reader is not None and reader.GetXMLName() == "OFFReader", "OpenDataFile uses the OFF reader")
surface = servermanager.Fetch(reader)
check(surface.GetNumberOfPolys() == 12542, "the reader gives the 12542 faces")

# Image views need the grid before any data: a fresh pipeline announces it.
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline

fresh = NormalAccumulation(Input=OpenDataFile(sample))
fresh.UpdatePipelineInformation()
info = fresh.GetClientSideObject().GetOutputInformation(0)
check(
    info.Has(vtkStreamingDemandDrivenPipeline.WHOLE_EXTENT()), "the accumulation announces its grid"
)

# The three filters, composed as a user would in the Pipeline Browser.
accumulation = NormalAccumulation(Input=reader, AccumulationDistance=8.0)
confidence = AccumulationConfidence(Input=accumulation, Surface=reader)
graph_proxy = GeodesicCenterlineGraph(Input=confidence, Surface=reader)
maps = servermanager.Fetch(confidence)
for name in ("Accumulation", "Confidence", "Radius"):
    check(
        maps.IsA("vtkImageData") and maps.GetPointData().GetArray(name) is not None,
        "the confidence image has %s" % name,
    )
graph = servermanager.Fetch(graph_proxy)
ends, junctions = topology(graph)
check(
    (ends, junctions) == (3, 1),
    "the graph has 3 ends and 1 junction (got %d, %d)" % (ends, junctions),
)
worst = max(arm_distance(graph.GetPoint(i)) for i in range(graph.GetNumberOfPoints()))
check(worst < 2.0, "every vertex within 0.4 radius of the axis (worst %.2f)" % worst)

# The composite, both outputs.
composite = CenterlineExtraction(Input=reader, AccumulationDistance=8.0)
one_step = servermanager.Fetch(composite)
check(topology(one_step) == (3, 1), "the composite gives the same topology")
image = servermanager.Fetch(composite, idx=1)
check(
    image.IsA("vtkImageData")
    and all(
        image.GetPointData().GetArray(name) is not None
        for name in ("Accumulation", "Confidence", "Radius")
    ),
    "the composite's port 1 is the confidence image",
)

# The measures: their own filter on the graph (with the surface), and the composite's switch.
measured_proxy = CenterlineGeometry(Input=graph_proxy, Surface=reader, Spacing=1.0)
measured = servermanager.Fetch(measured_proxy)
check(
    all(
        measured.GetPointData().GetArray(name) is not None
        for name in (
            "Curvature",
            "Abscissas",
            "ParallelTransportNormals",
            "CenterlineSectionRadius",
        )
    )
    and measured.GetCellData().GetArray("Tortuosity") is not None,
    "Centerline Geometry adds the curvature, frames, sections and tortuosity",
)
angles = measured.GetFieldData().GetArray("JunctionAngle")
check(
    angles is not None
    and angles.GetNumberOfTuples() == 3
    and all(abs(angles.GetValue(i) - 120) < 5 for i in range(3)),
    "the junction's three angles are 120 degrees",
)
switched = servermanager.Fetch(
    CenterlineExtraction(Input=reader, AccumulationDistance=8.0, ComputeSections=1)
)
check(
    switched.GetPointData().GetArray("CenterlineSectionArc") is not None,
    "the composite measures with Compute Sections",
)

# A point list without normals, read by the plugin's reader (ParaView's own readers
# also claim .xyz, .txt and .csv: File > Open then offers the choice), and the
# composite estimates the normals.
import os
import tempfile

folder = tempfile.mkdtemp()
points_path = os.path.join(folder, "sample.xyz")
with open(points_path, "w") as f:
    f.write("x y z\n")
    for i in range(surface.GetNumberOfPoints()):
        f.write("%.9g %.9g %.9g\n" % surface.GetPoint(i))
points = PointListReader(FileName=points_path)
check(
    servermanager.Fetch(points).GetNumberOfPoints() == surface.GetNumberOfPoints(),
    "the point list reader reads every point",
)
from_points = servermanager.Fetch(CenterlineExtraction(Input=points, AccumulationDistance=8.0))
check(
    topology(from_points) == (3, 1),
    "a bare point list gives 3 ends and 1 junction (got %d, %d)" % topology(from_points),
)

# An image (a torus as a level set, in a trivial producer): the composite takes it directly.
from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkImageData

torus = vtkImageData()
torus.SetDimensions(56, 56, 16)
torus.SetOrigin(-27.5, -27.5, -7.5)
values = vtkFloatArray()
values.SetName("LevelSet")
values.SetNumberOfTuples(torus.GetNumberOfPoints())
for i in range(torus.GetNumberOfPoints()):
    x, y, z = torus.GetPoint(i)
    values.SetValue(i, math.hypot(math.hypot(x, y) - 20, z) - 5)
torus.GetPointData().SetScalars(values)
producer = TrivialProducer()
producer.GetClientSideObject().SetOutput(torus)
ring = servermanager.Fetch(CenterlineExtraction(Input=producer))
degree = ring.GetPointData().GetArray("Degree")
check(
    ring.GetNumberOfPoints() > 10
    and all(int(degree.GetValue(i)) == 2 for i in range(ring.GetNumberOfPoints())),
    "a level-set image of a torus gives one loop (%d vertices)" % ring.GetNumberOfPoints(),
)
surface_proxy = ImageSurface(Input=producer)
check(
    servermanager.Fetch(surface_proxy).GetNumberOfPolys() > 1000,
    "Image Surface gives the torus's triangles",
)

# Same graph as the C++ library built against Debian's VTK.
expected_reader = vtkXMLPolyDataReader()
expected_reader.SetFileName(baseline)
expected_reader.Update()
expected = expected_reader.GetOutput()
same = expected.GetNumberOfPoints() == one_step.GetNumberOfPoints() and all(
    math.dist(expected.GetPoint(i), one_step.GetPoint(i)) < 1e-9
    for i in range(expected.GetNumberOfPoints())
)
check(same, "the graph equals Testing/Data's baseline")
check(
    math.dist(graph.GetPoint(0), one_step.GetPoint(0)) < 1e-12, "three filters and composite agree"
)

sys.exit(1 if failures else 0)
