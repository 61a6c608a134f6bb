// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "TestShapes.h"

#include "vtkCenterlineExtraction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageSurface.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

using namespace testshapes;

namespace
{
// An image of the tubes around `axis` at `spacing`, with a margin of 3 voxels: a mask
// (1 inside, else 0, as `label`) or a signed distance (negative inside).
vtkSmartPointer<vtkImageData> Voxelised(
  const std::vector<Segment>& axis, double spacing, bool levelSet, unsigned char label = 1)
{
  double low[3], high[3];
  std::fill(low, low + 3, std::numeric_limits<double>::infinity());
  std::fill(high, high + 3, -std::numeric_limits<double>::infinity());
  for (const Segment& s : axis)
  {
    const double r = std::max(s.RA, s.RB);
    for (int a = 0; a < 3; ++a)
    {
      low[a] = std::min({ low[a], s.A[a] - r, s.B[a] - r });
      high[a] = std::max({ high[a], s.A[a] + r, s.B[a] + r });
    }
  }
  int dims[3];
  for (int a = 0; a < 3; ++a)
  {
    low[a] -= 3 * spacing;
    dims[a] = static_cast<int>(std::ceil((high[a] + 3 * spacing - low[a]) / spacing)) + 1;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims);
  image->SetOrigin(low);
  image->SetSpacing(spacing, spacing, spacing);
  vtkSmartPointer<vtkDataArray> values;
  if (levelSet)
  {
    values = vtkSmartPointer<vtkFloatArray>::New();
  }
  else
  {
    values = vtkSmartPointer<vtkUnsignedCharArray>::New();
  }
  values->SetName(levelSet ? "LevelSet" : "Mask");
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    double p[3];
    image->GetPoint(i, p);
    // The tube's radius at the nearest piece of axis (the shapes here have one radius).
    const double d = DistanceToAxis(axis, p) - axis.front().RA;
    values->SetTuple1(i, levelSet ? d : (d < 0 ? label : 0));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

struct Extracted
{
  vtkSmartPointer<vtkPolyData> Graph;
  std::string Errors;
};

Extracted Extract(vtkImageData* image, int label = 0)
{
  vtkNew<vtkCenterlineExtraction> extract;
  extract->SetInputData(image);
  extract->SetImageLabel(label);
  MessageLog log;
  log.Watch(extract);
  extract->Update();
  return { extract->GetOutput(), log.Errors() };
}
}

TEST(ImageSurface, MasksAndLevelSetsGiveTheirAxes)
{
  // A Y and a torus, voxelised at a fifth of their radius; the composite takes the
  // image directly, every parameter at its default.
  const auto y = YAxis(5, 30);
  const auto torus = TorusAxis(20, 5);
  struct Case
  {
    const char* Name;
    const std::vector<Segment>* Axis;
    bool LevelSet;
    int Ends, Junctions, Loops;
  };
  for (const Case& c : { Case{ "Y mask", &y, false, 3, 1, 0 },
         Case{ "Y level set", &y, true, 3, 1, 0 }, Case{ "torus mask", &torus, false, 0, 0, 1 },
         Case{ "torus level set", &torus, true, 0, 0, 1 } })
  {
    auto image = Voxelised(*c.Axis, 1.0, c.LevelSet);
    Extracted r = Extract(image);
    ASSERT_TRUE(r.Errors.empty()) << c.Name << ": " << r.Errors;
    const GraphStats s = Analyze(r.Graph);
    EXPECT_EQ(s.Components, 1) << c.Name;
    EXPECT_EQ(s.Ends, c.Ends) << c.Name;
    EXPECT_EQ(s.Junctions, c.Junctions) << c.Name;
    EXPECT_EQ(s.Loops, c.Loops) << c.Name;
    // Away from the ends, within a tenth of the radius of the axis for a level set,
    // 0.15 for a mask (its boundary is a staircase of up to half a voxel: 0.1 radius).
    EXPECT_LT(MaxDistanceToAxis(r.Graph, *c.Axis, 2), c.LevelSet ? 0.5 : 0.75) << c.Name;
  }
}

TEST(ImageSurface, ALabelSelectsItsVoxels)
{
  // Label 1: a Y; label 2: a torus beside it. Label 2 alone gives the loop; 0, both.
  const auto y = YAxis(5, 30);
  auto torusAxis = TorusAxis(20, 5);
  for (Segment& s : torusAxis)
  {
    s.A[0] += 70;
    s.B[0] += 70;
  }
  std::vector<Segment> both = y;
  both.insert(both.end(), torusAxis.begin(), torusAxis.end());
  auto image = Voxelised(both, 1.0, false);
  auto* values = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    double p[3];
    image->GetPoint(i, p);
    if (values->GetValue(i) && DistanceToAxis(torusAxis, p) < 5)
    {
      values->SetValue(i, 2);
    }
  }
  Extracted torus = Extract(image, 2);
  ASSERT_TRUE(torus.Errors.empty()) << torus.Errors;
  GraphStats s = Analyze(torus.Graph);
  EXPECT_EQ(s.Components, 1);
  EXPECT_EQ(s.Loops, 1);
  EXPECT_EQ(s.Ends, 0);
  Extracted all = Extract(image, 0);
  ASSERT_TRUE(all.Errors.empty()) << all.Errors;
  s = Analyze(all.Graph);
  EXPECT_EQ(s.Components, 2);
  EXPECT_EQ(s.Loops, 1);
  EXPECT_EQ(s.Ends, 3);
}

TEST(ImageSurface, ImagesWithoutASurfaceAreRefused)
{
  auto y = Voxelised(YAxis(5, 30), 1.0, false);
  auto levelSet = Voxelised(YAxis(5, 30), 1.0, true);
  vtkNew<vtkImageData> flat;
  flat->SetDimensions(20, 20, 1);
  flat->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  vtkNew<vtkImageData> bare;
  bare->SetDimensions(5, 5, 5);
  vtkNew<vtkImageData> empty;
  empty->DeepCopy(y);
  empty->GetPointData()->GetScalars()->Fill(0);
  struct Case
  {
    vtkImageData* Image;
    int Mode;
    int Label;
    double Iso;
    const char* Error;
  };
  for (const Case& c : {
         Case{ empty, vtkImageSurface::AUTOMATIC, 0, 0, "no non-zero voxel" },
         Case{ y, vtkImageSurface::AUTOMATIC, 7, 0,
           "no voxel of label 7 (the values run from 0 to 1)" },
         Case{ flat, vtkImageSurface::AUTOMATIC, 0, 0, "is 2D (20 x 20 x 1 voxels)" },
         Case{ bare, vtkImageSurface::AUTOMATIC, 0, 0, "no point scalars" },
         Case{ levelSet, vtkImageSurface::LEVEL_SET, 0, -100, "never crosses ImageIsoValue -100" },
       })
  {
    vtkNew<vtkCenterlineExtraction> extract;
    extract->SetInputData(c.Image);
    extract->SetImageMode(c.Mode);
    extract->SetImageLabel(c.Label);
    extract->SetImageIsoValue(c.Iso);
    MessageLog log;
    log.Watch(extract);
    extract->Update();
    EXPECT_NE(log.Errors().find(c.Error), std::string::npos) << c.Error << " -> " << log.Errors();
    EXPECT_EQ(extract->GetOutput()->GetNumberOfPoints(), 0) << c.Error;
  }
}

TEST(ImageSurface, AutomaticModeTellsLevelSetsFromMasks)
{
  vtkNew<vtkImageSurface> surface;
  EXPECT_EQ(surface->ResolveMode(Voxelised(YAxis(5, 10), 1.0, true)), vtkImageSurface::LEVEL_SET);
  EXPECT_EQ(surface->ResolveMode(Voxelised(YAxis(5, 10), 1.0, false)), vtkImageSurface::MASK);
  surface->SetImageModeToMask();
  EXPECT_EQ(surface->ResolveMode(Voxelised(YAxis(5, 10), 1.0, true)), vtkImageSurface::MASK);
}
