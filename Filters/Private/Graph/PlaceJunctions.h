// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * A placement of the graph (vtkGeodesicCenterlineGraph).
 */
#ifndef CenterlineVotePlaceJunctions_h
#define CenterlineVotePlaceJunctions_h

#include "Private/Graph/Graph.h"

namespace centerlinevote
{
namespace graph
{

/**
 * A junction's band piece lies where the branches part, a little past the point
 * where their axes meet. With the branch vertices on the axes, put the junction
 * where the axes meet: the point nearest the lines through the first two vertices
 * of each branch (least squares), when the branches are straight enough near it
 * for that to be a point not far from the piece: within `maximumMove` or twice the
 * widest branch's radius (tubes part that far past the point for a fork of 60
 * degrees). A junction that moves back along
 * the branch it came from leaves that branch's last vertices behind it (a hook: the
 * branch runs past the junction and turns back); those vertices are removed (see
 * TrimBehindJunctions) and the junction placed again from the branches as they are
 * then. A loop that the placement leaves shorter than its tube's circumference (its
 * junctions came closer) is then merged into one vertex (MergeJunctions), which is
 * placed in turn.
 */
void PlaceJunctions(Graph& graph, double maximumMove);

/**
 * Remove, on each branch from a placed junction, the vertices within `reach` of it
 * that lie behind it: whose offset from the junction points away from the branch's
 * direction there (towards its first vertex beyond `reach`, or the end or junction
 * that ends it before). The branch then runs from the junction to its first vertex
 * ahead. Returns whether any vertex was removed.
 */
bool TrimBehindJunctions(Graph& graph, double reach);

} // namespace graph
} // namespace centerlinevote

#endif
