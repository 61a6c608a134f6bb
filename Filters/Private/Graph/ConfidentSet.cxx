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

void VoxelSet::IndexRows(const VoxelGrid& grid)
{
  const vtkIdType nx = grid.Dimensions[0];
  const vtkIdType ny = grid.Dimensions[1];
  const vtkIdType nz = grid.Dimensions[2];
  this->Nx = nx;
  this->Nxy = nx * ny;
  const size_t n = this->Voxels.size();
  this->RowOf.resize(n);
  this->RowStarts.clear();
  std::vector<vtkIdType> keys; // per row: y + ny z
  for (size_t i = 0; i < n; ++i)
  {
    const vtkIdType key = this->Voxels[i] / nx;
    if (keys.empty() || keys.back() != key)
    {
      keys.push_back(key);
      this->RowStarts.push_back(static_cast<int32_t>(i));
    }
    this->RowOf[i] = static_cast<int32_t>(keys.size() - 1);
  }
  this->RowStarts.push_back(static_cast<int32_t>(n));
  const size_t rows = keys.size();
  this->RowNeighbours.assign(8 * rows, -1);
  vtkSMPTools::For(0, static_cast<vtkIdType>(rows),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType r = b; r < e; ++r)
      {
        const vtkIdType y = keys[r] % ny, z = keys[r] / ny;
        for (int dz = -1; dz <= 1; ++dz)
        {
          for (int dy = -1; dy <= 1; ++dy)
          {
            if ((dy == 0 && dz == 0) || y + dy < 0 || y + dy >= ny || z + dz < 0 || z + dz >= nz)
            {
              continue;
            }
            const vtkIdType key = (y + dy) + ny * (z + dz);
            const auto it = std::lower_bound(keys.begin(), keys.end(), key);
            if (it != keys.end() && *it == key)
            {
              this->RowNeighbours[8 * r + RowSlot(dy, dz)] =
                static_cast<int32_t>(it - keys.begin());
            }
          }
        }
      }
    });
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
  set.IndexRows(grid);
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
