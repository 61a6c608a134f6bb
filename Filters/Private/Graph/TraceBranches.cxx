// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/TraceBranches.h"

#include <utility>

namespace centerlinevote
{
namespace graph
{

std::vector<std::vector<vtkIdType>> TraceBranches(const Graph& graph)
{
  std::vector<std::vector<std::pair<int32_t, int32_t>>> adjacency(graph.GetNumberOfVertices());
  for (size_t e = 0; e < graph.Edges.size(); ++e)
  {
    adjacency[graph.Edges[e].first].emplace_back(graph.Edges[e].second, static_cast<int32_t>(e));
    adjacency[graph.Edges[e].second].emplace_back(graph.Edges[e].first, static_cast<int32_t>(e));
  }
  std::vector<char> used(graph.Edges.size(), 0);
  std::vector<std::vector<vtkIdType>> branches;
  auto trace = [&](int32_t start, int32_t next, int32_t edge)
  {
    std::vector<vtkIdType> chain{ start };
    used[edge] = 1;
    int32_t current = next;
    while (current != start && adjacency[current].size() == 2)
    {
      chain.push_back(current);
      int32_t following = -1;
      for (const auto& [w, e] : adjacency[current])
      {
        if (!used[e])
        {
          used[e] = 1;
          following = w;
          break;
        }
      }
      if (following < 0)
      {
        break;
      }
      current = following;
    }
    chain.push_back(current);
    branches.push_back(std::move(chain));
  };
  for (int32_t v = 0; v < static_cast<int32_t>(adjacency.size()); ++v)
  {
    if (adjacency[v].size() != 2)
    {
      for (const auto& [w, e] : adjacency[v])
      {
        if (!used[e])
        {
          trace(v, w, e);
        }
      }
    }
  }
  for (int32_t v = 0; v < static_cast<int32_t>(adjacency.size()); ++v) // loops without a junction
  {
    for (const auto& [w, e] : adjacency[v])
    {
      if (!used[e])
      {
        trace(v, w, e);
      }
    }
  }
  return branches;
}

} // namespace graph
} // namespace centerlinevote
