// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "vtkGeodesicCenterlineGraph.h"

#include "vtk_eigen.h"
#include VTK_EIGEN(Dense)

#include "Private/vtkCenterlineVoteRanks.h"
#include "Private/vtkCenterlineVoteRays.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStaticPointLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkGeodesicCenterlineGraph);
vtkCxxSetObjectMacro(vtkGeodesicCenterlineGraph, Controller, vtkMultiProcessController);

namespace
{
namespace names = centerlinevote::names;

// The 26 neighbours of a voxel; the first 6 share a face with it.
struct Neighbourhood
{
  int Offset[26][3];
  Neighbourhood()
  {
    int n = 0;
    const int faces[6][3] = { { -1, 0, 0 }, { 1, 0, 0 }, { 0, -1, 0 }, { 0, 1, 0 }, { 0, 0, -1 },
      { 0, 0, 1 } };
    for (const auto& f : faces)
    {
      std::copy(f, f + 3, this->Offset[n++]);
    }
    for (int z = -1; z <= 1; ++z)
      for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x)
        {
          if (std::abs(x) + std::abs(y) + std::abs(z) > 1)
          {
            this->Offset[n][0] = x;
            this->Offset[n][1] = y;
            this->Offset[n][2] = z;
            ++n;
          }
        }
  }
};

struct UnionFind
{
  std::vector<int32_t> Parent;
  explicit UnionFind(size_t n)
    : Parent(n)
  {
    for (size_t i = 0; i < n; ++i)
    {
      this->Parent[i] = static_cast<int32_t>(i);
    }
  }
  int32_t Find(int32_t i)
  {
    while (this->Parent[i] != i)
    {
      this->Parent[i] = this->Parent[this->Parent[i]];
      i = this->Parent[i];
    }
    return i;
  }
  void Union(int32_t a, int32_t b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a != b)
    {
      // The smaller index wins: roots do not depend on the order of unions.
      this->Parent[std::max(a, b)] = std::min(a, b);
    }
  }
};

// The dilated confident set, stored only where it is (it is thin: tube axes),
// with each voxel's neighbours inside the set (-1 outside).
struct SparseSet
{
  std::vector<vtkIdType> Voxels; // sorted voxel ids
  std::vector<int32_t> Neighbours; // 26 per voxel
};

// First-order fast marching (Sethian) on the 6-neighbour grid, unit speed, in voxel
// units, from several seeds at distance 0.
std::vector<double> FastMarching(const SparseSet& set, const std::vector<int32_t>& seeds)
{
  const size_t n = set.Voxels.size();
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> t(n, inf);
  std::vector<char> known(n, 0);
  using Item = std::pair<double, int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  for (int32_t s : seeds)
  {
    t[s] = 0;
    heap.emplace(0.0, s);
  }
  while (!heap.empty())
  {
    const auto [ti, i] = heap.top();
    heap.pop();
    if (known[i] || ti > t[i])
    {
      continue;
    }
    known[i] = 1;
    for (int k = 0; k < 6; ++k)
    {
      const int32_t j = set.Neighbours[26 * i + k];
      if (j < 0 || known[j])
      {
        continue;
      }
      // Smallest known value along each axis around j, then the upwind update.
      double m[3];
      for (int a = 0; a < 3; ++a)
      {
        m[a] = inf;
        for (int side = 0; side < 2; ++side)
        {
          const int32_t q = set.Neighbours[26 * j + 2 * a + side];
          if (q >= 0 && known[q])
          {
            m[a] = std::min(m[a], t[q]);
          }
        }
      }
      std::sort(m, m + 3);
      double u = m[0] + 1;
      if (u > m[1])
      {
        const double d = m[0] - m[1];
        u = 0.5 * (m[0] + m[1] + std::sqrt(2 - d * d));
        if (u > m[2])
        {
          const double s = m[0] + m[1] + m[2];
          const double q = m[0] * m[0] + m[1] * m[1] + m[2] * m[2];
          u = (s + std::sqrt(std::max(0.0, s * s - 3 * (q - 1)))) / 3;
        }
      }
      if (u < t[j])
      {
        t[j] = u;
        heap.emplace(u, j);
      }
    }
  }
  return t;
}

struct NodeSums
{
  double Weight = 0;
  double Position[3] = { 0, 0, 0 };
  double PlainPosition[3] = { 0, 0, 0 };
  vtkIdType Count = 0;
  double Radius = 0;
  double Confidence = 0;
  // Set by RefineNodes: the point nearest the lines of the rays that voted here.
  bool Refined = false;
  double Point[3] = { 0, 0, 0 };
  double PointRadius = 0;
  // Set by PruneSpurs: a junction that lost a spur.
  bool LostSpur = false;
};

// Each vertex's neighbours along `edges`.
std::vector<std::vector<int32_t>> Neighbours(
  size_t n, const std::vector<std::pair<int32_t, int32_t>>& edges)
{
  std::vector<std::vector<int32_t>> neighbours(n);
  for (const auto& e : edges)
  {
    neighbours[e.first].push_back(e.second);
    neighbours[e.second].push_back(e.first);
  }
  return neighbours;
}

// Drops the `removed` vertices and their edges, numbering the others in order.
std::vector<int32_t> RemoveNodes(std::vector<NodeSums>& sums,
  std::vector<std::pair<int32_t, int32_t>>& edges, const std::vector<char>& removed)
{
  const size_t n = sums.size();
  std::vector<int32_t> renumber(n, -1);
  std::vector<NodeSums> kept;
  for (size_t v = 0; v < n; ++v)
  {
    if (!removed[v])
    {
      renumber[v] = static_cast<int32_t>(kept.size());
      kept.push_back(sums[v]);
    }
  }
  std::vector<std::pair<int32_t, int32_t>> keptEdges;
  for (const auto& e : edges)
  {
    if (!removed[e.first] && !removed[e.second])
    {
      keptEdges.emplace_back(renumber[e.first], renumber[e.second]);
    }
  }
  sums.swap(kept);
  edges.swap(keptEdges);
  return renumber;
}

// The dilation reaches past the confident voxels, so bands end in pieces that no
// ray voted for: tips that stick out of the axis by the dilation radius. Remove
// such vertices while they are ends (or alone); unvoted vertices that join voted
// ones stay, since they carry the connection.
std::vector<int32_t> PruneUnvotedLeaves(
  std::vector<NodeSums>& sums, std::vector<std::pair<int32_t, int32_t>>& edges)
{
  const size_t n = sums.size();
  const std::vector<std::vector<int32_t>> neighbours = Neighbours(n, edges);
  std::vector<size_t> degree(n);
  std::vector<char> removed(n, 0);
  std::vector<int32_t> queue;
  for (size_t v = 0; v < n; ++v)
  {
    degree[v] = neighbours[v].size();
    if (sums[v].Weight == 0 && degree[v] <= 1)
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
      if (!removed[w] && --degree[w] <= 1 && sums[w].Weight == 0)
      {
        queue.push_back(w);
      }
    }
  }
  return RemoveNodes(sums, edges, removed);
}

void Barycentre(const NodeSums& s, double x[3])
{
  for (int a = 0; a < 3; ++a)
  {
    x[a] = s.Weight > 0 ? s.Position[a] / s.Weight : s.PlainPosition[a] / s.Count;
  }
}

void NodePosition(const NodeSums& s, double x[3])
{
  if (s.Refined)
  {
    std::copy(s.Point, s.Point + 3, x);
    return;
  }
  Barycentre(s, x);
}

double NodeRadius(const NodeSums& s)
{
  if (s.Refined)
  {
    return s.PointRadius;
  }
  return s.Weight > 0 ? s.Radius / s.Weight : 0.0;
}

// Sub-voxel vertices. The rays that voted for the voxels of a vertex on a branch
// or at an end all pass near one point of the axis: move the vertex to the point nearest their lines
// (least squares: sum of (I - d d^T) over the rays), kept at the barycentre along
// the directions the lines leave free (along the tube) by a small pull towards
// it. The radius becomes the mean distance from that point to the rays' origins.
// Junctions are left at their barycentre: there the rays of several tubes meet on
// several axes, not at one point. Sums run over rays in order, so the result does
// not depend on the threads; with several processes, each sums its own rays and
// the sums are added up.
void RefineNodes(std::vector<NodeSums>& sums, const centerlinevote::RayCasting& casting,
  const std::vector<int32_t>& rayNode, const std::vector<char>& refinable, double maximumMove,
  const centerlinevote::Ranks& ranks)
{
  using Matrix = Eigen::Matrix3d;
  using Vector = Eigen::Vector3d;
  const size_t n = sums.size();
  std::vector<Matrix> a(n, Matrix::Zero());
  std::vector<Vector> b(n, Vector::Zero());
  std::vector<vtkIdType> voters(n, 0);
  const vtkIdType nRays = static_cast<vtkIdType>(rayNode.size());
  for (vtkIdType s = 0; s < nRays; ++s)
  {
    const int32_t k = rayNode[s];
    if (k < 0)
    {
      continue;
    }
    float df[3];
    casting.Direction(s, df);
    const Vector d(df[0], df[1], df[2]);
    const Vector o(casting.Samples.Origins[3 * s], casting.Samples.Origins[3 * s + 1],
      casting.Samples.Origins[3 * s + 2]);
    const Matrix p = Matrix::Identity() - d * d.transpose();
    a[k] += p;
    b[k] += p * o;
    ++voters[k];
  }
  if (ranks.Parallel())
  {
    std::vector<double> flat(13 * n);
    for (size_t k = 0; k < n; ++k)
    {
      std::copy(a[k].data(), a[k].data() + 9, &flat[13 * k]);
      std::copy(b[k].data(), b[k].data() + 3, &flat[13 * k + 9]);
      flat[13 * k + 12] = static_cast<double>(voters[k]);
    }
    ranks.Sum(flat.data(), static_cast<vtkIdType>(flat.size()));
    for (size_t k = 0; k < n; ++k)
    {
      std::copy(&flat[13 * k], &flat[13 * k] + 9, a[k].data());
      std::copy(&flat[13 * k + 9], &flat[13 * k] + 12, b[k].data());
      voters[k] = static_cast<vtkIdType>(flat[13 * k + 12]);
    }
  }
  for (size_t k = 0; k < n; ++k)
  {
    if (voters[k] < 3 || !refinable[k])
    {
      continue;
    }
    double c[3];
    Barycentre(sums[k], c);
    const Vector centre(c[0], c[1], c[2]);
    const double pull = 1e-3 * a[k].trace() / 3;
    const Vector x = (a[k] + pull * Matrix::Identity()).ldlt().solve(b[k] + pull * centre);
    if (x.allFinite() && (x - centre).norm() <= maximumMove)
    {
      sums[k].Refined = true;
      std::copy(x.data(), x.data() + 3, sums[k].Point);
    }
  }
  std::vector<double> distance(n, 0);
  for (vtkIdType s = 0; s < nRays; ++s)
  {
    const int32_t k = rayNode[s];
    if (k >= 0 && sums[k].Refined)
    {
      distance[k] += std::sqrt(vtkMath::Distance2BetweenPoints(&casting.Samples.Origins[3 * s], sums[k].Point));
    }
  }
  ranks.Sum(distance.data(), static_cast<vtkIdType>(n));
  for (size_t k = 0; k < n; ++k)
  {
    if (sums[k].Refined)
    {
      sums[k].PointRadius = distance[k] / voters[k];
    }
  }
}

// A junction's band piece lies where the branches part, a little past the point
// where their axes meet. With the branch vertices on the axes, put the junction
// where the axes meet: the point nearest the lines through the first two vertices
// of each branch (least squares), when the branches are straight enough near it
// for that to be a point not far from the piece.
void PlaceJunctions(std::vector<NodeSums>& sums, const std::vector<std::pair<int32_t, int32_t>>& edges,
  double maximumMove)
{
  using Matrix = Eigen::Matrix3d;
  using Vector = Eigen::Vector3d;
  const size_t n = sums.size();
  const std::vector<std::vector<int32_t>> neighbours = Neighbours(n, edges);
  auto position = [&](int32_t v) {
    double x[3];
    NodePosition(sums[v], x);
    return Vector(x[0], x[1], x[2]);
  };
  std::vector<std::pair<size_t, Vector>> moves;
  for (size_t j = 0; j < n; ++j)
  {
    if (neighbours[j].size() < 3)
    {
      continue;
    }
    Matrix a = Matrix::Zero();
    Vector b = Vector::Zero();
    size_t lines = 0;
    for (int32_t w1 : neighbours[j])
    {
      if (!sums[w1].Refined || neighbours[w1].size() != 2)
      {
        continue;
      }
      const int32_t w2 = neighbours[w1][0] == static_cast<int32_t>(j) ? neighbours[w1][1] : neighbours[w1][0];
      if (!sums[w2].Refined)
      {
        continue;
      }
      const Vector p1 = position(w1);
      const Vector d = (p1 - position(w2)).normalized();
      if (!d.allFinite())
      {
        continue;
      }
      const Matrix q = Matrix::Identity() - d * d.transpose();
      a += q;
      b += q * p1;
      ++lines;
    }
    if (lines < 3)
    {
      continue;
    }
    const Vector centre = position(static_cast<int32_t>(j));
    const double pull = 1e-3 * a.trace() / 3;
    const Vector x = (a + pull * Matrix::Identity()).ldlt().solve(b + pull * centre);
    if (x.allFinite() && (x - centre).norm() <= maximumMove)
    {
      moves.emplace_back(j, x);
    }
  }
  for (const auto& [j, x] : moves)
  {
    sums[j].Point[0] = x[0];
    sums[j].Point[1] = x[1];
    sums[j].Point[2] = x[2];
    if (!sums[j].Refined)
    {
      sums[j].PointRadius = NodeRadius(sums[j]);
      sums[j].Refined = true;
    }
  }
}

using WeightedAdjacency = std::vector<std::vector<std::pair<int32_t, double>>>;

// Each vertex's neighbours with the lengths of the edges to them; `length`, if
// given, gets the length of every edge.
WeightedAdjacency EdgeLengths(const std::vector<NodeSums>& sums,
  const std::vector<std::pair<int32_t, int32_t>>& edges, std::vector<double>* length = nullptr)
{
  WeightedAdjacency adjacency(sums.size());
  if (length)
  {
    length->resize(edges.size());
  }
  for (size_t e = 0; e < edges.size(); ++e)
  {
    const auto [a, b] = edges[e];
    double pa[3], pb[3];
    NodePosition(sums[a], pa);
    NodePosition(sums[b], pb);
    const double d = std::sqrt(vtkMath::Distance2BetweenPoints(pa, pb));
    adjacency[a].emplace_back(b, d);
    adjacency[b].emplace_back(a, d);
    if (length)
    {
      (*length)[e] = d;
    }
  }
  return adjacency;
}

// The length of the shortest path from a to b along the graph (without the edge
// (a, b) if `detour`), if shorter than `limit`, infinity otherwise: Dijkstra,
// stopped at the limit.
double PathLength(
  const WeightedAdjacency& adjacency, int32_t a, int32_t b, double limit, bool detour)
{
  std::unordered_map<int32_t, double> reached{ { a, 0.0 } };
  using Entry = std::pair<double, int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> front;
  front.emplace(0.0, a);
  while (!front.empty())
  {
    const auto [d, v] = front.top();
    front.pop();
    if (v == b)
    {
      return d;
    }
    if (d > reached[v])
    {
      continue;
    }
    for (const auto& [w, length] : adjacency[v])
    {
      const double dw = d + length;
      if ((detour && v == a && w == b) || dw >= limit)
      {
        continue;
      }
      auto it = reached.find(w);
      if (it == reached.end() || dw < it->second)
      {
        reached[w] = dw;
        front.emplace(dw, w);
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

// Holes in a scan, or confidence that thins out for a few voxels, break one tube's
// axis into pieces, each with free ends facing the gap. Join a free end to a vertex
// that it points at (within 60 degrees), closer than `factor` times the scale
// there: the larger radius of the two (a branch broken off where it leaves a wider
// tube ends at least that tube's radius from its axis), or `minimumScale` (the band
// step) where tubes are thinner than the graph resolves. The vertex is on another
// piece, or on the same piece if the loop this closes is longer than the tube's
// circumference (a ring broken by a hole). Gaps are taken shortest first; a vertex
// without edges has no direction and joins the nearest piece in reach.
void JoinBrokenEnds(const std::vector<NodeSums>& sums,
  std::vector<std::pair<int32_t, int32_t>>& edges, double factor, double minimumScale)
{
  const size_t n = sums.size();
  if (!(factor > 0) || n < 2)
  {
    return;
  }
  const std::vector<std::vector<int32_t>> neighbours = Neighbours(n, edges);
  UnionFind pieces(n);
  for (const auto& e : edges)
  {
    pieces.Union(e.first, e.second);
  }
  const WeightedAdjacency adjacency = EdgeLengths(sums, edges); // loops a gap would close
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(n));
  double widest = 0;
  for (size_t v = 0; v < n; ++v)
  {
    double x[3];
    NodePosition(sums[v], x);
    points->SetPoint(static_cast<vtkIdType>(v), x);
    widest = std::max(widest, NodeRadius(sums[v]));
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
    const double scale = std::max(NodeRadius(sums[v]), minimumScale);
    locator->FindPointsWithinRadius(factor * std::max(scale, widest), x, near);
    for (vtkIdType k = 0; k < near->GetNumberOfIds(); ++k)
    {
      const int32_t w = static_cast<int32_t>(near->GetId(k));
      double y[3];
      points->GetPoint(w, y);
      vtkMath::Subtract(y, x, y);
      const double length = vtkMath::Norm(y);
      const double reach = factor * std::max(scale, NodeRadius(sums[w]));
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
      edges.emplace_back(std::min(g.End, g.Other), std::max(g.End, g.Other));
      free[g.End] = free[g.Other] = 0;
      joined = true;
    }
  }
  if (joined)
  {
    std::sort(edges.begin(), edges.end());
  }
}

// Where branches part, the bands can cut the junction region into several pieces
// joined by short edges, or around a small loop. Merge into one vertex junctions
// joined by an edge shorter than 1.5 times the widest tube around them, and the
// vertices of loops shorter than the circumference of the widest tube around them
// (no hole fits inside: not a loop of the shape): what was a small loop becomes a
// single vertex (a leftover stub is then a spur).
void MergeJunctions(std::vector<NodeSums>& sums, std::vector<std::pair<int32_t, int32_t>>& edges)
{
  const size_t n = sums.size();
  std::vector<size_t> degree(n, 0);
  std::vector<double> around(n, 0.0); // the widest radius at a vertex and its neighbours
  for (size_t v = 0; v < n; ++v)
  {
    around[v] = NodeRadius(sums[v]);
  }
  for (const auto& e : edges)
  {
    ++degree[e.first];
    ++degree[e.second];
    around[e.first] = std::max(around[e.first], NodeRadius(sums[e.second]));
    around[e.second] = std::max(around[e.second], NodeRadius(sums[e.first]));
  }
  std::vector<double> length;
  const WeightedAdjacency adjacency = EdgeLengths(sums, edges, &length);
  UnionFind groups(n);
  bool merged = false;
  for (size_t e = 0; e < edges.size(); ++e)
  {
    const auto [a, b] = edges[e];
    const double widest = std::max(around[a], around[b]);
    const bool shortJunctionEdge =
      degree[a] >= 3 && degree[b] >= 3 && length[e] < 1.5 * widest;
    const double loop = 2 * vtkMath::Pi() * widest;
    if (shortJunctionEdge || length[e] + PathLength(adjacency, a, b, loop - length[e], true) < loop)
    {
      groups.Union(a, b);
      merged = true;
    }
  }
  if (!merged)
  {
    return;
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
    NodeSums& r = sums[root];
    const NodeSums& s = sums[v];
    r.Weight += s.Weight;
    r.Count += s.Count;
    r.Radius += s.Radius;
    r.Confidence += s.Confidence;
    for (int k = 0; k < 3; ++k)
    {
      r.Position[k] += s.Position[k];
      r.PlainPosition[k] += s.PlainPosition[k];
    }
    r.Refined = false;
    removed[v] = 1;
  }
  std::vector<std::pair<int32_t, int32_t>> rewired;
  for (const auto& [a, b] : edges)
  {
    const int32_t ra = groups.Find(a), rb = groups.Find(b);
    if (ra != rb)
    {
      rewired.emplace_back(std::min(ra, rb), std::max(ra, rb));
    }
  }
  std::sort(rewired.begin(), rewired.end());
  rewired.erase(std::unique(rewired.begin(), rewired.end()), rewired.end());
  edges.swap(rewired);
  RemoveNodes(sums, edges, removed);
}

// Noise on the surface makes short side branches: chains from a free end to a
// junction, shorter than the tube is wide there. Remove those shorter than
// `factor` times the junction's radius, or than `factor` times `minimumScale` (the
// band step) where the tube is thinner than the graph resolves, one at a time so
// that a junction left with two branches becomes a plain vertex before the next
// spur is judged.
void PruneSpurs(std::vector<NodeSums>& sums, std::vector<std::pair<int32_t, int32_t>>& edges,
  double factor, double minimumScale)
{
  if (!(factor > 0))
  {
    return;
  }
  const size_t n = sums.size();
  const std::vector<std::vector<int32_t>> neighbours = Neighbours(n, edges);
  std::vector<char> removed(n, 0);
  std::vector<size_t> degree(n);
  for (size_t v = 0; v < n; ++v)
  {
    degree[v] = neighbours[v].size();
  }
  auto next = [&](int32_t at, int32_t from) {
    for (int32_t w : neighbours[at])
    {
      if (!removed[w] && w != from)
      {
        return w;
      }
    }
    return int32_t(-1);
  };
  for (bool changed = true; changed;)
  {
    changed = false;
    for (size_t end = 0; end < n; ++end)
    {
      if (removed[end] || degree[end] != 1)
      {
        continue;
      }
      std::vector<int32_t> chain{ static_cast<int32_t>(end) };
      double length = 0;
      int32_t previous = -1, current = static_cast<int32_t>(end);
      for (;;)
      {
        const int32_t following = next(current, previous);
        if (following < 0)
        {
          break;
        }
        double a[3], b[3];
        NodePosition(sums[current], a);
        NodePosition(sums[following], b);
        length += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
        previous = current;
        current = following;
        if (degree[current] != 2)
        {
          break;
        }
        chain.push_back(current);
      }
      if (degree[current] >= 3 &&
        length < factor * std::max(NodeRadius(sums[current]), minimumScale))
      {
        for (int32_t v : chain)
        {
          removed[v] = 1;
        }
        --degree[current];
        sums[current].LostSpur = true;
        changed = true;
      }
    }
  }
  RemoveNodes(sums, edges, removed);
}

// A junction whose spur was pruned, left with two edges, is still where the
// junction's piece was (its barycentre, pulled towards the spur, never placed on
// rays): it goes midway between its two neighbours, back onto the branch.
void StraightenFormerJunctions(
  std::vector<NodeSums>& sums, const std::vector<std::pair<int32_t, int32_t>>& edges)
{
  const size_t n = sums.size();
  const std::vector<std::vector<int32_t>> neighbours = Neighbours(n, edges);
  std::vector<std::array<double, 4>> placed(n); // from the positions before any move
  for (size_t v = 0; v < n; ++v)
  {
    if (!sums[v].LostSpur || neighbours[v].size() != 2)
    {
      continue;
    }
    double a[3], b[3];
    NodePosition(sums[neighbours[v][0]], a);
    NodePosition(sums[neighbours[v][1]], b);
    for (int k = 0; k < 3; ++k)
    {
      placed[v][k] = 0.5 * (a[k] + b[k]);
    }
    placed[v][3] =
      0.5 * (NodeRadius(sums[neighbours[v][0]]) + NodeRadius(sums[neighbours[v][1]]));
  }
  for (size_t v = 0; v < n; ++v)
  {
    if (!sums[v].LostSpur || neighbours[v].size() != 2)
    {
      continue;
    }
    std::copy(placed[v].begin(), placed[v].begin() + 3, sums[v].Point);
    sums[v].PointRadius = placed[v][3];
    sums[v].Refined = true;
  }
}
// Noise leaves the vertices of a branch scattered about its axis by a fraction of
// a voxel. Taubin's smoothing (a step of lambda = 0.5 towards the neighbours'
// mean, then one of mu = -0.53 back, which keeps curves from shrinking) of the
// vertices inside branches, `passes` times; ends and junctions stay.
void SmoothBranches(
  std::vector<NodeSums>& sums, const std::vector<std::pair<int32_t, int32_t>>& edges, int passes)
{
  const size_t n = sums.size();
  const std::vector<std::vector<int32_t>> neighbours = Neighbours(n, edges);
  std::vector<std::array<double, 3>> x(n), moved(n);
  for (size_t v = 0; v < n; ++v)
  {
    NodePosition(sums[v], x[v].data());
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
      const double radius = NodeRadius(sums[v]);
      std::copy(x[v].begin(), x[v].end(), sums[v].Point);
      sums[v].PointRadius = radius;
      sums[v].Refined = true;
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkGeodesicCenterlineGraph::vtkGeodesicCenterlineGraph()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
  this->SetNumberOfInputPorts(2);
}

vtkGeodesicCenterlineGraph::~vtkGeodesicCenterlineGraph()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
int vtkGeodesicCenterlineGraph::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkGeodesicCenterlineGraph::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  centerlinevote::RequestWholeImage(inputVector);
  centerlinevote::Ranks(this->Controller).RequestPiece(inputVector[1]->GetInformationObject(0));
  return 1;
}

//------------------------------------------------------------------------------
int vtkGeodesicCenterlineGraph::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  // With several processes, each holds the whole image (the accumulation adds
  // up all pieces' counts), so all make the same graph; they add up the sums
  // of their own rays to place its vertices, and process 0 hands it out.
  const centerlinevote::Ranks ranks(this->Controller);
  if (!image || image->GetNumberOfPoints() == 0)
  {
    return 1;
  }
  centerlinevote::VoxelGrid grid;
  centerlinevote::VoxelLayout layout;
  std::string layoutError;
  if (!centerlinevote::ReadLayout(image, grid, layout, layoutError))
  {
    vtkErrorMacro(<< "Cannot make a graph: " << layoutError << ".");
    return 0;
  }
  vtkDataArray* confidence = centerlinevote::FindMap(image, names::Confidence, layout);
  vtkDataArray* accumulation = centerlinevote::FindMap(image, names::Accumulation, layout);
  vtkDataArray* radius = centerlinevote::FindMap(image, names::Radius, layout);
  if (!confidence || !accumulation || !radius)
  {
    vtkErrorMacro("The input image needs the point-data arrays '"
      << names::Confidence << "', '" << names::Accumulation << "' and '" << names::Radius
      << "': connect the output of vtkAccumulationConfidence.");
    return 0;
  }
  // A map's value at voxel v (0 where a grid held in blocks holds nothing).
  auto value = [&](vtkDataArray* map, vtkIdType v) {
    const vtkIdType at = layout.Index(v);
    return at < 0 ? 0.0 : map->GetComponent(at, 0);
  };
  const double h = grid.Spacing;
  const int* dims = grid.Dimensions;
  const vtkIdType nx = dims[0];
  const vtkIdType nxy = nx * dims[1];
  auto ijk = [&](vtkIdType v, int c[3]) {
    c[0] = static_cast<int>(v % nx);
    c[1] = static_cast<int>((v / nx) % dims[1]);
    c[2] = static_cast<int>(v / nxy);
  };
  auto centre = [&](vtkIdType v, double x[3]) {
    int c[3];
    ijk(v, c);
    for (int a = 0; a < 3; ++a)
    {
      x[a] = grid.Origin[a] + c[a] * h;
    }
  };

  // 1. The confident voxels.
  const double threshold = this->ConfidenceThreshold;
  vtkSMPThreadLocal<std::vector<vtkIdType>> localConfident;
  vtkSMPTools::For(0, layout.NumberOfValues, [&](vtkIdType b, vtkIdType e) {
    auto& mine = localConfident.Local();
    for (vtkIdType at = b; at < e; ++at)
    {
      const double c = confidence->GetComponent(at, 0);
      if (c > 0 && c >= threshold)
      {
        mine.push_back(layout.VoxelAt(at)); // a voted voxel: inside the grid
      }
    }
  });
  std::vector<vtkIdType> confident;
  for (auto& part : localConfident)
  {
    confident.insert(confident.end(), part.begin(), part.end());
  }
  std::sort(confident.begin(), confident.end());
  this->UpdateProgress(0.1);
  if (confident.empty())
  {
    return 1; // nothing is confident: an empty graph
  }

  // 2. Dilation by a ball, done only around the confident voxels.
  const double rv = std::max(1.0, (this->DilationRadius > 0 ? this->DilationRadius : 2 * h) / h);
  const int ri = static_cast<int>(std::floor(rv));
  std::vector<std::array<int, 3>> ball;
  for (int z = -ri; z <= ri; ++z)
    for (int y = -ri; y <= ri; ++y)
      for (int x = -ri; x <= ri; ++x)
      {
        if (x * x + y * y + z * z <= rv * rv + 1e-9)
        {
          ball.push_back({ x, y, z });
        }
      }
  SparseSet set;
  set.Voxels.reserve(confident.size() * ball.size());
  for (vtkIdType v : confident)
  {
    int c[3];
    ijk(v, c);
    for (const auto& o : ball)
    {
      const int x = c[0] + o[0], y = c[1] + o[1], z = c[2] + o[2];
      if (x >= 0 && y >= 0 && z >= 0 && x < dims[0] && y < dims[1] && z < dims[2])
      {
        set.Voxels.push_back(x + nx * y + nxy * z);
      }
    }
  }
  std::sort(set.Voxels.begin(), set.Voxels.end());
  set.Voxels.erase(std::unique(set.Voxels.begin(), set.Voxels.end()), set.Voxels.end());
  const size_t n = set.Voxels.size();
  if (n >= static_cast<size_t>(std::numeric_limits<int32_t>::max()))
  {
    vtkErrorMacro("The dilated confident set has " << n
                                                   << " voxels, too many: raise ConfidenceThreshold.");
    return 0;
  }
  std::unordered_map<vtkIdType, int32_t> index;
  index.reserve(2 * n);
  for (size_t i = 0; i < n; ++i)
  {
    index.emplace(set.Voxels[i], static_cast<int32_t>(i));
  }
  static const Neighbourhood hood;
  set.Neighbours.assign(26 * n, -1);
  vtkSMPTools::For(0, static_cast<vtkIdType>(n), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      int c[3];
      ijk(set.Voxels[i], c);
      for (int k = 0; k < 26; ++k)
      {
        const int x = c[0] + hood.Offset[k][0], y = c[1] + hood.Offset[k][1],
                  z = c[2] + hood.Offset[k][2];
        if (x >= 0 && y >= 0 && z >= 0 && x < dims[0] && y < dims[1] && z < dims[2])
        {
          auto it = index.find(x + nx * y + nxy * z);
          if (it != index.end())
          {
            set.Neighbours[26 * i + k] = it->second;
          }
        }
      }
    }
  });
  this->UpdateProgress(0.3);

  // 3. Connected parts; small ones are noise. Each keeps its seed: the voxel of
  // largest accumulation (the first one on a tie). Parts are connected through
  // faces, as the fast marching moves: a piece that touches the rest only along
  // an edge or at a corner is a part of its own (its own seed, or dropped when
  // small), never a piece the marching cannot reach.
  UnionFind parts(n);
  for (size_t i = 0; i < n; ++i)
  {
    for (int k = 0; k < 6; ++k)
    {
      const int32_t j = set.Neighbours[26 * i + k];
      if (j > static_cast<int32_t>(i))
      {
        parts.Union(static_cast<int32_t>(i), j);
      }
    }
  }
  std::vector<int32_t> part(n);
  std::vector<vtkIdType> confidentInPart(n, 0);
  std::vector<int32_t> seedOfPart(n, -1);
  {
    size_t c = 0;
    for (size_t i = 0; i < n; ++i)
    {
      part[i] = parts.Find(static_cast<int32_t>(i));
      while (c < confident.size() && confident[c] < set.Voxels[i])
      {
        ++c;
      }
      if (c < confident.size() && confident[c] == set.Voxels[i])
      {
        ++confidentInPart[part[i]];
      }
      int32_t& s = seedOfPart[part[i]];
      if (s < 0 ||
        value(accumulation, set.Voxels[i]) > value(accumulation, set.Voxels[s]))
      {
        s = static_cast<int32_t>(i);
      }
    }
  }
  std::vector<int32_t> seeds;
  for (size_t i = 0; i < n; ++i)
  {
    if (part[i] == static_cast<int32_t>(i) && confidentInPart[i] >= this->MinimumComponentSize)
    {
      seeds.push_back(seedOfPart[i]);
    }
  }
  if (seeds.empty())
  {
    return 1;
  }
  // Parts are connected components: the marching from the kept seeds never
  // enters a dropped part, whose voxels stay at an infinite distance.

  // 4. Geodesic distance and bands.
  const std::vector<double> distance = FastMarching(set, seeds);
  this->UpdateProgress(0.6);
  if (ranks.Any(centerlinevote::AbortRequested(this)))
  {
    return 1;
  }
  const double step = (this->GeodesicStep > 0 ? this->GeodesicStep : 3 * h) / h;
  std::vector<int64_t> band(n, -1);
  for (size_t i = 0; i < n; ++i)
  {
    if (std::isfinite(distance[i]))
    {
      band[i] = static_cast<int64_t>(std::floor(distance[i] / step));
    }
  }

  // 5. One vertex per connected piece of a band.
  UnionFind pieces(n);
  for (size_t i = 0; i < n; ++i)
  {
    if (band[i] < 0)
    {
      continue;
    }
    for (int k = 0; k < 26; ++k)
    {
      const int32_t j = set.Neighbours[26 * i + k];
      if (j > static_cast<int32_t>(i) && band[j] == band[i])
      {
        pieces.Union(static_cast<int32_t>(i), j);
      }
    }
  }
  std::vector<int32_t> node(n, -1);
  std::vector<int32_t> nodeOfRoot(n, -1);
  std::vector<NodeSums> sums;
  for (size_t i = 0; i < n; ++i)
  {
    if (band[i] < 0)
    {
      continue;
    }
    const int32_t root = pieces.Find(static_cast<int32_t>(i));
    if (nodeOfRoot[root] < 0)
    {
      nodeOfRoot[root] = static_cast<int32_t>(sums.size());
      sums.emplace_back();
    }
    node[i] = nodeOfRoot[root];
    NodeSums& s = sums[node[i]];
    const vtkIdType v = set.Voxels[i];
    const double conf = value(confidence, v);
    const double votes = std::round(conf * value(accumulation, v));
    double x[3];
    centre(v, x);
    for (int a = 0; a < 3; ++a)
    {
      s.Position[a] += votes * x[a];
      s.PlainPosition[a] += x[a];
    }
    s.Weight += votes;
    s.Count += 1;
    s.Radius += votes * value(radius, v);
    s.Confidence += votes * conf;
  }

  // 6. Edges between touching pieces of consecutive bands.
  std::vector<std::pair<int32_t, int32_t>> edges;
  for (size_t i = 0; i < n; ++i)
  {
    if (band[i] < 0)
    {
      continue;
    }
    for (int k = 0; k < 26; ++k)
    {
      const int32_t j = set.Neighbours[26 * i + k];
      if (j >= 0 && band[j] == band[i] + 1)
      {
        edges.emplace_back(std::min(node[i], node[j]), std::max(node[i], node[j]));
      }
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  const std::vector<int32_t> renumber = PruneUnvotedLeaves(sums, edges);

  // 7. With the surface, vertices move to where their rays meet.
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[1], 0);
  if (surface)
  {
    centerlinevote::RayCasting casting;
    std::string error;
    centerlinevote::PrepareRayCasting(image, surface, casting, error, ranks);
    error = ranks.FirstError(error);
    if (!error.empty())
    {
      vtkErrorMacro(<< "Cannot place the vertices on the rays (Surface input): " << error << ".");
      return 0;
    }
    std::vector<int32_t> rayNode(casting.Samples.GetNumberOfSamples(), -1);
    vtkSMPTools::For(0, static_cast<vtkIdType>(rayNode.size()), [&](vtkIdType b, vtkIdType e) {
      thread_local std::vector<vtkIdType> visited;
      for (vtkIdType r = b; r < e; ++r)
      {
        const vtkIdType v = casting.Vote(r, visited);
        auto it = v >= 0 ? index.find(v) : index.end();
        rayNode[r] = it != index.end() ? node[it->second] : -1;
      }
    });
    for (int32_t& k : rayNode)
    {
      k = k >= 0 ? renumber[k] : -1; // to the vertices left after pruning
    }
    std::vector<size_t> degree(sums.size(), 0);
    for (const auto& e : edges)
    {
      ++degree[e.first];
      ++degree[e.second];
    }
    std::vector<char> refinable(sums.size());
    for (size_t k = 0; k < sums.size(); ++k)
    {
      refinable[k] = degree[k] <= 2;
    }
    RefineNodes(sums, casting, rayNode, refinable, step * h, ranks);
  }
  this->UpdateProgress(0.7);


  JoinBrokenEnds(sums, edges, this->GapLength, step * h);
  MergeJunctions(sums, edges);
  PruneSpurs(sums, edges, this->SpurLength, step * h);
  StraightenFormerJunctions(sums, edges);
  if (surface)
  {
    PlaceJunctions(sums, edges, 2 * step * h);
  }
  SmoothBranches(sums, edges, this->BranchSmoothing);
  const vtkIdType nNodes = static_cast<vtkIdType>(sums.size());
  this->UpdateProgress(0.8);

  // 8. Branches: chains of degree-2 vertices between ends and junctions.
  std::vector<std::vector<std::pair<int32_t, int32_t>>> adjacency(nNodes);
  for (size_t e = 0; e < edges.size(); ++e)
  {
    adjacency[edges[e].first].emplace_back(edges[e].second, static_cast<int32_t>(e));
    adjacency[edges[e].second].emplace_back(edges[e].first, static_cast<int32_t>(e));
  }
  std::vector<char> used(edges.size(), 0);
  std::vector<std::vector<vtkIdType>> branches;
  auto trace = [&](int32_t start, int32_t next, int32_t edge) {
    std::vector<vtkIdType> chain{ start };
    used[edge] = 1;
    int32_t current = next;
    while (current != start && adjacency[current].size() == 2)
    {
      chain.push_back(current);
      int32_t following = -1;
      for (const auto& [w, e] : adjacency[current])
      {
        if (!used[e])
        {
          used[e] = 1;
          following = w;
          break;
        }
      }
      if (following < 0)
      {
        break;
      }
      current = following;
    }
    chain.push_back(current);
    branches.push_back(std::move(chain));
  };
  for (int32_t v = 0; v < nNodes; ++v)
  {
    if (adjacency[v].size() != 2)
    {
      for (const auto& [w, e] : adjacency[v])
      {
        if (!used[e])
        {
          trace(v, w, e);
        }
      }
    }
  }
  for (int32_t v = 0; v < nNodes; ++v) // loops without a junction
  {
    for (const auto& [w, e] : adjacency[v])
    {
      if (!used[e])
      {
        trace(v, w, e);
      }
    }
  }

  // 9. The output, from process 0 (one graph, not one per process).
  if (ranks.Rank() != 0)
  {
    return 1;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nNodes);
  vtkNew<vtkDoubleArray> nodeRadius;
  nodeRadius->SetName(names::Radius);
  nodeRadius->SetNumberOfTuples(nNodes);
  vtkNew<vtkDoubleArray> nodeConfidence;
  nodeConfidence->SetName(names::Confidence);
  nodeConfidence->SetNumberOfTuples(nNodes);
  vtkNew<vtkIntArray> degree;
  degree->SetName("Degree");
  degree->SetNumberOfTuples(nNodes);
  for (vtkIdType v = 0; v < nNodes; ++v)
  {
    const NodeSums& s = sums[v];
    double x[3];
    NodePosition(s, x);
    points->SetPoint(v, x);
    nodeRadius->SetValue(v, NodeRadius(s));
    nodeConfidence->SetValue(v, s.Weight > 0 ? s.Confidence / s.Weight : 0.0);
    degree->SetValue(v, static_cast<int>(adjacency[v].size()));
  }
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdTypeArray> branchId;
  branchId->SetName("BranchId");
  vtkNew<vtkDoubleArray> length;
  length->SetName("Length");
  vtkIdType nextBranch = 0;
  for (vtkIdType v = 0; v < nNodes; ++v)
  {
    if (adjacency[v].empty())
    {
      verts->InsertNextCell(1, &v);
      branchId->InsertNextValue(nextBranch++);
      length->InsertNextValue(0.0);
    }
  }
  for (const auto& chain : branches)
  {
    lines->InsertNextCell(static_cast<vtkIdType>(chain.size()), chain.data());
    double l = 0;
    for (size_t k = 1; k < chain.size(); ++k)
    {
      double a[3], b[3];
      points->GetPoint(chain[k - 1], a);
      points->GetPoint(chain[k], b);
      l += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
    }
    branchId->InsertNextValue(nextBranch++);
    length->InsertNextValue(l);
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  output->SetLines(lines);
  output->GetPointData()->AddArray(nodeRadius);
  output->GetPointData()->AddArray(nodeConfidence);
  output->GetPointData()->AddArray(degree);
  output->GetPointData()->SetActiveScalars(names::Radius);
  output->GetCellData()->AddArray(branchId);
  output->GetCellData()->AddArray(length);
  return 1;
}

//------------------------------------------------------------------------------
void vtkGeodesicCenterlineGraph::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "ConfidenceThreshold: " << this->ConfidenceThreshold << "\n";
  os << indent << "DilationRadius: " << this->DilationRadius << "\n";
  os << indent << "GeodesicStep: " << this->GeodesicStep << "\n";
  os << indent << "MinimumComponentSize: " << this->MinimumComponentSize << "\n";
  os << indent << "SpurLength: " << this->SpurLength << "\n";
  os << indent << "GapLength: " << this->GapLength << "\n";
  os << indent << "BranchSmoothing: " << this->BranchSmoothing << "\n";
}
