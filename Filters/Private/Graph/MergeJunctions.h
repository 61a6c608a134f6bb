// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * A repair of the graph (vtkGeodesicCenterlineGraph).
 */
#ifndef CenterlineVoteMergeJunctions_h
#define CenterlineVoteMergeJunctions_h

#include "Private/Graph/Graph.h"

namespace centerlinevote
{
namespace graph
{

/**
 * Where branches part, the bands can cut the junction region into several pieces
 * joined by short edges, or around a small loop. Merge into one vertex junctions
 * joined by an edge shorter than 1.5 times the widest tube around them, and the
 * vertices of loops shorter than the circumference of the widest tube around them
 * (no hole fits inside: not a loop of the shape): what was a small loop becomes a
 * single vertex (a leftover stub is then a spur). Returns whether any was merged
 * (a merged vertex is at the barycentre of its group, not placed).
 */
bool MergeJunctions(Graph& graph);

} // namespace graph
} // namespace centerlinevote

#endif
