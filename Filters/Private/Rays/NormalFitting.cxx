// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Rays/NormalFitting.h"

#include "Private/Geometry.h"
#include "Private/Pipeline/Ranks.h"

#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkKdTreePointLocator.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtk_eigen.h"
#include VTK_EIGEN(Eigenvalues)

#include <algorithm>
#include <cmath>
#include <limits>

namespace centerlinevote
{
namespace
{
// The samples of the other processes' pieces within `radius` of this one's
// (origins and normals, 6 per sample), for smoothing across the cuts.
std::vector<double> GhostSamples(const RaySamples& samples, double radius, const Ranks& ranks)
{
  constexpr double inf = std::numeric_limits<double>::infinity();
  const vtkIdType n = samples.GetNumberOfSamples();
  std::vector<double> box = { inf, -inf, inf, -inf, inf, -inf };
  for (vtkIdType s = 0; s < n; ++s)
  {
    for (int a = 0; a < 3; ++a)
    {
      box[2 * a] = std::min(box[2 * a], samples.Origins[3 * s + a] - radius);
      box[2 * a + 1] = std::max(box[2 * a + 1], samples.Origins[3 * s + a] + radius);
    }
  }
  const std::vector<double> boxes = ranks.Gather(box);
  auto inside = [&](int rank, const double* x)
  {
    const double* b = &boxes[6 * rank];
    return b[0] <= x[0] && x[0] <= b[1] && b[2] <= x[1] && x[1] <= b[3] && b[4] <= x[2] &&
      x[2] <= b[5];
  };
  std::vector<double> exported;
  for (vtkIdType s = 0; s < n; ++s)
  {
    const double* x = &samples.Origins[3 * s];
    for (int r = 0; r < ranks.Count(); ++r)
    {
      if (r != ranks.Rank() && inside(r, x))
      {
        exported.insert(exported.end(), x, x + 3);
        exported.insert(exported.end(), &samples.Normals[3 * s], &samples.Normals[3 * s] + 3);
        break;
      }
    }
  }
  const std::vector<double> sizes = ranks.Gather({ static_cast<double>(exported.size()) });
  const std::vector<double> all = ranks.Gather(exported);
  std::vector<double> ghosts;
  size_t begin = 0;
  for (int r = 0; r < ranks.Count(); ++r)
  {
    const size_t end = begin + static_cast<size_t>(sizes[r]);
    for (size_t k = begin; r != ranks.Rank() && k < end; k += 6)
    {
      if (inside(ranks.Rank(), &all[k]))
      {
        ghosts.insert(ghosts.end(), &all[k], &all[k] + 6);
      }
    }
    begin = end;
  }
  return ghosts;
}
}

// The normal at `origin` of the quadric that fits its neighbours best (a jet of
// order 2 in the frame of their plane: w = a + b u + c v + d u^2 + e u v + f v^2).
// The plane of the neighbours is tilted where they lie on one side of the origin
// (at the edge of a partial scan, on a curved surface: the rays from there miss
// the axis); the quadric is not. The plane's normal where the fit is degenerate.
Eigen::Vector3d JetNormal(const double* xyz, vtkIdList* ids, const Eigen::Vector3d& origin,
  const Eigen::Matrix3d& frame, double radius)
{
  const Eigen::Vector3d plane = frame.col(0);
  const vtkIdType m = ids->GetNumberOfIds();
  Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> atb = Eigen::Matrix<double, 6, 1>::Zero();
  double btb = 0;
  for (vtkIdType k = 0; k < m; ++k)
  {
    const Eigen::Vector3d d =
      (Eigen::Map<const Eigen::Vector3d>(xyz + 3 * ids->GetId(k)) - origin) / radius;
    const double u = d.dot(frame.col(2)), v = d.dot(frame.col(1)), w = d.dot(frame.col(0));
    Eigen::Matrix<double, 6, 1> row;
    row << 1, u, v, u * u, u * v, v * v;
    ata += row * row.transpose();
    atb += w * row;
    btb += w * w;
  }
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver(ata);
  if (solver.info() != Eigen::Success || !(solver.rcond() > 1e-6))
  {
    return plane;
  }
  const Eigen::Matrix<double, 6, 1> jet = solver.solve(atb);
  // Noise makes the slopes of a quadric uncertain, most where the neighbours are
  // one-sided: shrink each towards the plane's by its signal to noise,
  // s^2 / (s^2 + var(s)), var(s) from the residuals.
  const double residual =
    m > 6 ? std::max(0.0, btb - jet.dot(atb)) / static_cast<double>(m - 6) : 0.0;
  Eigen::Matrix<double, 6, 2> unit = Eigen::Matrix<double, 6, 2>::Zero();
  unit(1, 0) = unit(2, 1) = 1;
  const Eigen::Matrix<double, 6, 2> inverse = solver.solve(unit); // columns 1, 2 of the inverse
  double slope[2];
  for (int k = 0; k < 2; ++k)
  {
    const double s = jet[1 + k], var = residual * inverse(1 + k, k);
    slope[k] = s * s + var > 0 ? s * s * s / (s * s + var) : 0.0;
  }
  Eigen::Vector3d n = frame.col(0) - slope[0] * frame.col(2) - slope[1] * frame.col(1);
  return n.allFinite() ? Eigen::Vector3d(n.normalized()) : plane;
}

bool SmoothNormals(
  RaySamples& samples, double radius, const Ranks& ranks, const StageProgress& progress)
{
  if (!(radius > 0))
  {
    return true;
  }
  const std::vector<double> ghosts =
    ranks.Parallel() ? GhostSamples(samples, radius, ranks) : std::vector<double>();
  const vtkIdType n = samples.GetNumberOfSamples();
  const vtkIdType nGhosts = static_cast<vtkIdType>(ghosts.size() / 6);
  if (n == 0 || n + nGhosts < 2)
  {
    return true;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n + nGhosts);
  auto* xyz = static_cast<double*>(points->GetVoidPointer(0));
  std::copy(samples.Origins.begin(), samples.Origins.end(), xyz);
  std::vector<float> normals(samples.Normals);
  for (vtkIdType g = 0; g < nGhosts; ++g)
  {
    std::copy(&ghosts[6 * g], &ghosts[6 * g] + 3, xyz + 3 * (n + g));
    normals.insert(normals.end(), &ghosts[6 * g + 3], &ghosts[6 * g + 3] + 3);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  // A k-d tree, not vtkStaticPointLocator: its uniform bins are sized from the
  // bounding box, so thin tubes over a wide box (a neuron) put thousands of samples
  // in each bin a query scans (the neuron-like tree of bench/accuracy/multiscale.py:
  // 104 s in all with bins, 22 s with the tree; dense shapes: the same, 1.03x).
  vtkNew<vtkKdTreePointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator(); // once, on this thread: the queries below are then thread safe
  std::vector<float> smoothed(samples.Normals.size());
  vtkSMPThreadLocalObject<vtkIdList> neighbours;
  const bool done = ForInBatches(
    n,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkIdList* ids = neighbours.Local();
      for (vtkIdType s = begin; s < end; ++s)
      {
        const float* own = &normals[3 * s];
        locator->FindPointsWithinRadius(radius, &samples.Origins[3 * s], ids);
        double sum[3] = { 0, 0, 0 };
        const vtkIdType m = ids->GetNumberOfIds();
        if (m >= 8) // the plane of the neighbours: the direction of least spread
        {
          Eigen::Vector3d mean = Eigen::Vector3d::Zero();
          for (vtkIdType k = 0; k < m; ++k)
          {
            mean += Eigen::Map<const Eigen::Vector3d>(xyz + 3 * ids->GetId(k));
          }
          mean /= static_cast<double>(m);
          Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
          for (vtkIdType k = 0; k < m; ++k)
          {
            const Eigen::Vector3d d =
              Eigen::Map<const Eigen::Vector3d>(xyz + 3 * ids->GetId(k)) - mean;
            cov += d * d.transpose();
          }
          Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
          const Eigen::Vector3d nrm = JetNormal(
            xyz, ids, Eigen::Map<const Eigen::Vector3d>(xyz + 3 * s), eig.eigenvectors(), radius);
          const double sign = own[0] * nrm[0] + own[1] * nrm[1] + own[2] * nrm[2] < 0 ? -1 : 1;
          for (int a = 0; a < 3; ++a)
          {
            sum[a] = sign * nrm[a];
          }
        }
        else // too few for a plane: the average of their normals
        {
          for (vtkIdType k = 0; k < m; ++k)
          {
            const float* other = &normals[3 * ids->GetId(k)];
            const double sign =
              own[0] * other[0] + own[1] * other[1] + own[2] * other[2] < 0 ? -1 : 1;
            for (int a = 0; a < 3; ++a)
            {
              sum[a] += sign * other[a];
            }
          }
        }
        if (!Normalize(sum))
        {
          std::copy(own, own + 3, sum);
        }
        for (int a = 0; a < 3; ++a)
        {
          smoothed[3 * s + a] = static_cast<float>(sum[a]);
        }
      }
    },
    progress);
  if (done)
  {
    samples.Normals.swap(smoothed);
  }
  return done;
}

} // namespace centerlinevote
