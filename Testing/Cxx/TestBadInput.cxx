// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
//
// The bad inputs of the README's table, one test each: a one-line error naming
// the problem (or a warning where the result is still right) and an empty,
// valid output; never a crash.
#include "TestShapes.h"

#include "vtkAccumulationConfidence.h"
#include "vtkCellArray.h"
#include "vtkCenterlineExtraction.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGeodesicCenterlineGraph.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkNormalAccumulation.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStripper.h"

#include <gtest/gtest.h>

#include <limits>

using namespace testshapes;

namespace
{
struct Result
{
  vtkSmartPointer<vtkPolyData> Graph;
  std::string Errors;
  std::string Warnings;
};

Result Extract(vtkPolyData* input, double dacc = 8, double voxel = 0)
{
  vtkNew<vtkCenterlineExtraction> extract;
  extract->SetInputData(input);
  extract->SetAccumulationDistance(dacc);
  extract->SetVoxelSize(voxel);
  MessageLog log;
  log.Watch(extract);
  extract->Update();
  return { extract->GetOutput(), log.Errors(), log.Warnings() };
}

vtkSmartPointer<vtkPolyData> Cloud(
  const std::vector<Vec3>& points, const std::vector<Vec3>& normals)
{
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> p;
  for (const Vec3& x : points)
  {
    p->InsertNextPoint(x.data());
  }
  cloud->SetPoints(p);
  if (!normals.empty())
  {
    vtkNew<vtkFloatArray> n;
    n->SetName("Normals");
    n->SetNumberOfComponents(3);
    for (const Vec3& v : normals)
    {
      n->InsertNextTuple(v.data());
    }
    cloud->GetPointData()->SetNormals(n);
  }
  return cloud;
}

vtkSmartPointer<vtkPolyData> Tube()
{
  return TubeSurface(StraightAxis(5, 30), 0.5);
}

#define EXPECT_ERROR(result, text)                                                                 \
  do                                                                                               \
  {                                                                                                \
    EXPECT_NE((result).Errors.find(text), std::string::npos) << "errors: " << (result).Errors;     \
    EXPECT_EQ((result).Graph->GetNumberOfPoints(), 0);                                             \
    EXPECT_EQ((result).Graph->GetNumberOfCells(), 0);                                              \
  } while (false)
}

TEST(BadInput, EmptyInputGivesEmptyOutputWithoutError)
{
  vtkNew<vtkPolyData> empty;
  Result r = Extract(empty);
  EXPECT_TRUE(r.Errors.empty()) << r.Errors;
  EXPECT_EQ(r.Graph->GetNumberOfPoints(), 0);
}

TEST(BadInput, NaNCoordinates)
{
  vtkNew<vtkPolyData> mesh;
  mesh->DeepCopy(Tube());
  mesh->GetPoints()->SetPoint(0, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  EXPECT_ERROR(Extract(mesh), "non-finite coordinates");
}

TEST(BadInput, InfiniteCoordinates)
{
  vtkNew<vtkPolyData> mesh;
  mesh->DeepCopy(Tube());
  mesh->GetPoints()->SetPoint(0, 0, std::numeric_limits<double>::infinity(), 0);
  EXPECT_ERROR(Extract(mesh), "non-finite coordinates");
  EXPECT_ERROR(Extract(mesh, 0), "non-finite coordinates"); // also when estimating the distance
}

TEST(BadInput, AllPointsIdentical)
{
  vtkNew<vtkPolyData> mesh;
  mesh->DeepCopy(Tube());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    mesh->GetPoints()->SetPoint(i, 1, 2, 3);
  }
  EXPECT_ERROR(Extract(mesh), "faces have no area");
  EXPECT_ERROR(Extract(mesh, 0), "faces have no area");
}

TEST(BadInput, OnlyDegenerateFaces)
{
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 4; ++i)
  {
    points->InsertNextPoint(i, 0, 0);
  }
  vtkNew<vtkCellArray> polys;
  const vtkIdType a[3] = { 0, 1, 2 }, b[3] = { 1, 2, 3 }, c[3] = { 0, 0, 3 };
  polys->InsertNextCell(3, a);
  polys->InsertNextCell(3, b);
  polys->InsertNextCell(3, c);
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  EXPECT_ERROR(Extract(mesh, 1), "faces have no area");
}

TEST(BadInput, PointCloudTooSmallForNormals)
{
  EXPECT_ERROR(Extract(Cloud({ { 0, 0, 0 }, { 1, 0, 0 } }, {}), 1), "too few points to estimate");
}

TEST(BadInput, PointCloudWithZeroLengthNormals)
{
  EXPECT_ERROR(Extract(Cloud({ { 0, 0, 0 }, { 1, 0, 0 } }, { { 0, 0, 0 }, { 0, 0, 0 } }), 1),
    "none of the 2 points has a usable");
}

TEST(BadInput, SomeZeroLengthNormalsAreSkippedWithAWarning)
{
  auto cloud = PointCloud(Tube());
  cloud->GetPointData()->GetNormals()->SetTuple3(7, 0, 0, 0);
  Result r = Extract(cloud);
  EXPECT_TRUE(r.Errors.empty()) << r.Errors;
  EXPECT_NE(r.Warnings.find("1 points were skipped"), std::string::npos) << r.Warnings;
  EXPECT_EQ(Analyze(r.Graph).Ends, 2);
}

TEST(BadInput, PolygonFacesGiveTheSameCenterlineAsTriangles)
{
  // The tube as triangle strips (vtkStripper), then as its triangles.
  vtkNew<vtkStripper> strips;
  strips->SetInputData(Tube());
  strips->Update();
  ASSERT_GT(strips->GetOutput()->GetNumberOfStrips(), 0);
  Result fromStrips = Extract(strips->GetOutput());
  Result fromTriangles = Extract(Tube());
  EXPECT_TRUE(fromStrips.Errors.empty()) << fromStrips.Errors;
  EXPECT_EQ(Analyze(fromStrips.Graph).Ends, 2);
  EXPECT_EQ(fromStrips.Graph->GetNumberOfPoints(), fromTriangles.Graph->GetNumberOfPoints());
  // A square made of one quad and of two triangles casts the same number of rays.
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(1, 1, 0);
  points->InsertNextPoint(0, 1, 0);
  vtkNew<vtkCellArray> quad, triangles;
  const vtkIdType q[4] = { 0, 1, 2, 3 }, t1[3] = { 0, 1, 2 }, t2[3] = { 0, 2, 3 };
  quad->InsertNextCell(4, q);
  triangles->InsertNextCell(3, t1);
  triangles->InsertNextCell(3, t2);
  vtkIdType rays[2];
  int k = 0;
  for (vtkCellArray* cells : { quad.GetPointer(), triangles.GetPointer() })
  {
    vtkNew<vtkPolyData> square;
    square->SetPoints(points);
    square->SetPolys(cells);
    vtkNew<vtkNormalAccumulation> accumulate;
    accumulate->SetInputData(square);
    accumulate->SetAccumulationDistance(0.5);
    accumulate->SetVoxelSize(0.1);
    accumulate->Update();
    rays[k++] = accumulate->GetOutput()
                  ->GetFieldData()
                  ->GetAbstractArray("RayAlongNormal")
                  ->GetNumberOfTuples();
  }
  EXPECT_EQ(rays[0], 400); // 1 area / 0.01 voxel area * 4
  EXPECT_EQ(rays[0], rays[1]);
}

TEST(BadInput, NonManifoldEdgesAreFine)
{
  // A fin (a triangle sharing an edge of the tube) makes a non-manifold edge.
  auto tube = Tube();
  vtkNew<vtkPolyData> mesh;
  mesh->DeepCopy(tube);
  vtkIdType n;
  const vtkIdType* ids;
  mesh->GetPolys()->GetCellAtId(0, n, ids);
  double a[3];
  mesh->GetPoint(ids[0], a);
  const vtkIdType apex = mesh->GetPoints()->InsertNextPoint(a[0] + 3, a[1] + 3, a[2]);
  const vtkIdType fin[3] = { ids[0], ids[1], apex };
  mesh->GetPolys()->InsertNextCell(3, fin);
  Result r = Extract(mesh);
  EXPECT_TRUE(r.Errors.empty()) << r.Errors;
  EXPECT_EQ(Analyze(r.Graph).Components, 1);
}

TEST(BadInput, NegativeDistancesAndOutOfRangeParametersAreClamped)
{
  // VTK's convention: setters clamp to the documented range (the command line
  // tool refuses such values instead, exit code 2).
  vtkNew<vtkCenterlineExtraction> extract;
  extract->SetAccumulationDistance(-3); // 0: estimated
  EXPECT_EQ(extract->GetAccumulationDistance(), 0);
  extract->SetConfidenceThreshold(1.5);
  EXPECT_EQ(extract->GetConfidenceThreshold(), 1.0);
  extract->SetConfidenceThreshold(-0.5);
  EXPECT_EQ(extract->GetConfidenceThreshold(), 0.0);
  extract->SetVoxelSize(-1);
  EXPECT_EQ(extract->GetVoxelSize(), 0);
  extract->SetOrientationMode(7);
  EXPECT_EQ(extract->GetOrientationMode(), vtkNormalAccumulation::AUTOMATIC);
}

TEST(BadInput, VoxelSizeOverTheMemoryGuard)
{
  Result r = Extract(Tube(), 8, 0.001);
  EXPECT_ERROR(r, "MaximumNumberOfVoxels");
  // The advice names the values to set (a grid this large, 4e13 voxels, is held in
  // blocks only if the guard allows its table of pages of blocks, and then only if
  // the blocks the rays cross fit: the advice says so).
  EXPECT_NE(r.Errors.find("raise VoxelSize to at least "), std::string::npos) << r.Errors;
  EXPECT_NE(r.Errors.find("or MaximumNumberOfVoxels to at least "), std::string::npos) << r.Errors;
  EXPECT_NE(r.Errors.find("the blocks the rays cross may need more"), std::string::npos)
    << r.Errors;
}

TEST(BadInput, MixedUnits)
{
  // A tube of radius 5 mm with the distance given in metres: the grid would be
  // enormous, and the error says which parameter to change.
  EXPECT_ERROR(Extract(Tube(), 0.008), "MaximumNumberOfVoxels");
  // The other way round: a ray longer than the whole shape gets a warning.
  Result r = Extract(Tube(), 8000);
  EXPECT_NE(r.Warnings.find("is it in the input's units?"), std::string::npos) << r.Warnings;
  EXPECT_ERROR(r, "too small for voxels of 1000"); // and the voxels are larger than the tube
}

TEST(BadInput, AForcedOrientationThatPointsAwayGetsAWarning)
{
  // TubeSurface's normals point outward: Inward casts the rays away from the axis.
  for (int mode : { vtkNormalAccumulation::INWARD, vtkNormalAccumulation::OUTWARD,
         vtkNormalAccumulation::AUTOMATIC })
  {
    vtkNew<vtkCenterlineExtraction> extract;
    extract->SetInputData(Tube());
    extract->SetAccumulationDistance(8);
    extract->SetOrientationMode(mode);
    MessageLog log;
    log.Watch(extract);
    extract->Update();
    const bool warned = log.Warnings().find("may point the other way") != std::string::npos;
    EXPECT_EQ(warned, mode == vtkNormalAccumulation::INWARD) << mode << ": " << log.Warnings();
  }
}
