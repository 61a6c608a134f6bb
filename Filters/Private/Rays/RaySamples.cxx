// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Rays/RaySamples.h"

#include "Private/Geometry.h"
#include "Private/Pipeline/Ranks.h"
#include "Private/Rays/Faces.h"
#include "Private/Rays/NormalFitting.h"
#include "Private/Rays/PointTree.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtk_eigen.h"
#include VTK_EIGEN(Eigenvalues)
#include "vtkSmartPointer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <numeric>
#include <string>

namespace centerlinevote
{

namespace
{

// The points of `input` as the samples' origins: lent when they are doubles, else copied.
void TakePoints(vtkPoints* points, SampleOrigins& origins)
{
  if (auto* doubles = vtkDoubleArray::FastDownCast(points->GetData()))
  {
    origins.Lend(doubles);
    return;
  }
  std::vector<double>& xyz = origins.Own();
  xyz.resize(3 * points->GetNumberOfPoints());
  vtkSMPTools::For(0, points->GetNumberOfPoints(),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        points->GetPoint(i, &xyz[3 * i]);
      }
    });
}

vtkDataArray* FindNormals(vtkDataSetAttributes* attributes)
{
  vtkDataArray* normals = attributes->GetNormals();
  if (!normals)
  {
    normals = attributes->GetArray("Normals");
  }
  return (normals && normals->GetNumberOfComponents() == 3) ? normals : nullptr;
}

// A number in [0, 1) from a point's coordinates (their bits, mixed as SplitMix64
// does): a draw that depends on the point only. Draws of different `salt` are
// independent: a point drawn by one is as likely as any to be drawn by another.
double CoordinateDraw(const double* x, uint64_t salt = 0)
{
  uint64_t h = 0x9E3779B97F4A7C15ull ^ (salt * 0xD6E8FEB86659FD93ull);
  for (int a = 0; a < 3; ++a)
  {
    uint64_t bits;
    std::memcpy(&bits, &x[a], sizeof bits);
    h ^= bits + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ull;
    h = (h ^ (h >> 27)) * 0x94D049BB133111EBull;
    h ^= h >> 31;
  }
  return static_cast<double>(h >> 11) * 0x1p-53;
}

vtkIdType CountNonFinitePoints(vtkPoints* points)
{
  std::atomic<vtkIdType> bad(0);
  const PointReader reader(points);
  vtkSMPTools::For(0, points->GetNumberOfPoints(),
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkIdType local = 0;
      double p[3];
      for (vtkIdType i = begin; i < end; ++i)
      {
        reader.Get(i, p);
        local += !(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]));
      }
      bad += local;
    });
  return bad.load();
}

// A bare cloud's normals, where rays start (`keep`, or every sample when empty): the
// plane of each sample's PointsPerNormal nearest samples (PCA), its sign as
// computed (arbitrary: the automatic orientation decides each ray's way). Only the
// samples that cast rays need one (vtkPCANormalEstimation fits every point: a
// million-point cloud took 14 s a pass, three passes a run, for a few thousand rays).
constexpr int PointsPerNormal = 16;
bool EstimateNormals(
  RaySamples& samples, const std::vector<char>& keep, const StageProgress& progress)
{
  const vtkIdType n = samples.GetNumberOfSamples();
  const vtkSmartPointer<vtkKdTreePointLocator> locator = PointTree(samples.Origins.data(), n);
  std::vector<float>& normals = samples.Normals.Own();
  vtkSMPThreadLocalObject<vtkIdList> nearest;
  return ForInBatches(
    n,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkIdList* ids = nearest.Local();
      for (vtkIdType s = begin; s < end; ++s)
      {
        if (!keep.empty() && !keep[s])
        {
          continue;
        }
        locator->FindClosestNPoints(PointsPerNormal, &samples.Origins[3 * s], ids);
        const vtkIdType m = ids->GetNumberOfIds();
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (vtkIdType k = 0; k < m; ++k)
        {
          mean += Eigen::Map<const Eigen::Vector3d>(&samples.Origins[3 * ids->GetId(k)]);
        }
        mean /= static_cast<double>(std::max<vtkIdType>(m, 1));
        Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
        for (vtkIdType k = 0; k < m; ++k)
        {
          const Eigen::Vector3d d =
            Eigen::Map<const Eigen::Vector3d>(&samples.Origins[3 * ids->GetId(k)]) - mean;
          cov += d * d.transpose();
        }
        const Eigen::Vector3d normal =
          Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(0);
        for (int a = 0; a < 3; ++a)
        {
          normals[3 * s + a] = static_cast<float>(normal[a]);
        }
      }
    },
    progress);
}

bool BuildPointCloudSamples(vtkPolyData* input, RaySamples& samples, std::string& error)
{
  vtkDataArray* normals = FindNormals(input->GetPointData());
  const vtkIdType n = input->GetNumberOfPoints();
  if (!normals)
  {
    double bounds[6];
    input->GetBounds(bounds);
    if (!(Diagonal(bounds) > 0))
    {
      error = "the input has no faces and no point normals, and its points are all at one "
              "place: no normal can be estimated from them";
      return false;
    }
    if (n < PointsPerNormal)
    {
      error = "the input has no faces and no point normals, and too few points to estimate "
              "them from (" +
        std::to_string(n) + ": a point's normal is the plane of its " +
        std::to_string(PointsPerNormal) + " nearest)";
      return false;
    }
    // Every point a sample; its normal estimated once the rays are chosen.
    samples.FromPointCloud = true;
    samples.NormalsEstimated = true;
    TakePoints(input->GetPoints(), samples.Origins);
    samples.Normals.Own().assign(3 * n, 0.0f);
    return true;
  }
  std::vector<char> valid(n);
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      double v[3];
      for (vtkIdType i = begin; i < end; ++i)
      {
        normals->GetTuple(i, v);
        valid[i] = Normalize(v);
      }
    });
  // Prefix sum, sequential so that sample order never depends on the thread count.
  std::vector<vtkIdType> offset(n + 1, 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    offset[i + 1] = offset[i] + valid[i];
  }
  const vtkIdType count = offset[n];
  samples.FromPointCloud = true;
  samples.Skipped = n - count;
  vtkPoints* points = input->GetPoints();
  double* xyz = nullptr; // (null: every point is a sample, its coordinates lent)
  if (count == n)
  {
    TakePoints(points, samples.Origins);
  }
  else
  {
    std::vector<double>& own = samples.Origins.Own();
    own.resize(3 * count);
    xyz = own.data();
  }
  std::vector<float>& unit = samples.Normals.Own();
  unit.resize(3 * count);
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      double v[3];
      for (vtkIdType i = begin; i < end; ++i)
      {
        if (!valid[i])
        {
          continue;
        }
        const vtkIdType s = offset[i];
        if (xyz)
        {
          points->GetPoint(i, xyz + 3 * s);
        }
        normals->GetTuple(i, v);
        Normalize(v);
        for (int a = 0; a < 3; ++a)
        {
          unit[3 * s + a] = static_cast<float>(v[a]);
        }
      }
    });
  return true;
}

// The points of a dense cloud that cast rays: about `CloudDensity` times `density`
// a voxel face area of surface (a cloud of a thousand points a voxel face cast a
// thousand times the rays the maps need, and the rays' cost grew with them). The
// cloud's density about a point is read from the voxel cells around the one that
// holds it: a surface crosses about 1.5 cells per voxel face area, so where the
// occupied cells of its 3 x 3 x 3 block hold c points each on average, it has 1.5 c
// points a voxel face area, and each point of the cell is kept with probability
// min(1, CloudDensity density / 1.5 / c), drawn from a hash of its coordinates: the
// same for any order or threads. (A cell's own count is no measure of it: the
// surface crosses one cell by a corner, another through its middle with several
// times the area; thinned by its own count, a noisy one-sided cloud of
// bench/accuracy's loop, 2 points a voxel face, lost a ray in ten where its cells
// held more, and its ring broke.) Empty (keep all) when nowhere is denser. Every
// point still informs the normal fitting.
//
// A cloud keeps three times a mesh's density: its points are each off the surface
// by the scan's noise, where a mesh's samples lie on its faces, and more rays
// average more of it out. Measured on 80 noisy one-sided clouds (bench/accuracy's
// loop, thin tree, tree, Y and helix, 16 noise seeds each): thinned to the mesh's
// density, 4 fail its criteria (9 thinned by each cell's own count), at three
// times, 2, the same 2 as the clouds not thinned at all (5 times: as 3).
constexpr double CloudDensity = 3;
std::vector<char> ThinDenseCloud(
  const RaySamples& samples, double voxel, double density, const StageProgress& progress)
{
  const vtkIdType n = samples.GetNumberOfSamples();
  const double wanted = CloudDensity * density / 1.5;
  double side = voxel;
  uint64_t stride[3];
  const std::vector<std::pair<uint64_t, vtkIdType>> keys =
    SortIntoCells(samples.Origins.data(), n, side, progress.Part(0, 0.5), stride);
  if (static_cast<vtkIdType>(keys.size()) != n)
  {
    return {}; // stopped: the next stage sees it too
  }
  const std::vector<vtkIdType> starts = CellStarts(keys);
  const vtkIdType nCells = static_cast<vtkIdType>(starts.size()) - 1;
  std::vector<uint64_t> cellKeys(nCells); // increasing
  for (vtkIdType c = 0; c < nCells; ++c)
  {
    cellKeys[c] = keys[starts[c]].first;
  }
  const uint64_t alongJ = stride[0] / stride[1], alongK = stride[1];
  // The cells in parallel (each counts its block and draws for its points wherever
  // they are).
  std::vector<char> keep(n, 1);
  std::atomic<bool> thinned(false);
  const bool done = ForInBatches(
    nCells,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType c = begin; c < end; ++c)
      {
        const uint64_t key = cellKeys[c];
        const uint64_t i = key / stride[0], j = (key / stride[1]) % alongJ, k = key % alongK;
        const uint64_t k0 = k > 0 ? k - 1 : 0, k1 = std::min(k + 1, alongK - 1);
        double points = 0, occupied = 0;
        for (uint64_t ii = i > 0 ? i - 1 : 0; ii <= i + 1; ++ii)
        {
          for (uint64_t jj = j > 0 ? j - 1 : 0; jj <= std::min(j + 1, alongJ - 1); ++jj)
          {
            // The block's row along k: consecutive keys.
            const uint64_t row = ii * stride[0] + jj * stride[1];
            for (auto at = std::lower_bound(cellKeys.begin(), cellKeys.end(), row + k0);
                 at != cellKeys.end() && *at <= row + k1; ++at)
            {
              const vtkIdType other = at - cellKeys.begin();
              points += static_cast<double>(starts[other + 1] - starts[other]);
              ++occupied;
            }
          }
        }
        const double share = wanted * occupied / points;
        if (share >= 1)
        {
          continue;
        }
        if (!thinned.load(std::memory_order_relaxed))
        {
          thinned = true;
        }
        for (vtkIdType p = starts[c]; p < starts[c + 1]; ++p)
        {
          const vtkIdType s = keys[p].second;
          keep[s] = CoordinateDraw(&samples.Origins[3 * s]) < share;
        }
      }
    },
    progress.Part(0.5, 1));
  return done && thinned ? keep : std::vector<char>();
}

// A point of the triangle from a point of the unit square, folded so that the
// square's uniform measure maps to the triangle's.
inline void PointInTriangle(
  const double a[3], const double b[3], const double c[3], double u, double v, double out[3])
{
  if (u + v > 1)
  {
    u = 1 - u;
    v = 1 - v;
  }
  for (int k = 0; k < 3; ++k)
  {
    out[k] = a[k] + u * (b[k] - a[k]) + v * (c[k] - a[k]);
  }
}

bool BuildSurfaceSamples(vtkPolyData* input, const VoxelGrid& grid, double density,
  vtkIdType maximumNumberOfSamples, RaySamples& samples, std::string& error,
  const StageProgress& progress)
{
  const vtkSmartPointer<vtkPolyData> surface = WithoutStrips(input);
  const Triangles tri(surface);
  const vtkIdType nTri = tri.Count;
  const PointReader points(surface->GetPoints());
  vtkDataArray* cellNormals = FindNormals(surface->GetCellData());
  if (cellNormals && cellNormals->GetNumberOfTuples() != surface->GetNumberOfCells())
  {
    cellNormals = nullptr;
  }

  // Each face is sampled from its own geometry alone, so that the rays do not
  // depend on the order of the faces, on their first vertex, or on how the
  // surface is split among processes. Face t expects m = area x density / voxel
  // area samples and gets floor(m + dither) (see FaceHash): m on average, to
  // within one on every face. They sit at the points of an R2 low-discrepancy
  // sequence (Roberts 2018) started at the face's offset.
  const double perArea = density / (grid.Spacing * grid.Spacing);
  const double cellsPerUnit = 32 / grid.Spacing;
  // Counts per face, then their sums per block of faces and the blocks' offsets:
  // integers, so the same sums whatever the threads; all passes parallel.
  constexpr vtkIdType block = 4096;
  constexpr vtkTypeUInt32 tooMany = std::numeric_limits<vtkTypeUInt32>::max();
  const vtkIdType nBlocks = (nTri + block - 1) / block;
  std::unique_ptr<vtkTypeUInt32[]> count(new vtkTypeUInt32[nTri]); // every entry written below
  std::vector<vtkIdType> first(nBlocks + 1, 0);
  std::atomic<vtkIdType> skipped(0);
  vtkSMPThreadLocal<double> localArea;
  const bool counted = ForInBatches(
    nBlocks,
    [&](vtkIdType b0, vtkIdType b1)
    {
      double a[3], b[3], c[3], n[3], twice;
      vtkIdType localSkipped = 0;
      double& area = localArea.Local();
      for (vtkIdType k = b0; k < b1; ++k)
      {
        vtkIdType sum = 0;
        for (vtkIdType t = k * block; t < std::min(nTri, (k + 1) * block); ++t)
        {
          const bool ok = TriangleGeometry(points, cellNormals, tri, t, a, b, c, twice, n);
          // A face without area has no surface to sample: not worth a warning.
          localSkipped += !ok && std::isfinite(twice) && twice > 0;
          const double wanted = ok ? 0.5 * twice * perArea : 0.0;
          area += ok ? 0.5 * twice : 0.0;
          count[t] = !ok   ? 0
            : wanted < 1e9 ? static_cast<vtkTypeUInt32>(std::floor(
                               wanted + FaceHash::Dither(a, b, c, grid.Origin, cellsPerUnit)))
                           : tooMany; // refused below
          sum += count[t];
        }
        first[k + 1] = sum;
      }
      skipped += localSkipped;
    },
    progress.Part(0, 0.4));
  if (!counted)
  {
    return false;
  }
  samples.SurfaceArea = 0; // for messages only
  for (double area : localArea)
  {
    samples.SurfaceArea += area;
  }
  for (vtkIdType k = 0; k < nBlocks; ++k)
  {
    first[k + 1] = std::min<vtkIdType>(first[k] + first[k + 1], vtkIdType(1) << 50);
  }
  const vtkIdType total = first[nBlocks];
  if (total > maximumNumberOfSamples)
  {
    std::ostringstream msg;
    msg << "the surface would need "
        << (total < (vtkIdType(1) << 50) ? std::to_string(total) : "too many")
        << " rays at SamplingDensity " << density << " and VoxelSize " << grid.Spacing
        << ", more than the " << maximumNumberOfSamples
        << " allowed: raise VoxelSize or lower SamplingDensity";
    error = msg.str();
    return false;
  }

  samples.FromPointCloud = false;
  samples.Skipped = skipped.load();
  std::vector<double>& own = samples.Origins.Own();
  own.resize(3 * total);
  double* const xyz = own.data();
  std::vector<float>& normals = samples.Normals.Own();
  normals.resize(3 * total);
  constexpr double alpha1 = 0.7548776662466927;
  constexpr double alpha2 = 0.5698402909980532;
  const bool rounded = samples.FloatOrigins;
  return ForInBatches(
    nBlocks,
    [&](vtkIdType b0, vtkIdType b1)
    {
      double a[3], b[3], c[3], n[3], twice, offset[2];
      for (vtkIdType k = b0; k < b1; ++k)
      {
        vtkIdType s = first[k];
        for (vtkIdType t = k * block; t < std::min(nTri, (k + 1) * block); ++t)
        {
          if (count[t] == 0)
          {
            continue;
          }
          TriangleGeometry(points, cellNormals, tri, t, a, b, c, twice, n);
          FaceHash::Offset(
            a, b, c, grid.Origin, cellsPerUnit, offset); // a, b, c in canonical order
          for (vtkTypeUInt32 j = 0; j < count[t]; ++j, ++s)
          {
            const double u = offset[0] + alpha1 * j;
            const double v = offset[1] + alpha2 * j;
            PointInTriangle(a, b, c, u - std::floor(u), v - std::floor(v), xyz + 3 * s);
            if (rounded)
            {
              for (int q = 0; q < 3; ++q)
              {
                xyz[3 * s + q] = static_cast<float>(xyz[3 * s + q]);
              }
            }
            for (int q = 0; q < 3; ++q)
            {
              normals[3 * s + q] = static_cast<float>(n[q]);
            }
          }
        }
      }
    },
    progress.Part(0.4, 1));
}

} // namespace

bool BuildRaySamples(vtkPolyData* input, const VoxelGrid& grid, double density,
  double smoothingRadius, vtkIdType maximumNumberOfSamples, RaySamples& samples, std::string& error,
  const Ranks& ranks, const StageProgress& progress)
{
  samples = RaySamples();
  bool built = true;
  if (input && input->GetPoints() && input->GetNumberOfPoints() > 0)
  {
    // (Samples of float points are floats: the image holds them in 12 bytes, and
    // every stage walks them as the accumulation did.)
    samples.FloatOrigins = input->GetPoints()->GetDataType() == VTK_FLOAT;
    built = input->GetNumberOfPolys() + input->GetNumberOfStrips() > 0
      ? BuildSurfaceSamples(
          input, grid, density, maximumNumberOfSamples, samples, error, progress.Part(0, 0.3))
      : BuildPointCloudSamples(input, samples, error);
  }
  // (Nothing to sample: no rays, not an error.)
  if (ranks.Any(!built))
  {
    return false;
  }
  const std::vector<char> keep = samples.FromPointCloud
    ? ThinDenseCloud(samples, grid.Spacing, density, progress.Part(0.3, 0.35))
    : std::vector<char>();
  if (samples.NormalsEstimated && !EstimateNormals(samples, keep, progress.Part(0.3, 0.5)))
  {
    return false;
  }
  if (!SmoothNormals(samples, smoothingRadius, ranks,
        progress.Part(samples.NormalsEstimated ? 0.5 : 0.3, 1), keep.empty() ? nullptr : &keep))
  {
    return false;
  }
  if (!keep.empty())
  {
    // (The kept origins in a vector of their own: the cloud's points may be lent.)
    std::vector<float>& normals = samples.Normals.Own();
    std::vector<double> origins;
    origins.reserve(3 * std::count(keep.begin(), keep.end(), 1));
    vtkIdType kept = 0;
    for (vtkIdType s = 0; s < samples.GetNumberOfSamples(); ++s)
    {
      if (keep[s])
      {
        origins.insert(origins.end(), &samples.Origins[3 * s], &samples.Origins[3 * s] + 3);
        std::copy_n(&normals[3 * s], 3, &normals[3 * kept]);
        ++kept;
      }
    }
    samples.Thinned = samples.GetNumberOfSamples() - kept;
    samples.Origins.Own().swap(origins);
    normals.resize(3 * kept);
  }
  return true;
}

bool HasOwnNormals(vtkPolyData* input)
{
  return input &&
    (input->GetNumberOfPolys() + input->GetNumberOfStrips() > 0 ||
      FindNormals(input->GetPointData()));
}

bool CheckPoints(vtkPolyData* input, std::string& error)
{
  if (!input || !input->GetPoints())
  {
    return true;
  }
  const vtkIdType bad = CountNonFinitePoints(input->GetPoints());
  if (bad > 0)
  {
    error = std::to_string(bad) + " of the input's " + std::to_string(input->GetNumberOfPoints()) +
      " points have non-finite coordinates (NaN or infinity); remove them first";
    return false;
  }
  return true;
}

vtkSmartPointer<vtkPolyData> DrawPoints(vtkPolyData* cloud, double share)
{
  // With the thinning's own draw, the points drawn would be those it keeps first:
  // a drawn cloud thinned again kept 1/share times the rays it should (tested).
  constexpr uint64_t DrawSalt = 1;
  vtkNew<vtkIdList> from;
  const vtkIdType n = cloud && cloud->GetPoints() ? cloud->GetNumberOfPoints() : 0;
  double x[3];
  for (vtkIdType i = 0; i < n; ++i)
  {
    cloud->GetPoint(i, x);
    if (CoordinateDraw(x, DrawSalt) < share) // (not the thinning's draw: see above)
    {
      from->InsertNextId(i);
    }
  }
  const vtkIdType m = from->GetNumberOfIds();
  vtkNew<vtkIdList> to;
  to->SetNumberOfIds(m);
  std::iota(to->begin(), to->end(), 0);
  vtkNew<vtkPoints> points;
  points->SetDataType(n > 0 ? cloud->GetPoints()->GetDataType() : VTK_DOUBLE);
  points->SetNumberOfPoints(m);
  auto drawn = vtkSmartPointer<vtkPolyData>::New();
  if (m > 0)
  {
    points->InsertPoints(to, from, cloud->GetPoints());
    drawn->GetPointData()->CopyAllocate(cloud->GetPointData(), m);
    drawn->GetPointData()->CopyData(cloud->GetPointData(), from, to);
  }
  drawn->SetPoints(points);
  return drawn;
}

double MedianEdgeLength(vtkPolyData* input, double unit, const Ranks& ranks)
{
  constexpr int perOctave = 32, octaves = 16; // bins from unit / 2^16 to unit x 2^16
  constexpr int bins = 2 * octaves * perOctave;
  std::vector<vtkTypeUInt32> counts(bins, 0);
  if (input && input->GetPoints() && input->GetNumberOfPolys() + input->GetNumberOfStrips() > 0 &&
    unit > 0)
  {
    const vtkSmartPointer<vtkPolyData> surface = WithoutStrips(input);
    const Triangles tri(surface);
    const PointReader points(surface->GetPoints());
    vtkSMPThreadLocal<std::vector<vtkTypeUInt32>> local;
    vtkSMPTools::For(0, tri.Count,
      [&](vtkIdType begin, vtkIdType end)
      {
        std::vector<vtkTypeUInt32>& mine = local.Local();
        mine.resize(bins, 0);
        double x[3][3];
        for (vtkIdType t = begin; t < end; ++t)
        {
          for (int k = 0; k < 3; ++k)
          {
            points.Get(tri.Ids[3 * t + k], x[k]);
          }
          for (int k = 0; k < 3; ++k)
          {
            const double length =
              std::sqrt(vtkMath::Distance2BetweenPoints(x[k], x[(k + 1) % 3])) / unit;
            if (length > 0 && std::isfinite(length))
            {
              const double bin = std::floor(perOctave * (std::log2(length) + octaves));
              ++mine[static_cast<size_t>(std::min<double>(bins - 1, std::max(0.0, bin)))];
            }
          }
        }
      });
    for (const std::vector<vtkTypeUInt32>& mine : local)
    {
      for (size_t b = 0; b < mine.size(); ++b)
      {
        counts[b] += mine[b];
      }
    }
  }
  ranks.Sum(counts.data(), bins);
  const uint64_t total = std::accumulate(counts.begin(), counts.end(), uint64_t(0));
  if (total == 0)
  {
    return 0;
  }
  uint64_t below = 0;
  int b = 0;
  while (2 * (below + counts[b]) < total)
  {
    below += counts[b++];
  }
  return unit * std::exp2((b + 0.5) / perOctave - octaves);
}

} // namespace centerlinevote
