# SPDX-License-Identifier: BSD-3-Clause
"""The graph as plain Python data."""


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
