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
    # Point lists: x y z [nx ny nz] a line (see vtkPointListReader).
    ".xyz": ("centerlinevote.CenterlineVoteFilters", "vtkPointListReader"),
    ".txt": ("centerlinevote.CenterlineVoteFilters", "vtkPointListReader"),
    ".csv": ("centerlinevote.CenterlineVoteFilters", "vtkPointListReader"),
    ".pts": ("centerlinevote.CenterlineVoteFilters", "vtkPointListReader"),
}
#: Segmentation images (masks, label maps, level sets): the composite finds their surface.
_IMAGES = {
    ".vti": ("vtkmodules.vtkIOXML", "vtkXMLImageDataReader"),
    ".mha": ("vtkmodules.vtkIOImage", "vtkMetaImageReader"),
    ".mhd": ("vtkmodules.vtkIOImage", "vtkMetaImageReader"),
    ".nii": ("vtkmodules.vtkIOImage", "vtkNIFTIImageReader"),
    ".nii.gz": ("vtkmodules.vtkIOImage", "vtkNIFTIImageReader"),
    ".nrrd": ("vtkmodules.vtkIOImage", "vtkNrrdReader"),
    ".nhdr": ("vtkmodules.vtkIOImage", "vtkNrrdReader"),
}
_READERS.update(_IMAGES)
#: LiDAR files, read through laspy (an optional dependency: lazrs for .laz).
_LIDAR = (".las", ".laz")
SURFACE_FORMATS = tuple(_READERS) + _LIDAR


class InputError(Exception):
    """The input file cannot be used (missing, unreadable, unknown format)."""


def _read_lidar(path):
    """The points of a LAS or LAZ file (scaled coordinates, double precision), one
    vertex cell each; the normals are then estimated from the points."""
    try:
        import laspy
    except ImportError:
        raise InputError(
            "reading %s needs the Python package laspy, not installed: pip install 'laspy[lazrs]' "
            "(lazrs for .laz), or convert it to a point list (x y z a line, .xyz)" % path
        ) from None
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

    try:
        las = laspy.read(path)
    except Exception as error:  # laspy's errors (LaspyException, lazrs' own) have no common base
        text = str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__
        if path.lower().endswith(".laz") and "backend" in text.lower():
            text += ": pip install lazrs"
        raise InputError("cannot read %s: %s" % (path, text)) from None
    xyz = np.ascontiguousarray(np.stack([las.x, las.y, las.z], -1), dtype=np.float64)
    points = vtkPoints()
    points.SetData(numpy_to_vtk(xyz, deep=True))
    cloud = vtkPolyData()
    cloud.SetPoints(points)
    n = len(xyz)
    verts = vtkCellArray()
    verts.SetData(
        numpy_to_vtkIdTypeArray(np.arange(n + 1, dtype=np.int64), deep=True),
        numpy_to_vtkIdTypeArray(np.arange(n, dtype=np.int64), deep=True),
    )
    cloud.SetVerts(verts)
    return cloud


def _extension(path):
    lower = path.lower()
    return ".nii.gz" if lower.endswith(".nii.gz") else os.path.splitext(lower)[1]


def _reader_for(path):
    extension = _extension(path)
    if extension not in _READERS:
        raise InputError(
            "unknown format '%s': use one of %s" % (extension or path, ", ".join(SURFACE_FORMATS))
        )
    module, name = _READERS[extension]
    return getattr(importlib.import_module(module), name)()


def read_surface(path):
    """Read a mesh or a point cloud (OFF, PLY, STL, OBJ, VTP, legacy VTK; point lists
    .xyz, .txt, .csv, .pts; LAS and LAZ with the optional package laspy), or a
    segmentation image (.vti, .mha, .mhd, .nii, .nii.gz, .nrrd, .nhdr).

    Returns a vtkPolyData, or a vtkImageData for an image (vtkCenterlineExtraction
    takes either). Raises InputError with a one-line reason when the file
    is missing, unreadable or not of a known format.
    """
    if os.path.isdir(path):
        raise InputError("%s is a folder, not a file" % path)
    if not os.path.isfile(path):
        raise InputError("no such file: %s" % path)
    if _extension(path) in _LIDAR:
        surface = _read_lidar(path)
        if surface.GetNumberOfPoints() == 0:
            raise InputError("cannot read %s: it holds no points" % path)
        return surface
    reader = _reader_for(path)
    errors = ErrorLog(reader)
    reader.SetFileName(path)
    reader.Update()
    surface = reader.GetOutputDataObject(0)
    if errors.messages:
        message = errors.messages[0]
        raise InputError(message if path in message else "cannot read %s: %s" % (path, message))
    if surface is None or not (surface.IsA("vtkPolyData") or surface.IsA("vtkImageData")):
        raise InputError("cannot read %s: it holds no surface" % path)
    if surface.GetNumberOfPoints() == 0:
        raise InputError("cannot read %s: it holds no points" % path)
    return surface
