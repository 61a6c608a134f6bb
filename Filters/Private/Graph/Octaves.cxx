// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/Octaves.h"

#include "Private/Graph/TraceBranches.h"

#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStaticPointLocator.h"

#include <algorithm>
#include <cmath>

namespace centerlinevote
{
namespace graph
{

//------------------------------------------------------------------------------
void KeepResolved(Graph& graph, double smallestRadius)
{
  // By branch, on its median radius, so that one thin vertex (a junction's) does not
  // cut a resolved branch; a vertex goes when every branch through it goes.
  std::vector<char> removed(graph.GetNumberOfVertices(), 1);
  for (const std::vector<vtkIdType>& chain : TraceBranches(graph))
  {
    std::vector<double> radii;
    for (const vtkIdType v : chain)
    {
      radii.push_back(graph.Vertices[v].Radius());
    }
    std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
    if (radii[radii.size() / 2] >= smallestRadius)
    {
      for (const vtkIdType v : chain)
      {
        removed[v] = 0;
      }
    }
  }
  const std::vector<size_t> degrees = graph.Degrees();
  for (size_t v = 0; v < removed.size(); ++v)
  {
    if (degrees[v] == 0)
    {
      removed[v] = graph.Vertices[v].Radius() < smallestRadius;
    }
  }
  graph.Remove(removed);
}

//------------------------------------------------------------------------------
void Append(Graph& graph, const Graph& other)
{
  const auto offset = static_cast<int32_t>(graph.GetNumberOfVertices());
  graph.Vertices.insert(graph.Vertices.end(), other.Vertices.begin(), other.Vertices.end());
  for (const Edge& e : other.Edges)
  {
    graph.Edges.emplace_back(e.first + offset, e.second + offset);
  }
  graph.SortEdges();
}

//------------------------------------------------------------------------------
void JoinOctaves(Graph& graph, const std::vector<double>& voxel)
{
  struct Join
  {
    double Distance;
    int32_t End;
    size_t Edge; // the coarser edge
    double T;    // where on it, from its first vertex
  };
  const std::vector<size_t> degrees = graph.Degrees();
  const size_t nVertices = graph.GetNumberOfVertices();
  // The edges by their midpoints, and the longest reach any join can have: an end
  // looks only at the edges whose midpoint is within that plus half the longest edge.
  vtkNew<vtkPoints> midpoints;
  midpoints->SetDataTypeToDouble();
  double longest = 0, widest = 0;
  for (const Edge& e : graph.Edges)
  {
    double x[3], y[3];
    graph.Vertices[e.first].Position(x);
    graph.Vertices[e.second].Position(y);
    midpoints->InsertNextPoint(0.5 * (x[0] + y[0]), 0.5 * (x[1] + y[1]), 0.5 * (x[2] + y[2]));
    longest = std::max(longest, std::sqrt(vtkMath::Distance2BetweenPoints(x, y)));
  }
  for (size_t v = 0; v < nVertices; ++v)
  {
    widest = std::max(widest, graph.Vertices[v].Radius() + voxel[v]);
  }
  if (graph.Edges.empty())
  {
    return;
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(midpoints);
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  const double search = 4 * widest + 0.5 * longest; // 1.5 r + h + 2 r + 3 h, at most
  vtkNew<vtkIdList> near;
  std::vector<Join> joins;
  for (size_t v = 0; v < nVertices; ++v)
  {
    if (degrees[v] > 1)
    {
      continue;
    }
    double p[3];
    graph.Vertices[v].Position(p);
    Join best{ VTK_DOUBLE_MAX, static_cast<int32_t>(v), 0, 0 };
    locator->FindPointsWithinRadius(search, p, near);
    for (vtkIdType k = 0; k < near->GetNumberOfIds(); ++k)
    {
      const auto e = static_cast<size_t>(near->GetId(k));
      const int32_t a = graph.Edges[e].first, b = graph.Edges[e].second;
      if (voxel[a] == voxel[v] || voxel[b] == voxel[v])
      {
        continue;
      }
      double x[3], y[3], d[3], q[3];
      graph.Vertices[a].Position(x);
      graph.Vertices[b].Position(y);
      vtkMath::Subtract(y, x, d);
      const double dd = vtkMath::Dot(d, d);
      double t = dd > 0 ? (vtkMath::Dot(p, d) - vtkMath::Dot(x, d)) / dd : 0;
      t = std::min(1.0, std::max(0.0, t));
      for (int k = 0; k < 3; ++k)
      {
        q[k] = x[k] + t * d[k];
      }
      const double distance = std::sqrt(vtkMath::Distance2BetweenPoints(p, q));
      const double r =
        graph.Vertices[a].Radius() + t * (graph.Vertices[b].Radius() - graph.Vertices[a].Radius());
      // The coarser side's explained margin, and the finer side's radii and band.
      const double rv = graph.Vertices[v].Radius();
      const double reach = voxel[v] < voxel[a] ? 1.5 * r + voxel[a] + 2 * rv + 3 * voxel[v]
                                               : 1.5 * rv + voxel[v] + 2 * r + 3 * voxel[a];
      if (distance <= reach &&
        (distance < best.Distance || (distance == best.Distance && e < best.Edge)))
      {
        best = Join{ distance, static_cast<int32_t>(v), e, t };
      }
    }
    if (best.Distance < VTK_DOUBLE_MAX)
    {
      joins.push_back(best);
    }
  }
  std::sort(joins.begin(), joins.end(),
    [](const Join& x, const Join& y)
    { return x.Distance != y.Distance ? x.Distance < y.Distance : x.End < y.End; });

  // The joins that connect two pieces; each becomes a vertex on its edge.
  DisjointSets pieces(nVertices);
  for (const Edge& e : graph.Edges)
  {
    pieces.Union(e.first, e.second);
  }
  std::vector<std::vector<std::pair<double, int32_t>>> onEdge(graph.Edges.size());
  for (const Join& j : joins)
  {
    const Edge& e = graph.Edges[j.Edge];
    if (pieces.Find(j.End) == pieces.Find(e.first))
    {
      continue;
    }
    pieces.Union(j.End, e.first);
    const Vertex& a = graph.Vertices[e.first];
    const Vertex& b = graph.Vertices[e.second];
    double x[3], y[3], q[3];
    a.Position(x);
    b.Position(y);
    for (int k = 0; k < 3; ++k)
    {
      q[k] = x[k] + j.T * (y[k] - x[k]);
    }
    Vertex at;
    at.Votes = 1;
    at.VotedConfidence = a.Confidence() + j.T * (b.Confidence() - a.Confidence());
    at.Place(q, a.Radius() + j.T * (b.Radius() - a.Radius()));
    const auto n = static_cast<int32_t>(graph.Vertices.size());
    graph.Vertices.push_back(at);
    onEdge[j.Edge].emplace_back(j.T, n);
    graph.Edges.emplace_back(std::min(j.End, n), std::max(j.End, n));
  }
  // Each split edge becomes the chain through its new vertices.
  const size_t nEdges = onEdge.size();
  std::vector<Edge> edges;
  for (size_t e = 0; e < graph.Edges.size(); ++e)
  {
    if (e >= nEdges || onEdge[e].empty())
    {
      edges.push_back(graph.Edges[e]);
      continue;
    }
    std::sort(onEdge[e].begin(), onEdge[e].end());
    int32_t previous = graph.Edges[e].first;
    for (const auto& split : onEdge[e])
    {
      edges.emplace_back(std::min(previous, split.second), std::max(previous, split.second));
      previous = split.second;
    }
    edges.emplace_back(
      std::min(previous, graph.Edges[e].second), std::max(previous, graph.Edges[e].second));
  }
  graph.Edges.swap(edges);
  graph.SortEdges();
}

//------------------------------------------------------------------------------
void MarkExplained(const Graph& graph, const double* xyz, vtkIdType n, double factor, double voxel,
  std::vector<char>& unexplained)
{
  if (graph.GetNumberOfVertices() == 0 || n == 0)
  {
    return;
  }
  // The graph sampled every half voxel along its edges (its vertices too), each
  // sample with the radius there: the nearest sample is within a quarter voxel of
  // the nearest point of the graph.
  vtkNew<vtkPoints> samples;
  samples->SetDataTypeToDouble();
  std::vector<double> radius;
  auto add = [&](const double x[3], double r)
  {
    samples->InsertNextPoint(x);
    radius.push_back(r);
  };
  const std::vector<size_t> degrees = graph.Degrees();
  for (size_t v = 0; v < degrees.size(); ++v)
  {
    double x[3];
    graph.Vertices[v].Position(x);
    add(x, graph.Vertices[v].Radius());
  }
  for (const Edge& e : graph.Edges)
  {
    double a[3], b[3];
    graph.Vertices[e.first].Position(a);
    graph.Vertices[e.second].Position(b);
    const double ra = graph.Vertices[e.first].Radius(), rb = graph.Vertices[e.second].Radius();
    const double length = std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
    const int steps = static_cast<int>(std::ceil(length / (0.5 * voxel)));
    for (int k = 1; k < steps; ++k)
    {
      const double t = static_cast<double>(k) / steps;
      const double x[3] = { a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]),
        a[2] + t * (b[2] - a[2]) };
      add(x, ra + t * (rb - ra));
    }
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(samples);
  vtkNew<vtkStaticPointLocator> locator; // queries are thread-safe once built
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        if (!unexplained[i])
        {
          continue;
        }
        const double* p = xyz + 3 * i;
        const vtkIdType s = locator->FindClosestPoint(p);
        if (s < 0)
        {
          continue;
        }
        double q[3];
        samples->GetPoint(s, q);
        const double d = std::sqrt(vtkMath::Distance2BetweenPoints(p, q));
        if (d <= factor * radius[s] + voxel)
        {
          unexplained[i] = 0;
        }
      }
    });
}

} // namespace graph
} // namespace centerlinevote
