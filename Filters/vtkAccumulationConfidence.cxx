// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "vtkAccumulationConfidence.h"

#include "Private/Pipeline/ImageProtocol.h"
#include "Private/Pipeline/Ranks.h"
#include "Private/Pipeline/Requests.h"
#include "Private/Rays/RayCasting.h"
#include "Private/Rays/RaySamples.h"
#include "Private/Rays/Votes.h"
#include "Private/Rays/VoxelGrid.h"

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

#include <algorithm>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkAccumulationConfidence);
vtkCxxSetObjectMacro(vtkAccumulationConfidence, Controller, vtkMultiProcessController);

namespace
{
namespace names = centerlinevote::names;

// How much more the rays meet where they vote than where they start: the mean count
// at the votes over the mean count at the rays' first voxels; -1 without votes.
// Rays cast towards the axes meet there: 5 to 50 times on the accuracy benchmark's
// shapes, noisy ones included. Rays cast the wrong way (a forced OrientationMode
// on normals that point the other way) meet only near the surface: 1.2 to 1.5
// times on clean meshes. From each process's own rays' votes (`keys`), then
// added up. Collective.
double VoteRise(const centerlinevote::RayCasting& casting, const std::vector<vtkTypeUInt64>& keys,
  const centerlinevote::Ranks& ranks)
{
  double sums[4] = { 0, 0, 0, 0 }; // votes, the counts there; rays, the counts where they start
  for (const vtkTypeUInt64 key : keys)
  {
    if (key != centerlinevote::NoVote)
    {
      sums[0] += 1;
      sums[1] += casting.Counts[key >> 32]; // (the key holds where the maps hold the voxel)
    }
  }
  const centerlinevote::VoxelGrid& grid = casting.Grid;
  const vtkIdType nRays = casting.Samples.GetNumberOfSamples();
  for (vtkIdType r = 0; r < nRays; ++r)
  {
    int c[3];
    const vtkIdType at = grid.VoxelOf(casting.Samples.Origins.Point(r).data(), c)
      ? casting.Layout.Index(grid.Id(c[0], c[1], c[2]))
      : -1;
    sums[2] += 1;
    sums[3] += at < 0 ? 0.0 : casting.Counts[at];
  }
  ranks.Sum(sums, 4);
  if (!(sums[0] > 0) || !(sums[3] > 0))
  {
    return -1;
  }
  return (sums[1] / sums[0]) / (sums[3] / sums[2]);
}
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
  vtkDataObject::SetPointDataActiveScalarInfo(outputVector->GetInformationObject(0), VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkAccumulationConfidence::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  centerlinevote::RequestWholeImage(inputVector);
  centerlinevote::Ranks(this->Controller).RequestPiece(inputVector[1]->GetInformationObject(0));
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

  const centerlinevote::Ranks ranks(this->Controller);
  centerlinevote::RayCasting casting;
  std::string error;
  centerlinevote::PrepareRayCasting(image, surface, casting, error, ranks);
  error = ranks.FirstError(error);
  if (!error.empty())
  {
    vtkErrorMacro(<< "Cannot vote: " << error << ".");
    return 0;
  }
  casting.MinimumCount = static_cast<vtkTypeUInt32>(this->MinimumAccumulation);
  const centerlinevote::VoxelLayout& layout = casting.Layout;
  this->UpdateProgress(0.1);

  std::vector<vtkTypeUInt64> keys = centerlinevote::FindVotes(
    casting, centerlinevote::StageProgress(this, 0.1, 0.5, !ranks.Parallel()));
  this->UpdateProgress(0.5);
  if (ranks.Any(centerlinevote::AbortRequested(this)))
  {
    return 1;
  }
  const std::vector<centerlinevote::Tally> tallies =
    centerlinevote::TallyVotes(casting, keys, ranks);
  const double rise = VoteRise(casting, keys, ranks);
  std::vector<vtkTypeUInt64>().swap(keys);
  this->UpdateProgress(0.7);
  if (ranks.Rank() == 0 && rise >= 0 && rise < 2)
  {
    vtkWarningMacro("The rays hardly meet: where they vote, "
      << rise
      << " times as many rays cross as where they start (tubes give 5 or more). The normals "
         "may point the other way: if OrientationMode is Inward or Outward, try the other one "
         "or Automatic; or AccumulationDistance ("
      << casting.Length << ") may be shorter than the tubes' radius.");
  }

  vtkNew<vtkFloatArray> confidence;
  confidence->SetName(names::Confidence);
  confidence->SetNumberOfTuples(layout.NumberOfValues);
  vtkNew<vtkFloatArray> radius;
  radius->SetName(names::Radius);
  radius->SetNumberOfTuples(layout.NumberOfValues);
  centerlinevote::VoteMaps(casting, tallies, confidence->GetPointer(0), radius->GetPointer(0));

  output->CopyStructure(image);
  output->GetPointData()->PassData(image->GetPointData());
  output->GetFieldData()->PassData(image->GetFieldData());
  // The graph filter casts the same rays again to place its vertices.
  centerlinevote::WriteMinimumAccumulation(output, this->MinimumAccumulation);
  // Added, then activated: SetScalars would replace the passed Accumulation array.
  centerlinevote::AddMap(output, radius, layout, false);
  centerlinevote::AddMap(output, confidence, layout, true);
  return 1;
}

//------------------------------------------------------------------------------
void vtkAccumulationConfidence::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "MinimumAccumulation: " << this->MinimumAccumulation << "\n";
}
