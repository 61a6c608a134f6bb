// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * The rays of an accumulation cast again, by any filter after it: from the rays the
 * image carries, or from its surface sampled the same way. Any filter that casts
 * the rays again goes through PrepareRayCasting, so that all see the same rays.
 */
#ifndef CenterlineVoteRayCasting_h
#define CenterlineVoteRayCasting_h

#include "Private/Rays/RaySamples.h"
#include "Private/Rays/RayWalk.h"
#include "Private/Rays/VoxelGrid.h"

#include <string>
#include <vector>

class vtkBitArray;
class vtkImageData;
class vtkPolyData;

namespace centerlinevote
{
class Ranks;

/**
 * Everything needed to cast the rays of an accumulation again: its grid and
 * counts, the ray parameters of its field data, and the samples of its surface.
 */
struct RayCasting
{
  VoxelGrid Grid;
  VoxelLayout Layout;
  RaySamples Samples;
  vtkBitArray* AlongNormal = nullptr;
  double Length = 0;
  const float* Lengths = nullptr; // each ray's own length, when rays stopped at walls
  vtkTypeUInt32 MinimumCount = 1;
  const vtkTypeUInt32* Counts = nullptr;
  std::vector<vtkTypeUInt32> CountsCopy; // when the image's counts are not 32-bit integers

  /** The direction of ray s (unit). */
  void Direction(vtkIdType s, float d[3]) const;
  /** The voxel ray s votes for, or -1. */
  vtkIdType Vote(vtkIdType s, std::vector<vtkIdType>& visited) const
  {
    float d[3];
    this->Direction(s, d);
    const std::array<double, 3> o = this->Samples.Origins.Point(s);
    return FindVote(this->Grid, this->Layout, this->Counts, this->MinimumCount, o.data(), d,
      this->Lengths ? this->Lengths[s] : this->Length, visited);
  }
};

/**
 * Prepare `casting` from an image made by vtkNormalAccumulation (or by
 * vtkAccumulationConfidence, which keeps its arrays and field data) and the
 * surface it was made from. False, with `error` set to a sentence, when the image
 * is not an accumulation or the surface is not the one accumulated. Not
 * collective: the caller agrees on `error` with the other processes. With
 * several processes the image must carry its rays (the surface is not sampled
 * again, which would be collective).
 */
bool PrepareRayCasting(vtkImageData* image, vtkPolyData* surface, RayCasting& casting,
  std::string& error, const Ranks& ranks);

} // namespace centerlinevote

#endif
