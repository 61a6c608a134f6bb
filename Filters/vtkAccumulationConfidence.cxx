// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "vtkAccumulationConfidence.h"

#include "Private/Pipeline/Ranks.h"
#include "Private/Pipeline/ImageProtocol.h"
#include "Private/Pipeline/Requests.h"
#include "Private/Rays/RayCasting.h"
#include "Private/Rays/RaySamples.h"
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
using centerlinevote::RaySamples;
using centerlinevote::VoxelGrid;
using centerlinevote::WalkRay;
namespace names = centerlinevote::names;

constexpr vtkTypeUInt64 NoVote = std::numeric_limits<vtkTypeUInt64>::max();

// Each ray finds the voxel of largest accumulation on it and writes its vote as a key (voxel << 32 | ray): no shared writes, and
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

// The votes of one voxel: how many, and the sum of the voters' distances.
struct Tally
{
  vtkIdType Voxel;
  vtkIdType Votes;
  double Distance;
};

// Turns each run of keys of one voxel (sorted keys: runs start where the voxel
// changes) into its tally; sums run over the voters in ray order.
std::vector<Tally> TallyVotes(const VoxelGrid& grid, const RaySamples& samples,
  const std::vector<vtkTypeUInt64>& keys)
{
  const vtkIdType n = static_cast<vtkIdType>(
    std::lower_bound(keys.begin(), keys.end(), NoVote) - keys.begin());
  std::vector<vtkIdType> starts;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (i == 0 || (keys[i - 1] >> 32) != (keys[i] >> 32))
    {
      starts.push_back(i);
    }
  }
  starts.push_back(n);
  std::vector<Tally> tallies(starts.size() - 1);
  vtkSMPTools::For(0, static_cast<vtkIdType>(tallies.size()), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType r = begin; r < end; ++r)
    {
      const vtkIdType v = static_cast<vtkIdType>(keys[starts[r]] >> 32);
      double c[3];
      grid.Centre(v, c);
      double sum = 0;
      for (vtkIdType j = starts[r]; j < starts[r + 1]; ++j)
      {
        const double* o = &samples.Origins[3 * (keys[j] & 0xffffffffu)];
        sum += std::sqrt((c[0] - o[0]) * (c[0] - o[0]) + (c[1] - o[1]) * (c[1] - o[1]) +
          (c[2] - o[2]) * (c[2] - o[2]));
      }
      tallies[r] = { v, starts[r + 1] - starts[r], sum };
    }
  });
  return tallies;
}

// The tallies of all processes (each voted with its own rays) added up, voxel
// by voxel, in rank order.
std::vector<Tally> MergeTallies(const std::vector<Tally>& mine, const centerlinevote::Ranks& ranks)
{
  if (!ranks.Parallel())
  {
    return mine;
  }
  std::vector<double> flat;
  flat.reserve(3 * mine.size());
  for (const Tally& t : mine)
  {
    flat.insert(flat.end(), { static_cast<double>(t.Voxel), static_cast<double>(t.Votes), t.Distance });
  }
  const std::vector<double> all = ranks.Gather(flat);
  std::vector<Tally> tallies(all.size() / 3);
  for (size_t k = 0; k < tallies.size(); ++k)
  {
    tallies[k] = { static_cast<vtkIdType>(all[3 * k]), static_cast<vtkIdType>(all[3 * k + 1]), all[3 * k + 2] };
  }
  std::stable_sort(tallies.begin(), tallies.end(), [](const Tally& a, const Tally& b) { return a.Voxel < b.Voxel; });
  std::vector<Tally> merged;
  for (const Tally& t : tallies)
  {
    if (!merged.empty() && merged.back().Voxel == t.Voxel)
    {
      merged.back().Votes += t.Votes;
      merged.back().Distance += t.Distance;
    }
    else
    {
      merged.push_back(t);
    }
  }
  return merged;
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
  vtkDataObject::SetPointDataActiveScalarInfo(
    outputVector->GetInformationObject(0), VTK_FLOAT, 1);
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
  const VoxelGrid& grid = casting.Grid;
  const RaySamples& samples = casting.Samples;
  const vtkTypeUInt32* counts = casting.Counts;
  const centerlinevote::VoxelLayout& layout = casting.Layout;
  const vtkIdType nValues = layout.NumberOfValues;
  const vtkIdType nRays = samples.GetNumberOfSamples();
  this->UpdateProgress(0.1);

  std::vector<vtkTypeUInt64> keys(nRays);
  vtkSMPTools::For(0, nRays, FindVotes{ casting, keys });
  this->UpdateProgress(0.5);
  if (ranks.Any(centerlinevote::AbortRequested(this)))
  {
    return 1;
  }
  vtkSMPTools::Sort(keys.begin(), keys.end());
  const std::vector<Tally> tallies = MergeTallies(TallyVotes(grid, samples, keys), ranks);
  std::vector<vtkTypeUInt64>().swap(keys);
  this->UpdateProgress(0.7);

  vtkNew<vtkFloatArray> confidence;
  confidence->SetName(names::Confidence);
  confidence->SetNumberOfTuples(nValues);
  confidence->FillValue(0.f);
  vtkNew<vtkFloatArray> radius;
  radius->SetName(names::Radius);
  radius->SetNumberOfTuples(nValues);
  radius->FillValue(0.f);
  float* c = confidence->GetPointer(0);
  float* r = radius->GetPointer(0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(tallies.size()), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType k = begin; k < end; ++k)
    {
      const Tally& t = tallies[k];
      const vtkIdType at = layout.Index(t.Voxel); // held: a ray voted there, it crossed it
      c[at] = static_cast<float>(static_cast<double>(t.Votes) / counts[at]);
      r[at] = static_cast<float>(t.Distance / t.Votes);
    }
  });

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
