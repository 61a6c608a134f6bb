// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * The exact voxel walk of a ray (a 3D DDA, Amanatides and Woo 1987), which visits
 * every voxel the ray crosses once, and the vote of a ray: both hot, both inline.
 */
#ifndef CenterlineVoteRayWalk_h
#define CenterlineVoteRayWalk_h

#include "Private/Rays/VoxelGrid.h"

#include <cmath>
#include <limits>
#include <vector>

namespace centerlinevote
{

/**
 * Walk the ray origin + t dir, 0 <= t <= length (world units, `dir` unit), over
 * `grid`, calling visit(voxelId, i, j, k, tIn, tOut) once for every voxel it
 * crosses, in order from the origin, with the ray's times (in voxels: t / Spacing)
 * where it enters and leaves the voxel. Stops early when visit returns false or the
 * ray leaves the grid.
 */
template <typename Visitor>
inline void WalkRayTimes(
  const VoxelGrid& grid, const double origin[3], const float dir[3], double length, Visitor&& visit)
{
  const double inv = 1.0 / grid.Spacing;
  const double len = length * inv; // in voxel units
  double u[3];
  int idx[3];
  int step[3];
  double tMax[3];
  double tDelta[3];
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    // Voxel i covers [i - 1/2, i + 1/2) around its centre; shift so it is [i, i + 1).
    u[a] = (origin[a] - grid.Origin[a]) * inv + 0.5;
    idx[a] = static_cast<int>(std::floor(u[a]));
    const double d = dir[a];
    if (d > 0)
    {
      step[a] = 1;
      tDelta[a] = 1.0 / d;
      tMax[a] = (idx[a] + 1 - u[a]) / d;
    }
    else if (d < 0)
    {
      step[a] = -1;
      tDelta[a] = -1.0 / d;
      tMax[a] = (u[a] - idx[a]) / -d;
    }
    else
    {
      step[a] = 0;
      tDelta[a] = inf;
      tMax[a] = inf;
    }
  }
  const vtkIdType nx = grid.Dimensions[0];
  const vtkIdType nxy = nx * grid.Dimensions[1];
  double tIn = 0;
  for (;;)
  {
    if (idx[0] < 0 || idx[1] < 0 || idx[2] < 0 || idx[0] >= grid.Dimensions[0] ||
      idx[1] >= grid.Dimensions[1] || idx[2] >= grid.Dimensions[2])
    {
      return; // the grid is convex: a ray that left it does not come back
    }
    const int a =
      (tMax[0] <= tMax[1]) ? (tMax[0] <= tMax[2] ? 0 : 2) : (tMax[1] <= tMax[2] ? 1 : 2);
    if (!visit(idx[0] + nx * idx[1] + nxy * idx[2], idx[0], idx[1], idx[2], tIn, tMax[a]))
    {
      return;
    }
    if (tMax[a] > len)
    {
      return;
    }
    tIn = tMax[a];
    idx[a] += step[a];
    tMax[a] += tDelta[a];
  }
}

/** WalkRayTimes without the times: visit(voxelId, i, j, k). */
template <typename Visitor>
inline void WalkRay(
  const VoxelGrid& grid, const double origin[3], const float dir[3], double length, Visitor&& visit)
{
  WalkRayTimes(grid, origin, dir, length,
    [&visit](vtkIdType v, int i, int j, int k, double, double) { return visit(v, i, j, k); });
}

/**
 * The voxel the ray votes for: the one of largest count along it, the middle one
 * of the first run of equal largest counts (a flat peak must not pull votes
 * towards the scanned side); -1 when the largest count is below `minimumCount`,
 * or is that of the voxel the ray starts in: a ray whose count never rises above
 * its start, on the surface among its neighbours' origins, met no axis (noise has
 * turned its normal), and its vote would make the surface confident.
 * `counts` are held as `layout` says. `visited` is scratch space.
 */
inline vtkIdType FindVote(const VoxelGrid& grid, const VoxelLayout& layout,
  const vtkTypeUInt32* counts, vtkTypeUInt32 minimumCount, const double origin[3],
  const float dir[3], double length, std::vector<vtkIdType>& visited)
{
  vtkTypeUInt32 best = 0;
  vtkIdType runStart = -1, runLength = 0, step = 0;
  bool inRun = false;
  visited.clear();
  WalkRay(grid, origin, dir, length,
    [&](vtkIdType v, int i, int j, int k)
    {
      visited.push_back(v);
      const vtkIdType at = layout.Index(v, i, j, k);
      const vtkTypeUInt32 c = at < 0 ? 0 : counts[at];
      if (c > best)
      {
        best = c;
        runStart = step;
        runLength = 1;
        inRun = true;
      }
      else if (c == best && inRun)
      {
        ++runLength;
      }
      else
      {
        inRun = false;
      }
      ++step;
      return true;
    });
  return (runStart > 0 && best >= minimumCount) ? visited[runStart + (runLength - 1) / 2] : -1;
}

} // namespace centerlinevote

#endif
