// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Rays/Walls.h"

#include "Private/Pipeline/Ranks.h"
#include "Private/Rays/RayWalk.h"

#include <algorithm>
#include <cmath>

namespace centerlinevote
{
void BuildWallMap(
  const VoxelGrid& grid, const RaySamples& samples, const Ranks& ranks, WallMap& walls)
{
  walls = WallMap();
  walls.Layout.Shape(grid);
  const vtkIdType n = samples.GetNumberOfSamples();
  std::vector<vtkIdType> blocks;
  int c[3];
  for (vtkIdType s = 0; s < n; ++s)
  {
    if (grid.VoxelOf(&samples.Origins[3 * s], c))
    {
      const vtkIdType b = walls.Layout.BlockOf(c[0], c[1], c[2]);
      if (blocks.empty() || blocks.back() != b) // neighbouring samples share blocks
      {
        blocks.push_back(b);
      }
    }
  }
  std::sort(blocks.begin(), blocks.end());
  blocks.erase(std::unique(blocks.begin(), blocks.end()), blocks.end());
  ranks.Union(blocks); // every process's walls
  walls.Layout.Blocks(grid, blocks.data(), static_cast<vtkIdType>(blocks.size()));
  walls.Bits.assign(static_cast<size_t>((walls.Layout.NumberOfValues + 31) / 32), 0u);
  for (vtkIdType s = 0; s < n; ++s)
  {
    if (grid.VoxelOf(&samples.Origins[3 * s], c))
    {
      const vtkIdType at = walls.Layout.Index(grid.Id(c[0], c[1], c[2]), c[0], c[1], c[2]);
      walls.Bits[at >> 5] |= 1u << (at & 31);
    }
  }
  ranks.Or(walls.Bits.data(), static_cast<vtkIdType>(walls.Bits.size()));
}

namespace
{
// The distance from `origin` along `d` to the middle of the first wall voxel
// met, within `reach`; with `leaveFirst`, after the ray has left the walls it
// starts in. -1: none met.
double FirstWall(const VoxelGrid& grid, const WallMap& walls, const double origin[3],
  const float d[3], double reach, bool leaveFirst)
{
  double stop = -1;
  bool left = !leaveFirst;
  WalkRayTimes(grid, origin, d, reach,
    [&](vtkIdType v, int i, int j, int k, double tIn, double tOut)
    {
      if (!walls.Holds(v, i, j, k))
      {
        left = true;
        return true;
      }
      if (!left)
      {
        return true;
      }
      stop = 0.5 * (tIn + tOut) * grid.Spacing;
      return false;
    });
  return stop;
}

// Whether the free space around the middle of a ray of `length` from `origin`
// along `d` is at least a quarter of the length wide in the four directions
// across it: a cavity as wide as it is long, or open space between two parts (see
// Walls.h), not a tube seen along its axis (the rays of a flat cap, which would
// paint the tube in parallel lines).
bool Wide(const VoxelGrid& grid, const WallMap& walls, const double origin[3], const float d[3],
  double length)
{
  const double middle[3] = { origin[0] + 0.5 * length * d[0], origin[1] + 0.5 * length * d[1],
    origin[2] + 0.5 * length * d[2] };
  double u[3] = { 0, 0, 0 };
  u[std::fabs(d[0]) < 0.57 ? 0 : (std::fabs(d[1]) < 0.57 ? 1 : 2)] = 1; // not along d
  double v[3] = { d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2], d[0] * u[1] - d[1] * u[0] };
  const double nv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (double& x : v)
  {
    x /= nv;
  }
  const double w[3] = { d[1] * v[2] - d[2] * v[1], d[2] * v[0] - d[0] * v[2],
    d[0] * v[1] - d[1] * v[0] };
  const double across = 0.25 * length;
  for (int k = 0; k < 4; ++k)
  {
    const double* e = k < 2 ? v : w;
    const float sign = k % 2 == 0 ? 1.f : -1.f;
    const float dir[3] = { sign * static_cast<float>(e[0]), sign * static_cast<float>(e[1]),
      sign * static_cast<float>(e[2]) };
    const double wall = FirstWall(grid, walls, middle, dir, across, false);
    if (wall >= 0 && wall < across)
    {
      return false;
    }
  }
  return true;
}
} // namespace

bool CrossCavities(const VoxelGrid& grid, const WallMap& walls, double length, double reach,
  RaySamples& samples, const StageProgress& progress)
{
  const vtkIdType n = samples.GetNumberOfSamples();
  std::vector<float> lengths(2 * static_cast<size_t>(n));
  const bool done = ForInBatches(
    n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType s = begin; s < end; ++s)
      {
        const float* nrm = &samples.Normals[3 * s];
        const double* o = &samples.Origins[3 * s];
        for (int side = 0; side < 2; ++side)
        {
          const float sign = side == 0 ? 1.f : -1.f;
          const float d[3] = { sign * nrm[0], sign * nrm[1], sign * nrm[2] };
          // Stopped at the nearer walls of tubes, rays made more loops where
          // neurites touch (bench/realdata/neurons.py: 136 to 193 against 73 to
          // 100): within `length` they keep it.
          const double wall = FirstWall(grid, walls, o, d, reach, true);
          const bool across = wall > length && Wide(grid, walls, o, d, wall);
          lengths[2 * s + side] = static_cast<float>(across ? wall : length);
        }
      }
    },
    progress);
  if (done)
  {
    samples.Lengths.swap(lengths);
  }
  return done;
}

} // namespace centerlinevote
