// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * What the images of the filters carry from one filter to the next: the maps
 * (point data of a whole grid, field data of a grid held in blocks, with the list
 * of its blocks), and in field data the rays and the parameters they were cast
 * with, so that the surface is sampled once and users set the parameters once.
 * Written by vtkNormalAccumulation, read by the filters after it, through the
 * functions here only.
 */
#ifndef CenterlineVoteImageProtocol_h
#define CenterlineVoteImageProtocol_h

#include "Private/Rays/RaySamples.h"
#include "Private/Rays/VoxelGrid.h"

#include <string>
#include <vector>

class vtkBitArray;
class vtkDataArray;
class vtkDoubleArray;
class vtkFloatArray;
class vtkImageData;
class vtkPolyData;

namespace centerlinevote
{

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
constexpr const char* RayAlongNormal = "RayAlongNormal"; // per ray, 1: cast along its normal
constexpr const char* MinimumAccumulation = "MinimumAccumulation";
constexpr const char* RayOrigins = "RayOrigins";
constexpr const char* RayNormals = "RayNormals";
constexpr const char* RayLengths = "RayLengths";                 // per ray, when rays stop at walls
constexpr const char* AccumulatedSurface = "AccumulatedSurface"; // its points and cells
constexpr const char* Blocks = "AccumulationBlocks"; // per slot its block, when held in blocks
constexpr const char* BlockSize = "AccumulationBlockSize"; // the blocks' voxels a side (8: absent)
}

/**
 * The rays of an accumulation and the parameters they were cast with, as its
 * image's field data holds them.
 */
struct RayRecord
{
  double Length = 0;                  // names::AccumulationDistance
  double Density = 0;                 // names::SamplingDensity
  double Smoothing = 0;               // names::NormalSmoothingRadius
  double MinimumCount = 1;            // names::MinimumAccumulation (vtkAccumulationConfidence)
  vtkBitArray* AlongNormal = nullptr; // names::RayAlongNormal
  vtkDataArray* Origins = nullptr;    // names::RayOrigins (doubles, or floats when the surface's
                                      // points are): null (with Normals) when not carried
  vtkFloatArray* Normals = nullptr;   // names::RayNormals
  vtkFloatArray* Lengths = nullptr;   // names::RayLengths: null when all rays have Length
  vtkIdType SurfacePoints = -1;       // names::AccumulatedSurface: the accumulated surface's size
  vtkIdType SurfaceCells = -1;
};

/**
 * vtkNormalAccumulation's output: the counts map (active scalars of a whole grid),
 * the list of blocks of a grid held in blocks, and the rays: their parameters,
 * directions, origins and normals, and the size of `surface` (may be null).
 */
void WriteAccumulation(vtkImageData* image, const VoxelLayout& layout, vtkDataArray* counts,
  const RaySamples& samples, const std::vector<char>& alongNormal, double length, double density,
  double smoothing, vtkPolyData* surface);

/** The smallest count a vote needs, as vtkAccumulationConfidence voted. */
void WriteMinimumAccumulation(vtkImageData* image, double minimum);

/**
 * The rays of an accumulation image. False when it lacks the parameters every
 * accumulation has (length, density, directions); Origins and Normals are null
 * unless the image carries rays consistent with its directions.
 */
bool ReadRays(vtkImageData* image, RayRecord& rays);

} // namespace centerlinevote

#endif
