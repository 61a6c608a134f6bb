// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/MergeJunctions.h"

#include "vtkMath.h"

#include <algorithm>

namespace centerlinevote
{
namespace graph
{

bool MergeJunctions(Graph& graph)
{
  std::vector<Vertex>& vertices = graph.Vertices;
  const size_t n = vertices.size();
  std::vector<size_t> degree(n, 0);
  std::vector<double> around(n, 0.0); // the widest radius at a vertex and its neighbours
  for (size_t v = 0; v < n; ++v)
  {
    around[v] = vertices[v].Radius();
  }
  for (const auto& e : graph.Edges)
  {
    ++degree[e.first];
    ++degree[e.second];
    around[e.first] = std::max(around[e.first], vertices[e.second].Radius());
    around[e.second] = std::max(around[e.second], vertices[e.first].Radius());
  }
  std::vector<double> length;
  const WeightedAdjacency adjacency = graph.Adjacency(&length);
  DisjointSets groups(n);
  bool merged = false;
  for (size_t e = 0; e < graph.Edges.size(); ++e)
  {
    const auto [a, b] = graph.Edges[e];
    const double widest = std::max(around[a], around[b]);
    const bool shortJunctionEdge = degree[a] >= 3 && degree[b] >= 3 && length[e] < 1.5 * widest;
    const double loop = 2 * vtkMath::Pi() * widest;
    if (shortJunctionEdge || length[e] + PathLength(adjacency, a, b, loop - length[e], true) < loop)
    {
      groups.Union(a, b);
      merged = true;
    }
  }
  if (!merged)
  {
    return false;
  }
  // Each group becomes its first vertex, with the sums of all of them (its
  // position the barycentre of all; PlaceJunctions may move it after).
  std::vector<char> removed(n, 0);
  for (size_t v = 0; v < n; ++v)
  {
    const int32_t root = groups.Find(static_cast<int32_t>(v));
    if (root == static_cast<int32_t>(v))
    {
      continue;
    }
    vertices[root].Merge(vertices[v]);
    removed[v] = 1;
  }
  std::vector<Edge> rewired;
  for (const auto& [a, b] : graph.Edges)
  {
    const int32_t ra = groups.Find(a), rb = groups.Find(b);
    if (ra != rb)
    {
      rewired.emplace_back(std::min(ra, rb), std::max(ra, rb));
    }
  }
  std::sort(rewired.begin(), rewired.end());
  rewired.erase(std::unique(rewired.begin(), rewired.end()), rewired.end());
  graph.Edges.swap(rewired);
  graph.Remove(removed);
  return true;
}
} // namespace graph
} // namespace centerlinevote
