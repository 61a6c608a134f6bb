// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/Graph.h"

#include "vtkMath.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_map>

namespace centerlinevote
{
namespace graph
{

void Vertex::Barycentre(double x[3]) const
{
  for (int a = 0; a < 3; ++a)
  {
    x[a] = this->Votes > 0 ? this->VotedCentres[a] / this->Votes : this->Centres[a] / this->Voxels;
  }
}

void Vertex::Position(double x[3]) const
{
  if (this->Placed)
  {
    std::copy(this->Point, this->Point + 3, x);
    return;
  }
  this->Barycentre(x);
}

double Vertex::Radius() const
{
  if (this->Placed)
  {
    return this->PointRadius;
  }
  return this->Votes > 0 ? this->VotedRadius / this->Votes : 0.0;
}

double Vertex::Confidence() const
{
  return this->Votes > 0 ? this->VotedConfidence / this->Votes : 0.0;
}

void Vertex::Place(const double x[3], double radius)
{
  std::copy(x, x + 3, this->Point);
  this->PointRadius = radius;
  this->Placed = true;
}

void Vertex::Merge(const Vertex& other)
{
  this->Votes += other.Votes;
  this->Voxels += other.Voxels;
  this->VotedRadius += other.VotedRadius;
  this->VotedConfidence += other.VotedConfidence;
  for (int k = 0; k < 3; ++k)
  {
    this->VotedCentres[k] += other.VotedCentres[k];
    this->Centres[k] += other.Centres[k];
  }
  this->Placed = false;
}

std::vector<std::vector<int32_t>> Graph::Neighbours() const
{
  std::vector<std::vector<int32_t>> neighbours(this->Vertices.size());
  for (const Edge& e : this->Edges)
  {
    neighbours[e.first].push_back(e.second);
    neighbours[e.second].push_back(e.first);
  }
  return neighbours;
}

std::vector<size_t> Graph::Degrees() const
{
  std::vector<size_t> degree(this->Vertices.size(), 0);
  for (const Edge& e : this->Edges)
  {
    ++degree[e.first];
    ++degree[e.second];
  }
  return degree;
}

WeightedAdjacency Graph::Adjacency(std::vector<double>* lengths) const
{
  WeightedAdjacency adjacency(this->Vertices.size());
  if (lengths)
  {
    lengths->resize(this->Edges.size());
  }
  for (size_t e = 0; e < this->Edges.size(); ++e)
  {
    const auto [a, b] = this->Edges[e];
    double pa[3], pb[3];
    this->Vertices[a].Position(pa);
    this->Vertices[b].Position(pb);
    const double d = std::sqrt(vtkMath::Distance2BetweenPoints(pa, pb));
    adjacency[a].emplace_back(b, d);
    adjacency[b].emplace_back(a, d);
    if (lengths)
    {
      (*lengths)[e] = d;
    }
  }
  return adjacency;
}

std::vector<int32_t> Graph::Remove(const std::vector<char>& removed)
{
  const size_t n = this->Vertices.size();
  std::vector<int32_t> renumber(n, -1);
  std::vector<Vertex> kept;
  for (size_t v = 0; v < n; ++v)
  {
    if (!removed[v])
    {
      renumber[v] = static_cast<int32_t>(kept.size());
      kept.push_back(this->Vertices[v]);
    }
  }
  std::vector<Edge> keptEdges;
  for (const Edge& e : this->Edges)
  {
    if (!removed[e.first] && !removed[e.second])
    {
      keptEdges.emplace_back(renumber[e.first], renumber[e.second]);
    }
  }
  this->Vertices.swap(kept);
  this->Edges.swap(keptEdges);
  return renumber;
}

void Graph::SortEdges()
{
  std::sort(this->Edges.begin(), this->Edges.end());
  this->Edges.erase(std::unique(this->Edges.begin(), this->Edges.end()), this->Edges.end());
}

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

DisjointSets::DisjointSets(size_t n)
  : Parent(n)
{
  for (size_t i = 0; i < n; ++i)
  {
    this->Parent[i] = static_cast<int32_t>(i);
  }
}

int32_t DisjointSets::Find(int32_t i)
{
  while (this->Parent[i] != i)
  {
    this->Parent[i] = this->Parent[this->Parent[i]];
    i = this->Parent[i];
  }
  return i;
}

void DisjointSets::Union(int32_t a, int32_t b)
{
  a = this->Find(a);
  b = this->Find(b);
  if (a != b)
  {
    this->Parent[std::max(a, b)] = std::min(a, b);
  }
}

} // namespace graph
} // namespace centerlinevote
