// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Rays/NormalFitting.h"

#include "Private/Geometry.h"
#include "Private/Pipeline/Ranks.h"
#include "Private/Rays/PointTree.h"

#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtk_eigen.h"
#include VTK_EIGEN(Eigenvalues)

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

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
} // namespace

std::vector<std::pair<uint64_t, vtkIdType>> SortIntoCells(
  const double* xyz, vtkIdType n, double& side, const StageProgress& progress, uint64_t* strides)
{
  constexpr double inf = std::numeric_limits<double>::infinity();
  double low[3] = { inf, inf, inf }, high[3] = { -inf, -inf, -inf };
  for (vtkIdType s = 0; s < n; ++s)
  {
    for (int a = 0; a < 3; ++a)
    {
      low[a] = std::min(low[a], xyz[3 * s + a]);
      high[a] = std::max(high[a], xyz[3 * s + a]);
    }
  }
  // A cell's key: its indices in mixed radix over the cells that span the samples,
  // in 64 bits (wider cells in the unlikely case that 2^63 of them would not do).
  double first[3], count[3];
  for (;;)
  {
    double cells = 1;
    for (int a = 0; a < 3; ++a)
    {
      first[a] = std::floor(low[a] / side);
      count[a] = std::floor(high[a] / side) - first[a] + 1;
      cells *= count[a];
    }
    if (cells < 0x1p63)
    {
      break;
    }
    side *= 2;
  }
  const uint64_t stride[3] = { static_cast<uint64_t>(count[1]) * static_cast<uint64_t>(count[2]),
    static_cast<uint64_t>(count[2]), 1 };
  if (strides)
  {
    std::copy(stride, stride + 3, strides);
  }
  std::vector<std::pair<uint64_t, vtkIdType>> keys(n);
  if (!ForInBatches(
        n,
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType s = begin; s < end; ++s)
          {
            uint64_t key = 0;
            for (int a = 0; a < 3; ++a)
            {
              const double cell = std::floor(xyz[3 * s + a] / side) - first[a];
              key += stride[a] * static_cast<uint64_t>(std::min(std::max(cell, 0.0), count[a] - 1));
            }
            keys[s] = { key, s };
          }
        },
        progress.Part(0, 0.1)))
  {
    return {};
  }
  // By cell, then by sample: a stable radix sort of the keys (the samples are in
  // order to begin with), digit by digit from the lowest, each pass in parallel
  // over fixed chunks (counts, their offsets, then each chunk's keys scattered in
  // order), so the same for any threads; the user is heard between sweeps of 16
  // chunks (a single sort of 9 million keys took 1 s, 5 s under the sanitizers, that
  // nothing could interrupt; a comparison sort in chunks then merged took about
  // 3 s for 16 million keys on 2 cores, this 1.3 s).
  uint64_t largest = 0;
  for (int a = 0; a < 3; ++a)
  {
    largest += stride[a] * static_cast<uint64_t>(count[a] - 1);
  }
  int bits = 0;
  while (bits < 64 && (largest >> bits) != 0)
  {
    ++bits;
  }
  constexpr int digit = 11;
  constexpr uint64_t buckets = uint64_t(1) << digit;
  const int passes = (bits + digit - 1) / digit;
  const vtkIdType chunk = std::max<vtkIdType>(vtkIdType(1) << 16, (n + 255) / 256);
  const vtkIdType chunks = (n + chunk - 1) / chunk;
  std::vector<std::pair<uint64_t, vtkIdType>> other(passes > 0 ? n : 0);
  std::vector<vtkIdType> offsets(static_cast<size_t>(chunks) * buckets);
  // A sweep over the chunks, 16 at a time (a million keys: 0.05 s, 5 times that
  // under the sanitizers), the user heard between two.
  auto sweep = [&](auto&& functor, const StageProgress& part)
  {
    for (vtkIdType c = 0; c < chunks; c += 16)
    {
      vtkSMPTools::For(c, std::min(chunks, c + 16), functor);
      if (!part.Report(static_cast<double>(std::min(chunks, c + 16)) / chunks))
      {
        return false;
      }
    }
    return true;
  };
  for (int pass = 0; pass < passes; ++pass)
  {
    const int shift = digit * pass;
    const double done = static_cast<double>(pass) / passes, share = 0.9 / passes;
    const bool counted = sweep(
      [&](vtkIdType c0, vtkIdType c1)
      {
        for (vtkIdType c = c0; c < c1; ++c)
        {
          vtkIdType* counts = &offsets[c * buckets];
          std::fill(counts, counts + buckets, 0);
          for (vtkIdType k = c * chunk; k < std::min(n, (c + 1) * chunk); ++k)
          {
            ++counts[(keys[k].first >> shift) & (buckets - 1)];
          }
        }
      },
      progress.Part(0.1 + 0.9 * done, 0.1 + 0.9 * done + share / 2));
    if (!counted)
    {
      return {};
    }
    vtkIdType at = 0;
    for (uint64_t b = 0; b < buckets; ++b)
    {
      for (vtkIdType c = 0; c < chunks; ++c)
      {
        const vtkIdType here = offsets[c * buckets + b];
        offsets[c * buckets + b] = at;
        at += here;
      }
    }
    const bool scattered = sweep(
      [&](vtkIdType c0, vtkIdType c1)
      {
        for (vtkIdType c = c0; c < c1; ++c)
        {
          vtkIdType* next = &offsets[c * buckets];
          for (vtkIdType k = c * chunk; k < std::min(n, (c + 1) * chunk); ++k)
          {
            other[next[(keys[k].first >> shift) & (buckets - 1)]++] = keys[k];
          }
        }
      },
      progress.Part(0.1 + 0.9 * done + share / 2, 0.1 + 0.9 * done + share));
    if (!scattered)
    {
      return {};
    }
    keys.swap(other);
  }
  return keys;
}

std::vector<vtkIdType> CellStarts(const std::vector<std::pair<uint64_t, vtkIdType>>& keys)
{
  const vtkIdType n = static_cast<vtkIdType>(keys.size());
  // (Counted first: grown by doubling, the list took up to twice its size, 7 MB of
  // a neuron's peak.)
  vtkIdType cells = 0;
  for (vtkIdType k = 0; k < n; ++k)
  {
    cells += k == 0 || keys[k].first != keys[k - 1].first ? 1 : 0;
  }
  std::vector<vtkIdType> starts;
  starts.reserve(cells + 1);
  for (vtkIdType k = 0; k < n; ++k)
  {
    if (k == 0 || keys[k].first != keys[k - 1].first)
    {
      starts.push_back(k);
    }
  }
  starts.push_back(n);
  return starts;
}

namespace
{
// Samples gathered in cells: each cell's centroid, its count of samples, the sum
// of their normals (each turned to agree with the cell's first sample) and which
// samples it holds.
struct SampleCells
{
  std::vector<double> Centroids;  // 3 per cell
  std::vector<float> Weights;     // the samples in the cell (exact below 2^24)
  std::vector<float> Normals;     // 3 per cell, summed, not normalised (read where a fit has
                                  // too few cells: floats, as the samples' normals)
  std::vector<vtkIdType> Members; // the samples, cell by cell, each cell's in increasing order
  std::vector<vtkIdType> Starts;  // where each cell's members start, and the end
  vtkIdType GetNumberOfCells() const { return static_cast<vtkIdType>(this->Weights.size()); }
};

// The cells of side `side` (anchored at the world's origin, so that they do not
// depend on which samples a process holds) that hold any of the `n` samples.
bool GatherCells(const double* xyz, const float* normals, vtkIdType n, double side,
  SampleCells& cells, const StageProgress& progress)
{
  const std::vector<std::pair<uint64_t, vtkIdType>> keys =
    SortIntoCells(xyz, n, side, progress.Part(0, 0.7));
  if (static_cast<vtkIdType>(keys.size()) != n)
  {
    return false; // stopped
  }
  // The cells in parallel (each reads its samples wherever they are: the time goes
  // there, for a dense cloud's millions).
  cells.Starts = CellStarts(keys);
  const vtkIdType nCells = static_cast<vtkIdType>(cells.Starts.size()) - 1;
  cells.Members.resize(n);
  cells.Centroids.resize(3 * nCells);
  cells.Normals.resize(3 * nCells);
  cells.Weights.resize(nCells);
  return ForInBatches(
    nCells,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType c = begin; c < end; ++c)
      {
        const vtkIdType first = cells.Starts[c], last = cells.Starts[c + 1];
        double centroid[3] = { 0, 0, 0 }, normal[3] = { 0, 0, 0 };
        const float* reference = normals + 3 * keys[first].second; // the first non-zero normal
        for (vtkIdType j = first;
             j < last && reference[0] == 0 && reference[1] == 0 && reference[2] == 0; ++j)
        {
          reference = normals + 3 * keys[j].second;
        }
        for (vtkIdType j = first; j < last; ++j)
        {
          const vtkIdType s = keys[j].second;
          cells.Members[j] = s;
          const float* own = normals + 3 * s;
          const double sign =
            own[0] * reference[0] + own[1] * reference[1] + own[2] * reference[2] < 0 ? -1 : 1;
          for (int a = 0; a < 3; ++a)
          {
            centroid[a] += xyz[3 * s + a];
            normal[a] += sign * own[a];
          }
        }
        const double weight = static_cast<double>(last - first);
        for (int a = 0; a < 3; ++a)
        {
          cells.Centroids[3 * c + a] = centroid[a] / weight;
          cells.Normals[3 * c + a] = static_cast<float>(normal[a]);
        }
        cells.Weights[c] = static_cast<float>(weight);
      }
    },
    progress.Part(0.7, 1));
}

// The quadric that fits the cells around a centre best, each weighted by its
// samples: a jet of order 2 in the frame of their plane (PCA; columns: the normal,
// then the directions of middle and largest spread), w = a + b u + c v + d u^2 +
// e u v + f v^2, lengths in units of the fit's radius. The plane of the neighbours
// is tilted where they lie on one side of the centre (at the edge of a partial
// scan, on a curved surface: the rays from there miss the axis); the quadric is not.
struct Jet
{
  Eigen::Vector3d Centre;
  Eigen::Matrix3d Frame;
  double Radius = 1;
  bool Valid = false; // false where the fit is degenerate: the plane's normal then
  Eigen::Matrix<double, 6, 1> Coefficients;
  Eigen::Matrix<double, 6, 6> Inverse; // of the normal equations
  double Residual = 0;                 // variance per sample

  // The quadric's normal at `x` (a point near the centre), its slopes shrunk
  // towards the plane's by their signal to noise s^2 / (s^2 + var(s)), var(s) from
  // the residuals: noise makes a quadric's slopes uncertain, most where the
  // neighbours are one-sided.
  Eigen::Vector3d NormalAt(const Eigen::Vector3d& x) const
  {
    const Eigen::Vector3d plane = this->Frame.col(0);
    if (!this->Valid)
    {
      return plane;
    }
    const Eigen::Vector3d d = (x - this->Centre) / this->Radius;
    const double u = d.dot(this->Frame.col(2)), v = d.dot(this->Frame.col(1));
    Eigen::Matrix<double, 6, 1> du, dv; // the slopes' rows: d/du and d/dv of the jet's terms
    du << 0, 1, 0, 2 * u, v, 0;
    dv << 0, 0, 1, 0, u, 2 * v;
    double slope[2];
    const Eigen::Matrix<double, 6, 1>* rows[2] = { &du, &dv };
    for (int k = 0; k < 2; ++k)
    {
      const double s = rows[k]->dot(this->Coefficients);
      const double var = this->Residual * rows[k]->dot(this->Inverse * *rows[k]);
      slope[k] = s * s + var > 0 ? s * s * s / (s * s + var) : 0.0;
    }
    const Eigen::Vector3d n = plane - slope[0] * this->Frame.col(2) - slope[1] * this->Frame.col(1);
    return n.allFinite() && n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : plane;
  }
};

// The samples a fit wants: where the radius holds fewer, it reaches further. A
// quadric has 6 coefficients: 8 samples do for a mesh's, drawn evenly over its faces
// at the sampling density (about 26 within the radius). A cloud's points are each
// off the surface by the scan's noise, and fewer within the radius where the scan is
// sparse: fitted to the 9 its radius held at the edge of bench/accuracy's straight
// tube as a one-sided cloud (noise of a tenth of its radius), spread as much across
// the surface as along it, the normal came out 45 degrees off, and the rays of
// several such went outward and met (a spur two radii out of the tube). Measured on
// the 112 noisy one-sided clouds of bench/accuracy (7 shapes, 16 noise seeds),
// passes and median p95: at least 8 points 108, 0.111 radius; 16: 108, 0.101; 24:
// 108, 0.083; 32: 111, 0.074; 48: 0.068, at most as many passes. (For meshes too,
// 32 moved the thin tree's ends by up to a radius and failed the tree as a 126-degree
// arc: their samples are not observations, their faces are.)
constexpr int MeshFitSamples = 8, CloudFitSamples = 32;

// The jet of the cells `ids` (at least 8 samples in all) around `centre`.
Jet FitJet(const SampleCells& cells, vtkIdList* ids, const Eigen::Vector3d& centre, double radius)
{
  const vtkIdType m = ids->GetNumberOfIds();
  Jet jet;
  jet.Centre = centre;
  jet.Radius = radius;
  double weight = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (vtkIdType k = 0; k < m; ++k)
  {
    const vtkIdType c = ids->GetId(k);
    mean += static_cast<double>(cells.Weights[c]) *
      Eigen::Map<const Eigen::Vector3d>(&cells.Centroids[3 * c]);
    weight += cells.Weights[c];
  }
  mean /= weight;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (vtkIdType k = 0; k < m; ++k)
  {
    const vtkIdType c = ids->GetId(k);
    const Eigen::Vector3d d = Eigen::Map<const Eigen::Vector3d>(&cells.Centroids[3 * c]) - mean;
    cov += static_cast<double>(cells.Weights[c]) * d * d.transpose();
  }
  jet.Frame = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors();
  Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> atb = Eigen::Matrix<double, 6, 1>::Zero();
  double btb = 0;
  for (vtkIdType k = 0; k < m; ++k)
  {
    const vtkIdType c = ids->GetId(k);
    const double w = cells.Weights[c];
    const Eigen::Vector3d d =
      (Eigen::Map<const Eigen::Vector3d>(&cells.Centroids[3 * c]) - centre) / radius;
    const double x = d.dot(jet.Frame.col(2)), y = d.dot(jet.Frame.col(1)),
                 z = d.dot(jet.Frame.col(0));
    Eigen::Matrix<double, 6, 1> row;
    row << 1, x, y, x * x, x * y, y * y;
    ata += w * row * row.transpose();
    atb += w * z * row;
    btb += w * z * z;
  }
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver(ata);
  if (solver.info() != Eigen::Success || !(solver.rcond() > 1e-6))
  {
    return jet;
  }
  jet.Valid = true;
  jet.Coefficients = solver.solve(atb);
  jet.Inverse = solver.solve(Eigen::Matrix<double, 6, 6>::Identity());
  // (The cells' spread within is not seen: their centroids stand in for their samples.)
  jet.Residual = weight > 6 ? std::max(0.0, btb - jet.Coefficients.dot(atb)) / (weight - 6) : 0.0;
  return jet;
}

} // namespace

bool SmoothNormals(RaySamples& samples, double radius, const Ranks& ranks,
  const StageProgress& progress, const std::vector<char>* keep)
{
  if (!(radius > 0))
  {
    return true;
  }
  // The samples are fitted cell by cell, cells of a sixteenth of the radius: one
  // jet per cell, fitted to the cells (their centroids, weighted) within the radius
  // of its centroid, gives the normal of each of its samples at the sample; only
  // the cells where a ray starts (`keep`) are fitted. A fit per sample over every
  // sample within the radius cost in proportion to the density (a 400 000-point
  // cloud took 92 s, 12 times a 100 000-point one); here a fit sees at most the
  // cells within the radius, however dense the samples. A mesh's samples are
  // sparser than the cells: a cell of one sample is fitted at the sample, as before
  // (cells of radius/8 merged a few samples of noisy meshes: a Y with 10% noise went
  // from p95 0.146 to 0.215 radius). The ghosts reach twice the radius (the
  // fallback's, below) and two cells further, so that every cell within that of a
  // cell here is whole.
  const double side = radius / 16;
  const int fitSamples = samples.FromPointCloud ? CloudFitSamples : MeshFitSamples;
  const std::vector<double> ghosts = ranks.Parallel()
    ? GhostSamples(samples, 2 * radius + 2 * std::sqrt(3.0) * side, ranks)
    : std::vector<double>();
  const vtkIdType n = samples.GetNumberOfSamples();
  const vtkIdType nGhosts = static_cast<vtkIdType>(ghosts.size() / 6);
  if (n == 0 || n + nGhosts < 2)
  {
    return true;
  }
  SampleCells cells;
  const StageProgress gathering = progress.Part(0, 0.2);
  if (nGhosts == 0) // (no copy of the samples: a dense cloud's are most of the memory)
  {
    if (!GatherCells(samples.Origins.data(), samples.Normals.data(), n, side, cells, gathering))
    {
      return false;
    }
  }
  else
  {
    std::vector<double> xyz(samples.Origins.begin(), samples.Origins.end());
    std::vector<float> normals(samples.Normals.begin(), samples.Normals.end());
    for (vtkIdType g = 0; g < nGhosts; ++g)
    {
      xyz.insert(xyz.end(), &ghosts[6 * g], &ghosts[6 * g] + 3);
      normals.insert(normals.end(), &ghosts[6 * g + 3], &ghosts[6 * g + 3] + 3);
    }
    if (!GatherCells(xyz.data(), normals.data(), n + nGhosts, side, cells, gathering))
    {
      return false;
    }
  }
  // (A k-d tree: with uniform bins the neuron-like tree of
  // bench/accuracy/multiscale.py took 104 s in all, 22 s with the tree; dense
  // shapes: the same, 1.03x.)
  const vtkSmartPointer<vtkKdTreePointLocator> locator =
    PointTree(cells.Centroids.data(), cells.GetNumberOfCells());
  // Each sample's normal is written in place, once read: a sample is in one cell,
  // and the fits read the cells' normals, not the samples' (a copy of the normals
  // was 12 bytes a point of a dense cloud).
  std::vector<float>& normals = samples.Normals.Own();
  vtkSMPThreadLocalObject<vtkIdList> neighbours;
  const bool done = ForInBatches(
    cells.GetNumberOfCells(),
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkIdList* ids = neighbours.Local();
      for (vtkIdType c = begin; c < end; ++c)
      {
        const vtkIdType* first = &cells.Members[cells.Starts[c]];
        const vtkIdType* last = &cells.Members[0] + cells.Starts[c + 1];
        bool any = false; // a sample here to fit (not a ghost, kept)
        for (const vtkIdType* s = first; s != last && *s < n && !any; ++s)
        {
          any = !keep || (*keep)[*s];
        }
        if (!any)
        {
          continue;
        }
        const Eigen::Map<const Eigen::Vector3d> centroid(&cells.Centroids[3 * c]);
        locator->FindPointsWithinRadius(radius, centroid.data(), ids);
        vtkIdType m = ids->GetNumberOfIds();
        double weight = 0;
        for (vtkIdType k = 0; k < m; ++k)
        {
          weight += cells.Weights[ids->GetId(k)];
        }
        Jet jet;
        double reach = radius;
        if (weight < fitSamples)
        {
          // Too few to pin a quadric down against noise within the radius (a sparse
          // scan, its edges): the nearest fitSamples cells within twice the radius
          // (the ghosts' reach), the fit's reach as far as the farthest (averaging
          // their normals instead turned a bare cloud's rays there by up to 60
          // degrees: its normals are planes of 16 points, tilted at an edge).
          locator->FindClosestNPoints(fitSamples, centroid.data(), ids);
          weight = 0;
          reach = 0;
          vtkIdType kept = 0;
          for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
          {
            const vtkIdType other = ids->GetId(k);
            const double d = std::sqrt(
              vtkMath::Distance2BetweenPoints(centroid.data(), &cells.Centroids[3 * other]));
            if (d <= 2 * radius)
            {
              ids->SetId(kept++, other);
              weight += cells.Weights[other];
              reach = std::max(reach, d);
            }
          }
          ids->SetNumberOfIds(kept);
          m = kept;
          if (!(reach > 0))
          {
            reach = radius;
          }
        }
        if (weight >= 8) // else too few for a plane: the average of their normals
        {
          jet = FitJet(cells, ids, centroid, reach);
        }
        for (const vtkIdType* s = first; s != last && *s < n; ++s)
        {
          if (keep && !(*keep)[*s])
          {
            continue;
          }
          const float* own = &samples.Normals[3 * *s];
          double sum[3] = { 0, 0, 0 };
          if (weight >= 8)
          {
            const Eigen::Vector3d nrm =
              jet.NormalAt(Eigen::Map<const Eigen::Vector3d>(&samples.Origins[3 * *s]));
            const double sign = own[0] * nrm[0] + own[1] * nrm[1] + own[2] * nrm[2] < 0 ? -1 : 1;
            for (int a = 0; a < 3; ++a)
            {
              sum[a] = sign * nrm[a];
            }
          }
          else
          {
            for (vtkIdType k = 0; k < m; ++k)
            {
              const float* other = &cells.Normals[3 * ids->GetId(k)];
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
            normals[3 * *s + a] = static_cast<float>(sum[a]);
          }
        }
      }
    },
    progress.Part(0.2, 1));
  return done;
}

} // namespace centerlinevote
