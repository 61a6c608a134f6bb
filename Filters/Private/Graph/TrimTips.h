// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * A repair, after the bands of the graph (vtkGeodesicCenterlineGraph).
 */
#ifndef CenterlineVoteTrimTips_h
#define CenterlineVoteTrimTips_h

#include "Private/Graph/Graph.h"

namespace centerlinevote
{
namespace graph
{

/**
 * The ends of the bands' graph that nothing can place. The dilation reaches past
 * the confident voxels, so bands end in pieces that no ray voted for: tips that
 * stick out of the axis by the dilation radius. Remove such vertices while they
 * are ends (or alone); unvoted vertices that join voted ones stay, since they
 * carry the connection. Then a tip that fewer rays voted for than a vertex is
 * placed on (PlacementVoters: a sliver of a band past the last full one, where a
 * cut or a cap ends a tube, its barycentre wherever one vote fell) is merged into
 * its neighbour when that one has enough: the neighbour is the end, with the
 * sliver's rays. So is a tip of less than a tenth of the votes of the vertex of
 * degree 2 it continues (a sliver, its few rays a noisy cap's last).
 * Returns each old vertex's new number (-1: removed; a merged tip: its neighbour's).
 */
std::vector<int32_t> TrimTips(Graph& graph);

} // namespace graph
} // namespace centerlinevote

#endif
