// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/PlaceJunctions.h"

#include "Private/Geometry.h"

namespace centerlinevote
{
namespace graph
{

void PlaceJunctions(Graph& graph, double maximumMove)
{
  std::vector<Vertex>& vertices = graph.Vertices;
  using Vector = Eigen::Vector3d;
  const size_t n = vertices.size();
  const std::vector<std::vector<int32_t>> neighbours = graph.Neighbours();
  auto position = [&](int32_t v)
  {
    double x[3];
    vertices[v].Position(x);
    return Vector(x[0], x[1], x[2]);
  };
  std::vector<std::pair<size_t, Vector>> moves;
  for (size_t j = 0; j < n; ++j)
  {
    if (neighbours[j].size() < 3)
    {
      continue;
    }
    LinesMeet axes;
    size_t lines = 0;
    for (int32_t w1 : neighbours[j])
    {
      if (!vertices[w1].Placed || neighbours[w1].size() != 2)
      {
        continue;
      }
      const int32_t w2 =
        neighbours[w1][0] == static_cast<int32_t>(j) ? neighbours[w1][1] : neighbours[w1][0];
      if (!vertices[w2].Placed)
      {
        continue;
      }
      const Vector p1 = position(w1);
      const Vector d = (p1 - position(w2)).normalized();
      if (!d.allFinite())
      {
        continue;
      }
      axes.Add(p1, d);
      ++lines;
    }
    if (lines < 3)
    {
      continue;
    }
    const Vector centre = position(static_cast<int32_t>(j));
    const Vector x = axes.Solve(centre);
    if (x.allFinite() && (x - centre).norm() <= maximumMove)
    {
      moves.emplace_back(j, x);
    }
  }
  for (const auto& [j, x] : moves)
  {
    vertices[j].Point[0] = x[0];
    vertices[j].Point[1] = x[1];
    vertices[j].Point[2] = x[2];
    if (!vertices[j].Placed)
    {
      vertices[j].PointRadius = vertices[j].Radius();
      vertices[j].Placed = true;
    }
  }
}
} // namespace graph
} // namespace centerlinevote
