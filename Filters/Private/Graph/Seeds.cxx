// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/Seeds.h"

#include "Private/Graph/Graph.h" // for DisjointSets

#include <algorithm>
#include <vector>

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
  // A confident voxel's votes: its accumulation times its confidence.
  const auto votes = [&](size_t i) { return set.Accumulation[i] * set.Confidence[i]; };
  std::vector<double> confidentVotes;
  for (size_t i = 0; i < n; ++i)
  {
    if (set.Confident[i])
    {
      confidentVotes.push_back(votes(i));
    }
  }
  double median = 0;
  if (!confidentVotes.empty())
  {
    auto middle = confidentVotes.begin() + confidentVotes.size() / 2;
    std::nth_element(confidentVotes.begin(), middle, confidentVotes.end());
    median = *middle;
  }
  std::vector<int32_t> part(n);
  std::vector<vtkIdType> confidentInPart(n, 0);
  std::vector<double> votesInPart(n, 0.0);
  std::vector<int32_t> seedOfPart(n, -1);
  for (size_t i = 0; i < n; ++i)
  {
    part[i] = parts.Find(static_cast<int32_t>(i));
    confidentInPart[part[i]] += set.Confident[i];
    votesInPart[part[i]] += set.Confident[i] ? votes(i) : 0.0;
    int32_t& s = seedOfPart[part[i]];
    if (s < 0 || set.Accumulation[i] > set.Accumulation[s])
    {
      s = static_cast<int32_t>(i);
    }
  }
  // A part of fewer confident voxels is noise, unless the rays converged on it:
  // as many votes as the minimum number of the set's median confident voxels.
  const double worth = static_cast<double>(minimumConfident) * median;
  std::vector<int32_t> seeds;
  for (size_t i = 0; i < n; ++i)
  {
    if (part[i] == static_cast<int32_t>(i) &&
      (confidentInPart[i] >= minimumConfident ||
        (confidentInPart[i] > 0 && votesInPart[i] >= worth)))
    {
      seeds.push_back(seedOfPart[i]);
    }
  }
  return seeds;
}

} // namespace graph
} // namespace centerlinevote
