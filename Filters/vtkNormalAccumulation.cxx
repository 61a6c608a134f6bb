// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "vtkNormalAccumulation.h"

#include "Private/Geometry.h"
#include "Private/Pipeline/ImageProtocol.h"
#include "Private/Pipeline/InnerErrors.h"
#include "Private/Pipeline/Ranks.h"
#include "Private/Pipeline/Requests.h"
#include "Private/Rays/Counts.h"
#include "Private/Rays/Estimate.h"
#include "Private/Rays/RayCasting.h"
#include "Private/Rays/RaySamples.h"
#include "Private/Rays/VoxelGrid.h"
#include "Private/Rays/Walls.h"
#include "vtkDataArray.h"

#include "vtkAlgorithmOutput.h"
#include "vtkBitArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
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
#include <atomic>
#include <sstream>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkNormalAccumulation);

vtkCxxSetObjectMacro(vtkNormalAccumulation, Controller, vtkMultiProcessController);

namespace
{
// The default normal smoothing radius, as a share of the accumulation distance
// (about a quarter of the widest tube's radius): large enough for the fit to
// average vertex noise of 10% of the radius away, small enough to stay on one
// side of a tube. Chosen on the accuracy benchmark with the plane fit: 0.12, 0.15,
// 0.18, 0.21 passed 22/35 (subset), 56, 60, 58 of 70; not re-tuned for the quadric.
constexpr double DefaultSmoothingShare = 0.18;
// How far, in estimated ray lengths, a ray looks for the wall across wide space
// (meant for a neuron's cell body, several of its neurites' lengths across).
constexpr double WallReach = 8;

using centerlinevote::RaySamples;
using centerlinevote::VoxelGrid;
using centerlinevote::VoxelLayout;

// Whether a planned grid of `voxels` can be made: held whole within `limit`, or
// in blocks when its table of pages of blocks stays small (1/64 of the limit).
bool Accepted(const VoxelGrid& grid, double voxels, double limit)
{
  return std::isfinite(voxels) &&
    ((voxels <= limit && voxels < 4294967296.0) || VoxelLayout::CountPages(grid) <= limit / 64);
}

// What to set for a grid that is refused: the smallest VoxelSize (5% steps) that
// makes it acceptable, and a MaximumNumberOfVoxels that would. `h` is the voxel
// size in use, `named` says where it came from.
std::string GridAdvice(const double bounds[6], double h, const std::string& named, double dacc,
  double limit, const VoxelGrid& refused, double voxels)
{
  std::ostringstream advice;
  double larger = h;
  VoxelGrid grid;
  for (int k = 0; k < 1000; ++k)
  {
    larger *= 1.05;
    if (Accepted(grid, centerlinevote::PlanVoxelGrid(bounds, larger, dacc, grid), limit))
    {
      break;
    }
  }
  advice << "raise VoxelSize to at least " << larger << " (it is " << h << named << ")";
  const double needed = std::min(voxels, 64 * VoxelLayout::CountPages(refused));
  if (needed < static_cast<double>(VTK_ID_MAX))
  {
    advice << ", or MaximumNumberOfVoxels to at least " << static_cast<vtkIdType>(std::ceil(needed))
           << (needed < voxels ? " (the blocks the rays cross may need more)" : "");
  }
  advice << ". A shape of separate parts far apart: extract its parts first";
  return advice.str();
}

} // namespace

//------------------------------------------------------------------------------
vtkNormalAccumulation::vtkNormalAccumulation()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkNormalAccumulation::~vtkNormalAccumulation()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
double vtkNormalAccumulation::ResolveVoxelSize(double accumulationDistance) const
{
  return this->VoxelSize > 0 ? this->VoxelSize : accumulationDistance / 8.0;
}

//------------------------------------------------------------------------------
std::string vtkNormalAccumulation::VoxelSizeOrigin() const
{
  if (this->VoxelSize > 0)
  {
    return "";
  }
  return this->AccumulationDistance > 0 ? ", AccumulationDistance / 8"
                                        : ", the estimated AccumulationDistance / 8";
}

//------------------------------------------------------------------------------
const char* vtkNormalAccumulation::GetOrientationModeAsString() const
{
  switch (this->OrientationMode)
  {
    case INWARD:
      return "Inward";
    case OUTWARD:
      return "Outward";
    default:
      return "Automatic";
  }
}

//------------------------------------------------------------------------------
int vtkNormalAccumulation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkNormalAccumulation::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The grid follows the input's bounds, and the next image filters and ParaView's
  // image views need it now: bring the input up to date first, then plan the grid.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_INT, 1);
  const centerlinevote::Ranks ranks(this->Controller);
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  if (this->GetNumberOfInputConnections(0) > 0)
  {
    input = vtkPolyData::SafeDownCast(ranks.UpdateInput(this, 0));
  }
  std::string ignored; // RequestData reports the errors
  // Decided together: the processes below all take part in the same steps.
  const bool bad = ranks.Any(!centerlinevote::CheckPoints(input, ignored));
  if (bad || ranks.Sum(input ? input->GetNumberOfPoints() : vtkIdType(0)) == 0)
  {
    return 1;
  }
  const double dacc = this->ResolveAccumulationDistance(input, ignored);
  const double h = this->ResolveVoxelSize(dacc);
  VoxelGrid grid;
  double bounds[6];
  ranks.Bounds(input, bounds);
  const double voxels = dacc > 0 ? centerlinevote::PlanVoxelGrid(bounds, h, dacc, grid) : 0.0;
  if (dacc > 0 && Accepted(grid, voxels, static_cast<double>(this->MaximumNumberOfVoxels)))
  {
    const int extent[6] = { 0, grid.Dimensions[0] - 1, 0, grid.Dimensions[1] - 1, 0,
      grid.Dimensions[2] - 1 };
    const double spacing[3] = { h, h, h };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    outInfo->Set(vtkDataObject::ORIGIN(), grid.Origin, 3);
    outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkNormalAccumulation::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  centerlinevote::Ranks(this->Controller).RequestPiece(inputVector[0]->GetInformationObject(0));
  return 1;
}

//------------------------------------------------------------------------------
double vtkNormalAccumulation::ResolveAccumulationDistance(vtkPolyData* input, std::string& error)
{
  error.clear();
  if (this->AccumulationDistance > 0)
  {
    return this->AccumulationDistance;
  }
  // The estimate is a pass of its own: keep it while neither the input nor the
  // parameters change (RequestInformation and RequestData both need it).
  const bool kept = input == this->EstimatedFor && input &&
    this->EstimateTime > input->GetMTime() && this->EstimateTime > this->GetMTime();
  if (!centerlinevote::Ranks(this->Controller).Any(!kept)) // the estimate is collective
  {
    error = this->EstimateError;
    return this->Estimated;
  }
  this->Estimated =
    Estimate(input, this->EstimateError, this->Controller, &this->EstimatedFromWalls);
  this->EstimatedFor = input;
  this->EstimateTime.Modified();
  error = this->EstimateError;
  return this->Estimated;
}

//------------------------------------------------------------------------------
int vtkNormalAccumulation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->Initialize();
  this->EffectiveAccumulationDistance = 0;
  // Every decision below is taken together by the processes (each with a
  // piece of the surface), so that they all go through the same steps.
  const centerlinevote::Ranks ranks(this->Controller);
  if (ranks.Sum(input ? input->GetNumberOfPoints() : vtkIdType(0)) == 0)
  {
    return 1; // an empty input gives an empty image
  }

  // Points first: bounds, grid and estimate all need finite coordinates.
  std::string invalid;
  centerlinevote::CheckPoints(input, invalid);
  invalid = ranks.FirstError(invalid);
  if (!invalid.empty())
  {
    vtkErrorMacro(<< "Cannot cast rays: " << invalid << ".");
    return 0;
  }

  // A bare point cloud's normals are estimated from its points, with no side.
  if (this->OrientationMode != AUTOMATIC &&
    ranks.Any(input && input->GetNumberOfPoints() > 0 && !centerlinevote::HasOwnNormals(input)))
  {
    vtkErrorMacro("Cannot cast rays: the input is a point cloud without normals, whose normals "
                  "are estimated from the points with no side to them: OrientationMode "
      << this->GetOrientationModeAsString()
      << " needs normals in the input (point data 'Normals'); use the automatic "
         "orientation.");
    return 0;
  }

  std::string why;
  double dacc = this->ResolveAccumulationDistance(input, why);
  why = ranks.FirstError(why);
  if (this->AccumulationDistance == 0)
  {
    if (!why.empty())
    {
      vtkErrorMacro(<< why); // the input cannot give rays: say why, not "no estimate"
      return 0;
    }
    if (dacc == 0)
    {
      vtkErrorMacro("AccumulationDistance is not set and could not be estimated (no tube axis "
                    "found): set it, in the input's units, larger than the radius of the "
                    "widest tube.");
      return 0;
    }
  }
  this->EffectiveAccumulationDistance = dacc;
  const double h = this->ResolveVoxelSize(dacc);
  double bounds[6];
  ranks.Bounds(input, bounds);
  const double diagonal = centerlinevote::Diagonal(bounds);
  if (diagonal > 0 && dacc > 2 * diagonal && ranks.Rank() == 0)
  {
    vtkWarningMacro("AccumulationDistance (" << dacc
                                             << ") is more than twice the size of the whole "
                                                "input (bounding-box diagonal "
                                             << diagonal << "): is it in the input's units?");
  }

  // Plan the grid first so that one too large is refused before anything is built.
  // A grid within MaximumNumberOfVoxels is held whole; a larger one in blocks,
  // where rays go (see Accepted), and refused when those would be over the limit.
  // With several processes, always in blocks: each process holds the blocks its
  // own rays cross, not the whole grid (a grid within the limit is not refused,
  // as on one process).
  VoxelGrid grid;
  const double voxels = centerlinevote::PlanVoxelGrid(bounds, h, dacc, grid);
  const double limit = static_cast<double>(this->MaximumNumberOfVoxels);
  // (Whole, a voxel's place is its id, which the votes' keys hold in 32 bits.)
  const bool overLimit = voxels > limit || voxels >= 4294967296.0;
  const bool inBlocks = overLimit || ranks.Parallel();
  if (!Accepted(grid, voxels, limit))
  {
    std::ostringstream msg;
    msg << "The accumulation grid would be " << grid.Dimensions[0] << " x " << grid.Dimensions[1]
        << " x " << grid.Dimensions[2] << " = " << voxels << " voxels at VoxelSize " << h
        << ", more than can be held in blocks under MaximumNumberOfVoxels ("
        << this->MaximumNumberOfVoxels
        << "): " << GridAdvice(bounds, h, this->VoxelSizeOrigin(), dacc, limit, grid, voxels)
        << ".";
    vtkErrorMacro(<< msg.str());
    return 0;
  }

  RaySamples samples;
  std::string error;
  // Rays are indexed by 32 bits downstream; the guard keeps them in range.
  const vtkIdType maximumRays = (vtkIdType(1) << 31) - 1;
  const double smoothing = this->SmoothNormals
    ? (this->NormalSmoothingRadius > 0 ? this->NormalSmoothingRadius : DefaultSmoothingShare * dacc)
    : 0.0;
  // Progress: samples and normals to 0.3, then the passes over the rays.
  const bool alone = !ranks.Parallel();
  using centerlinevote::StageProgress;

  // In blocks, the marking stops once the blocks would hold more than the guard
  // allows; on a surface, a probe of one ray per block face area (no normal
  // fitting) is marked first, so that a grid far over it is refused before the
  // samples are made (a point cloud's points are its samples: no probe).
  const vtkIdType maximumBlocks = this->MaximumNumberOfVoxels / VoxelLayout::BlockVoxels;
  // `nBlocks`: the blocks all processes hold together (the guard is on the whole
  // grid's, whatever the number of processes); `share`: of the rays, those walked
  // before the marking stopped.
  const auto tooManyBlocks = [&](vtkIdType nBlocks, double share)
  {
    if (nBlocks <= maximumBlocks)
    {
      return false;
    }
    // (The marking stopped at the guard: the blocks held are at least these, and
    // all the rays would hold about held / share, voxels falling as h^3.)
    const double held = static_cast<double>(nBlocks) * VoxelLayout::BlockVoxels;
    const double all = held / std::max(share, 1e-9);
    vtkErrorMacro("The accumulation grid ("
      << grid.Dimensions[0] << " x " << grid.Dimensions[1] << " x " << grid.Dimensions[2]
      << " voxels at VoxelSize " << h << ") is held in blocks where rays go, but they would "
      << "hold more than " << static_cast<vtkIdType>(held)
      << " voxels, more than MaximumNumberOfVoxels (" << this->MaximumNumberOfVoxels
      << "): raise VoxelSize to about "
      << h * 1.05 * std::cbrt(all / static_cast<double>(this->MaximumNumberOfVoxels)) << " (it is "
      << h << this->VoxelSizeOrigin()
      << "; the voxels held fall as its cube), or MaximumNumberOfVoxels to more than "
      << static_cast<vtkIdType>(held) << ".");
    return true;
  };
  if (overLimit && ranks.Any(input->GetNumberOfPolys() + input->GetNumberOfStrips() > 0))
  {
    RaySamples probe;
    VoxelLayout shape;
    shape.Shape(grid);
    std::vector<vtkIdType> blocks;
    vtkIdType walked = 0;
    constexpr double oneRayPerBlockFace = 1.0 / (1 << (2 * VoxelLayout::Shift));
    if (centerlinevote::BuildRaySamples(
          input, grid, oneRayPerBlockFace, 0, maximumRays, probe, error, ranks))
    {
      centerlinevote::MarkBlocks(
        grid, shape, probe, dacc, nullptr, maximumBlocks, blocks, StageProgress(), &walked);
    }
    error.clear(); // the samples will say it again
    const vtkIdType nBlocks = ranks.CountDistinct(blocks);
    const double share = static_cast<double>(ranks.Sum(walked)) /
      static_cast<double>(std::max<vtkIdType>(1, ranks.Sum(probe.GetNumberOfSamples())));
    if (tooManyBlocks(nBlocks, share))
    {
      return 0;
    }
  }
  centerlinevote::BuildRaySamples(input, grid, this->SamplingDensity, smoothing, maximumRays,
    samples, error, ranks, StageProgress(this, 0, 0.3, alone));
  error = ranks.FirstError(error);
  if (ranks.Any(centerlinevote::AbortRequested(this)))
  {
    return 1; // stopped: the output stays empty
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< "Cannot cast rays: " << error << ".");
    return 0;
  }
  if (ranks.Sum(samples.GetNumberOfSamples()) == 0)
  {
    // Said by a process that has points (the others have nothing to say).
    std::ostringstream why;
    const vtkIdType points = input ? input->GetNumberOfPoints() : 0;
    if (points > 0 && samples.FromPointCloud)
    {
      why << "Cannot cast rays: none of the " << points
          << " points has a usable (non-zero, finite) normal.";
    }
    else if (points > 0 && samples.SurfaceArea > 0)
    {
      why << "Cannot cast rays: the surface (area " << samples.SurfaceArea
          << ") is too small for voxels of " << h << " (no ray at SamplingDensity "
          << this->SamplingDensity << "): lower VoxelSize (it is " << h << this->VoxelSizeOrigin()
          << ") to at most " << std::sqrt(samples.SurfaceArea * this->SamplingDensity / 1000)
          << ", for a thousand rays.";
    }
    else if (points > 0)
    {
      why << "Cannot cast rays: the input's faces have no area (degenerate faces, or all "
             "points at one place).";
    }
    vtkErrorMacro(<< ranks.FirstError(why.str()));
    return 0;
  }
  const vtkIdType skipped = ranks.Sum(samples.Skipped);
  if (skipped > 0 && ranks.Rank() == 0)
  {
    vtkWarningMacro(<< skipped << (samples.FromPointCloud ? " points" : " faces")
                    << " were skipped for a zero or non-finite normal.");
  }
  this->UpdateProgress(0.3);

  // On a closed surface, with the ray length estimated from its walls, a ray that
  // meets no wall within that length goes on across space as wide as it is long
  // (a cavity, or open space between two parts: Walls.h), within WallReach lengths.
  const bool ownLengths = this->AccumulationDistance == 0 && this->EstimatedFromWalls;
  if (ownLengths)
  {
    centerlinevote::WallMap walls;
    centerlinevote::BuildWallMap(grid, samples, ranks, walls);
    centerlinevote::CrossCavities(
      grid, walls, dacc, WallReach * dacc, samples, StageProgress(this, 0.3, 0.35, alone));
    if (ranks.Any(centerlinevote::AbortRequested(this)))
    {
      return 1;
    }
  }

  const vtkIdType nRays = samples.GetNumberOfSamples();
  std::vector<char> alongNormal(nRays, this->OrientationMode == INWARD ? 1 : 0);
  VoxelLayout layout;
  if (!inBlocks)
  {
    layout.Whole(grid);
  }
  else
  {
    layout.Shape(grid);
    std::vector<vtkIdType> blocks;
    vtkIdType walked = 0;
    centerlinevote::MarkBlocks(grid, layout, samples, dacc,
      this->OrientationMode == AUTOMATIC ? nullptr : &alongNormal,
      overLimit ? maximumBlocks : std::numeric_limits<vtkIdType>::max(), blocks,
      StageProgress(this, ownLengths ? 0.35 : 0.3, 0.4, alone), &walked);
    if (ranks.Any(centerlinevote::AbortRequested(this)))
    {
      return 1;
    }
    if (overLimit &&
      tooManyBlocks(ranks.CountDistinct(blocks),
        static_cast<double>(ranks.Sum(walked)) / static_cast<double>(ranks.Sum(nRays))))
    {
      return 0;
    }
    layout.Blocks(grid, blocks.data(), static_cast<vtkIdType>(blocks.size())); // this process's
  }
  const vtkIdType nValues = layout.NumberOfValues;
  vtkNew<vtkUnsignedIntArray> counts;
  counts->SetName(centerlinevote::names::Accumulation);
  counts->SetNumberOfTuples(nValues);
  counts->FillValue(0);
  // Each process counted its own rays: the counts of the blocks it holds summed
  // with those of the processes that hold them too (so that each of its rays
  // meets the counts of all rays, as on one process).
  // (A grid held whole is one process's: nothing to add.)
  const auto addUp = [&]()
  {
    if (layout.InBlocks)
    {
      ranks.SumShared(layout.BlockOfSlot, counts->GetPointer(0), VoxelLayout::BlockVoxels);
    }
  };

  if (this->OrientationMode == AUTOMATIC)
  {
    centerlinevote::AccumulateRays(grid, layout, samples, dacc, nullptr, counts->GetPointer(0),
      StageProgress(this, 0.4, 0.6, alone));
    addUp();
    if (ranks.Any(centerlinevote::AbortRequested(this)))
    {
      return 1; // stopped: the output stays empty
    }
    centerlinevote::ChooseDirections(grid, layout, samples, dacc, counts->GetPointer(0),
      alongNormal, StageProgress(this, 0.6, 0.75, alone));
    counts->FillValue(0);
    if (ranks.Any(centerlinevote::AbortRequested(this)))
    {
      return 1;
    }
  }
  centerlinevote::AccumulateRays(grid, layout, samples, dacc, &alongNormal, counts->GetPointer(0),
    StageProgress(this, this->OrientationMode == AUTOMATIC ? 0.75 : 0.4, 0.95, alone));
  addUp();
  if (ranks.Any(centerlinevote::AbortRequested(this)))
  {
    return 1;
  }
  // The blocks the rays cross only the way they were not cast (the automatic
  // orientation walks both) hold nothing: not held (a quarter of a neuron's
  // maps). Each process drops the same of the blocks it shares: their sums agree.
  counts->SetNumberOfTuples(layout.DropEmptyBlocks(grid, counts->GetPointer(0)));
  counts->Squeeze();
  this->UpdateProgress(0.95);

  output->SetExtent(
    0, grid.Dimensions[0] - 1, 0, grid.Dimensions[1] - 1, 0, grid.Dimensions[2] - 1);
  output->SetOrigin(grid.Origin);
  output->SetSpacing(h, h, h);
  centerlinevote::WriteAccumulation(
    output, layout, counts, samples, alongNormal, dacc, this->SamplingDensity, smoothing, input);
  return 1;
}

//------------------------------------------------------------------------------
double vtkNormalAccumulation::EstimateAccumulationDistance(vtkPolyData* surface)
{
  std::string ignored;
  return Estimate(surface, ignored, vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
double vtkNormalAccumulation::Estimate(
  vtkPolyData* surface, std::string& error, vtkMultiProcessController* controller, bool* fromWalls)
{
  return centerlinevote::EstimateAccumulationDistance(surface, error, controller, fromWalls);
}

//------------------------------------------------------------------------------
void vtkNormalAccumulation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "AccumulationDistance: " << this->AccumulationDistance << "\n";
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
  os << indent << "EffectiveAccumulationDistance: " << this->EffectiveAccumulationDistance << "\n";
  os << indent << "SamplingDensity: " << this->SamplingDensity << "\n";
  os << indent << "SmoothNormals: " << this->SmoothNormals << "\n";
  os << indent << "NormalSmoothingRadius: " << this->NormalSmoothingRadius << "\n";
  os << indent << "OrientationMode: " << this->GetOrientationModeAsString() << "\n";
  os << indent << "MaximumNumberOfVoxels: " << this->MaximumNumberOfVoxels << "\n";
}
