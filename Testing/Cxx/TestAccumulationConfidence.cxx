// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "TestShapes.h"

#include "vtkAccumulationConfidence.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkNormalAccumulation.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace testshapes;

namespace
{
struct Maps
{
  vtkSmartPointer<vtkImageData> Image;
  std::string Errors;
  vtkDataArray* Get(const char* name) { return this->Image->GetPointData()->GetArray(name); }
};

Maps Vote(vtkPolyData* accumulated, vtkPolyData* voting, double dacc, int minimum = 2)
{
  vtkNew<vtkNormalAccumulation> accumulate;
  accumulate->SetInputData(accumulated);
  accumulate->SetAccumulationDistance(dacc);
  vtkNew<vtkAccumulationConfidence> vote;
  vote->SetInputConnection(accumulate->GetOutputPort());
  vote->SetSurfaceData(voting);
  vote->SetMinimumAccumulation(minimum);
  MessageLog log;
  log.Watch(vote);
  vote->Update();
  return { vote->GetOutput(), log.Errors() };
}

// For a tube along z from 0 to 40: between z = 8 and 32, every voxel of
// confidence 0.5 or more lies within `tolerance` of the axis, and every slice has one.
void ExpectConfidentOnAxis(Maps& maps, double tolerance)
{
  vtkDataArray* confidence = maps.Get("Confidence");
  std::set<long> slices, confidentSlices;
  for (vtkIdType v = 0; v < maps.Image->GetNumberOfPoints(); ++v)
  {
    double p[3];
    maps.Image->GetPoint(v, p);
    if (p[2] <= 8 || p[2] >= 32)
    {
      continue;
    }
    const long slice = std::lround(p[2] * 1000);
    slices.insert(slice);
    if (confidence->GetTuple1(v) >= 0.5)
    {
      EXPECT_LE(std::hypot(p[0], p[1]), tolerance)
        << "confident voxel off the axis at z = " << p[2];
      confidentSlices.insert(slice);
    }
  }
  EXPECT_GE(slices.size(), 23u);
  EXPECT_EQ(confidentSlices, slices);
}
}

TEST(AccumulationConfidence, ConfidenceIsAShareAndPeaksOnTheAxis)
{
  auto surface = TubeSurface(StraightAxis(5, 40), 0.5);
  Maps maps = Vote(surface, surface, 8);
  ASSERT_TRUE(maps.Errors.empty()) << maps.Errors;
  vtkDataArray* confidence = maps.Get("Confidence");
  ASSERT_NE(confidence, nullptr);
  ASSERT_NE(maps.Get("Accumulation"), nullptr);
  EXPECT_EQ(maps.Image->GetPointData()->GetScalars(), confidence);
  double range[2];
  confidence->GetRange(range);
  EXPECT_GE(range[0], 0.0);
  EXPECT_LE(range[1], 1.0);
  // Confident voxels (>= 0.5) away from the caps are the voxels of the axis,
  // and there is one in every slice.
  ExpectConfidentOnAxis(maps, 1.0);
}

TEST(AccumulationConfidence, OneSidedScanStillPeaksOnTheAxis)
{
  auto half = OneSided(TubeSurface(StraightAxis(5, 40), 0.5), { 0, 1, 0 });
  Maps maps = Vote(half, half, 8);
  ExpectConfidentOnAxis(maps, 1.5);
}

TEST(AccumulationConfidence, RadiusOnTheAxisIsTheTubeRadius)
{
  auto surface = TubeSurface(StraightAxis(5, 40), 0.5);
  Maps maps = Vote(surface, surface, 8);
  vtkDataArray* radius = maps.Get("Radius");
  ASSERT_NE(radius, nullptr);
  double axis[3] = { 0, 0, 20 };
  EXPECT_NEAR(radius->GetTuple1(maps.Image->FindPoint(axis)), 5.0, 0.5);
}

TEST(AccumulationConfidence, SparselyCrossedVoxelsHaveNoConfidence)
{
  auto surface = TubeSurface(StraightAxis(5, 40), 0.5);
  for (int minimum : { 2, 50 })
  {
    Maps maps = Vote(surface, surface, 8, minimum);
    vtkDataArray* confidence = maps.Get("Confidence");
    vtkDataArray* counts = maps.Get("Accumulation");
    int nonZero = 0;
    for (vtkIdType v = 0; v < maps.Image->GetNumberOfPoints(); ++v)
    {
      if (counts->GetTuple1(v) < minimum)
      {
        ASSERT_EQ(confidence->GetTuple1(v), 0.0);
      }
      nonZero += confidence->GetTuple1(v) > 0;
    }
    EXPECT_GT(nonZero, 0);
  }
}

TEST(AccumulationConfidence, SameMapsOnOneAndManyThreads)
{
  auto surface = Reversed(TubeSurface(YAxis(5, 25), 0.5), 0.2);
  vtkSMPTools::Initialize(1);
  ASSERT_EQ(vtkSMPTools::GetEstimatedNumberOfThreads(), 1);
  Maps one = Vote(surface, surface, 8);
  vtkSMPTools::Initialize(4);
  ASSERT_GT(vtkSMPTools::GetEstimatedNumberOfThreads(), 1);
  Maps many = Vote(surface, surface, 8);
  vtkSMPTools::Initialize(0);
  for (const char* name : { "Confidence", "Radius" })
  {
    vtkDataArray* a = one.Get(name);
    vtkDataArray* b = many.Get(name);
    ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples());
    for (vtkIdType v = 0; v < a->GetNumberOfTuples(); ++v)
    {
      ASSERT_EQ(a->GetTuple1(v), b->GetTuple1(v)) << name << " at voxel " << v;
    }
  }
}

TEST(AccumulationConfidence, RaysCarriedAtThePrecisionOfTheSurfacesPointsVoteAsIfSampledAgain)
{
  // The image carries its rays' origins as floats when the surface's points are floats
  // (half the memory), as doubles when they are doubles; the votes walked from them
  // must be those of the rays sampled again from the surface (an image without
  // them), voxel for voxel: the accumulation counted the same rays.
  auto floats = Reversed(TubeSurface(YAxis(5, 25), 0.5), 0.2);
  ASSERT_EQ(floats->GetPoints()->GetDataType(), VTK_FLOAT);
  vtkNew<vtkPolyData> doubles;
  doubles->DeepCopy(floats);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->DeepCopy(floats->GetPoints());
  doubles->SetPoints(points);
  for (vtkPolyData* surface : { static_cast<vtkPolyData*>(floats), doubles.Get() })
  {
    const bool isFloat = surface->GetPoints()->GetDataType() == VTK_FLOAT;
    vtkNew<vtkNormalAccumulation> accumulate;
    accumulate->SetInputData(surface);
    accumulate->SetAccumulationDistance(8);
    accumulate->Update();
    vtkAbstractArray* origins =
      accumulate->GetOutput()->GetFieldData()->GetAbstractArray("RayOrigins");
    ASSERT_NE(origins, nullptr);
    EXPECT_EQ(origins->GetDataType(), isFloat ? VTK_FLOAT : VTK_DOUBLE);
    vtkNew<vtkImageData> bare; // the same counts, without the rays
    bare->DeepCopy(accumulate->GetOutput());
    bare->GetFieldData()->RemoveArray("RayOrigins");
    bare->GetFieldData()->RemoveArray("RayNormals");
    vtkSmartPointer<vtkImageData> maps[2];
    for (int k = 0; k < 2; ++k)
    {
      vtkNew<vtkAccumulationConfidence> vote;
      if (k == 0)
      {
        vote->SetInputConnection(accumulate->GetOutputPort());
      }
      else
      {
        vote->SetInputData(bare);
      }
      vote->SetSurfaceData(surface);
      MessageLog log;
      log.Watch(vote);
      vote->Update();
      ASSERT_TRUE(log.Errors().empty()) << log.Errors();
      maps[k] = vote->GetOutput();
    }
    for (const char* name : { "Confidence", "Radius" })
    {
      vtkDataArray* a = maps[0]->GetPointData()->GetArray(name);
      vtkDataArray* b = maps[1]->GetPointData()->GetArray(name);
      ASSERT_TRUE(a && b) << name;
      ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples());
      vtkIdType differ = 0, nonzero = 0;
      for (vtkIdType v = 0; v < a->GetNumberOfTuples(); ++v)
      {
        differ += a->GetTuple1(v) != b->GetTuple1(v) ? 1 : 0;
        nonzero += a->GetTuple1(v) != 0 ? 1 : 0;
      }
      EXPECT_GT(nonzero, 50) << name; // (the Y's axes)
      EXPECT_EQ(differ, 0) << name << (isFloat ? " (floats)" : " (doubles)");
    }
  }
}

TEST(AccumulationConfidence, ADifferentSurfaceIsRefused)
{
  auto surface = TubeSurface(StraightAxis(5, 40), 0.5);
  auto other = TubeSurface(StraightAxis(5, 20), 0.5);
  Maps maps = Vote(surface, other, 8);
  EXPECT_NE(maps.Errors.find("same surface"), std::string::npos) << maps.Errors;
  EXPECT_EQ(maps.Image->GetNumberOfPoints(), 0);
}

TEST(AccumulationConfidence, AnImageWithoutRayParametersIsRefused)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 4, 4);
  image->AllocateScalars(VTK_UNSIGNED_INT, 1);
  image->GetPointData()->GetScalars()->SetName("Accumulation");
  auto surface = TubeSurface(StraightAxis(1, 2), 0.5);
  vtkNew<vtkAccumulationConfidence> vote;
  vote->SetInputData(image);
  vote->SetSurfaceData(surface);
  MessageLog log;
  log.Watch(vote);
  vote->Update();
  EXPECT_NE(log.Errors().find("not an accumulation image"), std::string::npos) << log.Errors();
  EXPECT_EQ(vote->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(AccumulationConfidence, EmptyAccumulationGivesEmptyImage)
{
  vtkNew<vtkImageData> image;
  vtkNew<vtkPolyData> surface;
  vtkNew<vtkAccumulationConfidence> vote;
  vote->SetInputData(image);
  vote->SetSurfaceData(surface);
  MessageLog log;
  log.Watch(vote);
  vote->Update();
  EXPECT_TRUE(log.Errors().empty()) << log.Errors();
  EXPECT_EQ(vote->GetOutput()->GetNumberOfPoints(), 0);
}
