// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * A repair of the graph (vtkGeodesicCenterlineGraph), and the placement that
 * follows it.
 */
#ifndef CenterlineVotePruneSpurs_h
#define CenterlineVotePruneSpurs_h

#include "Private/Graph/Graph.h"

namespace centerlinevote
{
namespace graph
{

/**
 * Noise on the surface makes short side branches: chains from a free end to a
 * junction, shorter than the tube is wide there. Remove those shorter than
 * `factor` times the junction's radius, or than `factor` times `minimumScale` (the
 * band step) where the tube is thinner than the graph resolves, one at a time so
 * that a junction left with two branches becomes a plain vertex before the next
 * spur is judged, the least voted first (a tube's end and a sliver of noise beside
 * it: the end stays) (0: none). Returns the vertices that lost a spur, in the new
 * numbering, for StraightenFormerJunctions.
 */
std::vector<int32_t> PruneSpurs(Graph& graph, double factor, double minimumScale);

/**
 * A junction whose spur was pruned, left with two edges, is still where the
 * junction's piece was (its barycentre, pulled towards the spur, never placed on
 * rays): it goes midway between its two neighbours, back onto the branch.
 */
void StraightenFormerJunctions(Graph& graph, const std::vector<int32_t>& formerJunctions);

} // namespace graph
} // namespace centerlinevote

#endif
