// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * The faces of a surface as the rays' stages read them: its points, its triangles
 * (strips triangulated, polygons fanned), each triangle's area and normal, and a
 * face's numbers from where it is only (FaceHash). Used by the sampling and the
 * surface's resolution (RaySamples) and the ray-length estimate (Estimate), so that
 * they read a surface the same way.
 */
#ifndef CenterlineVoteFaces_h
#define CenterlineVoteFaces_h

#include "Private/Geometry.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace centerlinevote
{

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

// The surface whose polygons Triangles reads: `surface` itself, or when it has triangle
// strips a copy with them triangulated (vtkTriangleFilter; vertices and lines dropped).
inline vtkSmartPointer<vtkPolyData> WithoutStrips(vtkPolyData* surface)
{
  if (surface->GetNumberOfStrips() == 0)
  {
    return surface;
  }
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(surface);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  return triangulate->GetOutput();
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
      this->Ids =
        reinterpret_cast<const vtkIdType*>(polys->GetConnectivityArray64()->GetPointer(0));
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

  vtkIdType CellOf(vtkIdType t) const
  {
    return this->Cell.empty() ? this->FirstCell + t : this->Cell[t];
  }
};

// Twice the area and the unit normal (winding, or the cell-normals array) of a
// triangle; false when it has no usable normal (degenerate, or a zero normal).
inline bool TriangleGeometry(const PointReader& points, vtkDataArray* cellNormals,
  const Triangles& tri, vtkIdType t, double a[3], double b[3], double c[3], double& twiceArea,
  double n[3])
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
  static double Dither(const double a[3], const double b[3], const double c[3],
    const double corner[3], double cellsPerUnit)
  {
    constexpr double g[3] = { 0.8191725133961648, 0.6710436067037898, 0.5497004779019711 };
    double dither = 0.5;
    for (int q = 0; q < 3; ++q)
    {
      dither += g[q] *
        static_cast<double>(Cell(a, b, c, q, corner, cellsPerUnit) % (vtkTypeInt64(1) << 24));
    }
    return dither - std::floor(dither);
  }

  /** The offset of the face's samples (in [0, 1)^2); sorts a, b, c into their canonical order. */
  static void Offset(double a[3], double b[3], double c[3], const double corner[3],
    double cellsPerUnit, double offset[2])
  {
    auto less = [](const double* p, const double* q)
    { return std::lexicographical_compare(p, p + 3, q, q + 3); };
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
    const vtkTypeUInt64 h = Key(a, b, c, corner, cellsPerUnit);
    offset[0] = Unit(h);
    offset[1] = Unit(Mix(h));
  }

  /** A number in [0, 1) from the face's centre cell (any vertex order gives the same). */
  static double Draw(const double a[3], const double b[3], const double c[3],
    const double corner[3], double cellsPerUnit)
  {
    return Unit(Key(a, b, c, corner, cellsPerUnit));
  }

  /** The hash of the face's centre cell. */
  static vtkTypeUInt64 Key(const double a[3], const double b[3], const double c[3],
    const double corner[3], double cellsPerUnit)
  {
    vtkTypeUInt64 h = 0x9E3779B97F4A7C15ull;
    for (int q = 0; q < 3; ++q)
    {
      h = Mix(h ^ static_cast<vtkTypeUInt64>(Cell(a, b, c, q, corner, cellsPerUnit)));
    }
    return h;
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

} // namespace centerlinevote

#endif
