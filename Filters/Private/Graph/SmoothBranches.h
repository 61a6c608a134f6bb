// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * A placement, the last of the graph (vtkGeodesicCenterlineGraph).
 */
#ifndef CenterlineVoteSmoothBranches_h
#define CenterlineVoteSmoothBranches_h

#include "Private/Graph/Graph.h"

namespace centerlinevote
{
namespace graph
{

/**
 * Noise leaves the vertices of a branch scattered about its axis by a fraction of
 * a voxel. Taubin's smoothing (a step of lambda = 0.5 towards the neighbours'
 * mean, then one of mu = -0.53 back, which keeps curves from shrinking) of the
 * vertices inside branches, `passes` times; ends and junctions stay.
 */
void SmoothBranches(Graph& graph, int passes);

} // namespace graph
} // namespace centerlinevote

#endif
