// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * Where the rays start: samples spread evenly over a surface (each face from its
 * own geometry), or the points of an oriented point cloud, with their normals.
 */
#ifndef CenterlineVoteRaySamples_h
#define CenterlineVoteRaySamples_h

#include "Private/Pipeline/Requests.h"
#include "Private/Rays/VoxelGrid.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkSmartPointer.h"

#include <array>
#include <string>
#include <vector>

class vtkPolyData;

namespace centerlinevote
{
class Ranks;

/**
 * Values of the samples (3 a sample), of type T: held here, or lent by a VTK array
 * of T (ArrayT, held alive here), not copied: a dense cloud's points are most of the
 * memory, and an image's rays are read by the next filters where they are. Read
 * like a vector; written only through Own, which copies what was lent first.
 */
template <typename T, typename ArrayT>
class SampleValues
{
public:
  const T& operator[](std::size_t i) const { return this->data()[i]; }
  const T* data() const { return this->LentValues ? this->LentValues : this->Owned.data(); }
  std::size_t size() const { return this->LentValues ? this->LentSize : this->Owned.size(); }
  const T* begin() const { return this->data(); }
  const T* end() const { return this->data() + this->size(); }
  /** Read `array`'s values from now on, without a copy. */
  void Lend(ArrayT* array)
  {
    this->Owned = std::vector<T>();
    this->Lent = array;
    this->LentValues = array->GetPointer(0);
    this->LentSize = static_cast<std::size_t>(array->GetNumberOfValues());
  }
  /** The values to write: those held here (a lent array is copied here first). */
  std::vector<T>& Own()
  {
    if (this->Lent)
    {
      this->Owned.assign(this->LentValues, this->LentValues + this->LentSize);
      this->Lent = nullptr;
      this->LentValues = nullptr;
      this->LentSize = 0;
    }
    return this->Owned;
  }

private:
  std::vector<T> Owned;
  vtkSmartPointer<ArrayT> Lent;
  const T* LentValues = nullptr;
  std::size_t LentSize = 0;
};

/**
 * The samples' positions, 3 a sample, read as doubles: held here or lent as doubles
 * (a cloud's own points, when doubles), or lent as floats (an image's rays, when the
 * surface's points are floats: its samples are then rounded to floats as they are
 * made, see RaySamples::FloatOrigins, so that every stage walks the same rays from
 * the image's 12 bytes a ray instead of 24). Point reads either; the vector-like
 * reads (data, [], begin, end) are of doubles, for the accumulation, which makes them
 * and never lends floats.
 */
class SampleOrigins
{
public:
  const double& operator[](std::size_t i) const { return this->Doubles[i]; }
  const double* data() const { return this->Doubles.data(); }
  const double* begin() const { return this->Doubles.begin(); }
  const double* end() const { return this->Doubles.end(); }
  std::size_t size() const { return this->InFloats ? this->Floats.size() : this->Doubles.size(); }
  /** Read `array`'s doubles from now on, without a copy. */
  void Lend(vtkDoubleArray* array)
  {
    this->Floats = SampleValues<float, vtkFloatArray>();
    this->InFloats = false;
    this->Doubles.Lend(array);
  }
  /** Read `array`'s floats from now on, without a copy. */
  void Lend(vtkFloatArray* array)
  {
    this->Doubles = SampleValues<double, vtkDoubleArray>();
    this->InFloats = true;
    this->Floats.Lend(array);
  }
  /** Lend `array`, of doubles or floats; false for another type. */
  bool Lend(vtkDataArray* array)
  {
    if (auto* d = vtkDoubleArray::FastDownCast(array))
    {
      this->Lend(d);
      return true;
    }
    if (auto* f = vtkFloatArray::FastDownCast(array))
    {
      this->Lend(f);
      return true;
    }
    return false;
  }
  /** The doubles to write: those held here (what was lent is copied here first). */
  std::vector<double>& Own()
  {
    if (this->InFloats)
    {
      std::vector<double> copy(this->Floats.begin(), this->Floats.end());
      this->Floats = SampleValues<float, vtkFloatArray>();
      this->InFloats = false;
      this->Doubles.Own().swap(copy);
    }
    return this->Doubles.Own();
  }
  /** Sample s's position. */
  std::array<double, 3> Point(vtkIdType s) const
  {
    if (this->InFloats)
    {
      const float* x = this->Floats.data() + 3 * s;
      return { x[0], x[1], x[2] };
    }
    const double* x = this->Doubles.data() + 3 * s;
    return { x[0], x[1], x[2] };
  }

private:
  SampleValues<double, vtkDoubleArray> Doubles;
  SampleValues<float, vtkFloatArray> Floats; // lent, when InFloats
  bool InFloats = false;
};

/** The samples' normals, 3 floats a sample, unit length. */
using SampleNormals = SampleValues<float, vtkFloatArray>;

/** Where rays start and the normal they were given there (unit, not yet oriented). */
struct RaySamples
{
  SampleOrigins Origins; // 3 per sample
  SampleNormals Normals; // 3 per sample, unit length
  /** True when the samples' positions are floats (held as doubles): the surface's or
   * the cloud's points are floats. */
  bool FloatOrigins = false;
  /** The area of the surface sampled (0 for a point cloud). */
  double SurfaceArea = 0;
  /** True when the samples are the points of a point cloud. */
  bool FromPointCloud = false;
  /** True when the cloud had no normals: they are estimated from the points. */
  bool NormalsEstimated = false;
  /** Input elements (faces or points) skipped for a zero or non-finite normal. */
  vtkIdType Skipped = 0;
  /** Points of a dense cloud that cast no ray (see BuildRaySamples). */
  vtkIdType Thinned = 0;
  /**
   * The length of each sample's rays, 2 per sample (along the normal, against it),
   * when they stop at walls (see Walls.h); empty: all rays have the one length.
   */
  std::vector<float> Lengths;

  /** The length of sample s's ray along its normal or against it (`uniform`: the one length). */
  double Length(vtkIdType s, bool alongNormal, double uniform) const
  {
    return this->Lengths.empty() ? uniform : this->Lengths[2 * s + (alongNormal ? 0 : 1)];
  }

  vtkIdType GetNumberOfSamples() const { return static_cast<vtkIdType>(this->Normals.size() / 3); }
};

/**
 * Build the ray samples of `input`, their normals smoothed over `smoothingRadius`
 * (0: not smoothed; see SmoothNormals). A surface (polygons or strips) is sampled with
 * `density` samples per voxel face area (`grid.Spacing` squared), spread evenly over
 * its area whatever its triangulation, each face from its own geometry (in voxels
 * from `grid.Origin`) so that the samples do not depend on the order of the faces or
 * on how the surface is split among processes; the normal is the cell-normals array when
 * the input has one, else the face winding (v1 - v0) x (v2 - v0). Without faces,
 * every point with a valid point normal is one sample; without normals, every point,
 * its normal the plane of its nearest points (see HasOwnNormals). A cloud denser
 * than `density` points a voxel face area is thinned to about that many rays (each
 * point kept or not by a draw from its coordinates); all its points inform the
 * normal fitting. The points must be finite
 * (callers check them once with CheckPoints). Returns false and sets `error` to a
 * sentence for the user when the input cannot give rays. Collective over `ranks`
 * (each with its piece of the surface): false on every process when one fails,
 * `error` set on that one.
 * Reports `progress` as it goes; false, with `error` empty, when the user stopped it.
 */
bool BuildRaySamples(vtkPolyData* input, const VoxelGrid& grid, double density,
  double smoothingRadius, vtkIdType maximumNumberOfSamples, RaySamples& samples, std::string& error,
  const Ranks& ranks, const StageProgress& progress = StageProgress());

/**
 * True when the normals of `input`'s samples come from the input (its faces, or its
 * point normals); false for a bare point cloud, whose normals BuildRaySamples
 * estimates from the points (the plane of each point's nearest): they have no side.
 */
bool HasOwnNormals(vtkPolyData* input);

/**
 * The median length of the edges of `input`'s triangles (strips triangulated,
 * polygons fanned), 0 without any: the surface's resolution, the narrowest gap it can
 * show. Counted in 32 bins an octave (to within 1.1%) from `unit` / 65536 to
 * `unit` x 65536, summed over `ranks` (collective), so that it is the same however
 * the surface is split.
 */
double MedianEdgeLength(vtkPolyData* input, double unit, const Ranks& ranks);

/**
 * False, with `error` set, when some points of `input` have non-finite coordinates
 * (NaN or infinity): no bounds, grid or ray can be made from them.
 */
bool CheckPoints(vtkPolyData* input, std::string& error);

/**
 * A share of the points of `cloud` (vertices only: its cells are not kept), about
 * `share` of them, each kept or not by the draw from its coordinates that thins
 * dense clouds (the same whatever their order or the process holding them), with
 * their point data.
 */
vtkSmartPointer<vtkPolyData> DrawPoints(vtkPolyData* cloud, double share);

} // namespace centerlinevote

#endif
