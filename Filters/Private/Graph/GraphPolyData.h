// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * The graph as the filters' output polydata, and back: vtkGeodesicCenterlineGraph
 * writes it, vtkCenterlineExtraction reads the graphs of its octaves back to join
 * them into one.
 */
#ifndef CenterlineVoteGraphPolyData_h
#define CenterlineVoteGraphPolyData_h

#include "Private/Graph/Graph.h"

#include "vtkType.h"

#include <vector>

class vtkPolyData;

namespace centerlinevote
{
namespace graph
{

/**
 * The graph as polydata: its vertices as points (point data `Radius`, `Confidence`,
 * `Degree`), its `branches` (TraceBranches) as polylines and each vertex without edges
 * as a vertex cell (cell data `BranchId`, `Length`).
 */
void WriteGraph(
  const Graph& graph, const std::vector<std::vector<vtkIdType>>& branches, vtkPolyData* output);

/**
 * A graph that WriteGraph wrote (or any polydata of points and lines, with point data
 * `Radius` and `Confidence` where it has them): a vertex per point, placed there with
 * its radius, and an edge per pair of consecutive points of a line.
 */
Graph ReadGraph(vtkPolyData* input);

} // namespace graph
} // namespace centerlinevote

#endif
