# SPDX-License-Identifier: BSD-3-Clause
"""The whole method in one call."""
from . import parameters as _parameters
from .parameters import snake_case
from .CenterlineVoteFilters import vtkCenterlineExtraction
from .errors import ErrorLog


def extract_centerline(surface, accumulation_distance=0.0, **parameters):
    """Run vtkCenterlineExtraction on a vtkPolyData; returns (graph, confidence image, filter).

    `accumulation_distance` is the ray length in the surface's units (0: estimated
    from the data). Other keyword arguments set the filter's parameters by their
    names in snake case (``voxel_size=0.5``, ``spur_length=3``; the list:
    ``[snake_case(p.name) for p in centerlinevote.parameters.parameters()]``).
    Raises TypeError for an unknown parameter and RuntimeError with the filter's
    message when it fails (its outputs are then empty).
    """
    known = {snake_case(p.name): p.name for p in _parameters.parameters()}
    unknown = sorted(set(parameters) - set(known))
    if unknown:
        raise TypeError(
            "unknown parameter %s: use %s" % (", ".join(unknown), ", ".join(sorted(known)))
        )
    extract = vtkCenterlineExtraction()
    extract.SetInputData(surface)
    extract.SetAccumulationDistance(accumulation_distance)
    for name, value in parameters.items():
        getattr(extract, "Set" + known[name])(value)
    errors = ErrorLog(extract)
    extract.Update()
    if errors.messages:
        raise RuntimeError(errors.messages[0])
    return extract.GetOutput(), extract.GetConfidenceImage(), extract
