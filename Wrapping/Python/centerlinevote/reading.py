# SPDX-License-Identifier: BSD-3-Clause
"""Reading surfaces and point clouds for the filters."""
import importlib
import os

from .errors import ErrorLog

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
    if os.path.isdir(path):
        raise InputError("%s is a folder, not a file" % path)
    if not os.path.isfile(path):
        raise InputError("no such file: %s" % path)
    reader = _reader_for(path)
    errors = ErrorLog(reader)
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
