// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/PlaceOnRays.h"

#include "Private/Geometry.h"
#include "Private/Pipeline/ImageProtocol.h"
#include "Private/Pipeline/Ranks.h"
#include "Private/Pipeline/Requests.h"
#include "Private/Rays/RayCasting.h"
#include "Private/Rays/RaySamples.h"
#include "Private/Rays/VoxelGrid.h"

#include "vtkMath.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>

namespace centerlinevote
{
namespace graph
{

void PlaceOnRays(Graph& graph, const RayCasting& casting, const VoxelSet& set,
  const std::vector<int32_t>& vertexOfVoxel, double maximumMove, const Ranks& ranks)
{
  std::vector<Vertex>& vertices = graph.Vertices;
  std::vector<int32_t> rayVertex(casting.Samples.GetNumberOfSamples(), -1);
  vtkSMPTools::For(0, static_cast<vtkIdType>(rayVertex.size()),
    [&](vtkIdType first, vtkIdType last)
    {
      thread_local std::vector<vtkIdType> visited;
      for (vtkIdType r = first; r < last; ++r)
      {
        const vtkIdType v = casting.Vote(r, visited);
        const int32_t i = v >= 0 ? set.Find(v) : -1;
        rayVertex[r] = i >= 0 ? vertexOfVoxel[i] : -1;
      }
    });
  const std::vector<size_t> degree = graph.Degrees();
  std::vector<char> placeable(vertices.size());
  for (size_t k = 0; k < vertices.size(); ++k)
  {
    placeable[k] = degree[k] <= 2;
  }

  using Vector = Eigen::Vector3d;
  const size_t n = vertices.size();
  std::vector<LinesMeet> lines(n);
  std::vector<vtkIdType> voters(n, 0);
  const vtkIdType nRays = static_cast<vtkIdType>(rayVertex.size());
  for (vtkIdType s = 0; s < nRays; ++s)
  {
    const int32_t k = rayVertex[s];
    if (k < 0)
    {
      continue;
    }
    float df[3];
    casting.Direction(s, df);
    const Vector d(df[0], df[1], df[2]);
    const Vector o(casting.Samples.Origins[3 * s], casting.Samples.Origins[3 * s + 1],
      casting.Samples.Origins[3 * s + 2]);
    lines[k].Add(o, d);
    ++voters[k];
  }
  if (ranks.Parallel())
  {
    std::vector<double> flat(13 * n);
    for (size_t k = 0; k < n; ++k)
    {
      std::copy(lines[k].A.data(), lines[k].A.data() + 9, &flat[13 * k]);
      std::copy(lines[k].B.data(), lines[k].B.data() + 3, &flat[13 * k + 9]);
      flat[13 * k + 12] = static_cast<double>(voters[k]);
    }
    ranks.Sum(flat.data(), static_cast<vtkIdType>(flat.size()));
    for (size_t k = 0; k < n; ++k)
    {
      std::copy(&flat[13 * k], &flat[13 * k] + 9, lines[k].A.data());
      std::copy(&flat[13 * k + 9], &flat[13 * k] + 12, lines[k].B.data());
      voters[k] = static_cast<vtkIdType>(flat[13 * k + 12]);
    }
  }
  for (size_t k = 0; k < n; ++k)
  {
    if (voters[k] < 3 || !placeable[k])
    {
      continue;
    }
    double c[3];
    vertices[k].Barycentre(c);
    const Vector centre(c[0], c[1], c[2]);
    const Vector x = lines[k].Solve(centre);
    if (x.allFinite() && (x - centre).norm() <= maximumMove)
    {
      vertices[k].Placed = true;
      std::copy(x.data(), x.data() + 3, vertices[k].Point);
    }
  }
  std::vector<double> distance(n, 0);
  for (vtkIdType s = 0; s < nRays; ++s)
  {
    const int32_t k = rayVertex[s];
    if (k >= 0 && vertices[k].Placed)
    {
      distance[k] += std::sqrt(
        vtkMath::Distance2BetweenPoints(&casting.Samples.Origins[3 * s], vertices[k].Point));
    }
  }
  ranks.Sum(distance.data(), static_cast<vtkIdType>(n));
  for (size_t k = 0; k < n; ++k)
  {
    if (vertices[k].Placed)
    {
      vertices[k].PointRadius = distance[k] / voters[k];
    }
  }
}

} // namespace graph
} // namespace centerlinevote
