// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/PlaceJunctions.h"

#include "Private/Geometry.h"
#include "Private/Graph/MergeJunctions.h"

#include <algorithm>

namespace centerlinevote
{
namespace graph
{

namespace
{
using Vector = Eigen::Vector3d;

// Where the vertex is (see Vertex::Position), as a vector.
Vector Where(const Vertex& v)
{
  double x[3];
  v.Position(x);
  return Vector(x[0], x[1], x[2]);
}

// The junctions' moves to where their branches' axes meet (see PlaceJunctions);
// with `unplacedOnly`, of the junctions not placed yet only.
void MoveJunctions(Graph& graph, double maximumMove, bool unplacedOnly = false)
{
  std::vector<Vertex>& vertices = graph.Vertices;
  const size_t n = vertices.size();
  const std::vector<std::vector<int32_t>> neighbours = graph.Neighbours();
  auto position = [&](int32_t v) { return Where(vertices[v]); };
  std::vector<std::pair<size_t, Vector>> moves;
  for (size_t j = 0; j < n; ++j)
  {
    if (neighbours[j].size() < 3 || (unplacedOnly && vertices[j].Placed))
    {
      continue;
    }
    LinesMeet axes;
    size_t lines = 0;
    double widest = 0; // the widest branch's radius, by its first vertex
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
      widest = std::max(widest, vertices[w1].Radius());
    }
    if (lines < 3)
    {
      continue;
    }
    // Tubes of radius r at an angle a part r / sin(a / 2) past where their axes
    // meet: the junction's piece is there, up to 2 r away for a fork of 60 degrees.
    // (Bands alone, 2 of them, held back a noisy cloud's junction 0.01 radius short
    // of the move it needed and left it 1.2 radii in the crotch, bench/accuracy's
    // tree with seed 23; the thin tree's noisy clouds: p95 0.12-0.20 -> 0.08-0.12.)
    const double reach = std::max(maximumMove, 2 * widest);
    const Vector centre = position(static_cast<int32_t>(j));
    const Vector x = axes.Solve(centre);
    if (x.allFinite() && (x - centre).norm() <= reach)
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
} // namespace

void PlaceJunctions(Graph& graph, double maximumMove)
{
  MoveJunctions(graph, maximumMove);
  if (TrimBehindJunctions(graph, maximumMove))
  {
    MoveJunctions(graph, maximumMove);
  }
  // Placed, the junctions of a loop can come closer together (each where its axes
  // meet, the hooks behind it gone): a loop now shorter than its tube's
  // circumference holds no hole, and is merged into one vertex, placed in turn
  // (the others stay where they are: a second placement of a placed junction moves
  // it again). In navis' neurons' tufts, 5 to 10 loops a cell.
  if (MergeJunctions(graph))
  {
    MoveJunctions(graph, maximumMove, true);
  }
}

bool TrimBehindJunctions(Graph& graph, double reach)
{
  std::vector<Vertex>& vertices = graph.Vertices;
  const size_t n = vertices.size();
  const std::vector<std::vector<int32_t>> neighbours = graph.Neighbours();
  auto position = [&](int32_t v) { return Where(vertices[v]); };
  std::vector<char> removed(n, 0);
  std::vector<Edge> added;
  for (size_t j = 0; j < n; ++j)
  {
    if (neighbours[j].size() < 3 || !vertices[j].Placed)
    {
      continue;
    }
    const int32_t junction = static_cast<int32_t>(j);
    const Vector centre = position(junction);
    for (int32_t first : neighbours[j])
    {
      // The branch's vertices within reach, then the first one beyond (or its end).
      std::vector<int32_t> near;
      int32_t previous = junction, current = first;
      while (neighbours[current].size() == 2 && !removed[current] &&
        (position(current) - centre).norm() <= reach)
      {
        near.push_back(current);
        const int32_t next =
          neighbours[current][0] == previous ? neighbours[current][1] : neighbours[current][0];
        previous = current;
        current = next;
      }
      if (near.empty() || current == junction || removed[current])
      {
        continue;
      }
      const Vector ahead = position(current) - centre;
      std::vector<int32_t> kept;
      for (int32_t v : near)
      {
        if ((position(v) - centre).dot(ahead) > 0)
        {
          kept.push_back(v);
        }
        else
        {
          removed[v] = 1;
        }
      }
      if (kept.size() == near.size())
      {
        continue;
      }
      // The branch again: junction, the vertices ahead in their order, the one beyond.
      int32_t from = junction;
      kept.push_back(current);
      for (int32_t v : kept)
      {
        added.emplace_back(std::min(from, v), std::max(from, v));
        from = v;
      }
    }
  }
  if (added.empty())
  {
    return false;
  }
  graph.Edges.insert(graph.Edges.end(), added.begin(), added.end());
  graph.Remove(removed);
  graph.SortEdges();
  return true;
}

} // namespace graph
} // namespace centerlinevote
