// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * Step 4 of the graph (vtkGeodesicCenterlineGraph): the geodesic distance inside
 * the dilated set.
 */
#ifndef CenterlineVoteFastMarching_h
#define CenterlineVoteFastMarching_h

#include "Private/Graph/ConfidentSet.h"

namespace centerlinevote
{
namespace graph
{

/**
 * First-order fast marching (Sethian) on the 6-neighbour grid of `set`, unit speed,
 * in voxels, from the `seeds` (places in the set) at distance 0. Voxels the front
 * never reaches (parts without a seed) are at infinity.
 */
std::vector<double> FastMarching(const VoxelSet& set, const std::vector<int32_t>& seeds);

} // namespace graph
} // namespace centerlinevote

#endif
