// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * Steps 5 and 6 of the graph (vtkGeodesicCenterlineGraph), the paper's graph: the
 * geodesic distance cut into bands, one vertex per connected piece of a band, an
 * edge between pieces of consecutive bands that touch.
 */
#ifndef CenterlineVoteBands_h
#define CenterlineVoteBands_h

#include "Private/Graph/ConfidentSet.h"
#include "Private/Graph/Graph.h"

namespace centerlinevote
{
namespace graph
{

/**
 * The graph of the bands of width `step` (voxels) of `distance` (voxels, per voxel
 * of `set`; infinite ones belong to no band). A vertex sums its voxels (centres of
 * `grid`), weighted by their votes (confidence x accumulation); pieces are
 * connected through faces, edges and corners. `vertexOfVoxel` gets each voxel's
 * vertex (-1: in no band).
 */
Graph BandGraph(const VoxelSet& set, const VoxelGrid& grid, const std::vector<double>& distance,
  double step, std::vector<int32_t>& vertexOfVoxel);

} // namespace graph
} // namespace centerlinevote

#endif
