// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "vtkCenterlineExtraction.h"

#include "Private/Pipeline/InnerErrors.h"
#include "Private/Pipeline/Ranks.h"
#include "vtkAccumulationConfidence.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCallbackCommand.h"
#include "vtkCenterlineGeometry.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkGeodesicCenterlineGraph.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNormalAccumulation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cctype>
#include <cmath>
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
  this->Geometry->SetInputConnection(this->Graph->GetOutputPort());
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
  for (vtkAlgorithm* inner : { static_cast<vtkAlgorithm*>(this->Accumulation),
         static_cast<vtkAlgorithm*>(this->Confidence), static_cast<vtkAlgorithm*>(this->Graph) })
  {
    inner->SetAbortExecute(0);
  }

  centerlinevote::InnerErrors errors;
  StageProgress p1(this, 0.0, 0.4), p2(this, 0.4, 0.4), p3(this, 0.8, 0.2);
  errors.Watch(this->Accumulation);
  errors.Watch(this->Confidence);
  errors.Watch(this->Graph);
  p1.Watch(this->Accumulation);
  p2.Watch(this->Confidence);
  p3.Watch(this->Graph);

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
  if (!this->ComputeGeometry && !this->ComputeSections)
  {
    graph->ShallowCopy(this->Graph->GetOutput());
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
  os << indent << "ComputeGeometry: " << this->ComputeGeometry << "\n";
  os << indent << "ComputeSections: " << this->ComputeSections << "\n";
  os << indent << "Geometry:\n";
  this->Geometry->PrintSelf(os, indent.GetNextIndent());
}
