// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/TrimTips.h"

#include "Private/Graph/PlaceOnRays.h"

#include <vector>

namespace centerlinevote
{
namespace graph
{

std::vector<int32_t> TrimTips(Graph& graph)
{
  std::vector<Vertex>& vertices = graph.Vertices;
  const size_t n = vertices.size();
  const std::vector<std::vector<int32_t>> neighbours = graph.Neighbours();
  std::vector<size_t> degree(n);
  std::vector<char> removed(n, 0);
  std::vector<int32_t> queue;
  for (size_t v = 0; v < n; ++v)
  {
    degree[v] = neighbours[v].size();
    if (vertices[v].Votes == 0 && degree[v] <= 1)
    {
      queue.push_back(static_cast<int32_t>(v));
    }
  }
  while (!queue.empty())
  {
    const int32_t v = queue.back();
    queue.pop_back();
    if (removed[v])
    {
      continue;
    }
    removed[v] = 1;
    for (int32_t w : neighbours[v])
    {
      if (!removed[w] && --degree[w] <= 1 && vertices[w].Votes == 0)
      {
        queue.push_back(w);
      }
    }
  }
  // Tips too thinly voted to place, into their neighbour (once: not a chain).
  std::vector<int32_t> into(n, -1);
  for (size_t v = 0; v < n; ++v)
  {
    if (removed[v] || degree[v] != 1 || !(vertices[v].Votes < PlacementVoters))
    {
      continue;
    }
    for (const int32_t w : neighbours[v])
    {
      if (!removed[w] && into[w] < 0 && vertices[w].Votes >= PlacementVoters)
      {
        vertices[w].Merge(vertices[v]);
        into[v] = w;
        removed[v] = 1;
      }
    }
  }
  std::vector<int32_t> renumber = graph.Remove(removed);
  for (size_t v = 0; v < n; ++v)
  {
    if (into[v] >= 0)
    {
      renumber[v] = renumber[into[v]];
    }
  }
  return renumber;
}
} // namespace graph
} // namespace centerlinevote
