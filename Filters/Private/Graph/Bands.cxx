// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/Bands.h"

#include <algorithm>
#include <cmath>

namespace centerlinevote
{
namespace graph
{

Graph BandGraph(const VoxelSet& set, const VoxelGrid& grid, const std::vector<double>& distance,
  double step, std::vector<int32_t>& vertexOfVoxel)
{
  const size_t n = set.GetNumberOfVoxels();
  std::vector<int64_t> band(n, -1);
  for (size_t i = 0; i < n; ++i)
  {
    if (std::isfinite(distance[i]))
    {
      band[i] = static_cast<int64_t>(std::floor(distance[i] / step));
    }
  }

  // One vertex per connected piece of a band.
  DisjointSets pieces(n);
  for (size_t i = 0; i < n; ++i)
  {
    if (band[i] < 0)
    {
      continue;
    }
    set.ForEachNeighbour(static_cast<int32_t>(i),
      [&](int32_t j)
      {
        if (j > static_cast<int32_t>(i) && band[j] == band[i])
        {
          pieces.Union(static_cast<int32_t>(i), j);
        }
      });
  }
  Graph graph;
  vertexOfVoxel.assign(n, -1);
  std::vector<int32_t> vertexOfRoot(n, -1);
  for (size_t i = 0; i < n; ++i)
  {
    if (band[i] < 0)
    {
      continue;
    }
    const int32_t root = pieces.Find(static_cast<int32_t>(i));
    if (vertexOfRoot[root] < 0)
    {
      vertexOfRoot[root] = static_cast<int32_t>(graph.Vertices.size());
      graph.Vertices.emplace_back();
    }
    vertexOfVoxel[i] = vertexOfRoot[root];
    Vertex& s = graph.Vertices[vertexOfVoxel[i]];
    const double conf = set.Confidence[i];
    const double votes = std::round(conf * set.Accumulation[i]);
    double x[3];
    grid.Centre(set.Voxels[i], x);
    for (int a = 0; a < 3; ++a)
    {
      s.VotedCentres[a] += votes * x[a];
      s.Centres[a] += x[a];
    }
    s.Votes += votes;
    s.Voxels += 1;
    s.VotedRadius += votes * set.Radius[i];
    s.VotedConfidence += votes * conf;
  }

  // Edges between touching pieces of consecutive bands.
  for (size_t i = 0; i < n; ++i)
  {
    if (band[i] < 0)
    {
      continue;
    }
    set.ForEachNeighbour(static_cast<int32_t>(i),
      [&](int32_t j)
      {
        if (band[j] == band[i] + 1)
        {
          // (Neighbouring voxels join the same two pieces: an edge already the
          // last one found is not listed again, a neuron's 1.5 million voxel
          // pairs were 12 MB at the graph stage's peak.)
          const int32_t a = vertexOfVoxel[i], b = vertexOfVoxel[j];
          const std::pair<int32_t, int32_t> edge(std::min(a, b), std::max(a, b));
          if (graph.Edges.empty() || graph.Edges.back() != edge)
          {
            graph.Edges.push_back(edge);
          }
        }
      });
  }
  graph.SortEdges();
  return graph;
}

} // namespace graph
} // namespace centerlinevote
