# SPDX-License-Identifier: BSD-3-Clause
"""The graph, and the measures of a centerline, as plain Python data."""


def graph_to_dict(graph):
    """The graph as plain Python: nodes (position, radius, confidence, degree),
    edges (pairs of node ids) and branches (node ids along each polyline, length).
    Read through VTK's arrays, not numpy: importing numpy alone took 21 MB, a tenth of
    the command line tool's peak on a neuron."""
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
        offsets = lines.GetOffsetsArray()
        connectivity = lines.GetConnectivityArray()
        first_line = graph.GetNumberOfVerts()
        for c in range(lines.GetNumberOfCells()):
            chain = [
                int(connectivity.GetValue(k))
                for k in range(offsets.GetValue(c), offsets.GetValue(c + 1))
            ]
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


#: The per-branch columns of the measured centerline (vtkCenterlineGeometry's cell data).
BRANCH_COLUMNS = (
    "BranchId",
    "Length",
    "Chord",
    "Tortuosity",
    "MeanCurvature",
    "MaxCurvature",
    "MeanRadius",
)


def _branch_rows(measured):
    """(columns, rows) of the measured centerline's branches."""
    from vtkmodules.util import numpy_support

    cd = measured.GetCellData()
    columns = [c for c in BRANCH_COLUMNS if cd.GetArray(c) is not None]
    values = {c: numpy_support.vtk_to_numpy(cd.GetArray(c)) for c in columns}
    lines = measured.GetLines()
    chains = []
    if lines is not None and lines.GetNumberOfCells() > 0:
        offsets = numpy_support.vtk_to_numpy(lines.GetOffsetsArray())
        connectivity = numpy_support.vtk_to_numpy(lines.GetConnectivityArray())
        chains = [
            connectivity[offsets[c] : offsets[c + 1]] for c in range(lines.GetNumberOfCells())
        ]
    # With sections: their mean area (0 for the arcs of an open scan) and radius (the
    # equivalent radius, or the fitted circle's for an arc) along each branch.
    for name, column in (
        ("CenterlineSectionArea", "MeanSectionArea"),
        ("CenterlineSectionRadius", "MeanSectionRadius"),
    ):
        array = measured.GetPointData().GetArray(name)
        if array is not None:
            a = numpy_support.vtk_to_numpy(array)
            columns.append(column)
            values[column] = [float(a[chain].mean()) if len(chain) else 0.0 for chain in chains]
    rows = []
    for c in range(len(chains)):
        row = {}
        for name in columns:
            v = values[name][c]
            row[name] = int(v) if name == "BranchId" else float(v)
        rows.append(row)
    return columns, rows


def measures_to_dict(measured):
    """vtkCenterlineGeometry's output as plain Python: one entry per branch (its cell data)
    and the angles between branches at each junction (its field data)."""
    from vtkmodules.util import numpy_support

    _, branches = _branch_rows(measured)
    fd = measured.GetFieldData()
    angles = []
    if (
        fd.GetArray("JunctionAngle") is not None
        and fd.GetArray("JunctionAngle").GetNumberOfTuples()
    ):
        arrays = {
            n: numpy_support.vtk_to_numpy(fd.GetArray(n))
            for n in (
                "JunctionId",
                "JunctionPoint",
                "JunctionBranchA",
                "JunctionBranchB",
                "JunctionAngle",
            )
        }
        for i in range(len(arrays["JunctionAngle"])):
            angles.append(
                {
                    "junction": int(arrays["JunctionId"][i]),
                    "position": [float(x) for x in arrays["JunctionPoint"][i]],
                    "branches": [
                        int(arrays["JunctionBranchA"][i]),
                        int(arrays["JunctionBranchB"][i]),
                    ],
                    "angle": float(arrays["JunctionAngle"][i]),
                }
            )
    return {"branches": branches, "junction_angles": angles}


def branch_table(measured, stream):
    """The measured branches as CSV, one row each, to a text stream."""
    import csv

    columns, rows = _branch_rows(measured)
    writer = csv.DictWriter(stream, fieldnames=columns)
    writer.writeheader()
    for row in rows:
        writer.writerow({k: ("%.10g" % v if isinstance(v, float) else v) for k, v in row.items()})
