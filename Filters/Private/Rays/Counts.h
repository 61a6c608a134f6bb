// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * The accumulation (step 1 of the method): every ray counted once in each voxel it
 * crosses, with the automatic choice of each ray's direction and, for a grid held
 * in blocks, the blocks the rays cross. Counts are lock-free atomic increments in
 * place: the same whatever the number of threads or the order of rays. Each pass
 * reports `progress` as it goes and returns false when the user stopped it.
 */
#ifndef CenterlineVoteCounts_h
#define CenterlineVoteCounts_h

#include "Private/Pipeline/Requests.h"
#include "Private/Rays/RaySamples.h"
#include "Private/Rays/VoxelGrid.h"

#include <vector>

namespace centerlinevote
{

/**
 * The blocks of `shape` that the rays of length `length` cross (along their normal
 * where `alongNormal` says 1, against it where 0, both ways when it is null), in
 * increasing order, into `blocks`. Marks are kept per page of blocks, a page made
 * when a ray first reaches it, so that the cost follows the blocks crossed, not
 * the grid. Once more than `maximumBlocks` are marked, the rays left are not
 * walked: `blocks` then has more than `maximumBlocks` blocks, not all, and
 * `walked` (if given) says how many samples were.
 */
bool MarkBlocks(const VoxelGrid& grid, const VoxelLayout& shape, const RaySamples& samples,
  double length, const std::vector<char>* alongNormal, vtkIdType maximumBlocks,
  std::vector<vtkIdType>& blocks, const StageProgress& progress = StageProgress(),
  vtkIdType* walked = nullptr);

/** Add to `counts` (held as `layout` says) every ray once in each voxel it crosses. */
bool AccumulateRays(const VoxelGrid& grid, const VoxelLayout& layout, const RaySamples& samples,
  double length, const std::vector<char>* alongNormal, vtkTypeUInt32* counts,
  const StageProgress& progress = StageProgress());

/**
 * The automatic orientation: a tube's rays converge inside it and diverge
 * outside, so of a sample's two rays (counted both ways in `counts`) the inward
 * one meets the larger count. Sets `alongNormal` (1: along the normal) per sample.
 */
bool ChooseDirections(const VoxelGrid& grid, const VoxelLayout& layout, const RaySamples& samples,
  double length, const vtkTypeUInt32* counts, std::vector<char>& alongNormal,
  const StageProgress& progress = StageProgress());

} // namespace centerlinevote

#endif
