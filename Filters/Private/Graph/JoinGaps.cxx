// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/JoinGaps.h"

#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>
#include <utility>

namespace centerlinevote
{
namespace graph
{

void JoinGaps(Graph& graph, double factor, double minimumScale,
  const std::function<double()>& resolutionOf, const Walls& wallsBetween)
{
  const std::vector<Vertex>& vertices = graph.Vertices;
  const size_t n = vertices.size();
  if (!(factor > 0) || n < 2)
  {
    return;
  }
  const std::vector<std::vector<int32_t>> neighbours = graph.Neighbours();
  DisjointSets pieces(n);
  for (const auto& e : graph.Edges)
  {
    pieces.Union(e.first, e.second);
  }
  WeightedAdjacency adjacency = graph.Adjacency(); // loops a gap would close
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(n));
  double widest = 0;
  for (size_t v = 0; v < n; ++v)
  {
    double x[3];
    vertices[v].Position(x);
    points->SetPoint(static_cast<vtkIdType>(v), x);
    widest = std::max(widest, vertices[v].Radius());
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator();

  struct Gap
  {
    double Length;
    int32_t End;
    int32_t Other;
    bool OnlyApart; // taken only while the two are on different pieces
    double Loop;    // the shortest loop it may close: the tube's circumference
    bool Facing;    // the other is an end that points back at this one
    bool operator<(const Gap& g) const
    {
      return std::tie(this->Length, this->End, this->Other) < std::tie(g.Length, g.End, g.Other);
    }
  };
  // A piece that leaves another from an end within the other's tube (their tubes
  // overlap there: closer than their radii together) is a branch that lost its
  // junction, its end beside its parent whichever way it faces; unless the piece
  // runs alongside the other (a few vertices further in, still that close).
  vtkNew<vtkIdList> beside;
  auto attaches = [&](int32_t end, int32_t other)
  {
    const double touch = vertices[end].Radius() + vertices[other].Radius();
    double x[3], y[3];
    points->GetPoint(end, x);
    points->GetPoint(other, y);
    if (pieces.Find(end) == pieces.Find(other) ||
      !(vtkMath::Distance2BetweenPoints(x, y) < touch * touch))
    {
      return false;
    }
    int32_t previous = end, at = end;
    for (int step = 0; step < 3 && (step == 0 || neighbours[at].size() == 2); ++step)
    {
      const int32_t next = neighbours[at][0] != previous ? neighbours[at][0] : neighbours[at][1];
      previous = at;
      at = next;
    }
    points->GetPoint(at, x);
    locator->FindPointsWithinRadius(touch, x, beside);
    for (vtkIdType k = 0; k < beside->GetNumberOfIds(); ++k)
    {
      if (pieces.Find(static_cast<int32_t>(beside->GetId(k))) == pieces.Find(other))
      {
        return false;
      }
    }
    return true;
  };
  // An end's way out: from its one neighbour to it, of unit length (false when
  // the two coincide).
  auto wayOut = [&](size_t end, double out[3])
  {
    double x[3];
    points->GetPoint(static_cast<vtkIdType>(end), x);
    points->GetPoint(neighbours[end][0], out);
    vtkMath::Subtract(x, out, out);
    return vtkMath::Normalize(out) > 0;
  };
  std::vector<Gap> gaps;
  vtkNew<vtkIdList> near;
  for (size_t v = 0; v < n; ++v)
  {
    if (neighbours[v].size() > 1)
    {
      continue;
    }
    double x[3], out[3] = { 0, 0, 0 };
    points->GetPoint(static_cast<vtkIdType>(v), x);
    if (neighbours[v].size() == 1 && !wayOut(v, out))
    {
      continue;
    }
    const double scale = std::max(vertices[v].Radius(), minimumScale);
    locator->FindPointsWithinRadius(factor * std::max(scale, widest), x, near);
    for (vtkIdType k = 0; k < near->GetNumberOfIds(); ++k)
    {
      const int32_t w = static_cast<int32_t>(near->GetId(k));
      double y[3];
      points->GetPoint(w, y);
      vtkMath::Subtract(y, x, y);
      const double length = vtkMath::Norm(y);
      const double reach = factor * std::max(scale, vertices[w].Radius());
      if (w == static_cast<int32_t>(v) || length > reach)
      {
        continue;
      }
      const bool aimed = neighbours[v].size() != 1 || vtkMath::Dot(out, y) >= 0.5 * length;
      if (!aimed && !attaches(static_cast<int32_t>(v), w))
      {
        continue;
      }
      // Within one piece, a gap closes a loop: one the shape has (a ring broken by
      // a hole) only if it is longer than the tube's circumference (see
      // MergeJunctions).
      const double loop = 2 * vtkMath::Pi() * reach / factor;
      if (pieces.Find(w) == pieces.Find(static_cast<int32_t>(v)) &&
        length + PathLength(adjacency, static_cast<int32_t>(v), w, loop, false) < loop)
      {
        continue;
      }
      // Whether w is alone, or an end whose way out is towards v (within 90 degrees).
      bool facing = neighbours[w].empty();
      double back[3];
      if (neighbours[w].size() == 1 && wayOut(w, back))
      {
        facing = vtkMath::Dot(back, y) < 0; // (y: from v to w)
      }
      gaps.push_back({ length, static_cast<int32_t>(v), w, !aimed, loop, facing });
    }
  }
  std::sort(gaps.begin(), gaps.end());
  // Each end is joined once; pieces once to each other, and a piece to itself
  // (closing a loop) only by two free ends.
  std::vector<char> free(n, 0);
  for (size_t v = 0; v < n; ++v)
  {
    free[v] = neighbours[v].size() <= 1;
  }
  bool joined = false;
  for (const Gap& g : gaps)
  {
    const bool apart = pieces.Find(g.End) != pieces.Find(g.Other);
    // (Two pieces joined by an earlier gap are one: the loop is measured again.)
    if (free[g.End] &&
      (apart ||
        (free[g.Other] && !g.OnlyApart && g.Facing &&
          !(g.Length + PathLength(adjacency, g.End, g.Other, g.Loop, false) < g.Loop))))
    {
      pieces.Union(g.End, g.Other);
      adjacency[g.End].emplace_back(g.Other, g.Length);
      adjacency[g.Other].emplace_back(g.End, g.Length);
      graph.Edges.emplace_back(std::min(g.End, g.Other), std::max(g.End, g.Other));
      free[g.End] = free[g.Other] = 0;
      joined = true;
    }
  }
  // Pieces whose tubes come within `resolution` of each other (the surface's own
  // edge length: it cannot show a narrower gap), at their closest vertices,
  // closest first; unless the smaller runs alongside the other (all its vertices
  // that close to it: two tubes side by side, not one leaving the other).
  // (The resolution asked for only when there are pieces to join: measuring it
  // reads every face.)
  size_t roots = 0;
  for (size_t v = 0; v < n && roots < 2; ++v)
  {
    roots += pieces.Find(static_cast<int32_t>(v)) == static_cast<int32_t>(v);
  }
  const double resolution = roots > 1 && resolutionOf ? resolutionOf() : 0.0;
  if (resolution > 0)
  {
    std::vector<std::vector<int32_t>> members(n);
    for (size_t v = 0; v < n; ++v)
    {
      members[pieces.Find(static_cast<int32_t>(v))].push_back(static_cast<int32_t>(v));
    }
    // visit(b, distance) for each vertex b of another piece than a's whose tube comes
    // within the resolution of a's (axes closer than their radii and it), until visit
    // returns true; whether one did.
    const auto anyClose = [&](int32_t a, auto&& visit)
    {
      double x[3];
      points->GetPoint(a, x);
      locator->FindPointsWithinRadius(vertices[a].Radius() + widest + resolution, x, near);
      for (vtkIdType k = 0; k < near->GetNumberOfIds(); ++k)
      {
        const int32_t b = static_cast<int32_t>(near->GetId(k));
        double y[3];
        points->GetPoint(b, y);
        const double d = std::sqrt(vtkMath::Distance2BetweenPoints(x, y));
        if (pieces.Find(b) != pieces.Find(a) &&
          d <= vertices[a].Radius() + vertices[b].Radius() + resolution && visit(b, d))
        {
          return true;
        }
      }
      return false;
    };
    std::vector<std::tuple<double, int32_t, int32_t>> touching;
    for (int32_t v = 0; v < static_cast<int32_t>(n); ++v)
    {
      anyClose(v,
        [&](int32_t w, double d)
        {
          if (w > v)
          {
            touching.emplace_back(d, v, w);
          }
          return false;
        });
    }
    std::sort(touching.begin(), touching.end());
    // Whether the surface passes between each pair's axes (no surface known: it
    // does, as far as anyone can tell).
    std::vector<char> walled(touching.size(), 1);
    if (wallsBetween && !touching.empty())
    {
      std::vector<double> segments;
      segments.reserve(6 * touching.size());
      for (const auto& t : touching)
      {
        double x[3], y[3];
        points->GetPoint(std::get<1>(t), x);
        points->GetPoint(std::get<2>(t), y);
        segments.insert(segments.end(), { x[0], x[1], x[2], y[0], y[1], y[2] });
      }
      std::vector<char> answer = wallsBetween(segments);
      if (answer.size() == walled.size())
      {
        walled.swap(answer);
      }
    }
    // Each piece's length (its edges') and widest radius.
    std::vector<double> length(n, 0), width(n, 0);
    for (const auto& e : graph.Edges)
    {
      double x[3], y[3];
      points->GetPoint(e.first, x);
      points->GetPoint(e.second, y);
      length[pieces.Find(e.first)] += std::sqrt(vtkMath::Distance2BetweenPoints(x, y));
    }
    for (size_t v = 0; v < n; ++v)
    {
      double& w = width[pieces.Find(static_cast<int32_t>(v))];
      w = std::max(w, 2 * vertices[v].Radius());
    }
    // Whether `piece` leaves `other`: some vertex of it farther from every vertex
    // of the other than their tubes and the resolution; or it is shorter than its
    // tube is wide (a fragment, which runs alongside nothing).
    auto leaves = [&](int32_t piece, int32_t other)
    {
      if (length[piece] < width[piece])
      {
        return true;
      }
      for (int32_t a : members[piece])
      {
        if (!anyClose(a, [&](int32_t b, double) { return pieces.Find(b) == other; }))
        {
          return true;
        }
      }
      return false;
    };
    // (The pairs of pieces found alongside, so that the many close vertex pairs of
    // two tubes side by side are not each tested again; forgotten at each join,
    // which changes a piece under its root's id.)
    std::set<std::pair<int32_t, int32_t>> alongside;
    for (size_t k = 0; k < touching.size(); ++k)
    {
      const auto& t = touching[k];
      const int32_t v = std::get<1>(t), w = std::get<2>(t);
      int32_t a = pieces.Find(v), b = pieces.Find(w);
      if (a == b)
      {
        continue;
      }
      if (members[a].size() > members[b].size() ||
        (members[a].size() == members[b].size() && a > b))
      {
        std::swap(a, b);
      }
      // (Nothing of the surface between their axes: one body, whichever way they run.)
      if (walled[k] && (alongside.count({ a, b }) || !leaves(a, b)))
      {
        alongside.insert({ a, b });
        continue;
      }
      pieces.Union(a, b);
      alongside.clear();
      const int32_t root = pieces.Find(a);
      const int32_t gone = root == a ? b : a;
      members[root].insert(members[root].end(), members[gone].begin(), members[gone].end());
      members[gone] = std::vector<int32_t>();
      length[root] = length[a] + length[b] + std::get<0>(t);
      width[root] = std::max(width[a], width[b]);
      graph.Edges.emplace_back(v, w);
      joined = true;
    }
  }
  if (joined)
  {
    std::sort(graph.Edges.begin(), graph.Edges.end());
  }
}
} // namespace graph
} // namespace centerlinevote
