// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * The rays that vtkNormalAccumulation casts and vtkAccumulationConfidence walks
 * again: where they start (samples spread evenly over a surface, or the points of
 * an oriented point cloud), the grid they are walked on, and the exact voxel walk
 * (a 3D DDA, Amanatides and Woo 1987) that visits every voxel a ray crosses once.
 * Both filters build their rays with the same code so that they see the same rays.
 */
#ifndef vtkCenterlineVoteRays_h
#define vtkCenterlineVoteRays_h

#include "vtkAlgorithm.h"
#include "vtkType.h"
#include "vtkVersionMacros.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

class vtkBitArray;
class vtkDataArray;
class vtkInformationVector;
class vtkImageData;
class vtkPolyData;

namespace centerlinevote
{
class Ranks;

/** An axis-aligned voxel grid: voxel (i, j, k) is centred on Origin + (i, j, k) Spacing. */
struct VoxelGrid
{
  double Origin[3] = { 0, 0, 0 };
  double Spacing = 1;
  int Dimensions[3] = { 0, 0, 0 };

  vtkIdType GetNumberOfVoxels() const
  {
    return static_cast<vtkIdType>(this->Dimensions[0]) * this->Dimensions[1] *
      this->Dimensions[2];
  }
  /** Whether (i, j, k) is a voxel of the grid. */
  bool Contains(int i, int j, int k) const
  {
    return i >= 0 && j >= 0 && k >= 0 && i < this->Dimensions[0] && j < this->Dimensions[1] &&
      k < this->Dimensions[2];
  }
  /** The id of voxel (i, j, k): i + nx (j + ny k). */
  vtkIdType Id(int i, int j, int k) const
  {
    const vtkIdType nx = this->Dimensions[0];
    return i + nx * j + nx * this->Dimensions[1] * k;
  }
  /** The (i, j, k) of voxel v. */
  void Coordinates(vtkIdType v, int c[3]) const
  {
    const vtkIdType nx = this->Dimensions[0], ny = this->Dimensions[1];
    c[0] = static_cast<int>(v % nx);
    c[1] = static_cast<int>((v / nx) % ny);
    c[2] = static_cast<int>(v / (nx * ny));
  }
  /** The centre of voxel v, in world units. */
  void Centre(vtkIdType v, double x[3]) const
  {
    int c[3];
    this->Coordinates(v, c);
    for (int a = 0; a < 3; ++a)
    {
      x[a] = this->Origin[a] + c[a] * this->Spacing;
    }
  }
};

/** Where rays start and the normal they were given there (unit, not yet oriented). */
struct RaySamples
{
  std::vector<double> Origins; // 3 per sample
  std::vector<float> Normals;  // 3 per sample, unit length
  /** The area of the surface sampled (0 for a point cloud). */
  double SurfaceArea = 0;
  /** True when the samples are the points of an oriented point cloud. */
  bool FromPointCloud = false;
  /** Input elements (faces or points) skipped for a zero or non-finite normal. */
  vtkIdType Skipped = 0;

  vtkIdType GetNumberOfSamples() const
  {
    return static_cast<vtkIdType>(this->Normals.size() / 3);
  }
};

/**
 * Build the ray samples of `input`, their normals smoothed over `smoothingRadius`
 * (0: not smoothed; see SmoothNormals). A surface (polygons or strips) is sampled with
 * `density` samples per voxel face area (`grid.Spacing` squared), spread evenly over
 * its area whatever its triangulation, each face from its own geometry (in voxels
 * from `grid.Origin`) so that the samples do not depend on the order of the faces or
 * on how the surface is split among processes; the normal is the cell-normals array when
 * the input has one, else the face winding (v1 - v0) x (v2 - v0). Without faces,
 * every point with a valid point normal is one sample. The points must be finite
 * (callers check them once with CheckPoints). Returns false and sets `error` to a
 * sentence for the user when the input cannot give rays. Collective over `ranks`
 * (each with its piece of the surface): false on every process when one fails,
 * `error` set on that one.
 */
bool BuildRaySamples(vtkPolyData* input, const VoxelGrid& grid, double density,
  double smoothingRadius, vtkIdType maximumNumberOfSamples, RaySamples& samples,
  std::string& error, const Ranks& ranks);

/**
 * Re-estimate every sample's normal from its neighbours within `radius` (world
 * units): the normal at the sample of the quadric fitted to their positions in
 * the frame of their plane (PCA), its slopes shrunk towards the plane's by their
 * signal to noise (a plane alone is tilted where the neighbours lie on one side,
 * at a scan's edge), turned to agree with the sample's own normal; with fewer
 * than 8 neighbours, the average of their normals (each turned to agree first).
 * Vertex noise on a scan tilts face normals by tens of degrees, and tilted rays
 * meet off the axis (the confident voxels then form a ring around it, and on a
 * partial scan move towards the scanned side); the positions of many samples pin
 * the plane down far better than their normals. With several processes, the
 * samples of the other pieces within `radius` of this one's are fetched first
 * (ghosts), so that the result is the same however the surface is split.
 */
void SmoothNormals(RaySamples& samples, double radius, const Ranks& ranks);

/**
 * False, with `error` set, when some points of `input` have non-finite coordinates
 * (NaN or infinity): no bounds, grid or ray can be made from them.
 */
bool CheckPoints(vtkPolyData* input, std::string& error);

/**
 * Where the maps of a grid (counts, confidence, radius) keep the value of voxel v:
 * at v, for a grid held whole; or, for a grid too large for that, in blocks of
 * 16^3 voxels, only those some ray crosses (a tube network touches a small share
 * of its bounding box), at slot * 4096 + the voxel's place in its block.
 */
struct VoxelLayout
{
  static constexpr int Shift = 4; // blocks of 2^4 = 16 voxels a side
  static constexpr vtkIdType BlockVoxels = vtkIdType(1) << (3 * Shift);

  bool InBlocks = false;
  int Dimensions[3] = { 0, 0, 0 };      // the grid's
  int BlockDimensions[3] = { 0, 0, 0 }; // blocks a side
  std::vector<vtkTypeInt32> Slot;       // per block: its slot, -1 when no ray crosses it
  std::vector<vtkIdType> BlockOfSlot;   // per slot: its block, in increasing order
  vtkIdType NumberOfValues = 0;         // held: voxels (whole) or slots x 4096

  /** The whole grid. */
  void Whole(const VoxelGrid& grid);
  /** Blocks of `grid`, none held yet: enough for BlockOf. */
  void Shape(const VoxelGrid& grid);
  /** The number of blocks that cover `grid` (as a double: it may be huge). */
  static double CountBlocks(const VoxelGrid& grid);
  /** Blocks of `grid`: the blocks whose `touched` entry is not 0 get slots, in order. */
  void Blocks(const VoxelGrid& grid, const std::vector<vtkTypeUInt32>& touched);
  /** Blocks listed by `blockOfSlot` (as stored in an image's field data). */
  bool Blocks(const VoxelGrid& grid, const vtkIdType* blockOfSlot, vtkIdType slots);

  vtkIdType BlockOf(int i, int j, int k) const
  {
    return (i >> Shift) +
      this->BlockDimensions[0] * ((j >> Shift) + static_cast<vtkIdType>(this->BlockDimensions[1]) * (k >> Shift));
  }
  /** Where voxel v = (i, j, k) is held, or -1 (not held: its value is 0). */
  vtkIdType Index(vtkIdType v, int i, int j, int k) const
  {
    if (!this->InBlocks)
    {
      return v;
    }
    const vtkTypeInt32 slot = this->Slot[this->BlockOf(i, j, k)];
    constexpr int m = (1 << Shift) - 1;
    return slot < 0 ? -1
                    : (static_cast<vtkIdType>(slot) << (3 * Shift)) + (i & m) + ((j & m) << Shift) +
        ((k & m) << (2 * Shift));
  }
  vtkIdType Index(vtkIdType v) const
  {
    const vtkIdType nx = this->Dimensions[0], ny = this->Dimensions[1];
    return this->Index(v, static_cast<int>(v % nx), static_cast<int>((v / nx) % ny), static_cast<int>(v / (nx * ny)));
  }
  /** The voxel held at `index`, or -1 when that place of a block is outside the grid. */
  vtkIdType VoxelAt(vtkIdType index) const;
};

/**
 * The grid over `bounds` padded by `padding` on every side (rays of that length
 * stay inside). Returns the number of voxels it would have as a double, so that a
 * caller can refuse a grid too large to index before building it.
 */
double PlanVoxelGrid(const double bounds[6], double spacing, double padding, VoxelGrid& grid);

/**
 * Walk the ray origin + t dir, 0 <= t <= length (world units, `dir` unit), over
 * `grid`, calling visit(voxelId, i, j, k) once for every voxel it crosses, in order
 * from the origin. Stops early when visit returns false or the ray leaves the grid.
 */
template <typename Visitor>
inline void WalkRay(const VoxelGrid& grid, const double origin[3], const float dir[3],
  double length, Visitor&& visit)
{
  const double inv = 1.0 / grid.Spacing;
  const double len = length * inv; // in voxel units
  double u[3];
  int idx[3];
  int step[3];
  double tMax[3];
  double tDelta[3];
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    // Voxel i covers [i - 1/2, i + 1/2) around its centre; shift so it is [i, i + 1).
    u[a] = (origin[a] - grid.Origin[a]) * inv + 0.5;
    idx[a] = static_cast<int>(std::floor(u[a]));
    const double d = dir[a];
    if (d > 0)
    {
      step[a] = 1;
      tDelta[a] = 1.0 / d;
      tMax[a] = (idx[a] + 1 - u[a]) / d;
    }
    else if (d < 0)
    {
      step[a] = -1;
      tDelta[a] = -1.0 / d;
      tMax[a] = (u[a] - idx[a]) / -d;
    }
    else
    {
      step[a] = 0;
      tDelta[a] = inf;
      tMax[a] = inf;
    }
  }
  const vtkIdType nx = grid.Dimensions[0];
  const vtkIdType nxy = nx * grid.Dimensions[1];
  for (;;)
  {
    if (idx[0] < 0 || idx[1] < 0 || idx[2] < 0 || idx[0] >= grid.Dimensions[0] ||
      idx[1] >= grid.Dimensions[1] || idx[2] >= grid.Dimensions[2])
    {
      return; // the grid is convex: a ray that left it does not come back
    }
    if (!visit(idx[0] + nx * idx[1] + nxy * idx[2], idx[0], idx[1], idx[2]))
    {
      return;
    }
    const int a = (tMax[0] <= tMax[1]) ? (tMax[0] <= tMax[2] ? 0 : 2) : (tMax[1] <= tMax[2] ? 1 : 2);
    if (tMax[a] > len)
    {
      return;
    }
    idx[a] += step[a];
    tMax[a] += tDelta[a];
  }
}

/**
 * The voxel the ray votes for: the one of largest count along it, the middle one
 * of the first run of equal largest counts (a flat peak must not pull votes
 * towards the scanned side); -1 when the largest count is below `minimumCount`,
 * or is that of the voxel the ray starts in: a ray whose count never rises above
 * its start, on the surface among its neighbours' origins, met no axis (noise has
 * turned its normal), and its vote would make the surface confident.
 * `counts` are held as `layout` says. `visited` is scratch space.
 */
inline vtkIdType FindVote(const VoxelGrid& grid, const VoxelLayout& layout, const vtkTypeUInt32* counts,
  vtkTypeUInt32 minimumCount, const double origin[3], const float dir[3], double length,
  std::vector<vtkIdType>& visited)
{
  vtkTypeUInt32 best = 0;
  vtkIdType runStart = -1, runLength = 0, step = 0;
  bool inRun = false;
  visited.clear();
  WalkRay(grid, origin, dir, length, [&](vtkIdType v, int i, int j, int k) {
    visited.push_back(v);
    const vtkIdType at = layout.Index(v, i, j, k);
    const vtkTypeUInt32 c = at < 0 ? 0 : counts[at];
    if (c > best)
    {
      best = c;
      runStart = step;
      runLength = 1;
      inRun = true;
    }
    else if (c == best && inRun)
    {
      ++runLength;
    }
    else
    {
      inRun = false;
    }
    ++step;
    return true;
  });
  return (runStart > 0 && best >= minimumCount) ? visited[runStart + (runLength - 1) / 2] : -1;
}

/**
 * Everything needed to cast the rays of an accumulation again: its grid and
 * counts, the ray parameters of its field data, and the samples of its surface.
 */
struct RayCasting
{
  VoxelGrid Grid;
  VoxelLayout Layout;
  RaySamples Samples;
  vtkBitArray* AlongNormal = nullptr;
  double Length = 0;
  vtkTypeUInt32 MinimumCount = 1;
  const vtkTypeUInt32* Counts = nullptr;
  std::vector<vtkTypeUInt32> CountsCopy; // when the image's counts are not 32-bit integers

  /** The direction of ray s (unit). */
  void Direction(vtkIdType s, float d[3]) const;
  /** The voxel ray s votes for, or -1. */
  vtkIdType Vote(vtkIdType s, std::vector<vtkIdType>& visited) const
  {
    float d[3];
    this->Direction(s, d);
    return FindVote(this->Grid, this->Layout, this->Counts, this->MinimumCount, &this->Samples.Origins[3 * s], d,
      this->Length, visited);
  }
};

/**
 * Prepare `casting` from an image made by vtkNormalAccumulation (or by
 * vtkAccumulationConfidence, which keeps its arrays and field data) and the
 * surface it was made from. False, with `error` set to a sentence, when the image
 * is not an accumulation or the surface is not the one accumulated. Not
 * collective: the caller agrees on `error` with the other processes. With
 * several processes the image must carry its rays (the surface is not sampled
 * again, which would be collective).
 */
bool PrepareRayCasting(vtkImageData* image, vtkPolyData* surface, RayCasting& casting,
  std::string& error, const Ranks& ranks);

/**
 * Ask the producer of the image on port 0 for all of it: rays cross the whole grid.
 * For RequestUpdateExtent of the filters that take an accumulation image.
 */
void RequestWholeImage(vtkInformationVector** inputVector);

/** True when the user asked the algorithm to stop (ParaView's abort button). */
inline bool AbortRequested(vtkAlgorithm* algorithm)
{
#if defined(VTK_VERSION_CHECK) && VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
  return algorithm->CheckAbort();
#else
  return algorithm->GetAbortExecute() != 0;
#endif
}

/**
 * The map `name` of an image made by these filters: a point-data array when the
 * grid is held whole, else a field-data array of Layout.NumberOfValues values.
 * Null when there is none, or it has not one component and as many values as held.
 */
vtkDataArray* FindMap(vtkImageData* image, const char* name, const VoxelLayout& layout);

/**
 * The layout of an image made by these filters (blocks when its field data has
 * names::Blocks, else whole). False, with `error` set, when that list is wrong.
 */
bool ReadLayout(vtkImageData* image, VoxelGrid& grid, VoxelLayout& layout, std::string& error);

/**
 * Put `map` in `image` where FindMap finds it; `active` makes it the active
 * scalars of a whole grid.
 */
void AddMap(vtkImageData* image, vtkDataArray* map, const VoxelLayout& layout, bool active);

/** Names shared by the filters: arrays of the images and the ray parameters in field data. */
namespace names
{
constexpr const char* Accumulation = "Accumulation";
constexpr const char* Confidence = "Confidence";
constexpr const char* Radius = "Radius";
constexpr const char* AccumulationDistance = "AccumulationDistance";
constexpr const char* SamplingDensity = "SamplingDensity";
constexpr const char* NormalSmoothingRadius = "NormalSmoothingRadius";
constexpr const char* RayInward = "RayAlongNormal";
constexpr const char* MinimumAccumulation = "MinimumAccumulation";
constexpr const char* RayOrigins = "RayOrigins";
constexpr const char* RayNormals = "RayNormals";
constexpr const char* AccumulatedSurface = "AccumulatedSurface"; // its points and cells
constexpr const char* Blocks = "AccumulationBlocks"; // per slot its block, when held in blocks
}

} // namespace centerlinevote

#endif
