// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "vtkGeodesicCenterlineGraph.h"

// The stages, one a file, in the order RequestData runs them.
#include "Private/Graph/Bands.h"         // 5, 6
#include "Private/Graph/ConfidentSet.h"  // 1, 2
#include "Private/Graph/FastMarching.h"  // 4
#include "Private/Graph/GraphPolyData.h" // the output
#include "Private/Graph/JoinGaps.h"
#include "Private/Graph/MergeJunctions.h"
#include "Private/Graph/PlaceJunctions.h"
#include "Private/Graph/PlaceOnRays.h"
#include "Private/Graph/PruneSpurs.h"
#include "Private/Graph/Rims.h"
#include "Private/Graph/Scales.h"
#include "Private/Graph/Seeds.h" // 3
#include "Private/Graph/SmoothBranches.h"
#include "Private/Graph/TraceBranches.h" // 7
#include "Private/Graph/TrimTips.h"      // repairs and placements

#include "Private/Pipeline/ImageProtocol.h"
#include "Private/Pipeline/Ranks.h"
#include "Private/Pipeline/Requests.h"
#include "Private/Rays/FaceLocator.h"
#include "Private/Rays/RayCasting.h"
#include "Private/Rays/RaySamples.h"
#include "Private/Rays/VoxelGrid.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkGenericCell.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{
namespace graph = centerlinevote::graph;
namespace names = centerlinevote::names;

} // namespace

vtkStandardNewMacro(vtkGeodesicCenterlineGraph);
vtkCxxSetObjectMacro(vtkGeodesicCenterlineGraph, Controller, vtkMultiProcessController);

//------------------------------------------------------------------------------
vtkGeodesicCenterlineGraph::vtkGeodesicCenterlineGraph()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
  this->SetNumberOfInputPorts(2);
}

vtkGeodesicCenterlineGraph::~vtkGeodesicCenterlineGraph()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
int vtkGeodesicCenterlineGraph::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkGeodesicCenterlineGraph::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  centerlinevote::RequestWholeImage(inputVector);
  centerlinevote::Ranks(this->Controller).RequestPiece(inputVector[1]->GetInformationObject(0));
  return 1;
}

//------------------------------------------------------------------------------
int vtkGeodesicCenterlineGraph::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(inputVector[0], 0);
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  // With several processes, each holds the blocks of the maps its own rays
  // cross (with the values of all rays there): they share the confident voxels
  // and the maps' values on their dilation (a thin set), so that all make the
  // same graph; they add up the sums of their own rays to place its vertices,
  // and process 0 hands it out.
  const centerlinevote::Ranks ranks(this->Controller);
  if (!image || image->GetNumberOfPoints() == 0)
  {
    return 1;
  }
  graph::Maps maps;
  std::string error;
  if (!centerlinevote::ReadLayout(image, maps.Grid, maps.Layout, error))
  {
    vtkErrorMacro(<< "Cannot make a graph: " << error << ".");
    return 0;
  }
  maps.Confidence = centerlinevote::FindMap(image, names::Confidence, maps.Layout);
  maps.Accumulation = centerlinevote::FindMap(image, names::Accumulation, maps.Layout);
  maps.Radius = centerlinevote::FindMap(image, names::Radius, maps.Layout);
  if (!maps.Confidence || !maps.Accumulation || !maps.Radius)
  {
    vtkErrorMacro("The input image needs the point-data arrays '"
      << names::Confidence << "', '" << names::Accumulation << "' and '" << names::Radius
      << "': connect the output of vtkAccumulationConfidence.");
    return 0;
  }
  const graph::Scales scales =
    graph::Scales::Of(maps.Grid.Spacing, this->DilationRadius, this->GeodesicStep);

  // 1. The confident voxels (of all processes).
  std::vector<vtkIdType> confident = graph::ThresholdConfidence(maps, this->ConfidenceThreshold);
  ranks.Union(confident);
  this->UpdateProgress(0.1);
  if (confident.empty())
  {
    return 1; // nothing is confident: an empty graph
  }

  // 2. Their dilation.
  graph::VoxelSet set;
  if (!graph::Dilate(confident, maps, scales.Dilation, set, error))
  {
    vtkErrorMacro(<< "Cannot make a graph: " << error << ".");
    return 0;
  }
  graph::ShareValues(set, ranks);
  this->UpdateProgress(0.3);

  // 3. Its connected parts, each from its voxel of largest accumulation.
  const std::vector<int32_t> seeds = graph::Seeds(set, this->MinimumComponentSize);
  if (seeds.empty())
  {
    return 1;
  }

  // 4. The geodesic distance from the seeds.
  const std::vector<double> distance = graph::FastMarching(set, seeds);
  this->UpdateProgress(0.6);
  if (ranks.Any(centerlinevote::AbortRequested(this)))
  {
    return 1;
  }

  // 5, 6. Bands: a vertex per connected piece, edges between consecutive ones.
  std::vector<int32_t> vertexOfVoxel;
  graph::Graph g = graph::BandGraph(set, maps.Grid, distance, scales.BandStep, vertexOfVoxel);
  const std::vector<int32_t> renumber = graph::TrimTips(g);
  for (int32_t& v : vertexOfVoxel)
  {
    v = v >= 0 ? renumber[v] : -1;
  }

  // Repairs and placements: the vertices onto the rays that voted for them (with
  // the surface), gaps joined, junction pieces and small loops merged, spurs
  // pruned, junctions where their branches meet, branches smoothed.
  if (surface)
  {
    centerlinevote::RayCasting casting;
    centerlinevote::PrepareRayCasting(image, surface, casting, error, ranks);
    error = ranks.FirstError(error);
    if (!error.empty())
    {
      vtkErrorMacro(<< "Cannot place the vertices on the rays (Surface input): " << error << ".");
      return 0;
    }
    const std::vector<int32_t> withoutCaps =
      graph::PlaceOnRays(g, casting, set, vertexOfVoxel, scales.PlacementMove, ranks);
    graph::PlaceEndsAtRims(g, withoutCaps, surface, ranks);
  }
  this->UpdateProgress(0.7);
  // (The surface's resolution: pieces whose tubes come closer are one, see
  // JoinGaps; and whether its faces pass between two pieces' axes: each process
  // tests its own, a face of any is a wall. Every process has the same graph: all
  // ask, or none.)
  double edgeLength = -1; // the surface's median edge, when first asked (collective)
  const auto resolution = [&]()
  {
    if (edgeLength < 0)
    {
      edgeLength = centerlinevote::MedianEdgeLength(surface, maps.Grid.Spacing, ranks);
    }
    return edgeLength;
  };
  const auto wallsBetween = [&](const std::vector<double>& segments)
  {
    const size_t m = segments.size() / 6;
    const bool faces = surface && surface->GetNumberOfPolys() + surface->GetNumberOfStrips() > 0;
    if (!ranks.Any(faces))
    {
      return std::vector<char>(m, 1); // a point cloud: nothing says there is none
    }
    const double edge = resolution(); // (bins about two edges across; collective)
    std::vector<vtkTypeUInt32> crossed(m, 0);
    if (faces)
    {
      const vtkSmartPointer<vtkStaticCellLocator> locator =
        centerlinevote::FaceLocator(surface, edge);
      vtkNew<vtkGenericCell> cell;
      for (size_t k = 0; k < m; ++k)
      {
        double x[3], pc[3], t;
        int sub;
        vtkIdType id;
        crossed[k] = locator->IntersectWithLine(
                       &segments[6 * k], &segments[6 * k] + 3, 0.0, t, x, pc, sub, id, cell)
          ? 1
          : 0;
      }
    }
    ranks.Or(crossed.data(), static_cast<vtkIdType>(m));
    return std::vector<char>(crossed.begin(), crossed.end());
  };
  graph::JoinGaps(g, this->GapLength, scales.SmallestRepair, resolution, wallsBetween);
  graph::MergeJunctions(g);
  const std::vector<int32_t> formerJunctions =
    graph::PruneSpurs(g, this->SpurLength, scales.SmallestRepair);
  graph::StraightenFormerJunctions(g, formerJunctions);
  if (surface)
  {
    graph::PlaceJunctions(g, scales.JunctionMove);
  }
  graph::SmoothBranches(g, this->BranchSmoothing);
  this->UpdateProgress(0.8);

  // 7. Branches: chains of degree-2 vertices between ends and junctions.
  const std::vector<std::vector<vtkIdType>> branches = graph::TraceBranches(g);

  // The output, from process 0 (one graph, not one per process).
  if (ranks.Rank() != 0)
  {
    return 1;
  }
  WriteGraph(g, branches, output);
  return 1;
}

//------------------------------------------------------------------------------
//------------------------------------------------------------------------------
void vtkGeodesicCenterlineGraph::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "ConfidenceThreshold: " << this->ConfidenceThreshold << "\n";
  os << indent << "DilationRadius: " << this->DilationRadius << "\n";
  os << indent << "GeodesicStep: " << this->GeodesicStep << "\n";
  os << indent << "MinimumComponentSize: " << this->MinimumComponentSize << "\n";
  os << indent << "SpurLength: " << this->SpurLength << "\n";
  os << indent << "GapLength: " << this->GapLength << "\n";
  os << indent << "BranchSmoothing: " << this->BranchSmoothing << "\n";
}
