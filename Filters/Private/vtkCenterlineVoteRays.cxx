// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "vtkCenterlineVoteRays.h"

#include "vtkCenterlineVoteRanks.h"

#include "vtkBitArray.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkStaticPointLocator.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedIntArray.h"
#include "vtk_eigen.h"
#include VTK_EIGEN(Eigenvalues)

#include <algorithm>
#include <atomic>
#include <cstring>
#include <memory>
#include <sstream>

namespace centerlinevote
{
namespace
{

vtkDataArray* FindNormals(vtkDataSetAttributes* attributes)
{
  vtkDataArray* normals = attributes->GetNormals();
  if (!normals)
  {
    normals = attributes->GetArray("Normals");
  }
  return (normals && normals->GetNumberOfComponents() == 3) ? normals : nullptr;
}

// Reads points straight from float or double arrays (most meshes), through the
// virtual vtkPoints::GetPoint otherwise: the per-face passes are dominated by it.
struct PointReader
{
  const float* Floats = nullptr;
  const double* Doubles = nullptr;
  vtkPoints* Points;

  explicit PointReader(vtkPoints* points)
    : Points(points)
  {
    if (auto* f = vtkFloatArray::FastDownCast(points->GetData()))
    {
      this->Floats = f->GetPointer(0);
    }
    else if (auto* d = vtkDoubleArray::FastDownCast(points->GetData()))
    {
      this->Doubles = d->GetPointer(0);
    }
  }
  void Get(vtkIdType id, double x[3]) const
  {
    if (this->Floats)
    {
      std::copy(this->Floats + 3 * id, this->Floats + 3 * id + 3, x);
    }
    else if (this->Doubles)
    {
      std::copy(this->Doubles + 3 * id, this->Doubles + 3 * id + 3, x);
    }
    else
    {
      this->Points->GetPoint(id, x);
    }
  }
};

vtkIdType CountNonFinitePoints(vtkPoints* points)
{
  std::atomic<vtkIdType> bad(0);
  const PointReader reader(points);
  vtkSMPTools::For(0, points->GetNumberOfPoints(), [&](vtkIdType begin, vtkIdType end) {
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

bool Normalize(double n[3])
{
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(len > 0) || !std::isfinite(len))
  {
    return false;
  }
  n[0] /= len;
  n[1] /= len;
  n[2] /= len;
  return true;
}

bool BuildPointCloudSamples(vtkPolyData* input, RaySamples& samples, std::string& error)
{
  vtkDataArray* normals = FindNormals(input->GetPointData());
  if (!normals)
  {
    error = "the input has no faces and no point normals: a point cloud needs a "
            "3-component point-data normals array to cast rays from";
    return false;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<char> valid(n);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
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
  samples.Origins.resize(3 * count);
  samples.Normals.resize(3 * count);
  vtkPoints* points = input->GetPoints();
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    double v[3];
    for (vtkIdType i = begin; i < end; ++i)
    {
      if (!valid[i])
      {
        continue;
      }
      const vtkIdType s = offset[i];
      points->GetPoint(i, &samples.Origins[3 * s]);
      normals->GetTuple(i, v);
      Normalize(v);
      for (int a = 0; a < 3; ++a)
      {
        samples.Normals[3 * s + a] = static_cast<float>(v[a]);
      }
    }
  });
  return true;
}

// The triangles of a surface: the cell array itself when it holds only triangles
// (no copy), else a fan triangulation that remembers each triangle's cell.
struct Triangles
{
  const vtkIdType* Ids = nullptr; // 3 per triangle
  vtkIdType Count = 0;
  vtkIdType FirstCell = 0; // cell id of triangle 0 when Cell is empty
  std::vector<vtkIdType> Built;
  std::vector<vtkIdType> Cell;

  explicit Triangles(vtkPolyData* surface)
  {
    vtkCellArray* polys = surface->GetPolys();
    this->FirstCell = surface->GetNumberOfVerts() + surface->GetNumberOfLines();
#ifdef VTK_USE_64BIT_IDS
    if (polys->IsStorage64Bit() && polys->IsHomogeneous() == 3)
    {
      this->Ids = reinterpret_cast<const vtkIdType*>(polys->GetConnectivityArray64()->GetPointer(0));
      this->Count = polys->GetNumberOfCells();
      return;
    }
#endif
    this->Built.reserve(3 * polys->GetNumberOfCells());
    this->Cell.reserve(polys->GetNumberOfCells());
    auto it = vtk::TakeSmartPointer(polys->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType npts;
      const vtkIdType* pts;
      it->GetCurrentCell(npts, pts);
      for (vtkIdType k = 1; k + 1 < npts; ++k)
      {
        this->Built.insert(this->Built.end(), { pts[0], pts[k], pts[k + 1] });
        this->Cell.push_back(this->FirstCell + it->GetCurrentCellId());
      }
    }
    this->Ids = this->Built.data();
    this->Count = static_cast<vtkIdType>(this->Cell.size());
  }

  vtkIdType CellOf(vtkIdType t) const { return this->Cell.empty() ? this->FirstCell + t : this->Cell[t]; }
};

// Twice the area and the unit normal (winding, or the cell-normals array) of a
// triangle; false when it has no usable normal (degenerate, or a zero normal).
bool TriangleGeometry(const PointReader& points, vtkDataArray* cellNormals, const Triangles& tri,
  vtkIdType t, double a[3], double b[3], double c[3], double& twiceArea, double n[3])
{
  points.Get(tri.Ids[3 * t], a);
  points.Get(tri.Ids[3 * t + 1], b);
  points.Get(tri.Ids[3 * t + 2], c);
  const double e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double e2[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  n[0] = e1[1] * e2[2] - e1[2] * e2[1];
  n[1] = e1[2] * e2[0] - e1[0] * e2[2];
  n[2] = e1[0] * e2[1] - e1[1] * e2[0];
  twiceArea = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(std::isfinite(twiceArea) && twiceArea > 0 && Normalize(n)))
  {
    return false;
  }
  if (cellNormals)
  {
    cellNormals->GetTuple(tri.CellOf(t), n);
    return Normalize(n);
  }
  return true;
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

// A face's own numbers, from where it is only: the same whatever the face's
// place in the cell array, its first vertex, the process holding it, or the
// units (positions are taken in voxels from the grid's corner). Puts the
// vertices in a canonical order, in which the samples are then placed.
//
// The dither that rounds the face's expected number of samples is the cell of
// the face's centre (1/32 voxel) in the R3 sequence (Roberts 2018) used as a
// threshold pattern: nearby cells get thresholds spread evenly over [0, 1), so
// that a patch of faces smaller than a voxel gets close to as many samples as
// its area asks. The samples' places in the face come from a hash of the cell.
struct FaceHash
{
  /** The dither, from the face centre's cell (any vertex order gives the same). */
  static double Dither(const double a[3], const double b[3], const double c[3], const double corner[3],
    double cellsPerUnit)
  {
    constexpr double g[3] = { 0.8191725133961648, 0.6710436067037898, 0.5497004779019711 };
    double dither = 0.5;
    for (int q = 0; q < 3; ++q)
    {
      dither += g[q] * static_cast<double>(Cell(a, b, c, q, corner, cellsPerUnit) % (vtkTypeInt64(1) << 24));
    }
    return dither - std::floor(dither);
  }

  /** The offset of the face's samples (in [0, 1)^2); sorts a, b, c into their canonical order. */
  static void Offset(double a[3], double b[3], double c[3], const double corner[3], double cellsPerUnit,
    double offset[2])
  {
    auto less = [](const double* p, const double* q) { return std::lexicographical_compare(p, p + 3, q, q + 3); };
    double* v[3] = { a, b, c };
    std::sort(v, v + 3, less);
    double sorted[9];
    for (int k = 0; k < 3; ++k)
    {
      std::copy(v[k], v[k] + 3, sorted + 3 * k);
    }
    std::copy(sorted, sorted + 3, a);
    std::copy(sorted + 3, sorted + 6, b);
    std::copy(sorted + 6, sorted + 9, c);
    vtkTypeUInt64 h = 0x9E3779B97F4A7C15ull;
    for (int q = 0; q < 3; ++q)
    {
      h = Mix(h ^ static_cast<vtkTypeUInt64>(Cell(a, b, c, q, corner, cellsPerUnit)));
    }
    offset[0] = Unit(h);
    offset[1] = Unit(Mix(h));
  }

  static vtkTypeInt64 Cell(const double a[3], const double b[3], const double c[3], int q,
    const double corner[3], double cellsPerUnit)
  {
    // Summed smallest first, so that the vertex order cannot change the rounding.
    const double lo = std::min({ a[q], b[q], c[q] }), hi = std::max({ a[q], b[q], c[q] });
    const double mid = std::max(std::min(a[q], b[q]), std::min(std::max(a[q], b[q]), c[q]));
    const double centre = (lo + mid + hi) / 3;
    return static_cast<vtkTypeInt64>(std::floor((centre - corner[q]) * cellsPerUnit));
  }

  // SplitMix64's finaliser (Steele, Lea and Flood 2014).
  static vtkTypeUInt64 Mix(vtkTypeUInt64 z)
  {
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  static double Unit(vtkTypeUInt64 h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }
};

bool BuildSurfaceSamples(vtkPolyData* input, const VoxelGrid& grid, double density,
  vtkIdType maximumNumberOfSamples, RaySamples& samples, std::string& error)
{
  vtkSmartPointer<vtkPolyData> surface = input;
  if (input->GetNumberOfStrips() > 0)
  {
    vtkNew<vtkTriangleFilter> triangulate;
    triangulate->SetInputData(input);
    triangulate->PassVertsOff();
    triangulate->PassLinesOff();
    triangulate->Update();
    surface = triangulate->GetOutput();
  }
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
  vtkSMPTools::For(0, nBlocks, [&](vtkIdType b0, vtkIdType b1) {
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
        count[t] = !ok ? 0
          : wanted < 1e9 ? static_cast<vtkTypeUInt32>(std::floor(wanted + FaceHash::Dither(a, b, c, grid.Origin, cellsPerUnit)))
          : tooMany; // refused below
        sum += count[t];
      }
      first[k + 1] = sum;
    }
    skipped += localSkipped;
  });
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
    msg << "the surface would need " << (total < (vtkIdType(1) << 50) ? std::to_string(total) : "too many")
        << " rays at SamplingDensity " << density << " and VoxelSize " << grid.Spacing
        << ", more than the " << maximumNumberOfSamples
        << " allowed: raise VoxelSize or lower SamplingDensity";
    error = msg.str();
    return false;
  }

  samples.FromPointCloud = false;
  samples.Skipped = skipped.load();
  samples.Origins.resize(3 * total);
  samples.Normals.resize(3 * total);
  constexpr double alpha1 = 0.7548776662466927;
  constexpr double alpha2 = 0.5698402909980532;
  vtkSMPTools::For(0, nBlocks, [&](vtkIdType b0, vtkIdType b1) {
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
        FaceHash::Offset(a, b, c, grid.Origin, cellsPerUnit, offset); // a, b, c in canonical order
        for (vtkTypeUInt32 j = 0; j < count[t]; ++j, ++s)
        {
          const double u = offset[0] + alpha1 * j;
          const double v = offset[1] + alpha2 * j;
          PointInTriangle(a, b, c, u - std::floor(u), v - std::floor(v), &samples.Origins[3 * s]);
          for (int q = 0; q < 3; ++q)
          {
            samples.Normals[3 * s + q] = static_cast<float>(n[q]);
          }
        }
      }
    }
  });
  return true;
}

} // namespace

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
  auto inside = [&](int rank, const double* x) {
    const double* b = &boxes[6 * rank];
    return b[0] <= x[0] && x[0] <= b[1] && b[2] <= x[1] && x[1] <= b[3] && b[4] <= x[2] && x[2] <= b[5];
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
  const double residual = m > 6 ? std::max(0.0, btb - jet.dot(atb)) / static_cast<double>(m - 6) : 0.0;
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

void SmoothNormals(RaySamples& samples, double radius, const Ranks& ranks)
{
  if (!(radius > 0))
  {
    return;
  }
  const std::vector<double> ghosts =
    ranks.Parallel() ? GhostSamples(samples, radius, ranks) : std::vector<double>();
  const vtkIdType n = samples.GetNumberOfSamples();
  const vtkIdType nGhosts = static_cast<vtkIdType>(ghosts.size() / 6);
  if (n == 0 || n + nGhosts < 2)
  {
    return;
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
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator(); // once, on this thread: the queries below are then thread safe
  std::vector<float> smoothed(samples.Normals.size());
  vtkSMPThreadLocalObject<vtkIdList> neighbours;
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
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
          const Eigen::Vector3d d = Eigen::Map<const Eigen::Vector3d>(xyz + 3 * ids->GetId(k)) - mean;
          cov += d * d.transpose();
        }
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
        const Eigen::Vector3d nrm = JetNormal(xyz, ids,
          Eigen::Map<const Eigen::Vector3d>(xyz + 3 * s), eig.eigenvectors(), radius);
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
          const double sign = own[0] * other[0] + own[1] * other[1] + own[2] * other[2] < 0 ? -1 : 1;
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
  });
  samples.Normals.swap(smoothed);
}

bool BuildRaySamples(vtkPolyData* input, const VoxelGrid& grid, double density,
  double smoothingRadius, vtkIdType maximumNumberOfSamples, RaySamples& samples,
  std::string& error, const Ranks& ranks)
{
  samples = RaySamples();
  bool built = true;
  if (input && input->GetPoints() && input->GetNumberOfPoints() > 0)
  {
    built = input->GetNumberOfPolys() + input->GetNumberOfStrips() > 0
      ? BuildSurfaceSamples(input, grid, density, maximumNumberOfSamples, samples, error)
      : BuildPointCloudSamples(input, samples, error);
  }
  // (Nothing to sample: no rays, not an error.)
  if (ranks.Any(!built))
  {
    return false;
  }
  SmoothNormals(samples, smoothingRadius, ranks);
  return true;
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
    error = std::to_string(bad) + " of the input's " +
      std::to_string(input->GetNumberOfPoints()) +
      " points have non-finite coordinates (NaN or infinity); remove them first";
    return false;
  }
  return true;
}

double PlanVoxelGrid(const double bounds[6], double spacing, double padding, VoxelGrid& grid)
{
  grid.Spacing = spacing;
  double voxels = 1;
  for (int a = 0; a < 3; ++a)
  {
    const double lo = bounds[2 * a] - padding;
    const double hi = bounds[2 * a + 1] + padding;
    // One voxel more than the span so that both padded ends have a centre.
    const double n = std::floor((hi - lo) / spacing) + 2;
    grid.Origin[a] = lo;
    grid.Dimensions[a] = n < std::numeric_limits<int>::max() ? static_cast<int>(n) : 0;
    voxels *= n;
  }
  return voxels;
}

void RequestWholeImage(vtkInformationVector** inputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
}

void RayCasting::Direction(vtkIdType s, float d[3]) const
{
  const float* n = &this->Samples.Normals[3 * s];
  const float sign = this->AlongNormal->GetValue(s) ? 1.f : -1.f;
  d[0] = sign * n[0];
  d[1] = sign * n[1];
  d[2] = sign * n[2];
}

namespace
{
double FieldValue(vtkFieldData* fd, const char* name, double otherwise)
{
  vtkDataArray* a = fd ? vtkDataArray::SafeDownCast(fd->GetAbstractArray(name)) : nullptr;
  return (a && a->GetNumberOfTuples() == 1) ? a->GetComponent(0, 0) : otherwise;
}
}

void VoxelLayout::Whole(const VoxelGrid& grid)
{
  *this = VoxelLayout();
  std::copy(grid.Dimensions, grid.Dimensions + 3, this->Dimensions);
  this->NumberOfValues = grid.GetNumberOfVoxels();
}

double VoxelLayout::CountBlocks(const VoxelGrid& grid)
{
  double blocks = 1;
  for (int a = 0; a < 3; ++a)
  {
    blocks *= std::ceil(grid.Dimensions[a] / static_cast<double>(1 << Shift));
  }
  return blocks;
}

void VoxelLayout::Blocks(const VoxelGrid& grid, const std::vector<vtkTypeUInt32>& touched)
{
  std::vector<vtkIdType> list;
  for (size_t b = 0; b < touched.size(); ++b)
  {
    if (touched[b])
    {
      list.push_back(static_cast<vtkIdType>(b));
    }
  }
  this->Blocks(grid, list.data(), static_cast<vtkIdType>(list.size()));
}

void VoxelLayout::Shape(const VoxelGrid& grid)
{
  *this = VoxelLayout();
  this->InBlocks = true;
  std::copy(grid.Dimensions, grid.Dimensions + 3, this->Dimensions);
  for (int a = 0; a < 3; ++a)
  {
    this->BlockDimensions[a] = (grid.Dimensions[a] + (1 << Shift) - 1) >> Shift;
  }
}

bool VoxelLayout::Blocks(const VoxelGrid& grid, const vtkIdType* blockOfSlot, vtkIdType slots)
{
  this->Shape(grid);
  const vtkIdType blocks = static_cast<vtkIdType>(CountBlocks(grid));
  this->Slot.assign(blocks, -1);
  this->BlockOfSlot.assign(blockOfSlot, blockOfSlot + slots);
  for (vtkIdType s = 0; s < slots; ++s)
  {
    const vtkIdType b = blockOfSlot[s];
    if (b < 0 || b >= blocks || (s > 0 && b <= blockOfSlot[s - 1]) ||
      s >= std::numeric_limits<vtkTypeInt32>::max())
    {
      return false;
    }
    this->Slot[b] = static_cast<vtkTypeInt32>(s);
  }
  this->NumberOfValues = slots * BlockVoxels;
  return true;
}

vtkIdType VoxelLayout::VoxelAt(vtkIdType index) const
{
  if (!this->InBlocks)
  {
    return index;
  }
  const vtkIdType block = this->BlockOfSlot[index >> (3 * Shift)];
  constexpr int m = (1 << Shift) - 1;
  const vtkIdType bx = block % this->BlockDimensions[0];
  const vtkIdType by = (block / this->BlockDimensions[0]) % this->BlockDimensions[1];
  const vtkIdType bz = block / (static_cast<vtkIdType>(this->BlockDimensions[0]) * this->BlockDimensions[1]);
  const vtkIdType i = (bx << Shift) + (index & m);
  const vtkIdType j = (by << Shift) + ((index >> Shift) & m);
  const vtkIdType k = (bz << Shift) + ((index >> (2 * Shift)) & m);
  if (i >= this->Dimensions[0] || j >= this->Dimensions[1] || k >= this->Dimensions[2])
  {
    return -1;
  }
  return i + this->Dimensions[0] * (j + static_cast<vtkIdType>(this->Dimensions[1]) * k);
}

vtkDataArray* FindMap(vtkImageData* image, const char* name, const VoxelLayout& layout)
{
  vtkDataArray* map = layout.InBlocks
    ? vtkDataArray::SafeDownCast(image->GetFieldData()->GetAbstractArray(name))
    : image->GetPointData()->GetArray(name);
  return (map && map->GetNumberOfComponents() == 1 && map->GetNumberOfTuples() == layout.NumberOfValues)
    ? map
    : nullptr;
}

bool ReadLayout(vtkImageData* image, VoxelGrid& grid, VoxelLayout& layout, std::string& error)
{
  double spacing[3];
  image->GetSpacing(spacing);
  if (std::abs(spacing[1] - spacing[0]) > 1e-9 * spacing[0] ||
    std::abs(spacing[2] - spacing[0]) > 1e-9 * spacing[0] || !(spacing[0] > 0))
  {
    error = "the image must have cubic voxels";
    return false;
  }
  int extent[6];
  image->GetExtent(extent);
  double origin[3];
  image->GetOrigin(origin);
  grid.Spacing = spacing[0];
  for (int a = 0; a < 3; ++a)
  {
    grid.Origin[a] = origin[a] + extent[2 * a] * spacing[0];
    grid.Dimensions[a] = std::max(0, extent[2 * a + 1] - extent[2 * a] + 1);
  }
  const vtkIdType nVoxels = grid.GetNumberOfVoxels();
  if (nVoxels >= (vtkIdType(1) << 32))
  {
    error = "the image has " + std::to_string(nVoxels) + " voxels, more than the 2^32 supported";
    return false;
  }
  auto* blocks = vtkIdTypeArray::SafeDownCast(image->GetFieldData()->GetAbstractArray(names::Blocks));
  if (!blocks)
  {
    layout.Whole(grid);
    return true;
  }
  if (blocks->GetNumberOfComponents() != 1 ||
    !layout.Blocks(grid, blocks->GetPointer(0), blocks->GetNumberOfTuples()))
  {
    error = std::string("the image's '") + names::Blocks + "' list is not a list of its blocks";
    return false;
  }
  return true;
}

void AddMap(vtkImageData* image, vtkDataArray* map, const VoxelLayout& layout, bool active)
{
  if (layout.InBlocks)
  {
    image->GetFieldData()->AddArray(map);
    return;
  }
  image->GetPointData()->AddArray(map);
  if (active)
  {
    image->GetPointData()->SetActiveScalars(map->GetName());
  }
}

bool PrepareRayCasting(
  vtkImageData* image, vtkPolyData* surface, RayCasting& casting, std::string& error, const Ranks& ranks)
{
  if (!ReadLayout(image, casting.Grid, casting.Layout, error))
  {
    return false;
  }
  vtkDataArray* accumulation = FindMap(image, names::Accumulation, casting.Layout);
  vtkFieldData* fd = image->GetFieldData();
  casting.Length = FieldValue(fd, names::AccumulationDistance, 0);
  const double density = FieldValue(fd, names::SamplingDensity, 0);
  const double smoothing = FieldValue(fd, names::NormalSmoothingRadius, 0);
  casting.MinimumCount = static_cast<vtkTypeUInt32>(FieldValue(fd, names::MinimumAccumulation, 1));
  casting.AlongNormal = vtkBitArray::SafeDownCast(fd ? fd->GetAbstractArray(names::RayInward) : nullptr);
  if (!accumulation || !(casting.Length > 0) || !(density > 0) || !casting.AlongNormal)
  {
    error = std::string("the image is not an accumulation image: it needs the point-data array '") +
      names::Accumulation + "' and the field data '" + names::AccumulationDistance + "', '" +
      names::SamplingDensity + "' and '" + names::RayInward + "' that vtkNormalAccumulation writes";
    return false;
  }
  const vtkIdType nValues = casting.Layout.NumberOfValues;
  auto* origins = vtkDoubleArray::SafeDownCast(fd->GetAbstractArray(names::RayOrigins));
  auto* normals = vtkFloatArray::SafeDownCast(fd->GetAbstractArray(names::RayNormals));
  auto* size = vtkIdTypeArray::SafeDownCast(fd->GetAbstractArray(names::AccumulatedSurface));
  const vtkIdType nBits = casting.AlongNormal->GetNumberOfTuples();
  if (origins && normals && size && size->GetNumberOfTuples() == 2 && origins->GetNumberOfComponents() == 3 &&
    normals->GetNumberOfComponents() == 3 && origins->GetNumberOfTuples() == nBits &&
    normals->GetNumberOfTuples() == nBits)
  {
    // The accumulation carries its rays: no need to sample the surface again.
    const vtkIdType points = surface ? surface->GetNumberOfPoints() : 0;
    const vtkIdType cells = surface ? surface->GetNumberOfCells() : 0;
    if (points != size->GetValue(0) || cells != size->GetValue(1))
    {
      error = "the surface has " + std::to_string(points) + " points and " + std::to_string(cells) +
        " cells but the accumulated one had " + std::to_string(size->GetValue(0)) + " and " +
        std::to_string(size->GetValue(1)) + ": connect the same surface that was accumulated";
      return false;
    }
    casting.Samples = RaySamples();
    casting.Samples.Origins.assign(origins->GetPointer(0), origins->GetPointer(0) + 3 * nBits);
    casting.Samples.Normals.assign(normals->GetPointer(0), normals->GetPointer(0) + 3 * nBits);
  }
  else if (ranks.Parallel())
  {
    error = std::string("the image has no '") + names::RayOrigins + "' and '" + names::RayNormals +
      "' field data: with several processes the rays must come with the image from "
      "vtkNormalAccumulation";
    return false;
  }
  else if (!CheckPoints(surface, error) ||
    !BuildRaySamples(surface, casting.Grid, density, smoothing, (vtkIdType(1) << 31) - 1,
      casting.Samples, error, ranks))
  {
    error = "cannot cast rays: " + error;
    return false;
  }
  const vtkIdType nRays = casting.Samples.GetNumberOfSamples();
  if (nRays != casting.AlongNormal->GetNumberOfTuples())
  {
    error = "the surface gives " + std::to_string(nRays) + " rays but the accumulation was made of " +
      std::to_string(casting.AlongNormal->GetNumberOfTuples()) +
      ": connect the same surface that was accumulated";
    return false;
  }
  // The counts as 32-bit integers, without a copy when they already are.
  if (auto* u = vtkUnsignedIntArray::SafeDownCast(accumulation))
  {
    casting.Counts = u->GetPointer(0);
  }
  else
  {
    casting.CountsCopy.resize(nValues);
    vtkSMPTools::For(0, nValues, [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType v = b; v < e; ++v)
      {
        const double x = accumulation->GetComponent(v, 0);
        casting.CountsCopy[v] = x > 0 ? static_cast<vtkTypeUInt32>(std::min(x, 4294967295.0)) : 0;
      }
    });
    casting.Counts = casting.CountsCopy.data();
  }
  return true;
}

} // namespace centerlinevote
