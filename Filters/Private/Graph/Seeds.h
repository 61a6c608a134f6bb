// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * Step 3 of the graph (vtkGeodesicCenterlineGraph): the connected parts of the
 * dilated set, and where the geodesic distance of each starts.
 */
#ifndef CenterlineVoteSeeds_h
#define CenterlineVoteSeeds_h

#include "Private/Graph/ConfidentSet.h"

namespace centerlinevote
{
namespace graph
{

/**
 * One seed per connected part of `set` with at least `minimumConfident` confident
 * voxels (smaller parts are noise), or with as many votes (accumulation times
 * confidence, over its confident voxels) as `minimumConfident` of the set's median
 * confident voxel (rays converged on it: a noisy round cap's centre, which a gap of
 * spread votes cut off from its axis): its voxel of largest accumulation, the first
 * on a tie. Parts are connected through faces, as the fast marching moves: a
 * piece that touches the rest only along an edge or at a corner is a part of its
 * own, never one the marching cannot reach. Places in the set, in the order of the
 * parts' first voxels.
 */
std::vector<int32_t> Seeds(const VoxelSet& set, vtkIdType minimumConfident);

} // namespace graph
} // namespace centerlinevote

#endif
