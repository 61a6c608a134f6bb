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
 * for that to be a point not far from the piece.
 */
void PlaceJunctions(Graph& graph, double maximumMove);

} // namespace graph
} // namespace centerlinevote

#endif
