// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "vtkExtractAccumulationMaps.h"

#include "Private/Pipeline/ImageProtocol.h"
#include "Private/Pipeline/Ranks.h"
#include "Private/Pipeline/Requests.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedIntArray.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkExtractAccumulationMaps);
vtkCxxSetObjectMacro(vtkExtractAccumulationMaps, Controller, vtkMultiProcessController);

namespace
{
using centerlinevote::VoxelGrid;
using centerlinevote::VoxelLayout;

// SampleRate as used: at least 1 on each axis.
void Rates(const int sampleRate[3], int rate[3])
{
  for (int a = 0; a < 3; ++a)
  {
    rate[a] = std::max(1, sampleRate[a]);
  }
}

// The output's whole extent: the voxels of `voi` within `whole` (the input's
// extent) every `rate` voxels, in steps of `rate`. False when none is left.
bool SampledBox(const int whole[6], const int voi[6], const int rate[3], int box[6])
{
  for (int a = 0; a < 3; ++a)
  {
    const int lo = std::max(voi[2 * a], whole[2 * a]);
    const int hi = std::min(voi[2 * a + 1], whole[2 * a + 1]);
    box[2 * a] = static_cast<int>(std::ceil(static_cast<double>(lo) / rate[a]));
    box[2 * a + 1] = static_cast<int>(std::floor(static_cast<double>(hi) / rate[a]));
    if (lo > hi || box[2 * a] > box[2 * a + 1])
    {
      return false;
    }
  }
  return true;
}

double CountOf(const int extent[6])
{
  double n = 1;
  for (int a = 0; a < 3; ++a)
  {
    n *= std::max(0, extent[2 * a + 1] - extent[2 * a] + 1);
  }
  return n;
}

// The values of `map` (as the image holds it: `layout`) at the output points of
// `extent`, x fastest; 0 where no block is held. `first`: the input's first index
// on each axis (its extent's start).
template <typename T>
void Fill(vtkDataArray* map, const VoxelGrid& grid, const VoxelLayout& layout, const int first[3],
  const int rate[3], const int extent[6], T* out)
{
  const T* values = static_cast<const T*>(map->GetVoidPointer(0));
  const int nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  vtkSMPTools::For(extent[4], extent[5] + 1,
    [&](vtkIdType kBegin, vtkIdType kEnd)
    {
      for (vtkIdType K = kBegin; K < kEnd; ++K)
      {
        const int k = static_cast<int>(K) * rate[2] - first[2];
        for (int J = extent[2]; J <= extent[3]; ++J)
        {
          const int j = J * rate[1] - first[1];
          T* row = out + (static_cast<vtkIdType>(K - extent[4]) * ny + (J - extent[2])) * nx;
          for (int I = extent[0]; I <= extent[1]; ++I)
          {
            const int i = I * rate[0] - first[0];
            const vtkIdType at = layout.Index(grid.Id(i, j, k), i, j, k);
            row[I - extent[0]] = at < 0 ? T(0) : values[at];
          }
        }
      }
    });
}

// Every process's piece of `map` (`pieces`: 6 extents a process, in rank order):
// each process fills each piece from the blocks it holds (0 elsewhere), and the
// largest value of each voxel goes to the piece's process (a block's values are
// the same on every process that holds it). `mine`: this process's piece.
template <typename T>
void Pieces(vtkDataArray* map, const VoxelGrid& grid, const VoxelLayout& layout, const int first[3],
  const int rate[3], const std::vector<double>& pieces, const centerlinevote::Ranks& ranks, T* mine)
{
  for (int q = 0; q < ranks.Count(); ++q)
  {
    int extent[6];
    std::copy(pieces.begin() + 6 * q, pieces.begin() + 6 * q + 6, extent);
    const vtkIdType n = static_cast<vtkIdType>(CountOf(extent));
    if (n == 0)
    {
      continue;
    }
    if (!ranks.Parallel())
    {
      Fill(map, grid, layout, first, rate, extent, mine);
      continue;
    }
    std::vector<T> buffer(n);
    Fill(map, grid, layout, first, rate, extent, buffer.data());
    ranks.MaxOnto(buffer.data(), n, q);
    if (q == ranks.Rank())
    {
      std::copy(buffer.begin(), buffer.end(), mine);
    }
  }
}

// The map's type: counts are unsigned int, the others float (as the filters write them).
bool IsCounts(vtkDataArray* map)
{
  return vtkUnsignedIntArray::SafeDownCast(map) != nullptr;
}
} // namespace

//------------------------------------------------------------------------------
vtkExtractAccumulationMaps::vtkExtractAccumulationMaps()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkExtractAccumulationMaps::~vtkExtractAccumulationMaps()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
int vtkExtractAccumulationMaps::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int whole[6];
  double origin[3], spacing[3];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  inInfo->Get(vtkDataObject::ORIGIN(), origin);
  inInfo->Get(vtkDataObject::SPACING(), spacing);
  int rate[3], box[6] = { 0, -1, 0, -1, 0, -1 };
  Rates(this->SampleRate, rate);
  SampledBox(whole, this->VOI, rate, box);
  for (int a = 0; a < 3; ++a)
  {
    spacing[a] *= rate[a];
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), box, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkExtractAccumulationMaps::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  centerlinevote::RequestWholeImage(inputVector); // (each process holds its own blocks of it)
  return 1;
}

//------------------------------------------------------------------------------
int vtkExtractAccumulationMaps::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(inputVector[0], 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->Initialize();
  const centerlinevote::Ranks ranks(this->Controller);

  // Every decision is taken together: the processes exchange values below.
  std::string error;
  VoxelGrid grid;
  VoxelLayout layout;
  std::vector<vtkDataArray*> maps;
  int whole[6] = { 0, -1, 0, -1, 0, -1 }, box[6] = { 0, -1, 0, -1, 0, -1 }, rate[3];
  Rates(this->SampleRate, rate);
  if (!image || image->GetNumberOfPoints() == 0)
  {
    error = "The input image is empty";
  }
  else if (!centerlinevote::ReadLayout(image, grid, layout, error))
  {
    error = "The input is not an image of these filters: " + error;
  }
  else
  {
    for (const char* name : { centerlinevote::names::Accumulation,
           centerlinevote::names::Confidence, centerlinevote::names::Radius })
    {
      if (vtkDataArray* map = centerlinevote::FindMap(image, name, layout))
      {
        maps.push_back(map);
      }
    }
    image->GetExtent(whole);
    if (maps.empty())
    {
      error = "The input image has no maps (Accumulation, Confidence, Radius): connect the "
              "output of Normal Accumulation or Accumulation Confidence";
    }
    else if (!SampledBox(whole, this->VOI, rate, box))
    {
      std::ostringstream msg;
      msg << "The VOI (" << this->VOI[0] << ", " << this->VOI[1] << ", " << this->VOI[2] << ", "
          << this->VOI[3] << ", " << this->VOI[4] << ", " << this->VOI[5]
          << ") holds no voxel of the grid (" << whole[0] << " to " << whole[1] << ", " << whole[2]
          << " to " << whole[3] << ", " << whole[4] << " to " << whole[5] << ")";
      error = msg.str();
    }
    else if (CountOf(box) > static_cast<double>(this->MaximumNumberOfVoxels))
    {
      const double over = CountOf(box) / static_cast<double>(this->MaximumNumberOfVoxels);
      std::ostringstream msg;
      msg << "The box would have " << static_cast<vtkIdType>(CountOf(box))
          << " voxels, more than MaximumNumberOfVoxels (" << this->MaximumNumberOfVoxels
          << "): raise SampleRate to at least "
          << static_cast<int>(std::ceil(std::cbrt(over) * rate[0]))
          << " on each axis, set a smaller VOI, or raise MaximumNumberOfVoxels";
      error = msg.str();
    }
  }
  error = ranks.FirstError(error);
  if (!error.empty())
  {
    vtkErrorMacro(<< error << ".");
    return 0;
  }

  // This process's piece: what the pipeline asks of it, within the box.
  int piece[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), piece);
  for (int a = 0; a < 3; ++a)
  {
    piece[2 * a] = std::max(piece[2 * a], box[2 * a]);
    piece[2 * a + 1] = std::min(piece[2 * a + 1], box[2 * a + 1]);
  }
  const int first[3] = { whole[0], whole[2], whole[4] };
  output->SetOrigin(outInfo->Get(vtkDataObject::ORIGIN())); // (as RequestInformation said)
  output->SetSpacing(outInfo->Get(vtkDataObject::SPACING()));
  output->SetExtent(piece);
  const vtkIdType nMine = static_cast<vtkIdType>(CountOf(piece));

  const std::vector<double> pieces =
    ranks.Gather(std::vector<double>(piece, piece + 6)); // 6 a process, in rank order
  for (vtkDataArray* map : maps)
  {
    vtkSmartPointer<vtkDataArray> values;
    if (IsCounts(map))
    {
      values = vtkSmartPointer<vtkUnsignedIntArray>::New();
      values->SetNumberOfTuples(nMine);
      Pieces(map, grid, layout, first, rate, pieces, ranks,
        static_cast<vtkTypeUInt32*>(values->GetVoidPointer(0)));
    }
    else
    {
      values = vtkSmartPointer<vtkFloatArray>::New();
      values->SetNumberOfTuples(nMine);
      Pieces(map, grid, layout, first, rate, pieces, ranks,
        static_cast<float*>(values->GetVoidPointer(0)));
    }
    values->SetName(map->GetName());
    output->GetPointData()->AddArray(values);
  }
  vtkPointData* pd = output->GetPointData();
  pd->SetActiveScalars(pd->GetArray(centerlinevote::names::Confidence)
      ? centerlinevote::names::Confidence
      : maps.front()->GetName());
  return 1;
}

//------------------------------------------------------------------------------
void vtkExtractAccumulationMaps::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VOI: " << this->VOI[0] << " " << this->VOI[1] << " " << this->VOI[2] << " "
     << this->VOI[3] << " " << this->VOI[4] << " " << this->VOI[5] << "\n";
  os << indent << "SampleRate: " << this->SampleRate[0] << " " << this->SampleRate[1] << " "
     << this->SampleRate[2] << "\n";
  os << indent << "MaximumNumberOfVoxels: " << this->MaximumNumberOfVoxels << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
}
