// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/PruneSpurs.h"

#include "vtkMath.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace centerlinevote
{
namespace graph
{

std::vector<int32_t> PruneSpurs(Graph& graph, double factor, double minimumScale)
{
  std::vector<Vertex>& vertices = graph.Vertices;
  if (!(factor > 0))
  {
    return {};
  }
  const size_t n = vertices.size();
  const std::vector<std::vector<int32_t>> neighbours = graph.Neighbours();
  std::vector<char> removed(n, 0);
  std::vector<char> lostSpur(n, 0);
  std::vector<size_t> degree(n);
  for (size_t v = 0; v < n; ++v)
  {
    degree[v] = neighbours[v].size();
  }
  auto next = [&](int32_t at, int32_t from)
  {
    for (int32_t w : neighbours[at])
    {
      if (!removed[w] && w != from)
      {
        return w;
      }
    }
    return int32_t(-1);
  };
  // A spur: the chain from a free end to the junction it leaves, shorter than the
  // tube is wide there.
  struct Spur
  {
    double Votes;
    double Length;
    int32_t Junction;
    std::vector<int32_t> Chain;
  };
  for (bool changed = true; changed;)
  {
    changed = false;
    std::vector<Spur> spurs;
    for (size_t end = 0; end < n; ++end)
    {
      if (removed[end] || degree[end] != 1)
      {
        continue;
      }
      Spur spur{ 0, 0, -1, { static_cast<int32_t>(end) } };
      int32_t previous = -1, current = static_cast<int32_t>(end);
      for (;;)
      {
        const int32_t following = next(current, previous);
        if (following < 0)
        {
          break;
        }
        double a[3], b[3];
        vertices[current].Position(a);
        vertices[following].Position(b);
        spur.Length += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
        previous = current;
        current = following;
        if (degree[current] != 2)
        {
          break;
        }
        spur.Chain.push_back(current);
      }
      if (degree[current] >= 3 &&
        spur.Length < factor * std::max(vertices[current].Radius(), minimumScale))
      {
        spur.Junction = current;
        for (int32_t v : spur.Chain)
        {
          spur.Votes += vertices[v].Votes;
        }
        spurs.push_back(std::move(spur));
      }
    }
    // One at a time, the least voted first: where two leave one junction (a tube's
    // end and a sliver of noise beside it), pruning one makes the other a plain end,
    // and the one the rays voted for stays. (Ties: the shorter, then by vertex.)
    std::sort(spurs.begin(), spurs.end(),
      [](const Spur& p, const Spur& q)
      {
        return p.Votes != q.Votes ? p.Votes < q.Votes
          : p.Length != q.Length  ? p.Length < q.Length
                                  : p.Chain[0] < q.Chain[0];
      });
    for (const Spur& spur : spurs)
    {
      if (degree[spur.Junction] < 3)
      {
        continue; // no longer a junction: judged again, as part of a longer chain
      }
      for (int32_t v : spur.Chain)
      {
        removed[v] = 1;
      }
      --degree[spur.Junction];
      lostSpur[spur.Junction] = 1;
      changed = true;
    }
  }
  const std::vector<int32_t> renumber = graph.Remove(removed);
  std::vector<int32_t> formerJunctions;
  for (size_t v = 0; v < n; ++v)
  {
    if (lostSpur[v] && renumber[v] >= 0)
    {
      formerJunctions.push_back(renumber[v]);
    }
  }
  return formerJunctions;
}

void StraightenFormerJunctions(Graph& graph, const std::vector<int32_t>& formerJunctions)
{
  std::vector<Vertex>& vertices = graph.Vertices;
  const size_t n = vertices.size();
  const std::vector<std::vector<int32_t>> neighbours = graph.Neighbours();
  std::vector<std::array<double, 4>> placed(n); // from the positions before any move
  for (int32_t v : formerJunctions)
  {
    if (neighbours[v].size() != 2)
    {
      continue;
    }
    double a[3], b[3];
    vertices[neighbours[v][0]].Position(a);
    vertices[neighbours[v][1]].Position(b);
    for (int k = 0; k < 3; ++k)
    {
      placed[v][k] = 0.5 * (a[k] + b[k]);
    }
    placed[v][3] =
      0.5 * (vertices[neighbours[v][0]].Radius() + vertices[neighbours[v][1]].Radius());
  }
  for (int32_t v : formerJunctions)
  {
    if (neighbours[v].size() != 2)
    {
      continue;
    }
    std::copy(placed[v].begin(), placed[v].begin() + 3, vertices[v].Point);
    vertices[v].PointRadius = placed[v][3];
    vertices[v].Placed = true;
  }
}

} // namespace graph
} // namespace centerlinevote
