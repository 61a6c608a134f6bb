// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/Seeds.h"

#include "Private/Graph/Graph.h" // for DisjointSets

namespace centerlinevote
{
namespace graph
{

std::vector<int32_t> Seeds(const VoxelSet& set, vtkIdType minimumConfident)
{
  const size_t n = set.GetNumberOfVoxels();
  DisjointSets parts(n);
  for (size_t i = 0; i < n; ++i)
  {
    for (int k = 0; k < 6; ++k)
    {
      const int32_t j = set.Neighbour(static_cast<int32_t>(i), k);
      if (j > static_cast<int32_t>(i))
      {
        parts.Union(static_cast<int32_t>(i), j);
      }
    }
  }
  std::vector<int32_t> part(n);
  std::vector<vtkIdType> confidentInPart(n, 0);
  std::vector<int32_t> seedOfPart(n, -1);
  for (size_t i = 0; i < n; ++i)
  {
    part[i] = parts.Find(static_cast<int32_t>(i));
    confidentInPart[part[i]] += set.Confident[i];
    int32_t& s = seedOfPart[part[i]];
    if (s < 0 || set.Accumulation[i] > set.Accumulation[s])
    {
      s = static_cast<int32_t>(i);
    }
  }
  std::vector<int32_t> seeds;
  for (size_t i = 0; i < n; ++i)
  {
    if (part[i] == static_cast<int32_t>(i) && confidentInPart[i] >= minimumConfident)
    {
      seeds.push_back(seedOfPart[i]);
    }
  }
  return seeds;
}

} // namespace graph
} // namespace centerlinevote
