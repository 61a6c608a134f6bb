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
#include <tuple>

namespace centerlinevote
{
namespace graph
{

void JoinGaps(Graph& graph, double factor, double minimumScale)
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
  const WeightedAdjacency adjacency = graph.Adjacency(); // loops a gap would close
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
    bool operator<(const Gap& g) const
    {
      return std::tie(this->Length, this->End, this->Other) < std::tie(g.Length, g.End, g.Other);
    }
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
    if (neighbours[v].size() == 1)
    {
      points->GetPoint(neighbours[v][0], out);
      vtkMath::Subtract(x, out, out);
      if (vtkMath::Normalize(out) == 0)
      {
        continue;
      }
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
      if (w == static_cast<int32_t>(v) || length > reach ||
        (neighbours[v].size() == 1 && vtkMath::Dot(out, y) < 0.5 * length))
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
      gaps.push_back({ length, static_cast<int32_t>(v), w });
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
    if (free[g.End] && (apart || free[g.Other]))
    {
      pieces.Union(g.End, g.Other);
      graph.Edges.emplace_back(std::min(g.End, g.Other), std::max(g.End, g.Other));
      free[g.End] = free[g.Other] = 0;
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
