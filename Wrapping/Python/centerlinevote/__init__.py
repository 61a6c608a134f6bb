# SPDX-License-Identifier: BSD-3-Clause
"""CenterlineVote: centerline graphs of tubular surfaces by confidence vote.

The VTK filters, as ordinary VTK classes::

    from centerlinevote import vtkCenterlineExtraction
    extract = vtkCenterlineExtraction()
    extract.SetInputConnection(reader.GetOutputPort())
    extract.SetAccumulationDistance(8.0)   # larger than the widest radius, mesh units
    extract.Update()
    graph = extract.GetOutput()            # vtkPolyData: vertices and branch polylines

and a few helpers for scripts: :func:`read_surface`, :func:`extract_centerline`,
:func:`graph_to_dict`.
"""
from .CenterlineVoteFilters import (  # noqa: F401  (the public classes)
    vtkAccumulationConfidence,
    vtkCenterlineExtraction,
    vtkGeodesicCenterlineGraph,
    vtkNormalAccumulation,
    vtkOFFReader,
)

__version__ = "0.1.0"

#: Readers by file extension (module, class): every format the command line tool takes.
_READERS = {
    ".off": ("centerlinevote.CenterlineVoteFilters", "vtkOFFReader"),
    ".ply": ("vtkmodules.vtkIOPLY", "vtkPLYReader"),
    ".stl": ("vtkmodules.vtkIOGeometry", "vtkSTLReader"),
    ".obj": ("vtkmodules.vtkIOGeometry", "vtkOBJReader"),
    ".vtp": ("vtkmodules.vtkIOXML", "vtkXMLPolyDataReader"),
    ".vtk": ("vtkmodules.vtkIOLegacy", "vtkPolyDataReader"),
}
SURFACE_FORMATS = tuple(_READERS)


class InputError(Exception):
    """The input file cannot be used (missing, unreadable, unknown format)."""


def _reader_for(path):
    import importlib
    import os

    extension = os.path.splitext(path)[1].lower()
    if extension not in _READERS:
        raise InputError(
            "unknown format '%s': use one of %s" % (extension or path, ", ".join(SURFACE_FORMATS))
        )
    module, name = _READERS[extension]
    return getattr(importlib.import_module(module), name)()


def read_surface(path):
    """Read a mesh or an oriented point cloud (OFF, PLY, STL, OBJ, VTP, legacy VTK).

    Returns a vtkPolyData. Raises InputError with a one-line reason when the file
    is missing, unreadable or not of a known format.
    """
    import os

    if not os.path.isfile(path):
        raise InputError("no such file: %s" % path)
    reader = _reader_for(path)
    errors = _ErrorLog(reader)
    reader.SetFileName(path)
    reader.Update()
    surface = reader.GetOutputDataObject(0)
    if errors.messages:
        message = errors.messages[0]
        raise InputError(message if path in message else "cannot read %s: %s" % (path, message))
    if surface is None or not surface.IsA("vtkPolyData"):
        raise InputError("cannot read %s: it holds no surface" % path)
    if surface.GetNumberOfPoints() == 0:
        raise InputError("cannot read %s: it holds no points" % path)
    return surface


class _ErrorLog:
    """Collects the error and warning messages of VTK algorithms instead of printing them."""

    def __init__(self, *algorithms):
        self.messages = []
        self.warnings = []
        for algorithm in algorithms:
            algorithm.AddObserver("ErrorEvent", self._on_error)
            algorithm.AddObserver("WarningEvent", self._on_warning)
            # The executive then says the algorithm "returned failure": nothing to add.
            algorithm.GetExecutive().AddObserver("ErrorEvent", lambda *unused: None)

    @staticmethod
    def _text(message):
        text = str(message or "unknown error")
        # VTK's text is "ERROR: In file, line N\nvtkClass (address): what": keep "what".
        if "): " in text:
            text = text.split("): ", 1)[1]
        return " ".join(text.split())

    def _on_error(self, caller, event, message=None):
        self.messages.append(self._text(message))

    def _on_warning(self, caller, event, message=None):
        self.warnings.append(self._text(message))

    # VTK passes the message to observers that declare a string call data.
    _on_error.CallDataType = 13  # vtkmodules.util.vtkConstants.VTK_STRING
    _on_warning.CallDataType = 13


def extract_centerline(surface, accumulation_distance=0.0, **parameters):
    """Run vtkCenterlineExtraction on a vtkPolyData.

    `accumulation_distance` is the ray length in the surface's units (0: estimated
    from the data). Other keyword arguments set the filter's parameters by name, in
    snake case (voxel_size, sampling_density, orientation_mode, confidence_threshold,
    dilation_radius, geodesic_step, minimum_component_size, minimum_accumulation,
    maximum_number_of_voxels, spur_length, gap_length, branch_smoothing). Returns (graph, confidence image, filter). Raises
    RuntimeError with the filter's message when it fails.
    """
    extract = vtkCenterlineExtraction()
    extract.SetInputData(surface)
    extract.SetAccumulationDistance(accumulation_distance)
    for name, value in parameters.items():
        setter = "Set" + "".join(part.capitalize() for part in name.split("_"))
        getattr(extract, setter)(value)
    errors = _ErrorLog(extract)
    extract.Update()
    if errors.messages:
        raise RuntimeError(errors.messages[0])
    return extract.GetOutput(), extract.GetConfidenceImage(), extract


def graph_to_dict(graph):
    """The graph as plain Python: nodes (position, radius, confidence, degree),
    edges (pairs of node ids) and branches (node ids along each polyline, length)."""
    from vtkmodules.util import numpy_support

    points = graph.GetPoints()
    pd = graph.GetPointData()
    radius = pd.GetArray("Radius")
    confidence = pd.GetArray("Confidence")
    degree = pd.GetArray("Degree")
    nodes = []
    for i in range(graph.GetNumberOfPoints()):
        x, y, z = points.GetPoint(i)
        nodes.append(
            {
                "id": i,
                "position": [x, y, z],
                "radius": radius.GetValue(i) if radius else None,
                "confidence": confidence.GetValue(i) if confidence else None,
                "degree": int(degree.GetValue(i)) if degree else None,
            }
        )
    lengths = graph.GetCellData().GetArray("Length")
    ids = graph.GetCellData().GetArray("BranchId")
    branches, edges = [], set()
    lines = graph.GetLines()
    if lines is not None and lines.GetNumberOfCells() > 0:
        offsets = numpy_support.vtk_to_numpy(lines.GetOffsetsArray())
        connectivity = numpy_support.vtk_to_numpy(lines.GetConnectivityArray())
        first_line = graph.GetNumberOfVerts()
        for c in range(lines.GetNumberOfCells()):
            chain = [int(v) for v in connectivity[offsets[c] : offsets[c + 1]]]
            for a, b in zip(chain, chain[1:]):
                edges.add((min(a, b), max(a, b)))
            branches.append(
                {
                    "id": int(ids.GetValue(first_line + c)) if ids else c,
                    "nodes": chain,
                    "length": float(lengths.GetValue(first_line + c)) if lengths else None,
                }
            )
    return {"nodes": nodes, "edges": [list(e) for e in sorted(edges)], "branches": branches}
