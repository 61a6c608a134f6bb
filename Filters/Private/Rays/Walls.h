// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * Rays across cavities (vtkNormalAccumulation, the automatic ray length of a
 * closed surface): the voxels holding a sample are the surface's walls. A ray
 * that meets no wall within the estimated length, in a cavity wider than that (a
 * neuron's soma, several of its neurites' lengths across), goes on to the wall
 * across, so that the cavity's rays meet at its centre instead of leaving a shell
 * of confidence that the graph turns into a star; it goes on only if the space
 * around the middle of its way is a quarter of its length wide across it, a
 * cavity and not a tube seen along its axis (a flat cap's rays, parallel, would
 * paint the tube). Open space between two parts passes that test too: a ray from
 * one neurite goes on to the next and bridges them (bench/realdata/neurons.py:
 * fewer pieces, more loops; asking for a wall within the length across, the
 * space enclosed, gave fewer loops but as many pieces as without the pass).
 * Included by vtkNormalAccumulation only.
 */
#ifndef CenterlineVoteWalls_h
#define CenterlineVoteWalls_h

#include "Private/Pipeline/Requests.h"
#include "Private/Rays/RaySamples.h"
#include "Private/Rays/VoxelGrid.h"

#include <vector>

namespace centerlinevote
{
class Ranks;

/** The voxels of a grid that hold a sample of the surface (of any process): a bit each. */
struct WallMap
{
  VoxelLayout Layout;              // the blocks holding a sample
  std::vector<vtkTypeUInt32> Bits; // a bit per held voxel: 1 where a sample is
  bool Holds(vtkIdType v, int i, int j, int k) const
  {
    const vtkIdType at = this->Layout.Index(v, i, j, k);
    return at >= 0 && ((this->Bits[at >> 5] >> (at & 31)) & 1u);
  }
};

/** The walls of `samples` (each process its own: collective) on `grid`. */
void BuildWallMap(
  const VoxelGrid& grid, const RaySamples& samples, const Ranks& ranks, WallMap& walls);

/**
 * Sets samples.Lengths, both ways (along the normal, against it), for every
 * sample: `length`, or, for a ray that meets no wall within it, the distance to
 * the middle of the first wall voxel it meets within `reach` across a cavity (see
 * above). False when the user stopped it (samples.Lengths is then empty).
 */
bool CrossCavities(const VoxelGrid& grid, const WallMap& walls, double length, double reach,
  RaySamples& samples, const StageProgress& progress = StageProgress());

} // namespace centerlinevote

#endif
