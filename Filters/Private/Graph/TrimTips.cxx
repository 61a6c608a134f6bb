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
  // Tips too thinly voted to place, into their neighbour (once: not a chain), and
  // slivers of a band past a tube's last: tips of a tenth of the votes of the
  // vertex they continue (one of degree 2; beside a junction a tip may be a thin
  // twig's off a wide trunk). A sliver's few rays are a noisy cap's last: on the
  // noisy one-sided clouds of bench/accuracy such ends stood up to 0.47 radius past
  // and beside the cap's centre, on 3 rays. Measured on its 77 cases and 105
  // re-seeded clouds (with PlaceOnRays' ends of too few cap rays): p95 of 26 runs
  // nearer (the Y's noisy cloud 0.127 -> 0.088, its noisy mesh 0.146 -> 0.092), 5
  // farther by at most 0.026, none failing; the clouds' end errors, median 0.150 ->
  // 0.077 radius. A quarter took more nearer and more farther (the tree's noisy
  // cloud 0.106 -> 0.126).
  constexpr double SliverShare = 0.1;
  std::vector<int32_t> into(n, -1);
  for (size_t v = 0; v < n; ++v)
  {
    if (removed[v] || degree[v] != 1)
    {
      continue;
    }
    for (const int32_t w : neighbours[v])
    {
      const bool thin = vertices[v].Votes < PlacementVoters ||
        (degree[w] == 2 && vertices[v].Votes < SliverShare * vertices[w].Votes);
      if (thin && !removed[w] && into[w] < 0 && vertices[w].Votes >= PlacementVoters)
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
