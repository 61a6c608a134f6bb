// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "vtkCenterlineExtraction.h"

#include "Private/Pipeline/InnerErrors.h"
#include "Private/Pipeline/Ranks.h"
#include "vtkAccumulationConfidence.h"
#include "vtkAlgorithmOutput.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkPointData.h"
#include "vtkGeodesicCenterlineGraph.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNormalAccumulation.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <utility>
#include <vector>
#include <string>

vtkStandardNewMacro(vtkCenterlineExtraction);
vtkCxxSetObjectMacro(vtkCenterlineExtraction, Controller, vtkMultiProcessController);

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
    this->Command->SetCallback([](vtkObject* caller, unsigned long, void* self, void*) {
      auto* stage = static_cast<StageProgress*>(self);
      stage->Owner->UpdateProgress(
        stage->Begin + stage->Width * static_cast<vtkAlgorithm*>(caller)->GetProgress());
    });
  }
  void Watch(vtkAlgorithm* algorithm)
  {
    algorithm->AddObserver(vtkCommand::ProgressEvent, this->Command);
  }
};
} // namespace

//------------------------------------------------------------------------------
vtkCenterlineExtraction::vtkCenterlineExtraction()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
  this->SetNumberOfOutputPorts(2);
}

vtkCenterlineExtraction::~vtkCenterlineExtraction()
{
  this->SetController(nullptr);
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
  return 1;
}

//------------------------------------------------------------------------------
int vtkCenterlineExtraction::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPolyData" : "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
void vtkCenterlineExtraction::SetUpAccumulation(
  vtkNormalAccumulation* accumulate, vtkPolyData* input, vtkPolyData* surface)
{
  // The inner pipeline runs on a shallow copy so that it never reaches upstream.
  if (input)
  {
    surface->ShallowCopy(input);
  }
  accumulate->SetController(this->Controller);
  accumulate->SetInputData(surface);
  accumulate->SetAccumulationDistance(this->AccumulationDistance);
  accumulate->SetVoxelSize(this->VoxelSize);
  accumulate->SetSamplingDensity(this->SamplingDensity);
  accumulate->SetSmoothNormals(this->SmoothNormals);
  accumulate->SetNormalSmoothingRadius(this->NormalSmoothingRadius);
  accumulate->SetOrientationMode(this->OrientationMode);
  accumulate->SetMaximumNumberOfVoxels(this->MaximumNumberOfVoxels);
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
  auto* input = vtkPolyData::SafeDownCast(centerlinevote::Ranks(this->Controller).UpdateInput(this, 0));
  vtkNew<vtkPolyData> surface;
  vtkNew<vtkNormalAccumulation> plan;
  this->SetUpAccumulation(plan, input, surface);
  centerlinevote::InnerErrors errors; // RequestData reports them
  errors.Watch(plan);
  plan->UpdateInformation();
  vtkInformation* planned = plan->GetOutputInformation(0);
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
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* graph = vtkPolyData::GetData(outputVector, 0);
  vtkImageData* image = vtkImageData::GetData(outputVector, 1);
  graph->Initialize();
  image->Initialize();
  // (No early return on an empty piece: with several processes the inner filters
  // decide together; on one, they give an empty output for an empty input.)
  vtkNew<vtkPolyData> surface;
  vtkNew<vtkNormalAccumulation> accumulate;
  this->SetUpAccumulation(accumulate, input, surface);

  vtkNew<vtkAccumulationConfidence> vote;
  vote->SetController(this->Controller);
  vote->SetInputConnection(accumulate->GetOutputPort());
  vote->SetSurfaceData(surface);
  vote->SetMinimumAccumulation(this->MinimumAccumulation);

  vtkNew<vtkGeodesicCenterlineGraph> extract;
  extract->SetController(this->Controller);
  extract->SetInputConnection(vote->GetOutputPort());
  extract->SetSurfaceData(surface);
  extract->SetConfidenceThreshold(this->ConfidenceThreshold);
  extract->SetDilationRadius(this->DilationRadius);
  extract->SetGeodesicStep(this->GeodesicStep);
  extract->SetMinimumComponentSize(this->MinimumComponentSize);
  extract->SetSpurLength(this->SpurLength);
  extract->SetGapLength(this->GapLength);
  extract->SetBranchSmoothing(this->BranchSmoothing);

  centerlinevote::InnerErrors errors;
  StageProgress p1(this, 0.0, 0.4), p2(this, 0.4, 0.4), p3(this, 0.8, 0.2);
  errors.Watch(accumulate);
  errors.Watch(vote);
  errors.Watch(extract);
  p1.Watch(accumulate);
  p2.Watch(vote);
  p3.Watch(extract);

  extract->Update();
  this->EffectiveAccumulationDistance = accumulate->GetEffectiveAccumulationDistance();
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
  graph->ShallowCopy(extract->GetOutput());
  image->ShallowCopy(vote->GetOutput());
  return 1;
}

//------------------------------------------------------------------------------
void vtkCenterlineExtraction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "AccumulationDistance: " << this->AccumulationDistance << "\n";
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
  os << indent << "SamplingDensity: " << this->SamplingDensity << "\n";
  os << indent << "SmoothNormals: " << this->SmoothNormals << "\n";
  os << indent << "NormalSmoothingRadius: " << this->NormalSmoothingRadius << "\n";
  os << indent << "OrientationMode: " << this->OrientationMode << "\n";
  os << indent << "MaximumNumberOfVoxels: " << this->MaximumNumberOfVoxels << "\n";
  os << indent << "MinimumAccumulation: " << this->MinimumAccumulation << "\n";
  os << indent << "ConfidenceThreshold: " << this->ConfidenceThreshold << "\n";
  os << indent << "DilationRadius: " << this->DilationRadius << "\n";
  os << indent << "GeodesicStep: " << this->GeodesicStep << "\n";
  os << indent << "MinimumComponentSize: " << this->MinimumComponentSize << "\n";
  os << indent << "SpurLength: " << this->SpurLength << "\n";
  os << indent << "GapLength: " << this->GapLength << "\n";
  os << indent << "BranchSmoothing: " << this->BranchSmoothing << "\n";
}
