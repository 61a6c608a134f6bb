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
tool in ``cli``.
"""
from .CenterlineVoteFilters import (  # noqa: F401  (the public classes)
    vtkAccumulationConfidence,
    vtkCenterlineExtraction,
    vtkGeodesicCenterlineGraph,
    vtkNormalAccumulation,
    vtkOFFReader,
)

from .errors import ErrorLog  # noqa: F401
from .export import graph_to_dict  # noqa: F401
from .reading import SURFACE_FORMATS, InputError, read_surface  # noqa: F401
from .pipeline import extract_centerline  # noqa: F401

__version__ = "0.1.0"
