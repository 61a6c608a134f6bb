// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Measures/Junctions.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace centerlinevote
{
namespace measures
{

//------------------------------------------------------------------------------
Point DepartureDirection(const std::vector<Point>& p, const std::vector<double>& s, bool fromEnd,
  double distance, const Point& tangent)
{
  const size_t n = p.size();
  if (n < 2 || !(distance > 0))
  {
    return fromEnd ? Point{ -tangent[0], -tangent[1], -tangent[2] } : tangent;
  }
  const double length = s[n - 1];
  // The point at `distance` from the end, along the branch.
  const double target = fromEnd ? std::max(0.0, length - distance) : std::min(length, distance);
  const size_t k = std::min<size_t>(
    n - 1, std::max<size_t>(1, std::lower_bound(s.begin(), s.end(), target) - s.begin()));
  const double span = s[k] - s[k - 1];
  const double t = span > 0 ? (target - s[k - 1]) / span : 1.0;
  Point q, d;
  const Point& origin = fromEnd ? p[n - 1] : p[0];
  double norm = 0;
  for (int j = 0; j < 3; ++j)
  {
    q[j] = p[k - 1][j] + t * (p[k][j] - p[k - 1][j]);
    d[j] = q[j] - origin[j];
    norm += d[j] * d[j];
  }
  norm = std::sqrt(norm);
  if (!(norm > 0))
  {
    return fromEnd ? Point{ -tangent[0], -tangent[1], -tangent[2] } : tangent;
  }
  return Point{ d[0] / norm, d[1] / norm, d[2] / norm };
}

//------------------------------------------------------------------------------
std::vector<JunctionAngle> JunctionAngles(const std::vector<Departure>& departures)
{
  std::vector<int64_t> order;
  std::map<int64_t, std::vector<size_t>> at;
  for (size_t i = 0; i < departures.size(); ++i)
  {
    auto& list = at[departures[i].Junction];
    if (list.empty())
    {
      order.push_back(departures[i].Junction);
    }
    list.push_back(i);
  }
  std::vector<JunctionAngle> angles;
  for (int64_t junction : order)
  {
    const std::vector<size_t>& list = at[junction];
    for (size_t a = 0; a < list.size(); ++a)
    {
      for (size_t b = a + 1; b < list.size(); ++b)
      {
        const Departure& x = departures[list[a]];
        const Departure& y = departures[list[b]];
        double c = x.Direction[0] * y.Direction[0] + x.Direction[1] * y.Direction[1] +
          x.Direction[2] * y.Direction[2];
        c = std::max(-1.0, std::min(1.0, c));
        angles.push_back(JunctionAngle{
          junction, x.Branch, y.Branch, std::acos(c) * 180 / 3.14159265358979323846 });
      }
    }
  }
  return angles;
}

} // namespace measures
} // namespace centerlinevote
