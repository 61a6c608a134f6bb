// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * Steps 1 and 2 of the graph (vtkGeodesicCenterlineGraph): the voxels of
 * confidence at least the threshold, and their dilation by a ball, kept sparse
 * (the set is thin: the tubes' axes), with each voxel's neighbours in the set and
 * the values of the maps there, for the steps that follow.
 */
#ifndef CenterlineVoteConfidentSet_h
#define CenterlineVoteConfidentSet_h

#include "Private/Rays/VoxelGrid.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

class vtkDataArray;

namespace centerlinevote
{
class Ranks;

namespace graph
{

/** The maps of an image of vtkAccumulationConfidence, and where they hold each voxel. */
struct Maps
{
  VoxelGrid Grid;
  VoxelLayout Layout;
  vtkDataArray* Accumulation = nullptr;
  vtkDataArray* Confidence = nullptr;
  vtkDataArray* Radius = nullptr;

  /** The value of `map` at voxel v (0 where a grid held in blocks holds nothing). */
  double Value(vtkDataArray* map, vtkIdType v) const;
};

/** A sparse set of voxels of a grid. */
struct VoxelSet
{
  std::vector<vtkIdType> Voxels;   // sorted voxel ids
  std::vector<int32_t> Neighbours; // 26 per voxel (the first 6 share a face): place or -1
  std::vector<char> Confident;     // 1 for the voxels that were confident
  std::vector<double> Accumulation, Confidence, Radius; // the maps' values at each voxel

  size_t GetNumberOfVoxels() const { return this->Voxels.size(); }
  /** The place of voxel v in the set, or -1. */
  int32_t Find(vtkIdType v) const
  {
    auto it = std::lower_bound(this->Voxels.begin(), this->Voxels.end(), v);
    return it == this->Voxels.end() || *it != v ? -1
                                                : static_cast<int32_t>(it - this->Voxels.begin());
  }
};

/** Step 1: the voxels of confidence at least `threshold` (and above 0: voted), sorted. */
std::vector<vtkIdType> ThresholdConfidence(const Maps& maps, double threshold);

/**
 * Step 2: the `confident` voxels dilated by a ball of `radius` voxels (at least 1),
 * with neighbours and map values. False, with `error` set, when the set would have
 * too many voxels to number with 32 bits.
 */
bool Dilate(const std::vector<vtkIdType>& confident, const Maps& maps, double radius, VoxelSet& set,
  std::string& error);

/**
 * With several processes, each holding the blocks of the maps its own rays cross:
 * the maps' values on `set` (the same set on every process) from the processes
 * that hold each voxel (where a process does not hold one its values are 0;
 * where it does they are all rays': the largest is the value). Sent as the maps
 * hold them (32-bit counts, floats: exact). Collective.
 */
void ShareValues(VoxelSet& set, const Ranks& ranks);

} // namespace graph
} // namespace centerlinevote

#endif
