// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Rays/RayCasting.h"

#include "Private/Pipeline/ImageProtocol.h"
#include "Private/Pipeline/Ranks.h"

#include "vtkBitArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedIntArray.h"

#include <algorithm>

namespace centerlinevote
{

void RayCasting::Direction(vtkIdType s, float d[3]) const
{
  const float* n = &this->Samples.Normals[3 * s];
  const float sign = this->AlongNormal->GetValue(s) ? 1.f : -1.f;
  d[0] = sign * n[0];
  d[1] = sign * n[1];
  d[2] = sign * n[2];
}

bool PrepareRayCasting(vtkImageData* image, vtkPolyData* surface, RayCasting& casting,
  std::string& error, const Ranks& ranks)
{
  if (!ReadLayout(image, casting.Grid, casting.Layout, error))
  {
    return false;
  }
  if (ranks.Parallel() && !casting.Layout.InBlocks)
  {
    error = "the image holds its whole grid, but with several processes each holds the blocks "
            "its own rays cross: connect vtkNormalAccumulation run with the same controller";
    return false;
  }
  vtkDataArray* accumulation = FindMap(image, names::Accumulation, casting.Layout);
  RayRecord rays;
  if (!ReadRays(image, rays) || !accumulation)
  {
    error = std::string("the image is not an accumulation image: it needs the point-data array '") +
      names::Accumulation + "' and the field data '" + names::AccumulationDistance + "', '" +
      names::SamplingDensity + "' and '" + names::RayAlongNormal +
      "' that vtkNormalAccumulation writes";
    return false;
  }
  casting.Length = rays.Length;
  casting.Lengths = rays.Lengths ? rays.Lengths->GetPointer(0) : nullptr;
  casting.MinimumCount = static_cast<vtkTypeUInt32>(rays.MinimumCount);
  casting.AlongNormal = rays.AlongNormal;
  const vtkIdType nValues = casting.Layout.NumberOfValues;
  if (rays.Origins)
  {
    // The accumulation carries its rays: no need to sample the surface again.
    const vtkIdType points = surface ? surface->GetNumberOfPoints() : 0;
    const vtkIdType cells = surface ? surface->GetNumberOfCells() : 0;
    if (points != rays.SurfacePoints || cells != rays.SurfaceCells)
    {
      error = "the surface has " + std::to_string(points) + " points and " + std::to_string(cells) +
        " cells but the accumulated one had " + std::to_string(rays.SurfacePoints) + " and " +
        std::to_string(rays.SurfaceCells) + ": connect the same surface that was accumulated";
      return false;
    }
    casting.Samples = RaySamples();
    casting.Samples.Origins.Lend(rays.Origins); // (the image's own: no copy)
    casting.Samples.FloatOrigins = vtkFloatArray::SafeDownCast(rays.Origins) != nullptr;
    casting.Samples.Normals.Lend(rays.Normals);
  }
  else if (ranks.Parallel())
  {
    error = std::string("the image has no '") + names::RayOrigins + "' and '" + names::RayNormals +
      "' field data: with several processes the rays must come with the image from "
      "vtkNormalAccumulation";
    return false;
  }
  else if (!CheckPoints(surface, error) ||
    !BuildRaySamples(surface, casting.Grid, rays.Density, rays.Smoothing, (vtkIdType(1) << 31) - 1,
      casting.Samples, error, ranks))
  {
    error = "cannot cast rays: " + error;
    return false;
  }
  const vtkIdType nRays = casting.Samples.GetNumberOfSamples();
  if (nRays != casting.AlongNormal->GetNumberOfTuples())
  {
    error = "the surface gives " + std::to_string(nRays) +
      " rays but the accumulation was made of " +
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
    vtkSMPTools::For(0, nValues,
      [&](vtkIdType b, vtkIdType e)
      {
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
