// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "vtkCenterlineExtraction.h"

#include "Private/Graph/GraphPolyData.h"
#include "Private/Graph/Octaves.h"
#include "Private/Graph/PruneSpurs.h"
#include "Private/Graph/Scales.h"
#include "Private/Graph/TraceBranches.h"
#include "Private/Pipeline/ImageProtocol.h"
#include "Private/Pipeline/InnerErrors.h"
#include "Private/Pipeline/Ranks.h"
#include "Private/Rays/FaceLocator.h"
#include "Private/Rays/PointTree.h"
#include "Private/Rays/RaySamples.h"
#include "vtkAccumulationConfidence.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCallbackCommand.h"
#include "vtkCenterlineGeometry.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkGeodesicCenterlineGraph.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkNormalAccumulation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkStaticPointLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkCenterlineExtraction);

namespace
{
// Forwards the progress of one stage as a share of the composite's progress.
struct StageProgress
{
  vtkAlgorithm* Owner;
  double Begin;
  double Width;
  vtkNew<vtkCallbackCommand> Command;
  StageProgress(vtkAlgorithm* owner, double begin, double width)
    : Owner(owner)
    , Begin(begin)
    , Width(width)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback(
      [](vtkObject* caller, unsigned long, void* self, void*)
      {
        auto* stage = static_cast<StageProgress*>(self);
        auto* inner = static_cast<vtkAlgorithm*>(caller);
        stage->Owner->UpdateProgress(stage->Begin + stage->Width * inner->GetProgress());
        // A request to stop this filter (ParaView's button; Ctrl-C in the command
        // line tool: both reach it through its progress observers) stops the inner one.
        if (stage->Owner->GetAbortExecute())
        {
          inner->SetAbortExecute(1);
        }
      });
  }
  void Watch(vtkAlgorithm* algorithm)
  {
    this->Watched = algorithm;
    this->Tag = algorithm->AddObserver(vtkCommand::ProgressEvent, this->Command);
  }
  ~StageProgress()
  {
    if (this->Watched)
    {
      this->Watched->RemoveObserver(this->Tag);
    }
  }
  StageProgress(const StageProgress&) = delete;
  StageProgress& operator=(const StageProgress&) = delete;
  vtkSmartPointer<vtkAlgorithm> Watched;
  unsigned long Tag = 0;
};

// A run of the three steps as the share [begin, begin + width) of the composite's
// progress: their stop requests cleared, their messages collected in `errors`, while
// this lives.
struct ThreeSteps
{
  StageProgress Accumulation, Confidence, Graph;
  ThreeSteps(vtkAlgorithm* owner, vtkAlgorithm* accumulation, vtkAlgorithm* confidence,
    vtkAlgorithm* graph, double begin, double width, centerlinevote::InnerErrors& errors)
    : Accumulation(owner, begin, 0.4 * width)
    , Confidence(owner, begin + 0.4 * width, 0.4 * width)
    , Graph(owner, begin + 0.8 * width, 0.2 * width)
  {
    for (vtkAlgorithm* inner : { accumulation, confidence, graph })
    {
      inner->SetAbortExecute(0);
      errors.Watch(inner);
    }
    this->Accumulation.Watch(accumulation);
    this->Confidence.Watch(confidence);
    this->Graph.Watch(graph);
  }
};

// The cells of `surface` whose points are all kept, with their points (and point
// data); for a cloud without cells, the kept points.
vtkSmartPointer<vtkPolyData> Subset(vtkPolyData* surface, const std::vector<char>& keep)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  if (surface->GetNumberOfCells() == 0)
  {
    vtkNew<vtkPoints> points;
    points->SetDataType(surface->GetPoints() ? surface->GetPoints()->GetDataType() : VTK_FLOAT);
    out->GetPointData()->CopyAllocate(surface->GetPointData());
    for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
    {
      if (keep[i])
      {
        out->GetPointData()->CopyData(
          surface->GetPointData(), i, points->InsertNextPoint(surface->GetPoint(i)));
      }
    }
    out->SetPoints(points);
    return out;
  }
  vtkNew<vtkIdList> cells;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, ids);
    bool all = ids->GetNumberOfIds() > 0;
    for (vtkIdType k = 0; all && k < ids->GetNumberOfIds(); ++k)
    {
      all = keep[ids->GetId(k)] != 0;
    }
    if (all)
    {
      cells->InsertNextId(c);
    }
  }
  out->AllocateCopy(surface);
  out->CopyCells(surface, cells);
  return out;
}

// The median distance from a point of `mesh` to its nearest neighbour (over up to
// about 1000 of its points): the scale of its sampling; 0 without two points.
double SampleSpacing(vtkPolyData* mesh)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  if (n < 2)
  {
    return 0;
  }
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  vtkNew<vtkIdList> nearest;
  std::vector<double> distances;
  for (vtkIdType i = 0; i < n; i += std::max<vtkIdType>(1, n / 1000))
  {
    double p[3], q[3];
    mesh->GetPoint(i, p);
    locator->FindClosestNPoints(2, p, nearest);
    for (vtkIdType k = 0; k < nearest->GetNumberOfIds(); ++k)
    {
      if (nearest->GetId(k) != i)
      {
        mesh->GetPoint(nearest->GetId(k), q);
        distances.push_back(std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
        break;
      }
    }
  }
  if (distances.empty())
  {
    return 0;
  }
  std::nth_element(distances.begin(), distances.begin() + distances.size() / 2, distances.end());
  return distances[distances.size() / 2];
}

// The graph on every process (the graph filter writes it on process 0).
vtkSmartPointer<vtkPolyData> Shared(
  vtkPolyData* graph, const centerlinevote::Ranks& ranks, vtkMultiProcessController* controller)
{
  auto shared = vtkSmartPointer<vtkPolyData>::New();
  shared->ShallowCopy(graph);
  if (ranks.Parallel())
  {
    controller->Broadcast(shared, 0);
  }
  return shared;
}

// The distances from the graph's vertices to the nearest point of the surface: of
// its faces (their locator built once, for every octave), else of the rays' origins
// of the octave's accumulation (a cloud's points thinned to the sampling density: a
// tree over all of a dense cloud's took 1.7 s and 16 bytes a point for 4 million).
class SurfaceDistance
{
public:
  // (Collective: the surface's median edge sizes the locator's bins.)
  SurfaceDistance(vtkPolyData* surface, double unit, const centerlinevote::Ranks& ranks)
    : Ranks(ranks)
  {
    const double edge = centerlinevote::MedianEdgeLength(surface, unit, ranks);
    if (surface->GetNumberOfPolys() + surface->GetNumberOfStrips() > 0)
    {
      this->Faces = centerlinevote::FaceLocator(surface, edge);
    }
  }

  // Each vertex's distance, the least over the processes' pieces (collective). An
  // end's is its neighbour's, the tube's there (an end on a flat cap's plane has
  // none; a round cap's end, a radius); that of a piece of two ends, infinite (a
  // piece too short to be told from the space between two tubes).
  std::vector<double> Clearance(const centerlinevote::graph::Graph& g, vtkImageData* rays) const
  {
    const size_t n = g.GetNumberOfVertices();
    const std::vector<std::vector<int32_t>> neighbours = g.Neighbours();
    // (Where each vertex's is measured: the vertex, its neighbour, or nowhere, -1.)
    std::vector<int64_t> where(n);
    for (size_t v = 0; v < n; ++v)
    {
      where[v] = static_cast<int64_t>(v);
      if (neighbours[v].size() == 1)
      {
        const int32_t u = neighbours[v][0];
        where[v] = neighbours[u].size() == 1 ? -1 : u;
      }
    }
    std::vector<float> negated(n, -std::numeric_limits<float>::max());
    centerlinevote::RayRecord record;
    if (this->Faces)
    {
      vtkNew<vtkGenericCell> cell;
      for (size_t v = 0; v < n; ++v)
      {
        if (where[v] < 0)
        {
          continue;
        }
        double x[3], nearest[3], d2 = 0;
        vtkIdType id;
        int sub;
        g.Vertices[where[v]].Position(x);
        this->Faces->FindClosestPoint(x, nearest, cell, id, sub, d2);
        negated[v] = -static_cast<float>(std::sqrt(d2));
      }
    }
    else if (rays && centerlinevote::ReadRays(rays, record) && record.Origins &&
      record.Origins->GetNumberOfTuples() > 0)
    {
      const vtkIdType points = record.Origins->GetNumberOfTuples();
      std::vector<double> xyz(3 * static_cast<size_t>(points));
      for (vtkIdType i = 0; i < points; ++i)
      {
        record.Origins->GetTuple(i, &xyz[3 * static_cast<size_t>(i)]);
      }
      const vtkSmartPointer<vtkKdTreePointLocator> tree =
        centerlinevote::PointTree(xyz.data(), points);
      for (size_t v = 0; v < n; ++v)
      {
        if (where[v] < 0)
        {
          continue;
        }
        double x[3];
        g.Vertices[where[v]].Position(x);
        const vtkIdType id = tree->FindClosestPoint(x);
        negated[v] = -static_cast<float>(
          std::sqrt(vtkMath::Distance2BetweenPoints(x, &xyz[3 * static_cast<size_t>(id)])));
      }
    }
    this->Ranks.Max(negated.data(), static_cast<vtkIdType>(n));
    std::vector<double> clearance(n);
    for (size_t v = 0; v < n; ++v)
    {
      clearance[v] = -static_cast<double>(negated[v]);
    }
    return clearance;
  }

private:
  const centerlinevote::Ranks& Ranks;
  vtkSmartPointer<vtkStaticCellLocator> Faces;
};
} // namespace

//------------------------------------------------------------------------------
// Each parameter is its filter's: set there (which clamps it), and this filter is
// modified only when the value changed.
#define FORWARD(Stage, Name, Type)                                                                 \
  void vtkCenterlineExtraction::Set##Name(Type value)                                              \
  {                                                                                                \
    const vtkMTimeType before = this->Stage->GetMTime();                                           \
    this->Stage->Set##Name(value);                                                                 \
    if (this->Stage->GetMTime() != before)                                                         \
    {                                                                                              \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  Type vtkCenterlineExtraction::Get##Name()                                                        \
  {                                                                                                \
    return this->Stage->Get##Name();                                                               \
  }
FORWARD(ImageSurface, ImageMode, int)
FORWARD(ImageSurface, ImageLabel, int)
FORWARD(ImageSurface, ImageIsoValue, double)
FORWARD(Accumulation, AccumulationDistance, double)
FORWARD(Accumulation, VoxelSize, double)
FORWARD(Accumulation, SamplingDensity, double)
FORWARD(Accumulation, SmoothNormals, bool)
FORWARD(Accumulation, NormalSmoothingRadius, double)
FORWARD(Accumulation, OrientationMode, int)
FORWARD(Accumulation, MaximumNumberOfVoxels, vtkIdType)
FORWARD(Confidence, MinimumAccumulation, int)
FORWARD(Graph, ConfidenceThreshold, double)
FORWARD(Graph, DilationRadius, double)
FORWARD(Graph, GeodesicStep, double)
FORWARD(Graph, MinimumComponentSize, int)
FORWARD(Graph, SpurLength, double)
FORWARD(Graph, GapLength, double)
FORWARD(Graph, BranchSmoothing, int)
FORWARD(Geometry, Spacing, double)
FORWARD(Geometry, SmoothingLength, double)
FORWARD(Geometry, AngleDistance, double)
#undef FORWARD

//------------------------------------------------------------------------------
vtkCenterlineExtraction::vtkCenterlineExtraction()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
  this->SetNumberOfOutputPorts(2);
  // The inner pipeline runs on a shallow copy so that it never reaches upstream.
  this->Accumulation->SetInputData(this->Surface);
  this->Confidence->SetInputConnection(this->Accumulation->GetOutputPort());
  this->Confidence->SetSurfaceData(this->Surface);
  this->Graph->SetInputConnection(this->Confidence->GetOutputPort());
  this->Graph->SetSurfaceData(this->Surface);
  this->OctaveAccumulation->SetInputData(this->OctaveSurface);
  this->OctaveConfidence->SetInputConnection(this->OctaveAccumulation->GetOutputPort());
  this->OctaveConfidence->SetSurfaceData(this->OctaveSurface);
  this->OctaveGraph->SetInputConnection(this->OctaveConfidence->GetOutputPort());
  this->OctaveGraph->SetSurfaceData(this->OctaveSurface);
}

vtkCenterlineExtraction::~vtkCenterlineExtraction()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
void vtkCenterlineExtraction::SetController(vtkMultiProcessController* controller)
{
  if (this->Controller != controller)
  {
    vtkSetObjectBodyMacro(Controller, vtkMultiProcessController, controller);
    this->Accumulation->SetController(controller);
    this->Confidence->SetController(controller);
    this->Graph->SetController(controller);
    this->OctaveAccumulation->SetController(controller);
    this->OctaveConfidence->SetController(controller);
    this->OctaveGraph->SetController(controller);
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkCenterlineExtraction::GetMTime()
{
  return std::max(
    { this->Superclass::GetMTime(), this->ImageSurface->GetMTime(), this->Accumulation->GetMTime(),
      this->Confidence->GetMTime(), this->Graph->GetMTime(), this->Geometry->GetMTime() });
}

//------------------------------------------------------------------------------
double vtkCenterlineExtraction::GetEffectiveAccumulationDistance()
{
  return this->Accumulation->GetEffectiveAccumulationDistance();
}

//------------------------------------------------------------------------------
vtkImageData* vtkCenterlineExtraction::GetConfidenceImage()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(1));
}

//------------------------------------------------------------------------------
int vtkCenterlineExtraction::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkCenterlineExtraction::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPolyData" : "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
bool vtkCenterlineExtraction::UpdateSurface(vtkDataObject* input, std::string& error)
{
  auto* image = vtkImageData::SafeDownCast(input);
  const bool changed = input != this->SurfaceOf || !input ||
    input->GetMTime() > this->SurfaceTime ||
    (image && this->ImageSurface->GetMTime() > this->SurfaceTime);
  if (!input)
  {
    if (this->SurfaceOf || this->Surface->GetNumberOfPoints() > 0)
    {
      this->Surface->Initialize();
      this->SurfaceOf = nullptr;
    }
    return true;
  }
  if (!changed)
  {
    return true;
  }
  if (image)
  {
    vtkNew<vtkImageData> copy; // never reach upstream
    copy->ShallowCopy(image);
    this->ImageSurface->SetInputData(copy);
    centerlinevote::InnerErrors errors;
    errors.Watch(this->ImageSurface);
    this->ImageSurface->Update();
    this->ImageSurface->SetInputData(nullptr);
    if (!errors.Messages.empty())
    {
      error = errors.Messages;
      this->Surface->Initialize();
      this->SurfaceOf = nullptr; // made again, and the error said again, next time
      return false;
    }
    this->Surface->ShallowCopy(this->ImageSurface->GetOutput());
  }
  else
  {
    this->Surface->ShallowCopy(vtkPolyData::SafeDownCast(input));
  }
  this->SurfaceOf = input;
  this->SurfaceTime.Modified();
  return true;
}

//------------------------------------------------------------------------------
int vtkCenterlineExtraction::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Port 1's image has the grid of the accumulation: plan it the way
  // vtkNormalAccumulation does (which brings the input up to date first), so that
  // image views can show it.
  if (this->GetNumberOfInputConnections(0) == 0)
  {
    return 1;
  }
  vtkDataObject* input = centerlinevote::Ranks(this->Controller).UpdateInput(this, 0);
  std::string error; // RequestData reports it
  if (!this->UpdateSurface(input, error))
  {
    return 1;
  }
  centerlinevote::InnerErrors errors; // RequestData reports them
  errors.Watch(this->Accumulation);
  this->Accumulation->UpdateInformation();
  vtkInformation* planned = this->Accumulation->GetOutputInformation(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(1);
  if (planned->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    outInfo->CopyEntry(planned, vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
    outInfo->CopyEntry(planned, vtkDataObject::ORIGIN());
    outInfo->CopyEntry(planned, vtkDataObject::SPACING());
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkCenterlineExtraction::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  centerlinevote::Ranks(this->Controller).RequestPiece(inputVector[0]->GetInformationObject(0));
  return 1;
}

//------------------------------------------------------------------------------
int vtkCenterlineExtraction::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkPolyData* graph = vtkPolyData::GetData(outputVector, 0);
  vtkImageData* image = vtkImageData::GetData(outputVector, 1);
  graph->Initialize();
  image->Initialize();
  this->CenterlineGraph->Initialize();
  // (No early return on an empty piece: with several processes the inner filters
  // decide together; on one, they give an empty output for an empty input.)
  std::string surfaceError;
  if (!this->UpdateSurface(input, surfaceError))
  {
    vtkErrorMacro(<< surfaceError);
    return 0;
  }
  if (this->InnerFailed)
  {
    this->Accumulation->Modified(); // run again, and say again why it failed or stopped
  }
  centerlinevote::InnerErrors errors;
  const double share = this->UsesOctaves() ? 0.6 : 1.0; // the rest for the octaves
  const ThreeSteps steps(
    this, this->Accumulation, this->Confidence, this->Graph, 0.0, share, errors);

  this->Graph->Update();
  // A stopped step left an empty output that is up to date: run it again next time.
  this->InnerFailed = !errors.Messages.empty() || this->GetAbortExecute();
  if (!errors.Warnings.empty())
  {
    vtkWarningMacro(<< errors.Warnings);
  }
  if (!errors.Messages.empty())
  {
    vtkErrorMacro(<< errors.Messages);
    return 0;
  }
  if (this->GetAbortExecute())
  {
    return 1;
  }
  image->ShallowCopy(this->Confidence->GetOutput());
  vtkSmartPointer<vtkPolyData> centerline = this->Graph->GetOutput();
  if (this->UsesOctaves())
  {
    centerline = vtkSmartPointer<vtkPolyData>::New();
    std::string warning;
    if (!this->RunOctaves(centerline, warning))
    {
      this->InnerFailed = true;
      image->Initialize();
      return 1;
    }
    if (!warning.empty())
    {
      vtkWarningMacro(<< warning);
    }
  }
  this->CenterlineGraph->ShallowCopy(centerline);
  if (!this->ComputeGeometry && !this->ComputeSections)
  {
    graph->ShallowCopy(centerline);
    return 1;
  }
  // The measures: on the graph, and for the sections on the whole surface (one process).
  const bool sections =
    this->ComputeSections && !centerlinevote::Ranks(this->Controller).Parallel();
  if (this->ComputeSections && !sections)
  {
    vtkWarningMacro("ComputeSections: each process holds a piece of the surface, so no "
                    "sections were cut; measure the graph against the whole surface with "
                    "vtkCenterlineGeometry on one process");
  }
  this->Geometry->SetInputData(centerline);
  this->Geometry->SetSurfaceData(sections ? this->Surface.Get() : nullptr);
  this->Geometry->SetAbortExecute(0);
  errors.Watch(this->Geometry);
  this->Geometry->Update();
  if (!errors.Messages.empty())
  {
    vtkErrorMacro(<< errors.Messages);
    return 0;
  }
  graph->ShallowCopy(this->Geometry->GetOutput());
  return 1;
}

//------------------------------------------------------------------------------
bool vtkCenterlineExtraction::UsesOctaves()
{
  return this->NumberOfOctaves > 1 && this->Accumulation->GetAccumulationDistance() == 0 &&
    this->Accumulation->GetVoxelSize() == 0;
}

//------------------------------------------------------------------------------
bool vtkCenterlineExtraction::RunOctaves(vtkPolyData* output, std::string& warning)
{
  namespace graph = centerlinevote::graph;
  const centerlinevote::Ranks ranks(this->Controller);
  double length = this->Accumulation->GetEffectiveAccumulationDistance();
  double voxel = this->Confidence->GetOutput()->GetSpacing()[0];
  vtkPolyData* surface = this->Surface;
  const vtkIdType n = surface->GetNumberOfPoints();
  std::vector<double> xyz(3 * static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    surface->GetPoint(i, &xyz[3 * i]);
  }
  // An octave runs on what the coarser ones left, unless that is under 1/200 of the
  // surface's points (a few stray samples make no tube) or sampled too coarsely.
  const vtkIdType total = ranks.Sum(n);
  std::vector<char> unexplained(n, 1);
  graph::Graph joined;
  std::vector<double> voxelOf;           // of each vertex of joined, its octave's voxel
  std::vector<double> lengths{ length }; // of the octaves that found something
  auto append = [&](const graph::Graph& piece, double pieceVoxel)
  {
    graph::Append(joined, piece);
    voxelOf.resize(joined.GetNumberOfVertices(), pieceVoxel);
  };
  graph::Graph g = graph::ReadGraph(Shared(this->Graph->GetOutput(), ranks, this->Controller));
  vtkImageData* rays = this->Accumulation->GetOutput(); // the rays g was made from
  const SurfaceDistance distance(surface, voxel, ranks);
  for (int octave = 2;; ++octave)
  {
    // The tubes this octave resolves, and the surface they leave.
    graph::Graph resolved = g;
    graph::KeepResolved(resolved, 2 * voxel, distance.Clearance(resolved, rays));
    std::vector<char> left = unexplained;
    graph::MarkExplained(resolved, xyz.data(), n, 1.5, voxel, left);
    vtkSmartPointer<vtkPolyData> rest =
      octave <= this->NumberOfOctaves ? Subset(surface, left) : nullptr;
    const vtkIdType restPoints = ranks.Sum(rest ? rest->GetNumberOfPoints() : vtkIdType(0));
    // A tube is sampled as one only if its rays cross three of its samples' spacings
    // (below that, the next octave finds the bumps of the noise).
    const double spacing = rest && restPoints > 0
      ? ranks.Sum(SampleSpacing(rest) * rest->GetNumberOfPoints()) / restPoints
      : 0;
    if (restPoints == 0 || restPoints < total / 200 || length / 2 < 3 * spacing)
    {
      append(g, voxel); // the last octave keeps all it found
      break;
    }

    // The next octave: the inner filters' parameters at half the ray length.
    this->OctaveSurface->ShallowCopy(rest);
    this->OctaveSurface->Modified();
    vtkNormalAccumulation* a = this->OctaveAccumulation;
    a->SetAccumulationDistance(length / 2);
    a->SetVoxelSize(0);
    a->SetSamplingDensity(this->Accumulation->GetSamplingDensity());
    a->SetSmoothNormals(this->Accumulation->GetSmoothNormals());
    a->SetNormalSmoothingRadius(this->Accumulation->GetNormalSmoothingRadius());
    a->SetOrientationMode(this->Accumulation->GetOrientationMode());
    a->SetMaximumNumberOfVoxels(this->Accumulation->GetMaximumNumberOfVoxels());
    this->OctaveConfidence->SetMinimumAccumulation(this->Confidence->GetMinimumAccumulation());
    vtkGeodesicCenterlineGraph* o = this->OctaveGraph;
    o->SetConfidenceThreshold(this->Graph->GetConfidenceThreshold());
    o->SetDilationRadius(this->Graph->GetDilationRadius());
    o->SetGeodesicStep(this->Graph->GetGeodesicStep());
    o->SetMinimumComponentSize(this->Graph->GetMinimumComponentSize());
    o->SetSpurLength(this->Graph->GetSpurLength());
    o->SetGapLength(this->Graph->GetGapLength());
    o->SetBranchSmoothing(this->Graph->GetBranchSmoothing());
    centerlinevote::InnerErrors errors;
    const ThreeSteps steps(this, a, this->OctaveConfidence, o, 1 - 0.4 / (1 << (octave - 2)),
      0.2 / (1 << (octave - 2)), errors);
    o->Update();
    // (Every process got the same errors: the filters decide together.)
    if (this->GetAbortExecute())
    {
      return false;
    }
    if (!errors.Messages.empty())
    {
      warning = "the octave of ray length " + std::to_string(length / 2) +
        " gave no graph, so the tubes thinner than " + std::to_string(2 * voxel) +
        " are as the octave before found them: " + errors.Messages;
    }
    graph::Graph finer = errors.Messages.empty()
      ? graph::ReadGraph(Shared(o->GetOutput(), ranks, this->Controller))
      : graph::Graph();
    if (finer.GetNumberOfVertices() == 0)
    {
      // What is left is no tube at this scale, nor at finer ones (noise): the octave
      // before keeps all it found.
      append(g, voxel);
      break;
    }
    append(resolved, voxel);
    unexplained.swap(left);
    length /= 2;
    voxel /= 2;
    lengths.push_back(length);
    g = std::move(finer);
    rays = a->GetOutput();
  }
  if (lengths.size() == 1)
  {
    // No finer octave found anything: the first graph, whole, as the graph filter made it.
    output->ShallowCopy(this->Graph->GetOutput());
    return true;
  }
  // One graph: the pieces of the octaves joined where a thinner tube leaves a wider one.
  graph::JoinOctaves(joined, voxelOf);
  // A finer octave's piece of noise joined to a wider tube is a spur of it.
  const graph::Scales scales =
    graph::Scales::Of(voxel, this->Graph->GetDilationRadius(), this->Graph->GetGeodesicStep());
  graph::StraightenFormerJunctions(
    joined, graph::PruneSpurs(joined, this->Graph->GetSpurLength(), scales.SmallestRepair));
  if (ranks.Rank() == 0)
  {
    graph::WriteGraph(joined, graph::TraceBranches(joined), output);
    vtkNew<vtkDoubleArray> octaves;
    octaves->SetName("OctaveAccumulationDistances");
    for (const double l : lengths)
    {
      octaves->InsertNextValue(l);
    }
    output->GetFieldData()->AddArray(octaves);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkCenterlineExtraction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "ImageSurface:\n";
  this->ImageSurface->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Accumulation:\n";
  this->Accumulation->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Confidence:\n";
  this->Confidence->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Graph:\n";
  this->Graph->PrintSelf(os, indent.GetNextIndent());
  os << indent << "NumberOfOctaves: " << this->NumberOfOctaves << "\n";
  os << indent << "ComputeGeometry: " << this->ComputeGeometry << "\n";
  os << indent << "ComputeSections: " << this->ComputeSections << "\n";
  os << indent << "Geometry:\n";
  this->Geometry->PrintSelf(os, indent.GetNextIndent());
}
