// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Rays/Estimate.h"

#include "Private/Geometry.h"
#include "Private/Pipeline/InnerErrors.h"
#include "Private/Pipeline/Ranks.h"
#include "Private/Rays/RayCasting.h"
#include "Private/Rays/Votes.h"
#include "Private/Rays/VoxelGrid.h"

#include "vtkImageData.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkNormalAccumulation.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

namespace centerlinevote
{
double EstimateAccumulationDistance(
  vtkPolyData* surface, std::string& error, vtkMultiProcessController* controller)
{
  const Ranks ranks(controller);
  if (ranks.Sum(surface ? surface->GetNumberOfPoints() : vtkIdType(0)) == 0)
  {
    return 0;
  }
  double bounds[6];
  ranks.Bounds(surface, bounds);
  const double diagonal = Diagonal(bounds);
  if (!(diagonal > 0) || !std::isfinite(diagonal))
  {
    error = "Cannot cast rays: the input's faces have no area (all points at one place).";
    return 0;
  }
  vtkNew<vtkPolyData> copy;
  if (surface)
  {
    copy->ShallowCopy(surface);
  }
  vtkNew<vtkNormalAccumulation> accumulate;
  accumulate->SetController(controller);
  accumulate->SetInputData(copy);
  accumulate->SetAccumulationDistance(diagonal / 4);
  accumulate->SetVoxelSize(diagonal / 128);
  // Its rays are much longer than the tubes are wide: smooth over one voxel only,
  // not a share of the ray length (that would span whole tubes).
  accumulate->SetNormalSmoothingRadius(diagonal / 128);
  InnerErrors errors;
  errors.Watch(accumulate);
  accumulate->Update();
  error = errors.Messages;
  vtkImageData* image = accumulate->GetOutput();
  if (image->GetNumberOfPoints() == 0)
  {
    if (error.find("too small for voxels") != std::string::npos)
    {
      std::ostringstream why;
      why << "AccumulationDistance could not be estimated: the input's faces are too small for "
          << "its extent (bounding-box diagonal " << diagonal
          << ": separate parts far apart, or thin tubes over a large extent). Set "
          << "AccumulationDistance, in the input's units, larger than the widest tube's radius.";
      error = why.str();
    }
    return 0;
  }
  // The coarse vote, as vtkAccumulationConfidence would cast it (with its default
  // minimum count, 2): the radius of the confident voxels.
  RayCasting casting;
  std::string voteError;
  PrepareRayCasting(image, copy, casting, voteError, ranks);
  voteError = ranks.FirstError(voteError);
  if (!voteError.empty())
  {
    error += "Cannot vote: " + voteError + ".";
    return 0;
  }
  casting.MinimumCount = 2;
  std::vector<vtkTypeUInt64> keys = FindVotes(casting);
  const std::vector<Tally> tallies = TallyVotes(casting, keys, ranks);
  const VoxelLayout& layout = casting.Layout;
  std::vector<float> confidence(layout.NumberOfValues), radius(layout.NumberOfValues);
  VoteMaps(casting, tallies, confidence.data(), radius.data());
  std::vector<std::pair<double, double>> votes; // (radius, votes)
  double total = 0;
  for (vtkIdType v = 0; v < layout.NumberOfValues; ++v) // held values: 0 elsewhere
  {
    const double c = confidence[v];
    if (c >= 0.5)
    {
      const double w = c * static_cast<double>(casting.Counts[v]);
      votes.emplace_back(static_cast<double>(radius[v]), w);
      total += w;
    }
  }
  if (votes.empty() || !(total > 0))
  {
    return 0;
  }
  std::sort(votes.begin(), votes.end());
  double running = 0;
  for (const auto& [r, w] : votes)
  {
    running += w;
    if (running >= 0.9 * total)
    {
      return 1.5 * r;
    }
  }
  return 1.5 * votes.back().first;
}

} // namespace centerlinevote
