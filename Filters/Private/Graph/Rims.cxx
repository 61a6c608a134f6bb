// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/Rims.h"

#include "Private/Pipeline/Ranks.h"

#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"

#include <vtk_eigen.h>
#include VTK_EIGEN(Eigenvalues)

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace centerlinevote
{
namespace graph
{
namespace
{
using Point = std::array<double, 3>;
using Segment = std::array<Point, 2>; // its lower point first

// Where rims are looked for: about the graph's ends.
struct Ball
{
  double Centre[3];
  double Reach;
};

// This piece's boundary edges (of one face only) between points within a ball
// (all the faces around such a point are at hand, so an edge between two of them
// that one face has is on the boundary), as coordinates and the rank they come
// from. One pass over the faces, with the balls in a grid of their largest reach:
// no edge table of the whole surface.
std::vector<double> BoundaryEdges(vtkPolyData* surface, const std::vector<Ball>& balls, int rank)
{
  std::vector<double> edges;
  if (!surface || surface->GetNumberOfPolys() == 0 || balls.empty())
  {
    return edges;
  }
  double cell = 0;
  for (const Ball& b : balls)
  {
    cell = std::max(cell, b.Reach);
  }
  if (!(cell > 0) || !std::isfinite(cell))
  {
    return edges;
  }
  // Each ball in the 27 cells about its own, so that a point looks in its cell only.
  const auto cellOf = [&](const double x[3], int dx, int dy, int dz)
  {
    vtkTypeUInt64 key = 1469598103934665603ull; // (a hash of the cell's three indices)
    for (const long long c : { static_cast<long long>(std::floor(x[0] / cell)) + dx,
           static_cast<long long>(std::floor(x[1] / cell)) + dy,
           static_cast<long long>(std::floor(x[2] / cell)) + dz })
    {
      key = (key ^ static_cast<vtkTypeUInt64>(c)) * 1099511628211ull;
    }
    return key;
  };
  std::unordered_map<vtkTypeUInt64, std::vector<size_t>> grid;
  for (size_t b = 0; b < balls.size(); ++b)
  {
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
        {
          grid[cellOf(balls[b].Centre, dx, dy, dz)].push_back(b);
        }
  }
  const vtkIdType nPoints = surface->GetNumberOfPoints();
  std::vector<char> near(static_cast<size_t>(nPoints), 0);
  vtkSMPTools::For(0, nPoints,
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType p = first; p < last; ++p)
      {
        double x[3];
        surface->GetPoint(p, x);
        if (!std::isfinite(x[0] + x[1] + x[2]))
        {
          continue;
        }
        auto it = grid.find(cellOf(x, 0, 0, 0));
        if (it == grid.end())
        {
          continue;
        }
        for (const size_t b : it->second) // (a hash collision only adds balls to test)
        {
          const double* c = balls[b].Centre;
          if (std::hypot(x[0] - c[0], x[1] - c[1], x[2] - c[2]) <= balls[b].Reach)
          {
            near[p] = 1;
            break;
          }
        }
      }
    });
  using IdPair = std::pair<vtkIdType, vtkIdType>;
  vtkCellArray* polys = surface->GetPolys();
  vtkSMPThreadLocal<std::vector<IdPair>> local;
  vtkSMPThreadLocalObject<vtkIdList> scratch;
  vtkSMPTools::For(0, polys->GetNumberOfCells(),
    [&](vtkIdType first, vtkIdType last)
    {
      std::vector<IdPair>& mine = local.Local();
      vtkIdList* list = scratch.Local();
      for (vtkIdType cellId = first; cellId < last; ++cellId)
      {
        polys->GetCellAtId(cellId, list); // (a copy: thread-safe)
        const vtkIdType n = list->GetNumberOfIds();
        const vtkIdType* ids = list->GetPointer(0);
        for (vtkIdType k = 0; k < n; ++k)
        {
          const vtkIdType a = ids[k], b = ids[(k + 1) % n];
          if (a >= 0 && b >= 0 && a < nPoints && b < nPoints && near[a] && near[b])
          {
            mine.emplace_back(std::min(a, b), std::max(a, b));
          }
        }
      }
    });
  std::vector<IdPair> faceEdges;
  for (const std::vector<IdPair>& part : local)
  {
    faceEdges.insert(faceEdges.end(), part.begin(), part.end());
  }
  std::sort(faceEdges.begin(), faceEdges.end());
  for (size_t e = 0; e < faceEdges.size();)
  {
    size_t same = e + 1;
    while (same < faceEdges.size() && faceEdges[same] == faceEdges[e])
    {
      ++same;
    }
    if (same == e + 1 && faceEdges[e].first != faceEdges[e].second)
    {
      Point a, b;
      surface->GetPoint(faceEdges[e].first, a.data());
      surface->GetPoint(faceEdges[e].second, b.data());
      if (b < a)
      {
        std::swap(a, b);
      }
      edges.insert(edges.end(), { a[0], a[1], a[2], b[0], b[1], b[2], static_cast<double>(rank) });
    }
    e = same;
  }
  return edges;
}

// The loop of `edges` (a closed chain) as a rim, if it is flat and round enough.
bool AsRim(const std::vector<Segment>& edges, Rim& rim)
{
  using Vector = Eigen::Vector3d;
  double perimeter = 0;
  Vector centre = Vector::Zero();
  for (const Segment& e : edges)
  {
    const Vector a(e[0].data()), b(e[1].data());
    const double length = (b - a).norm();
    perimeter += length;
    centre += length * 0.5 * (a + b);
  }
  if (!(perimeter > 0))
  {
    return false;
  }
  centre /= perimeter;
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  double smallest = 1e300, largest = 0;
  for (const Segment& e : edges)
  {
    for (const Point& p : e) // (each point as often as it is on an edge)
    {
      const Vector u = Vector(p.data()) - centre;
      spread += u * u.transpose();
      smallest = std::min(smallest, u.norm());
      largest = std::max(largest, u.norm());
    }
  }
  spread /= static_cast<double>(2 * edges.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> plane(spread);
  const double offPlane = std::sqrt(std::max(0.0, plane.eigenvalues()(0)));
  if (!(smallest > 0) || offPlane > 0.1 * smallest || largest > 1.6 * smallest)
  {
    return false;
  }
  const Vector normal = plane.eigenvectors().col(0);
  std::copy(centre.data(), centre.data() + 3, rim.Centre);
  std::copy(normal.data(), normal.data() + 3, rim.Normal);
  rim.Radius = smallest;
  return true;
}

// The open rims of `surface` within the balls: the loops of its boundary edges
// that are flat (within a tenth of their radius of a plane) and round (the largest
// distance from the centre at most 1.6 times the smallest: a tube cut at up to
// about 50 degrees). With several processes, of all the pieces together: an edge
// on the boundary of two pieces is a seam, not a boundary (collective).
std::vector<Rim> FindRims(vtkPolyData* surface, const std::vector<Ball>& balls, const Ranks& ranks)
{
  // All pieces' boundary edges (with the rank they come from); one that two
  // pieces share is a seam between them. (An edge twice in one piece, its
  // points repeated, is one edge.)
  const std::vector<double> flat = ranks.Gather(BoundaryEdges(surface, balls, ranks.Rank()));
  std::vector<std::pair<Segment, int>> all(flat.size() / 7);
  for (size_t e = 0; e < all.size(); ++e)
  {
    for (int a = 0; a < 3; ++a)
    {
      all[e].first[0][a] = flat[7 * e + a];
      all[e].first[1][a] = flat[7 * e + 3 + a];
    }
    all[e].second = static_cast<int>(flat[7 * e + 6]);
  }
  std::sort(all.begin(), all.end());
  std::vector<Segment> edges;
  for (size_t e = 0; e < all.size();)
  {
    size_t same = e + 1;
    while (same < all.size() && all[same].first == all[e].first)
    {
      ++same;
    }
    if (all[same - 1].second == all[e].second && all[e].first[0] != all[e].first[1])
    { // (sorted: one rank only; a zero-length edge, of coincident points, is none)
      edges.push_back(all[e].first);
    }
    e = same;
  }

  // The loops: what is left once dangling edges are pruned (a degenerate face at
  // the rim leaves one), in chains that close, every point on an even number of
  // edges (two, or four where a jagged rim touches itself at a point).
  std::vector<Point> points;
  for (const Segment& e : edges)
  {
    points.push_back(e[0]);
    points.push_back(e[1]);
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  const auto id = [&](const Point& p) {
    return static_cast<size_t>(std::lower_bound(points.begin(), points.end(), p) - points.begin());
  };
  std::vector<std::vector<size_t>> edgesAt(points.size());
  for (size_t e = 0; e < edges.size(); ++e)
  {
    edgesAt[id(edges[e][0])].push_back(e);
    edgesAt[id(edges[e][1])].push_back(e);
  }
  std::vector<char> kept(edges.size(), 1);
  std::vector<int> degree(points.size());
  std::vector<size_t> dangling;
  for (size_t v = 0; v < points.size(); ++v)
  {
    degree[v] = static_cast<int>(edgesAt[v].size());
    if (degree[v] == 1)
    {
      dangling.push_back(v);
    }
  }
  while (!dangling.empty())
  {
    const size_t v = dangling.back();
    dangling.pop_back();
    for (const size_t e : edgesAt[v])
    {
      if (kept[e])
      {
        kept[e] = 0;
        --degree[v];
        const size_t w = id(edges[e][0]) == v ? id(edges[e][1]) : id(edges[e][0]);
        if (--degree[w] == 1)
        {
          dangling.push_back(w);
        }
      }
    }
  }
  DisjointSets chains(points.size());
  for (size_t e = 0; e < edges.size(); ++e)
  {
    if (kept[e])
    {
      chains.Union(static_cast<int32_t>(id(edges[e][0])), static_cast<int32_t>(id(edges[e][1])));
    }
  }
  const auto root = [&](size_t v)
  { return static_cast<size_t>(chains.Find(static_cast<int32_t>(v))); };
  std::vector<std::vector<Segment>> loops(points.size());
  std::vector<char> closed(points.size(), 1);
  for (size_t v = 0; v < points.size(); ++v)
  {
    closed[root(v)] = closed[root(v)] && degree[v] % 2 == 0;
  }
  for (size_t e = 0; e < edges.size(); ++e)
  {
    if (kept[e])
    {
      loops[root(id(edges[e][0]))].push_back(edges[e]);
    }
  }
  std::vector<Rim> rims;
  for (size_t r = 0; r < points.size(); ++r)
  {
    Rim rim;
    if (closed[r] && loops[r].size() >= 6 && AsRim(loops[r], rim))
    {
      rims.push_back(rim);
    }
  }
  return rims;
}
}

void PlaceEndsAtRims(
  Graph& graph, const std::vector<int32_t>& ends, vtkPolyData* surface, const Ranks& ranks)
{
  using Vector = Eigen::Vector3d;
  const std::vector<std::vector<int32_t>> neighbours = graph.Neighbours();
  // A rim within one of its radii of an end, 1.6 times wider at most across: its
  // points are within 3 of the end's radii (10% narrower than the rim) of the end.
  std::vector<Ball> balls;
  for (const int32_t k : ends)
  {
    Ball b;
    graph.Vertices[k].Position(b.Centre);
    b.Reach = 3 * graph.Vertices[k].Radius();
    if (std::isfinite(b.Centre[0] + b.Centre[1] + b.Centre[2]) && b.Reach > 0)
    {
      balls.push_back(b);
    }
  }
  const std::vector<Rim> rims = FindRims(surface, balls, ranks);
  for (const int32_t k : ends)
  {
    if (neighbours[k].size() != 1)
    {
      continue;
    }
    Vertex& end = graph.Vertices[k];
    double x[3], b[3];
    end.Position(x);
    graph.Vertices[neighbours[k][0]].Position(b);
    const Vector at(x), out = (at - Vector(b)).normalized();
    const double radius = end.Radius();
    const Rim* best = nullptr;
    double nearest = 1e300;
    for (const Rim& rim : rims)
    {
      const Vector c(rim.Centre), n(rim.Normal);
      const double d = (c - at).norm();
      if (d <= rim.Radius && std::abs(rim.Radius - radius) <= 0.1 * radius &&
        std::abs(n.dot(out)) >= std::sqrt(0.5) && d < nearest)
      {
        nearest = d;
        best = &rim;
      }
    }
    if (best)
    {
      end.Place(best->Centre, best->Radius);
    }
  }
}

} // namespace graph
} // namespace centerlinevote
