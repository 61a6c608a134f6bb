// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * A repair, after the bands of the graph (vtkGeodesicCenterlineGraph).
 */
#ifndef CenterlineVotePruneUnvotedTips_h
#define CenterlineVotePruneUnvotedTips_h

#include "Private/Graph/Graph.h"

namespace centerlinevote
{
namespace graph
{

/**
 * The dilation reaches past the confident voxels, so bands end in pieces that no
 * ray voted for: tips that stick out of the axis by the dilation radius. Remove
 * such vertices while they are ends (or alone); unvoted vertices that join voted
 * ones stay, since they carry the connection.
 * Returns each old vertex's new number (-1: removed).
 */
std::vector<int32_t> PruneUnvotedTips(Graph& graph);

} // namespace graph
} // namespace centerlinevote

#endif
