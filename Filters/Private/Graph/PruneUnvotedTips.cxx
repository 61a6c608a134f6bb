// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/PruneUnvotedTips.h"

#include <vector>

namespace centerlinevote
{
namespace graph
{

std::vector<int32_t> PruneUnvotedTips(Graph& graph)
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
  return graph.Remove(removed);
}
} // namespace graph
} // namespace centerlinevote
