// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/FastMarching.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace centerlinevote
{
namespace graph
{

std::vector<double> FastMarching(const VoxelSet& set, const std::vector<int32_t>& seeds)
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
      const int32_t j = set.Neighbour(static_cast<int32_t>(i), k);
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
          const int32_t q = set.Neighbour(j, 2 * a + side);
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

} // namespace graph
} // namespace centerlinevote
