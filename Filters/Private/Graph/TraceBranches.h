// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * The last step of the graph (vtkGeodesicCenterlineGraph): its branches.
 */
#ifndef CenterlineVoteTraceBranches_h
#define CenterlineVoteTraceBranches_h

#include "Private/Graph/Graph.h"

namespace centerlinevote
{
namespace graph
{

/**
 * The branches of `graph`: chains of vertices of degree 2 from an end or a junction
 * to the next end or junction (the first and last vertices), then loops without a
 * junction (a chain that ends where it starts), each edge in exactly one branch.
 * In the order of their first vertex, and of the edges there.
 */
std::vector<std::vector<vtkIdType>> TraceBranches(const Graph& graph);

} // namespace graph
} // namespace centerlinevote

#endif
