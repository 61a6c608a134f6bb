// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "vtkImageSurface.h"

#include "vtkDataArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkImageThreshold.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <sstream>

vtkStandardNewMacro(vtkImageSurface);

namespace
{
// The image's scalars: the active ones, else its first one-component array.
vtkDataArray* ScalarsOf(vtkImageData* image)
{
  vtkPointData* pd = image->GetPointData();
  vtkDataArray* scalars = pd->GetScalars();
  for (int a = 0; !scalars && a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    scalars = array && array->GetNumberOfComponents() == 1 ? array : nullptr;
  }
  return scalars && scalars->GetNumberOfComponents() == 1 ? scalars : nullptr;
}
} // namespace

//------------------------------------------------------------------------------
const char* vtkImageSurface::GetImageModeAsString() const
{
  switch (this->ImageMode)
  {
    case MASK:
      return "Mask";
    case LEVEL_SET:
      return "LevelSet";
    default:
      return "Automatic";
  }
}

//------------------------------------------------------------------------------
int vtkImageSurface::ResolveMode(vtkImageData* image) const
{
  if (this->ImageMode != AUTOMATIC)
  {
    return this->ImageMode;
  }
  vtkDataArray* scalars = image ? ScalarsOf(image) : nullptr;
  if (!scalars)
  {
    return MASK;
  }
  const int type = scalars->GetDataType();
  const bool floating = type == VTK_FLOAT || type == VTK_DOUBLE;
  return floating && scalars->GetRange()[0] < 0 ? LEVEL_SET : MASK;
}

//------------------------------------------------------------------------------
int vtkImageSurface::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkImageSurface::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return 1; // an empty image gives an empty surface
  }
  vtkDataArray* scalars = ScalarsOf(input);
  if (!scalars)
  {
    vtkErrorMacro("The image has no point scalars (one value a voxel) to find a surface in.");
    return 0;
  }
  int dims[3];
  input->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    vtkErrorMacro("The image is 2D (" << dims[0] << " x " << dims[1] << " x " << dims[2]
                                      << " voxels): a tube's surface needs three dimensions.");
    return 0;
  }
  vtkNew<vtkImageData> image;
  image->ShallowCopy(input);
  image->GetPointData()->SetScalars(scalars);
  double range[2];
  scalars->GetRange(range);
  const int mode = this->ResolveMode(input);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  vtkNew<vtkImageThreshold> inside;
  if (mode == LEVEL_SET)
  {
    if (!(range[0] < this->ImageIsoValue && this->ImageIsoValue < range[1]))
    {
      vtkErrorMacro("The level set never crosses ImageIsoValue "
        << this->ImageIsoValue << " (its values run from " << range[0] << " to " << range[1]
        << "): no surface.");
      return 0;
    }
    contour->SetInputData(image);
    contour->SetValue(0, this->ImageIsoValue);
  }
  else
  {
    // 1 inside, 0 outside; the boundary halfway between.
    inside->SetInputData(image);
    if (this->ImageLabel == 0)
    {
      inside->ThresholdBetween(0, 0);
      inside->SetInValue(0);
      inside->SetOutValue(1);
    }
    else
    {
      inside->ThresholdBetween(this->ImageLabel, this->ImageLabel);
      inside->SetInValue(1);
      inside->SetOutValue(0);
    }
    inside->ReplaceInOn();
    inside->ReplaceOutOn();
    inside->SetOutputScalarTypeToUnsignedChar();
    inside->Update();
    double got[2];
    inside->GetOutput()->GetPointData()->GetScalars()->GetRange(got);
    if (got[1] < 1)
    {
      std::ostringstream what;
      if (this->ImageLabel == 0)
      {
        what << "no non-zero voxel";
      }
      else
      {
        what << "no voxel of label " << this->ImageLabel << " (the values run from " << range[0]
             << " to " << range[1] << ")";
      }
      vtkErrorMacro("The image has " << what.str() << ": nothing is inside, no surface.");
      return 0;
    }
    contour->SetInputConnection(inside->GetOutputPort());
    contour->SetValue(0, 0.5);
  }
  contour->Update();
  if (contour->GetOutput()->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro("The image gives no surface: every voxel is inside (no boundary within it).");
    return 0;
  }
  output->ShallowCopy(contour->GetOutput());
  output->GetPointData()->Initialize();
  return 1;
}

//------------------------------------------------------------------------------
void vtkImageSurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ImageMode: " << this->GetImageModeAsString() << "\n";
  os << indent << "ImageLabel: " << this->ImageLabel << "\n";
  os << indent << "ImageIsoValue: " << this->ImageIsoValue << "\n";
}
