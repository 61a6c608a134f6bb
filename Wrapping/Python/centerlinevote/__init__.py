# SPDX-License-Identifier: BSD-3-Clause
"""CenterlineVote: centerline graphs of tubular surfaces by confidence vote.

The VTK filters, as ordinary VTK classes::

    from centerlinevote import vtkCenterlineExtraction
    extract = vtkCenterlineExtraction()
    extract.SetInputConnection(reader.GetOutputPort())
    extract.SetAccumulationDistance(8.0)   # larger than the widest radius, mesh units
    extract.Update()
    graph = extract.GetOutput()            # vtkPolyData: vertices and branch polylines

and a few helpers for scripts: :func:`read_surface` (``reading``), :func:`extract_centerline`
(``pipeline``), :func:`graph_to_dict` (``export``), :class:`ErrorLog` (``errors``); the
parameters, with their documentation and defaults, in ``parameters``; the command line
tool in ``cli``. The names load on first use, so that ``import centerlinevote`` (and the
command line tool, which checks it) works in a Python without VTK.
"""
import importlib

__version__ = "0.1.0"

# Public name -> the module that defines it.
_NAMES = {
    "vtkAccumulationConfidence": ".CenterlineVoteFilters",
    "vtkCenterlineExtraction": ".CenterlineVoteFilters",
    "vtkCenterlineGeometry": ".CenterlineVoteFilters",
    "vtkExtractAccumulationMaps": ".CenterlineVoteFilters",
    "vtkGeodesicCenterlineGraph": ".CenterlineVoteFilters",
    "vtkImageSurface": ".CenterlineVoteFilters",
    "vtkNormalAccumulation": ".CenterlineVoteFilters",
    "vtkOFFReader": ".CenterlineVoteFilters",
    "vtkPointListReader": ".CenterlineVoteFilters",
    "ErrorLog": ".errors",
    "graph_to_dict": ".export",
    "measures_to_dict": ".export",
    "branch_table": ".export",
    "SURFACE_FORMATS": ".reading",
    "InputError": ".reading",
    "read_surface": ".reading",
    "extract_centerline": ".pipeline",
}
__all__ = sorted(_NAMES)


def __getattr__(name):
    if name in _NAMES:
        return getattr(importlib.import_module(_NAMES[name], __name__), name)
    raise AttributeError("module 'centerlinevote' has no attribute %r" % name)


def __dir__():
    return sorted(list(globals()) + list(_NAMES))
