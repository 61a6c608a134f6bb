# SPDX-License-Identifier: BSD-3-Clause
"""The wrapped filters as a VTK Python user sees them."""
import math
import os

import numpy as np
import pytest
from vtkmodules.util import numpy_support
from vtkmodules.vtkIOGeometry import vtkSTLReader, vtkSTLWriter
from vtkmodules.vtkIOPLY import vtkPLYReader, vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

import centerlinevote as cv

from conftest import SAMPLE, TEST_DATA


def arm_distance(point):
    """Distance to the sample's axis: three segments of 30 from the origin in z = 0."""
    best = math.inf
    for k in range(3):
        a = math.pi / 2 + 2 * math.pi * k / 3
        d = np.array([30 * math.cos(a), 30 * math.sin(a), 0.0])
        t = min(1.0, max(0.0, float(np.dot(point, d) / np.dot(d, d))))
        best = min(best, float(np.linalg.norm(point - t * d)))
    return best


def three_filter_pipeline(reader):
    accumulate = cv.vtkNormalAccumulation()
    accumulate.SetInputConnection(reader.GetOutputPort())
    accumulate.SetAccumulationDistance(8.0)
    vote = cv.vtkAccumulationConfidence()
    vote.SetInputConnection(0, accumulate.GetOutputPort())
    vote.SetSurfaceConnection(reader.GetOutputPort())
    graph = cv.vtkGeodesicCenterlineGraph()
    graph.SetInputConnection(vote.GetOutputPort())
    graph.SetSurfaceConnection(reader.GetOutputPort())
    graph.Update()
    return accumulate, vote, graph


def test_three_filters_chain_in_a_pipeline():
    reader = cv.vtkOFFReader()
    reader.SetFileName(SAMPLE)
    accumulate, vote, graph = three_filter_pipeline(reader)
    out = graph.GetOutput()
    assert out.GetNumberOfLines() == 3
    degree = numpy_support.vtk_to_numpy(out.GetPointData().GetArray("Degree"))
    assert (degree == 1).sum() == 3 and (degree == 3).sum() == 1
    points = numpy_support.vtk_to_numpy(out.GetPoints().GetData())
    assert max(arm_distance(p) for p in points) < 2.0


@pytest.mark.parametrize("extension", [".stl", ".ply", ".vtp"])
def test_filters_take_the_usual_vtk_readers(tmp_path, sample, extension):
    writers = {".stl": vtkSTLWriter, ".ply": vtkPLYWriter, ".vtp": vtkXMLPolyDataWriter}
    readers = {".stl": vtkSTLReader, ".ply": vtkPLYReader, ".vtp": vtkXMLPolyDataReader}
    path = str(tmp_path / ("sample" + extension))
    writer = writers[extension]()
    writer.SetFileName(path)
    writer.SetInputData(sample)
    assert writer.Write() == 1
    reader = readers[extension]()
    reader.SetFileName(path)
    _, _, graph = three_filter_pipeline(reader)
    degree = numpy_support.vtk_to_numpy(graph.GetOutput().GetPointData().GetArray("Degree"))
    assert (degree == 1).sum() == 3 and (degree == 3).sum() == 1


@pytest.mark.parametrize("extension", [".off", ".ply", ".stl", ".obj", ".vtp", ".vtk"])
def test_read_surface_reads_every_format_the_cli_takes(tmp_path, sample, extension):
    from vtkmodules.vtkIOGeometry import vtkOBJWriter
    from vtkmodules.vtkIOLegacy import vtkPolyDataWriter

    import shapes  # Testing/Python

    path = str(tmp_path / ("sample" + extension))
    if extension == ".off":
        shapes.write_off(sample, path)
    else:
        writer = {
            ".ply": vtkPLYWriter,
            ".stl": vtkSTLWriter,
            ".obj": vtkOBJWriter,
            ".vtp": vtkXMLPolyDataWriter,
            ".vtk": vtkPolyDataWriter,
        }[extension]()
        writer.SetFileName(path)
        writer.SetInputData(sample)
        assert writer.Write() == 1
    surface = cv.read_surface(path)
    assert surface.GetNumberOfPolys() == sample.GetNumberOfPolys()
    graph, _, _ = cv.extract_centerline(surface, 8.0)
    degree = numpy_support.vtk_to_numpy(graph.GetPointData().GetArray("Degree"))
    assert (degree == 1).sum() == 3 and (degree == 3).sum() == 1


def test_maps_round_trip_through_numpy(sample):
    graph, image, _ = cv.extract_centerline(sample, 8.0)
    dims = image.GetDimensions()
    counts = numpy_support.vtk_to_numpy(image.GetPointData().GetArray("Accumulation"))
    confidence = numpy_support.vtk_to_numpy(image.GetPointData().GetArray("Confidence"))
    radius = numpy_support.vtk_to_numpy(image.GetPointData().GetArray("Radius"))
    assert counts.dtype == np.uint32 and counts.shape == (dims[0] * dims[1] * dims[2],)
    assert confidence.min() >= 0 and confidence.max() <= 1
    # VTK's x-fastest order is numpy's (z, y, x): the most confident voxels lie on the axis.
    volume = confidence.reshape(dims[2], dims[1], dims[0])
    origin, spacing = np.array(image.GetOrigin()), image.GetSpacing()[0]
    k, j, i = np.nonzero(volume >= 0.9)
    assert len(i) > 20
    centres = origin + spacing * np.stack([i, j, k], axis=1)
    assert np.median([arm_distance(c) for c in centres]) < 1.0
    # Radius on the axis: the tube radius, 5.
    assert abs(np.median(radius[confidence >= 0.9]) - 5.0) < 0.5
    # And back: a numpy array becomes a VTK array again.
    again = numpy_support.numpy_to_vtk(confidence)
    assert again.GetNumberOfTuples() == image.GetNumberOfPoints()


def test_composite_equals_the_cxx_baseline(sample):
    # Testing/Data/y-branch-partial.graph.vtp is what the C++ test checks too.
    graph, _, _ = cv.extract_centerline(sample, 8.0)
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(TEST_DATA, "y-branch-partial.graph.vtp"))
    reader.Update()
    expected = reader.GetOutput()
    got = numpy_support.vtk_to_numpy(graph.GetPoints().GetData())
    want = numpy_support.vtk_to_numpy(expected.GetPoints().GetData())
    assert got.shape == want.shape
    assert np.abs(got - want).max() < 1e-9
    assert cv.graph_to_dict(graph)["branches"] == cv.graph_to_dict(expected)["branches"]


def test_graph_to_dict_describes_the_graph(sample):
    graph, _, _ = cv.extract_centerline(sample, 8.0)
    d = cv.graph_to_dict(graph)
    assert len(d["nodes"]) == graph.GetNumberOfPoints()
    assert sum(len(b["nodes"]) - 1 for b in d["branches"]) == len(d["edges"])
    assert all(n["radius"] > 0 for n in d["nodes"])
    assert all(b["length"] > 0 for b in d["branches"])


def test_errors_raise_with_the_filter_message(sample):
    with pytest.raises(RuntimeError, match="MaximumNumberOfVoxels"):
        cv.extract_centerline(sample, 8.0, voxel_size=0.001)


def test_read_surface_refuses_bad_files(tmp_path):
    with pytest.raises(cv.InputError, match="no such file"):
        cv.read_surface(str(tmp_path / "missing.off"))
    other = tmp_path / "notes.doc"
    other.write_text("hello")
    with pytest.raises(cv.InputError, match="unknown format"):
        cv.read_surface(str(other))
    # A .txt is a point list: words in it are named with their line.
    notes = tmp_path / "notes.txt"
    notes.write_text("hello\n1 2 3\n4 five 6\n")
    with pytest.raises(cv.InputError, match="line 3: 'five' is not a number"):
        cv.read_surface(str(notes))
    broken = tmp_path / "broken.off"
    broken.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")
    with pytest.raises(cv.InputError, match=r"outside \[0, 3\)"):
        cv.read_surface(str(broken))
