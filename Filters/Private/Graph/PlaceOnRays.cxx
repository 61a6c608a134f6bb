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
#include <limits>

namespace centerlinevote
{
namespace graph
{

std::vector<int32_t> PlaceOnRays(Graph& graph, const RayCasting& casting, const VoxelSet& set,
  const std::vector<int32_t>& vertexOfVoxel, double maximumMove, const Ranks& ranks)
{
  std::vector<int32_t> withoutCaps;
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
  const std::vector<std::vector<int32_t>> neighbours = graph.Neighbours();
  const size_t n = vertices.size();

  // An end's direction: from its neighbour to it, out of the tube.
  using Vector = Eigen::Vector3d;
  std::vector<Vector> outwards(n, Vector::Zero());
  for (size_t k = 0; k < n; ++k)
  {
    if (neighbours[k].size() == 1)
    {
      double c[3], b[3];
      vertices[k].Barycentre(c);
      vertices[neighbours[k][0]].Barycentre(b);
      const Vector a(c[0] - b[0], c[1] - b[1], c[2] - b[2]);
      if (a.norm() > 0)
      {
        outwards[k] = a.normalized();
      }
    }
  }
  const auto origin = [&](vtkIdType s)
  {
    const std::array<double, 3> o = casting.Samples.Origins.Point(s);
    return Vector(o[0], o[1], o[2]);
  };
  const auto direction = [&](vtkIdType s)
  {
    float d[3];
    casting.Direction(s, d);
    return Vector(d[0], d[1], d[2]);
  };
  // A ray of an end's cap goes back into the tube; a ray of its walls, across it.
  const auto capRay = [&](int32_t k, const Vector& d) { return d.dot(outwards[k]) <= -0.5; };
  const auto wallRay = [&](int32_t k, const Vector& d)
  { return outwards[k].squaredNorm() > 0 && std::abs(d.dot(outwards[k])) < 0.2; };

  // Per vertex, the lines of its rays and, at an end, its cap's rays: how many, and
  // the sums of a . o and a . d over them (a: the end's direction); and the lines of
  // its walls' rays alone.
  enum : size_t
  {
    Voters = 12,
    CapVoters,
    CapHeight,
    CapReach,
    WallLines, // (12: A, then B)
    Size = WallLines + 12
  };
  std::vector<double> sums(Size * n, 0.0);
  std::vector<LinesMeet> lines(n), wallLines(n);
  const vtkIdType nRays = static_cast<vtkIdType>(rayVertex.size());
  for (vtkIdType s = 0; s < nRays; ++s)
  {
    const int32_t k = rayVertex[s];
    if (k < 0)
    {
      continue;
    }
    const Vector d = direction(s);
    const Vector o = origin(s);
    lines[k].Add(o, d);
    double* sum = &sums[Size * k];
    sum[Voters] += 1;
    if (capRay(k, d))
    {
      sum[CapVoters] += 1;
      sum[CapHeight] += outwards[k].dot(o);
      sum[CapReach] += outwards[k].dot(d);
    }
    if (wallRay(k, d))
    {
      wallLines[k].Add(o, d);
    }
  }
  for (size_t k = 0; k < n; ++k)
  {
    std::copy(lines[k].A.data(), lines[k].A.data() + 9, &sums[Size * k]);
    std::copy(lines[k].B.data(), lines[k].B.data() + 3, &sums[Size * k + 9]);
    std::copy(wallLines[k].A.data(), wallLines[k].A.data() + 9, &sums[Size * k + WallLines]);
    std::copy(wallLines[k].B.data(), wallLines[k].B.data() + 3, &sums[Size * k + WallLines + 9]);
  }
  ranks.Sum(sums.data(), static_cast<vtkIdType>(sums.size()));
  for (size_t k = 0; k < n; ++k)
  {
    std::copy(&sums[Size * k], &sums[Size * k] + 9, lines[k].A.data());
    std::copy(&sums[Size * k + 9], &sums[Size * k] + 12, lines[k].B.data());
    std::copy(&sums[Size * k + WallLines], &sums[Size * k + WallLines] + 9, wallLines[k].A.data());
    std::copy(
      &sums[Size * k + WallLines + 9], &sums[Size * k + WallLines] + 12, wallLines[k].B.data());
  }

  // The point nearest the lines.
  for (size_t k = 0; k < n; ++k)
  {
    if (sums[Size * k + Voters] < PlacementVoters || neighbours[k].size() > 2)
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

  // A placed vertex's axis: the direction its rays' lines leave free (the largest
  // eigenvector of their sum); at an end, out of the tube. (The direction from the
  // neighbour is a band long and tilted by up to 20 degrees on VMTK's aorta.)
  std::vector<Vector> axes(n, Vector::Zero());
  for (size_t k = 0; k < n; ++k)
  {
    if (vertices[k].Placed)
    {
      const Vector axis =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(lines[k].A).eigenvectors().col(2);
      axes[k] = axis.dot(outwards[k]) < 0 ? Vector(-axis) : axis;
    }
  }
  // A ray across the tube at an end, within 3 degrees of square to its axis: along
  // the axis its origin is within a twentieth of a radius of where the walls end,
  // on a cap's first ring as on a rim.
  const auto rimRay = [&](int32_t k, const Vector& d) { return std::abs(d.dot(axes[k])) < 0.05; };

  // The radius: the mean distance from its axis to the rays' origins (they start
  // anywhere along its band, three voxels long: their distance to the vertex was up
  // to 9% more on a tube two voxels in radius); at an end, also
  // that to its walls' origins, across the tube; and the heights of its rim rays'
  // origins along its axis (how many, their sum and that of their squares); and how
  // its cap's rays turn with their origins, across its axis (the sums of |u|^2 and
  // u . d across it, u = o - x, over the rays within 37 degrees of it: a round cap's
  // d = -u / r, they meet at its centre; a flat cap's are parallel, d = 0 across,
  // whatever u), their origins' mean height along it and their mean length. Only
  // the steeper rays: at a flat cap's rim the fitted normals turn and tilt its rays,
  // which start below its plane (with the rays within 60 degrees, the plane of a can
  // wider than long came out 2.5 short of its cap).
  enum : size_t
  {
    Distance,
    Walls,
    WallDistance,
    RimVoters,
    RimHeight,
    RimHeight2,
    CapSteep,
    CapAcross2,
    CapAcrossReach,
    CapPlane,
    CapLength,
    RadiusSize
  };
  std::vector<double> radii(RadiusSize * n, 0.0);
  // (And how far along the axis the last rim ray starts, from the vertex: floats, the
  // largest over the processes.)
  std::vector<float> rimTop(n, std::numeric_limits<float>::lowest());
  for (vtkIdType s = 0; s < nRays; ++s)
  {
    const int32_t k = rayVertex[s];
    if (k < 0 || !vertices[k].Placed)
    {
      continue;
    }
    const Vector u = origin(s) - Vector(vertices[k].Point);
    double* radius = &radii[RadiusSize * k];
    radius[Distance] += (u - axes[k] * axes[k].dot(u)).norm();
    const Vector d = direction(s);
    if (wallRay(k, d))
    {
      const Vector& a = outwards[k];
      radius[Walls] += 1;
      radius[WallDistance] += (u - a * a.dot(u)).norm();
    }
    const bool end = outwards[k].squaredNorm() > 0;
    if (end && d.dot(outwards[k]) <= -0.8)
    {
      const Vector& a = axes[k];
      const Vector across = u - a * a.dot(u);
      const Vector reach = d - a * a.dot(d);
      radius[CapSteep] += 1;
      radius[CapAcross2] += across.squaredNorm();
      radius[CapAcrossReach] += across.dot(reach);
      radius[CapPlane] += a.dot(origin(s));
      radius[CapLength] += casting.Lengths ? casting.Lengths[s] : casting.Length;
    }
    if (end && rimRay(k, d))
    {
      const double h = axes[k].dot(origin(s));
      radius[RimVoters] += 1;
      radius[RimHeight] += h;
      radius[RimHeight2] += h * h;
      rimTop[k] =
        std::max(rimTop[k], static_cast<float>(h - axes[k].dot(Vector(vertices[k].Point))));
    }
  }
  ranks.Sum(radii.data(), static_cast<vtkIdType>(radii.size()));
  ranks.Max(rimTop.data(), static_cast<vtkIdType>(rimTop.size()));
  for (size_t k = 0; k < n; ++k)
  {
    if (!vertices[k].Placed)
    {
      continue;
    }
    const double* sum = &sums[Size * k];
    const double* radius = &radii[RadiusSize * k];
    vertices[k].PointRadius = radius[Distance] / sum[Voters];
    // An end: the walls' rays lie in the planes of their origins, so that along the
    // tube they hold it at their mean height, short of the tube's end. A round cap's
    // rays point at its centre from one radius r (the walls') away: along the tube,
    // it goes to their mean origin + r d (not to where the cap's lines meet, which
    // noise and the one-sided normals at a partial cap's edge throw far), if they
    // do turn towards it: k = -r sum(u . d) / sum(|u|^2) across the axis, 1 for a
    // hemisphere, 0 for a flat cap, is at least a half (measured: round caps 0.92 to
    // 1.00, with 10% noise 0.84 to 0.99, scanned on an arc 0.79 to 0.94; a flat can
    // 0.00; VMTK's aorta, its inlet flat with a rounded rim 0.45, its domed outlets
    // 0.63 and 0.68), over at least 16 of them (a noisy cap's one or two steep rays
    // can turn anyhow). A flat cap's rays go back along the tube from its plane (o + r
    // d a radius short of it: VMTK caps a vessel's cut ends so, and the aorta's inlet
    // end was a radius short): across, it goes where its walls' lines meet (the cap's
    // are parallel and say nothing of where the axis is: they pulled the ends of a
    // can wider than long half a unit aside), and along its axis to their origins'
    // mean height, however few they are among its voters (a tenth of that can's),
    // and as far as they reach (they voted for it from there: that can's end was 6.9
    // short of its cap, more than the band a vertex may move otherwise). Without
    // a cap's ray (at most 2% of them: an open rim, or a cap not scanned; a few are
    // a cap's last, on a sliver of the end's band), and with too few of them to
    // place a round end by (under a tenth: a cap mostly not scanned; such an end stayed in
    // its band's middle, half a band short, on bench/accuracy's thin tree scanned
    // over an arc of 126 degrees), the walls end where the tube does: the rim rays'
    // origins spread evenly along it over the end's band up to there, so the end
    // goes along its axis to their mean height + sqrt(3) times their spread (a
    // uniform spread's end), never back, and not past the last of them (a partial
    // cap's rays square to an axis tilted by a one-sided scan start beyond its base:
    // the thin tree as a 126-degree arc had an end half a radius past its cap).
    const double m = sum[CapVoters];
    if (neighbours[k].size() == 1 && m <= 0.02 * sum[Voters])
    {
      withoutCaps.push_back(static_cast<int32_t>(k));
    }
    Vector a = outwards[k];
    Vector x(vertices[k].Point);
    double height = a.dot(x);
    const double r = radius[Walls] > 0 ? radius[WallDistance] / radius[Walls] : 0.0;
    const bool flat =
      radius[CapSteep] >= 16 && -2 * r * radius[CapAcrossReach] < radius[CapAcross2];
    double reach = maximumMove;
    if (flat && radius[Walls] >= 3)
    {
      const Vector across = wallLines[k].Solve(x);
      if (across.allFinite())
      {
        x = across;
      }
      a = axes[k];
      height = radius[CapPlane] / radius[CapSteep];
      reach = radius[CapLength] / radius[CapSteep];
    }
    else if (m >= std::max(3.0, 0.1 * sum[Voters]) && radius[Walls] >= 3)
    {
      height = (sum[CapHeight] + r * sum[CapReach]) / m;
    }
    else if (radius[RimVoters] >= 3 && radius[Walls] >= 3)
    {
      a = axes[k];
      const double w = radius[RimVoters];
      const double mean = radius[RimHeight] / w;
      const double variance = std::max(0.0, radius[RimHeight2] / w - mean * mean);
      height = std::max(a.dot(x), std::min(mean + std::sqrt(3 * variance), a.dot(x) + rimTop[k]));
    }
    else
    {
      continue;
    }
    x += a * (height - a.dot(x));
    double c[3];
    vertices[k].Barycentre(c);
    if ((x - Vector(c[0], c[1], c[2])).norm() <= reach)
    {
      std::copy(x.data(), x.data() + 3, vertices[k].Point);
      vertices[k].PointRadius = r;
    }
  }
  return withoutCaps;
}

} // namespace graph
} // namespace centerlinevote
