// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Pipeline/ImageProtocol.h"

#include "vtkBitArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>

namespace centerlinevote
{
namespace
{
double FieldValue(vtkFieldData* fd, const char* name, double otherwise)
{
  vtkDataArray* a = fd ? vtkDataArray::SafeDownCast(fd->GetAbstractArray(name)) : nullptr;
  return (a && a->GetNumberOfTuples() == 1) ? a->GetComponent(0, 0) : otherwise;
}

void AddFieldValue(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(1);
  a->SetValue(0, value);
  fd->AddArray(a);
}
} // namespace

vtkDataArray* FindMap(vtkImageData* image, const char* name, const VoxelLayout& layout)
{
  vtkDataArray* map = layout.InBlocks
    ? vtkDataArray::SafeDownCast(image->GetFieldData()->GetAbstractArray(name))
    : image->GetPointData()->GetArray(name);
  return (map && map->GetNumberOfComponents() == 1 &&
           map->GetNumberOfTuples() == layout.NumberOfValues)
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
  auto* blocks =
    vtkIdTypeArray::SafeDownCast(image->GetFieldData()->GetAbstractArray(names::Blocks));
  if (!blocks)
  {
    const vtkIdType nVoxels = grid.GetNumberOfVoxels();
    if (nVoxels >= (vtkIdType(1) << 32)) // the votes' keys hold where a voxel is in 32 bits
    {
      error = "the image has " + std::to_string(nVoxels) +
        " voxels, more than the 2^32 supported for a grid held whole";
      return false;
    }
    layout.Whole(grid);
    return true;
  }
  // (Images written before the blocks' size was recorded held blocks of 8^3.)
  const double edge = FieldValue(image->GetFieldData(), names::BlockSize, 8);
  if (edge != VoxelLayout::BlockEdge)
  {
    error = "the image's maps are held in blocks of " + std::to_string(static_cast<int>(edge)) +
      "^3 voxels (its '" + names::BlockSize + "'; 8 when it has none, as CenterlineVote " +
      "wrote them before it recorded it), not in the blocks of " +
      std::to_string(VoxelLayout::BlockEdge) + "^3 this build reads: run the accumulation again";
    return false;
  }
  if (VoxelLayout::CountPages(grid) >= 2147483648.0)
  {
    error = "the image's grid has too many blocks to be held in blocks";
    return false;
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

void WriteAccumulation(vtkImageData* image, const VoxelLayout& layout, vtkDataArray* counts,
  const RaySamples& samples, const std::vector<char>& alongNormal, double length, double density,
  double smoothing, vtkPolyData* surface)
{
  vtkFieldData* fd = image->GetFieldData();
  if (layout.InBlocks)
  {
    vtkNew<vtkIdTypeArray> blocks;
    blocks->SetName(names::Blocks);
    blocks->SetNumberOfTuples(static_cast<vtkIdType>(layout.BlockOfSlot.size()));
    std::copy(layout.BlockOfSlot.begin(), layout.BlockOfSlot.end(), blocks->GetPointer(0));
    fd->AddArray(blocks);
    AddFieldValue(fd, names::BlockSize, VoxelLayout::BlockEdge);
  }
  AddMap(image, counts, layout, true);

  AddFieldValue(fd, names::AccumulationDistance, length);
  AddFieldValue(fd, names::SamplingDensity, density);
  AddFieldValue(fd, names::NormalSmoothingRadius, smoothing);
  const vtkIdType nRays = samples.GetNumberOfSamples();
  vtkNew<vtkBitArray> bits;
  bits->SetName(names::RayAlongNormal);
  bits->SetNumberOfTuples(nRays);
  for (vtkIdType s = 0; s < nRays; ++s)
  {
    bits->SetValue(s, alongNormal[s]);
  }
  fd->AddArray(bits);
  // The rays themselves, so that the next filters need not sample the surface
  // again, and the size of the surface, to check they are given the same one.
  // (Floats when the samples are, as the surface's points: half the memory.)
  const auto addOrigins = [&](auto origins)
  {
    origins->SetName(names::RayOrigins);
    origins->SetNumberOfComponents(3);
    origins->SetNumberOfTuples(nRays);
    std::copy(samples.Origins.begin(), samples.Origins.end(), origins->GetPointer(0));
    fd->AddArray(origins);
  };
  if (samples.FloatOrigins)
  {
    addOrigins(vtkSmartPointer<vtkFloatArray>::New());
  }
  else
  {
    addOrigins(vtkSmartPointer<vtkDoubleArray>::New());
  }
  vtkNew<vtkFloatArray> normals;
  normals->SetName(names::RayNormals);
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(nRays);
  std::copy(samples.Normals.begin(), samples.Normals.end(), normals->GetPointer(0));
  fd->AddArray(normals);
  if (!samples.Lengths.empty()) // each ray's own length, the way it was cast
  {
    vtkNew<vtkFloatArray> lengths;
    lengths->SetName(names::RayLengths);
    lengths->SetNumberOfTuples(nRays);
    for (vtkIdType s = 0; s < nRays; ++s)
    {
      lengths->SetValue(s, static_cast<float>(samples.Length(s, alongNormal[s], length)));
    }
    fd->AddArray(lengths);
  }
  vtkNew<vtkIdTypeArray> size;
  size->SetName(names::AccumulatedSurface);
  size->SetNumberOfTuples(2);
  size->SetValue(0, surface ? surface->GetNumberOfPoints() : 0);
  size->SetValue(1, surface ? surface->GetNumberOfCells() : 0);
  fd->AddArray(size);
}

void WriteMinimumAccumulation(vtkImageData* image, double minimum)
{
  AddFieldValue(image->GetFieldData(), names::MinimumAccumulation, minimum);
}

bool ReadRays(vtkImageData* image, RayRecord& rays)
{
  rays = RayRecord();
  vtkFieldData* fd = image->GetFieldData();
  rays.Length = FieldValue(fd, names::AccumulationDistance, 0);
  rays.Density = FieldValue(fd, names::SamplingDensity, 0);
  rays.Smoothing = FieldValue(fd, names::NormalSmoothingRadius, 0);
  rays.MinimumCount = FieldValue(fd, names::MinimumAccumulation, 1);
  rays.AlongNormal =
    vtkBitArray::SafeDownCast(fd ? fd->GetAbstractArray(names::RayAlongNormal) : nullptr);
  if (!(rays.Length > 0) || !(rays.Density > 0) || !rays.AlongNormal)
  {
    return false;
  }
  vtkDataArray* origins = vtkDoubleArray::SafeDownCast(fd->GetAbstractArray(names::RayOrigins));
  if (!origins)
  {
    origins = vtkFloatArray::SafeDownCast(fd->GetAbstractArray(names::RayOrigins));
  }
  auto* normals = vtkFloatArray::SafeDownCast(fd->GetAbstractArray(names::RayNormals));
  auto* size = vtkIdTypeArray::SafeDownCast(fd->GetAbstractArray(names::AccumulatedSurface));
  const vtkIdType nBits = rays.AlongNormal->GetNumberOfTuples();
  auto* lengths = vtkFloatArray::SafeDownCast(fd->GetAbstractArray(names::RayLengths));
  if (lengths && lengths->GetNumberOfComponents() == 1 && lengths->GetNumberOfTuples() == nBits)
  {
    rays.Lengths = lengths;
  }
  if (origins && normals && size && size->GetNumberOfTuples() == 2 &&
    origins->GetNumberOfComponents() == 3 && normals->GetNumberOfComponents() == 3 &&
    origins->GetNumberOfTuples() == nBits && normals->GetNumberOfTuples() == nBits)
  {
    rays.Origins = origins;
    rays.Normals = normals;
    rays.SurfacePoints = size->GetValue(0);
    rays.SurfaceCells = size->GetValue(1);
  }
  return true;
}

} // namespace centerlinevote
