// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/SmoothBranches.h"

#include <algorithm>
#include <array>

namespace centerlinevote
{
namespace graph
{

void SmoothBranches(Graph& graph, int passes)
{
  std::vector<Vertex>& vertices = graph.Vertices;
  const size_t n = vertices.size();
  const std::vector<std::vector<int32_t>> neighbours = graph.Neighbours();
  std::vector<std::array<double, 3>> x(n), moved(n);
  for (size_t v = 0; v < n; ++v)
  {
    vertices[v].Position(x[v].data());
  }
  for (int pass = 0; pass < 2 * passes; ++pass)
  {
    const double step = pass % 2 == 0 ? 0.5 : -0.53;
    for (size_t v = 0; v < n; ++v)
    {
      moved[v] = x[v];
      if (neighbours[v].size() != 2)
      {
        continue;
      }
      for (int a = 0; a < 3; ++a)
      {
        const double mean = 0.5 * (x[neighbours[v][0]][a] + x[neighbours[v][1]][a]);
        moved[v][a] = x[v][a] + step * (mean - x[v][a]);
      }
    }
    x.swap(moved);
  }
  for (size_t v = 0; v < n; ++v)
  {
    if (neighbours[v].size() == 2)
    {
      const double radius = vertices[v].Radius();
      std::copy(x[v].begin(), x[v].end(), vertices[v].Point);
      vertices[v].PointRadius = radius;
      vertices[v].Placed = true;
    }
  }
}
} // namespace graph
} // namespace centerlinevote
