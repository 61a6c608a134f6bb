// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/Octaves.h"

#include "Private/Graph/TraceBranches.h"

#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkStaticPointLocator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace centerlinevote
{
namespace graph
{

//------------------------------------------------------------------------------
void KeepResolved(Graph& graph, double smallestRadius, const std::vector<double>& clearance)
{
  // Vertex by vertex along each branch, on the median of the vertex and its
  // Window neighbours on either side, so that one thin vertex (a junction's) does
  // not cut a resolved branch, but a thick tube's thin end or a stretch between two
  // tubes goes to the finer octave; a vertex goes when every branch through it
  // drops it.
  constexpr int Window = 3, Run = 2 * Window + 1;
  const size_t n = graph.GetNumberOfVertices();
  std::vector<double> radius(n);
  for (size_t v = 0; v < n; ++v)
  {
    // (Votes from walls farther than the nearest: between two tubes, not on an axis.)
    const double r = graph.Vertices[v].Radius();
    radius[v] = v < clearance.size() && clearance[v] < 0.5 * r ? 0.0 : r;
  }
  auto median = [](std::vector<double> values)
  {
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
  };
  std::vector<char> removed(n, 1);
  for (const std::vector<vtkIdType>& chain : TraceBranches(graph))
  {
    const int m = static_cast<int>(chain.size());
    std::vector<double> radii(m);
    for (int k = 0; k < m; ++k)
    {
      radii[k] = radius[chain[k]];
    }
    std::vector<char> kept(m, 0);
    if (m < Run)
    {
      // A short branch as a whole.
      std::fill(kept.begin(), kept.end(), median(radii) >= smallestRadius);
    }
    else
    {
      for (int k = 0; k < m; ++k)
      {
        kept[k] = median(std::vector<double>(radii.begin() + std::max(0, k - Window),
                    radii.begin() + std::min(m, k + Window + 1))) >= smallestRadius;
      }
      // A stretch kept shorter than the window is the window's noise, not a tube
      // (left alone, a lone vertex of an octave that no join could reach).
      for (int k = 0; k < m;)
      {
        int end = k;
        while (end < m && kept[end] == kept[k])
        {
          ++end;
        }
        if (kept[k] && end - k < Run)
        {
          std::fill(kept.begin() + k, kept.begin() + end, 0);
        }
        k = end;
      }
    }
    for (int k = 0; k < m; ++k)
    {
      removed[chain[k]] = removed[chain[k]] && !kept[k];
    }
  }
  const std::vector<size_t> degrees = graph.Degrees();
  for (size_t v = 0; v < n; ++v)
  {
    if (degrees[v] == 0)
    {
      removed[v] = radius[v] < smallestRadius;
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
  // sample with its reach (factor x the radius there, plus a voxel): a point within
  // a sample's reach is within about a quarter voxel of the graph's reach.
  vtkNew<vtkPoints> samples;
  samples->SetDataTypeToDouble();
  std::vector<double> reach;
  auto add = [&](const double x[3], double r)
  {
    samples->InsertNextPoint(x);
    reach.push_back(factor * r + voxel);
  };
  for (const Vertex& vertex : graph.Vertices)
  {
    double x[3];
    vertex.Position(x);
    add(x, vertex.Radius());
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
  const vtkIdType m = samples->GetNumberOfPoints();
  const double largest = *std::max_element(reach.begin(), reach.end());
  const double* at = static_cast<double*>(samples->GetVoidPointer(0));

  // Most points (a dense cloud's: millions) lie in cells of a quarter of the
  // largest reach that some sample's reach holds whole: those are looked up (a
  // sorted list of the cells' keys), the others asked of every sample within the
  // largest reach (a 16-million-point cloud took 7.5 s when each asked the nearest).
  const double side = largest / 4;
  double low[3], count[3];
  double cells = 1;
  for (int a = 0; a < 3; ++a)
  {
    double lo = at[a], hi = at[a];
    for (vtkIdType s = 0; s < m; ++s)
    {
      lo = std::min(lo, at[3 * s + a]);
      hi = std::max(hi, at[3 * s + a]);
    }
    low[a] = std::floor((lo - largest) / side);
    count[a] = std::floor((hi + largest) / side) - low[a] + 1;
    cells *= count[a];
  }
  const bool keyed = cells < 0x1p62; // else every point asks the samples
  auto cellKey = [&](int i, int j, int k)
  {
    return (static_cast<uint64_t>(i) * static_cast<uint64_t>(count[1]) + static_cast<uint64_t>(j)) *
      static_cast<uint64_t>(count[2]) +
      static_cast<uint64_t>(k);
  };
  auto key = [&](const double x[3], uint64_t& k)
  {
    int c[3];
    for (int a = 0; a < 3; ++a)
    {
      const double cell = std::floor(x[a] / side) - low[a];
      if (!(cell >= 0 && cell < count[a]))
      {
        return false;
      }
      c[a] = static_cast<int>(cell);
    }
    k = cellKey(c[0], c[1], c[2]);
    return true;
  };
  std::vector<uint64_t> held; // the cells some sample's reach holds whole
  if (keyed)
  {
    vtkSMPThreadLocal<std::vector<uint64_t>> local;
    const double corner = 0.5 * std::sqrt(3.0) * side; // a cell's centre to its corners
    vtkSMPTools::For(0, m,
      [&](vtkIdType begin, vtkIdType end)
      {
        std::vector<uint64_t>& mine = local.Local();
        for (vtkIdType s = begin; s < end; ++s)
        {
          const double* p = at + 3 * s;
          const double inner = reach[s] - corner; // a cell whose centre is within holds whole
          if (!(inner > 0))
          {
            continue;
          }
          int first[3], last[3];
          for (int a = 0; a < 3; ++a)
          {
            first[a] = static_cast<int>(std::floor((p[a] - inner) / side - low[a]));
            last[a] = static_cast<int>(std::floor((p[a] + inner) / side - low[a]));
          }
          for (int i = first[0]; i <= last[0]; ++i)
          {
            for (int j = first[1]; j <= last[1]; ++j)
            {
              for (int k = first[2]; k <= last[2]; ++k)
              {
                const double c[3] = { (low[0] + i + 0.5) * side, (low[1] + j + 0.5) * side,
                  (low[2] + k + 0.5) * side };
                if (vtkMath::Distance2BetweenPoints(c, p) <= inner * inner)
                {
                  mine.push_back(cellKey(i, j, k));
                }
              }
            }
          }
        }
      });
    for (const std::vector<uint64_t>& mine : local)
    {
      held.insert(held.end(), mine.begin(), mine.end());
    }
    vtkSMPTools::Sort(held.begin(), held.end());
    held.erase(std::unique(held.begin(), held.end()), held.end());
  }

  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(samples);
  vtkNew<vtkStaticPointLocator> locator; // queries are thread-safe once built
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  vtkSMPThreadLocalObject<vtkIdList> near;
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkIdList* ids = near.Local();
      for (vtkIdType i = begin; i < end; ++i)
      {
        if (!unexplained[i])
        {
          continue;
        }
        const double* p = xyz + 3 * i;
        uint64_t k;
        if (keyed && key(p, k) && std::binary_search(held.begin(), held.end(), k))
        {
          unexplained[i] = 0;
          continue;
        }
        locator->FindPointsWithinRadius(largest, p, ids);
        for (vtkIdType q = 0; q < ids->GetNumberOfIds(); ++q)
        {
          const vtkIdType s = ids->GetId(q);
          if (vtkMath::Distance2BetweenPoints(p, at + 3 * s) <= reach[s] * reach[s])
          {
            unexplained[i] = 0;
            break;
          }
        }
      }
    });
}

} // namespace graph
} // namespace centerlinevote
