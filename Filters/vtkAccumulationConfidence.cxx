// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "vtkAccumulationConfidence.h"

#include "Private/vtkCenterlineVoteRays.h"

#include "vtkBitArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedIntArray.h"

#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkAccumulationConfidence);
vtkCxxSetObjectMacro(vtkAccumulationConfidence, Controller, vtkMultiProcessController);

namespace
{
using centerlinevote::RaySamples;
using centerlinevote::VoxelGrid;
using centerlinevote::WalkRay;
namespace names = centerlinevote::names;

constexpr vtkTypeUInt64 NoVote = std::numeric_limits<vtkTypeUInt64>::max();

// Each ray finds the voxel of largest accumulation on it (the first on a tie) and
// writes its vote as a key (voxel << 32 | ray): no shared writes, and sorting the
// keys groups the votes of a voxel in an order that does not depend on threads.
// Each ray writes its vote as a key (voxel << 32 | ray): no shared writes, and
// sorting the keys groups the votes of a voxel in an order that does not depend
// on the number of threads.
struct FindVotes
{
  const centerlinevote::RayCasting& Casting;
  std::vector<vtkTypeUInt64>& Keys;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    thread_local std::vector<vtkIdType> visited;
    for (vtkIdType s = begin; s < end; ++s)
    {
      const vtkIdType winner = this->Casting.Vote(s, visited);
      this->Keys[s] = winner >= 0
        ? (static_cast<vtkTypeUInt64>(winner) << 32) | static_cast<vtkTypeUInt64>(s)
        : NoVote;
    }
  }
};

// Turns each run of keys of one voxel into its confidence and mean voter distance.
struct TallyVotes
{
  const VoxelGrid& Grid;
  const RaySamples& Samples;
  const vtkTypeUInt32* Counts;
  const std::vector<vtkTypeUInt64>& Keys;
  float* Confidence;
  float* Radius;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    const vtkIdType n = static_cast<vtkIdType>(this->Keys.size());
    const vtkIdType nx = this->Grid.Dimensions[0];
    const vtkIdType nxy = nx * this->Grid.Dimensions[1];
    for (vtkIdType i = begin; i < end; ++i)
    {
      const vtkTypeUInt64 key = this->Keys[i];
      if (key == NoVote)
      {
        return; // sorted last
      }
      const vtkTypeUInt64 voxel = key >> 32;
      if (i > 0 && (this->Keys[i - 1] >> 32) == voxel)
      {
        continue; // not the start of a run: the thread owning the start tallies it
      }
      const vtkIdType v = static_cast<vtkIdType>(voxel);
      const double c[3] = { this->Grid.Origin[0] + this->Grid.Spacing * (v % nx),
        this->Grid.Origin[1] + this->Grid.Spacing * ((v / nx) % this->Grid.Dimensions[1]),
        this->Grid.Origin[2] + this->Grid.Spacing * (v / nxy) };
      double sum = 0;
      vtkIdType votes = 0;
      for (vtkIdType j = i; j < n && (this->Keys[j] >> 32) == voxel; ++j, ++votes)
      {
        const double* o = &this->Samples.Origins[3 * (this->Keys[j] & 0xffffffffu)];
        sum += std::sqrt((c[0] - o[0]) * (c[0] - o[0]) + (c[1] - o[1]) * (c[1] - o[1]) +
          (c[2] - o[2]) * (c[2] - o[2]));
      }
      this->Confidence[v] = static_cast<float>(static_cast<double>(votes) / this->Counts[v]);
      this->Radius[v] = static_cast<float>(sum / votes);
    }
  }
};

} // namespace

//------------------------------------------------------------------------------
vtkAccumulationConfidence::vtkAccumulationConfidence()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
  this->SetNumberOfInputPorts(2);
}

vtkAccumulationConfidence::~vtkAccumulationConfidence()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
int vtkAccumulationConfidence::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkAccumulationConfidence::RequestInformation(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Superclass::RequestInformation(request, inputVector, outputVector);
  vtkDataObject::SetPointDataActiveScalarInfo(
    outputVector->GetInformationObject(0), VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkAccumulationConfidence::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  centerlinevote::RequestWholeImage(inputVector);
  return 1;
}

//------------------------------------------------------------------------------
int vtkAccumulationConfidence::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(inputVector[0], 0);
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[1], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->Initialize();
  if (!image || image->GetNumberOfPoints() == 0)
  {
    return 1; // an empty accumulation gives an empty image
  }
  if (!surface)
  {
    vtkErrorMacro("No surface on input port 1: connect the surface the accumulation was "
                  "computed from.");
    return 0;
  }

  centerlinevote::RayCasting casting;
  std::string error;
  if (!centerlinevote::PrepareRayCasting(image, surface, casting, error))
  {
    vtkErrorMacro(<< "Cannot vote: " << error << ".");
    return 0;
  }
  casting.MinimumCount = static_cast<vtkTypeUInt32>(this->MinimumAccumulation);
  const VoxelGrid& grid = casting.Grid;
  const RaySamples& samples = casting.Samples;
  const vtkTypeUInt32* counts = casting.Counts;
  const vtkIdType nVoxels = grid.GetNumberOfVoxels();
  const vtkIdType nRays = samples.GetNumberOfSamples();
  this->UpdateProgress(0.1);

  std::vector<vtkTypeUInt64> keys(nRays);
  vtkSMPTools::For(0, nRays, FindVotes{ casting, keys });
  this->UpdateProgress(0.5);
  if (centerlinevote::AbortRequested(this))
  {
    return 1;
  }
  vtkSMPTools::Sort(keys.begin(), keys.end());
  this->UpdateProgress(0.7);

  vtkNew<vtkFloatArray> confidence;
  confidence->SetName(names::Confidence);
  confidence->SetNumberOfTuples(nVoxels);
  confidence->FillValue(0.f);
  vtkNew<vtkFloatArray> radius;
  radius->SetName(names::Radius);
  radius->SetNumberOfTuples(nVoxels);
  radius->FillValue(0.f);
  vtkSMPTools::For(0, nRays,
    TallyVotes{ grid, samples, counts, keys, confidence->GetPointer(0), radius->GetPointer(0) });

  output->CopyStructure(image);
  output->GetPointData()->PassData(image->GetPointData());
  output->GetFieldData()->PassData(image->GetFieldData());
  // The graph filter casts the same rays again to place its vertices.
  vtkNew<vtkDoubleArray> minimum;
  minimum->SetName(names::MinimumAccumulation);
  minimum->SetNumberOfTuples(1);
  minimum->SetValue(0, this->MinimumAccumulation);
  output->GetFieldData()->AddArray(minimum);
  output->GetPointData()->AddArray(radius);
  // Add, then activate: SetScalars would replace the passed Accumulation array.
  output->GetPointData()->AddArray(confidence);
  output->GetPointData()->SetActiveScalars(names::Confidence);
  return 1;
}

//------------------------------------------------------------------------------
void vtkAccumulationConfidence::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "MinimumAccumulation: " << this->MinimumAccumulation << "\n";
}
