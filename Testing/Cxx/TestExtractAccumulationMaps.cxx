// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "TestShapes.h"

#include "vtkAccumulationConfidence.h"
#include "vtkDataArray.h"
#include "vtkExtractAccumulationMaps.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkNormalAccumulation.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

#include <string>

using namespace testshapes;

namespace
{
const char* const MapNames[] = { "Accumulation", "Confidence", "Radius" };

// A thin pipe along the diagonal of its box, cast from one side: most of its grid
// is far from any ray.
vtkSmartPointer<vtkPolyData> DiagonalPipe()
{
  const std::vector<Segment> axis = { { { 0, 0, 0 }, { 80, 80, 80 }, 3, 3 } };
  return OneSided(TubeSurface(axis, 0.6), { 1, -1, 0 });
}
}

TEST(ExtractAccumulationMaps, AGridHeldInBlocksGivesTheMapsOfTheWholeGrid)
{
  // Held in blocks, the maps are field data that a slice does not show; extracted,
  // they must be the point data of the same grid held whole, voxel for voxel.
  auto surface = DiagonalPipe();
  Pipeline whole(surface, 5);
  whole.Vote->Update();
  vtkImageData* expected = whole.Vote->GetOutput();
  const vtkIdType voxels = expected->GetNumberOfPoints();
  ASSERT_GT(voxels, 1500000);

  Pipeline blocks(surface, 5);
  blocks.Accumulate->SetMaximumNumberOfVoxels(voxels / 4);
  vtkNew<vtkExtractAccumulationMaps> extract;
  extract->SetInputConnection(blocks.Vote->GetOutputPort());
  MessageLog log;
  log.Watch(extract);
  extract->Update();
  ASSERT_TRUE(log.Errors().empty()) << log.Errors();
  ASSERT_EQ(blocks.Vote->GetOutput()->GetPointData()->GetArray("Confidence"), nullptr)
    << "the maps are held in blocks";
  vtkImageData* got = extract->GetOutput();
  int a[6], b[6];
  got->GetExtent(a);
  expected->GetExtent(b);
  for (int k = 0; k < 6; ++k)
  {
    EXPECT_EQ(a[k], b[k]) << "extent " << k;
  }
  for (const char* name : MapNames)
  {
    vtkDataArray* mine = got->GetPointData()->GetArray(name);
    vtkDataArray* theirs = expected->GetPointData()->GetArray(name);
    ASSERT_NE(mine, nullptr) << name;
    ASSERT_NE(theirs, nullptr) << name;
    ASSERT_EQ(mine->GetNumberOfTuples(), voxels) << name;
    EXPECT_EQ(mine->GetDataType(), theirs->GetDataType()) << name;
    vtkIdType differ = 0, nonzero = 0;
    for (vtkIdType v = 0; v < voxels; ++v)
    {
      differ += mine->GetComponent(v, 0) != theirs->GetComponent(v, 0) ? 1 : 0;
      nonzero += theirs->GetComponent(v, 0) != 0 ? 1 : 0;
    }
    EXPECT_GT(nonzero, 100) << name; // (confidence and radius: the axis alone)
    EXPECT_EQ(differ, 0) << name;
  }
  EXPECT_STREQ(got->GetPointData()->GetScalars()->GetName(), "Confidence");
}

TEST(ExtractAccumulationMaps, TheVOIAndSampleRatePickTheirVoxels)
{
  Pipeline pipeline(TubeSurface(StraightAxis(3, 30), 0.5), 5);
  pipeline.Vote->Update();
  vtkImageData* image = pipeline.Vote->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  vtkNew<vtkExtractAccumulationMaps> extract;
  extract->SetInputConnection(pipeline.Vote->GetOutputPort());
  extract->SetVOI(3, 20, 2, 17, 1, 1000); // (k beyond the grid: clamped)
  extract->SetSampleRate(2, 3, 1);
  extract->Update();
  vtkImageData* got = extract->GetOutput();
  int e[6];
  got->GetExtent(e);
  EXPECT_EQ(e[0], 2);
  EXPECT_EQ(e[1], 10);
  EXPECT_EQ(e[2], 1);
  EXPECT_EQ(e[3], 5);
  EXPECT_EQ(e[4], 1);
  EXPECT_EQ(e[5], dims[2] - 1);
  double spacing[3], h[3];
  got->GetSpacing(spacing);
  image->GetSpacing(h);
  EXPECT_DOUBLE_EQ(spacing[0], 2 * h[0]);
  EXPECT_DOUBLE_EQ(spacing[1], 3 * h[1]);
  EXPECT_DOUBLE_EQ(spacing[2], h[2]);
  for (const char* name : MapNames)
  {
    vtkDataArray* in = image->GetPointData()->GetArray(name);
    vtkDataArray* out = got->GetPointData()->GetArray(name);
    ASSERT_NE(out, nullptr) << name;
    int checked = 0, nonzero = 0;
    for (int K = e[4]; K <= e[5]; ++K)
    {
      for (int J = e[2]; J <= e[3]; ++J)
      {
        for (int I = e[0]; I <= e[1]; ++I)
        {
          int ijk[3] = { I, J, K }, source[3] = { 2 * I, 3 * J, K };
          double world[3], there[3];
          got->GetPoint(got->ComputePointId(ijk), world);
          image->GetPoint(image->ComputePointId(source), there);
          ASSERT_DOUBLE_EQ(world[0], there[0]);
          ASSERT_DOUBLE_EQ(world[1], there[1]);
          ASSERT_DOUBLE_EQ(world[2], there[2]);
          const double value = in->GetComponent(image->ComputePointId(source), 0);
          ASSERT_EQ(out->GetComponent(got->ComputePointId(ijk), 0), value) << name;
          ++checked;
          nonzero += value > 0 ? 1 : 0;
        }
      }
    }
    EXPECT_EQ(checked, out->GetNumberOfTuples()) << name;
    if (std::string(name) == "Accumulation")
    {
      EXPECT_GT(nonzero, 100);
    }
  }
}

TEST(ExtractAccumulationMaps, ASubExtentIsThePieceAskedFor)
{
  // The pipeline may ask for a piece (ParaView's pieces, a streaming view): the
  // output is that piece of the box, with the values of the whole.
  auto surface = DiagonalPipe();
  Pipeline pipeline(surface, 5);
  pipeline.Accumulate->SetMaximumNumberOfVoxels(400000); // in blocks
  vtkNew<vtkExtractAccumulationMaps> all, part;
  all->SetInputConnection(pipeline.Vote->GetOutputPort());
  part->SetInputConnection(pipeline.Vote->GetOutputPort());
  all->Update();
  int whole[6];
  all->GetOutput()->GetExtent(whole);
  int piece[6] = { whole[0], whole[1], whole[2], whole[3], whole[5] / 3, whole[5] / 2 };
  part->UpdateExtent(piece);
  vtkImageData* got = part->GetOutput();
  int e[6];
  got->GetExtent(e);
  for (int k = 0; k < 6; ++k)
  {
    EXPECT_EQ(e[k], piece[k]) << "extent " << k;
  }
  vtkDataArray* mine = got->GetPointData()->GetArray("Accumulation");
  vtkDataArray* theirs = all->GetOutput()->GetPointData()->GetArray("Accumulation");
  ASSERT_NE(mine, nullptr);
  vtkIdType nonzero = 0;
  for (int K = e[4]; K <= e[5]; ++K)
  {
    for (int J = e[2]; J <= e[3]; ++J)
    {
      for (int I = e[0]; I <= e[1]; ++I)
      {
        int ijk[3] = { I, J, K };
        const double value = theirs->GetComponent(all->GetOutput()->ComputePointId(ijk), 0);
        ASSERT_EQ(mine->GetComponent(got->ComputePointId(ijk), 0), value);
        nonzero += value > 0 ? 1 : 0;
      }
    }
  }
  EXPECT_GT(nonzero, 100);
}

TEST(ExtractAccumulationMaps, BadInputGivesAnErrorAndAnEmptyImage)
{
  const auto errorsOf = [](vtkExtractAccumulationMaps* extract)
  {
    MessageLog log;
    log.Watch(extract);
    extract->Update();
    EXPECT_EQ(extract->GetOutput()->GetNumberOfPoints(), 0) << "an error leaves an empty output";
    return log.Errors();
  };
  vtkNew<vtkImageData> plain; // an image of no filter of ours
  plain->SetDimensions(4, 4, 4);
  vtkNew<vtkExtractAccumulationMaps> extract;
  extract->SetInputData(plain);
  EXPECT_NE(errorsOf(extract).find("no maps"), std::string::npos);

  Pipeline pipeline(TubeSurface(StraightAxis(3, 30), 0.5), 5);
  extract->SetInputConnection(pipeline.Vote->GetOutputPort());
  extract->SetVOI(5000, 6000, 0, 10, 0, 10);
  EXPECT_NE(errorsOf(extract).find("holds no voxel"), std::string::npos);
  extract->SetVOI(0, VTK_INT_MAX, 0, VTK_INT_MAX, 0, VTK_INT_MAX);
  extract->SetMaximumNumberOfVoxels(1000);
  const std::string over = errorsOf(extract);
  EXPECT_NE(over.find("MaximumNumberOfVoxels"), std::string::npos) << over;
  EXPECT_NE(over.find("SampleRate"), std::string::npos) << over;
}

TEST(ExtractAccumulationMaps, MapsHeldInBlocksOfAnotherSizeAreRefused)
{
  // The image says how large its blocks are (AccumulationBlockSize, voxels a side): an
  // image whose blocks are not this build's (one written before the field, in blocks of
  // 8^3, has none) would be read voxel for voxel in the wrong places.
  Pipeline pipeline(DiagonalPipe(), 5);
  pipeline.Accumulate->SetMaximumNumberOfVoxels(400000);
  pipeline.Vote->Update();
  vtkNew<vtkImageData> image;
  image->DeepCopy(pipeline.Vote->GetOutput());
  vtkFieldData* fields = image->GetFieldData();
  vtkDataArray* size = fields->GetArray("AccumulationBlockSize");
  ASSERT_NE(size, nullptr);
  const double edge = size->GetComponent(0, 0);
  const vtkIdType slots = fields->GetAbstractArray("AccumulationBlocks")->GetNumberOfTuples();
  EXPECT_EQ(fields->GetAbstractArray("Accumulation")->GetNumberOfTuples(),
    slots * static_cast<vtkIdType>(edge * edge * edge));

  const auto errorsOf = [&](bool refused)
  {
    vtkNew<vtkExtractAccumulationMaps> extract;
    extract->SetInputData(image);
    MessageLog log;
    log.Watch(extract);
    extract->Update();
    EXPECT_EQ(extract->GetOutput()->GetNumberOfPoints() == 0, refused);
    return log.Errors();
  };
  EXPECT_TRUE(errorsOf(false).empty());
  size->SetComponent(0, 0, 2 * edge);
  const std::string other = errorsOf(true);
  EXPECT_NE(
    other.find("blocks of " + std::to_string(static_cast<int>(2 * edge)) + "^3"), std::string::npos)
    << other;
  fields->RemoveArray("AccumulationBlockSize");
  const std::string older = errorsOf(true);
  EXPECT_NE(older.find("blocks of 8^3"), std::string::npos) << older;
}
