// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/ConfidentSet.h"

#include "Private/Pipeline/Ranks.h"

#include "vtkDataArray.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace centerlinevote
{
namespace graph
{

namespace
{
struct Offsets
{
  int Offset[26][3];
  Offsets()
  {
    int n = 0;
    const int faces[6][3] = { { -1, 0, 0 }, { 1, 0, 0 }, { 0, -1, 0 }, { 0, 1, 0 }, { 0, 0, -1 },
      { 0, 0, 1 } };
    for (const auto& f : faces)
    {
      std::copy(f, f + 3, this->Offset[n++]);
    }
    for (int z = -1; z <= 1; ++z)
      for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x)
        {
          if (std::abs(x) + std::abs(y) + std::abs(z) > 1)
          {
            this->Offset[n][0] = x;
            this->Offset[n][1] = y;
            this->Offset[n][2] = z;
            ++n;
          }
        }
  }
};
const Offsets offsets;
}

double Maps::Value(vtkDataArray* map, vtkIdType v) const
{
  const vtkIdType at = this->Layout.Index(v);
  return at < 0 ? 0.0 : map->GetComponent(at, 0);
}

std::vector<vtkIdType> ThresholdConfidence(const Maps& maps, double threshold)
{
  vtkSMPThreadLocal<std::vector<vtkIdType>> local;
  vtkSMPTools::For(0, maps.Layout.NumberOfValues,
    [&](vtkIdType b, vtkIdType e)
    {
      auto& mine = local.Local();
      for (vtkIdType at = b; at < e; ++at)
      {
        const double c = maps.Confidence->GetComponent(at, 0);
        if (c > 0 && c >= threshold)
        {
          mine.push_back(maps.Layout.VoxelAt(at)); // a voted voxel: inside the grid
        }
      }
    });
  std::vector<vtkIdType> confident;
  for (auto& part : local)
  {
    confident.insert(confident.end(), part.begin(), part.end());
  }
  std::sort(confident.begin(), confident.end());
  return confident;
}

bool Dilate(const std::vector<vtkIdType>& confident, const Maps& maps, double radius, VoxelSet& set,
  std::string& error)
{
  const VoxelGrid& grid = maps.Grid;
  const double rv = std::max(1.0, radius);
  const int ri = static_cast<int>(std::floor(rv));
  std::vector<std::array<int, 3>> ball;
  for (int z = -ri; z <= ri; ++z)
    for (int y = -ri; y <= ri; ++y)
      for (int x = -ri; x <= ri; ++x)
      {
        if (x * x + y * y + z * z <= rv * rv + 1e-9)
        {
          ball.push_back({ x, y, z });
        }
      }
  set = VoxelSet();
  set.Voxels.reserve(confident.size() * ball.size());
  for (vtkIdType v : confident)
  {
    int c[3];
    grid.Coordinates(v, c);
    for (const auto& o : ball)
    {
      const int x = c[0] + o[0], y = c[1] + o[1], z = c[2] + o[2];
      if (grid.Contains(x, y, z))
      {
        set.Voxels.push_back(grid.Id(x, y, z));
      }
    }
  }
  std::sort(set.Voxels.begin(), set.Voxels.end());
  set.Voxels.erase(std::unique(set.Voxels.begin(), set.Voxels.end()), set.Voxels.end());
  const size_t n = set.Voxels.size();
  if (n >= static_cast<size_t>(std::numeric_limits<int32_t>::max()))
  {
    error = "the dilated confident set has " + std::to_string(n) +
      " voxels, too many: raise ConfidenceThreshold";
    set = VoxelSet();
    return false;
  }
  // The neighbours: for each of the 26 offsets, the voxels' neighbour ids grow
  // with theirs, so one sweep along the sorted voxels finds them all.
  set.Neighbours.assign(26 * n, -1);
  vtkSMPTools::For(0, 26,
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType k = first; k < last; ++k)
      {
        const int* o = offsets.Offset[k];
        size_t at = 0;
        for (size_t i = 0; i < n; ++i)
        {
          int c[3];
          grid.Coordinates(set.Voxels[i], c);
          const int x = c[0] + o[0], y = c[1] + o[1], z = c[2] + o[2];
          if (!grid.Contains(x, y, z))
          {
            continue;
          }
          const vtkIdType w = grid.Id(x, y, z);
          while (at < n && set.Voxels[at] < w)
          {
            ++at;
          }
          if (at < n && set.Voxels[at] == w)
          {
            set.Neighbours[26 * i + k] = static_cast<int32_t>(at);
          }
        }
      }
    });
  set.Accumulation.resize(n);
  set.Confidence.resize(n);
  set.Radius.resize(n);
  vtkSMPTools::For(0, static_cast<vtkIdType>(n),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        const vtkIdType v = set.Voxels[i];
        set.Accumulation[i] = maps.Value(maps.Accumulation, v);
        set.Confidence[i] = maps.Value(maps.Confidence, v);
        set.Radius[i] = maps.Value(maps.Radius, v);
      }
    });
  set.Confident.assign(n, 0);
  for (size_t i = 0, c = 0; i < n; ++i)
  {
    while (c < confident.size() && confident[c] < set.Voxels[i])
    {
      ++c;
    }
    set.Confident[i] = c < confident.size() && confident[c] == set.Voxels[i];
  }
  return true;
}

void ShareValues(VoxelSet& set, const Ranks& ranks)
{
  if (!ranks.Parallel())
  {
    return;
  }
  const size_t n = set.GetNumberOfVoxels();
  std::vector<vtkTypeUInt32> counts(n);
  std::vector<float> maps(2 * n); // confidence, then radius
  for (size_t i = 0; i < n; ++i)
  {
    counts[i] = static_cast<vtkTypeUInt32>(set.Accumulation[i]);
    maps[i] = static_cast<float>(set.Confidence[i]);
    maps[n + i] = static_cast<float>(set.Radius[i]);
  }
  ranks.Max(counts.data(), static_cast<vtkIdType>(n));
  ranks.Max(maps.data(), static_cast<vtkIdType>(2 * n));
  for (size_t i = 0; i < n; ++i)
  {
    set.Accumulation[i] = counts[i];
    set.Confidence[i] = maps[i];
    set.Radius[i] = maps[n + i];
  }
}

} // namespace graph
} // namespace centerlinevote
