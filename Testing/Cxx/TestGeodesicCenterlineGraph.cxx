// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
//
// The whole method on shapes whose centerline is known on paper: the graph must
// lie on the axis and have the axis' topology, for complete and one-sided scans.
#include "TestShapes.h"

#include "vtkAccumulationConfidence.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGeodesicCenterlineGraph.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkNormalAccumulation.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedIntArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>

using namespace testshapes;

namespace
{
// The three filters chained; voxel = dacc / 8. `refine`: the graph filter gets
// the surface too and moves its vertices onto the rays.
vtkSmartPointer<vtkPolyData> Centerline(vtkPolyData* surface, double dacc,
  int orientation = vtkNormalAccumulation::AUTOMATIC, bool refine = true, bool smooth = true)
{
  Pipeline pipeline(surface, dacc, refine);
  pipeline.Accumulate->SetOrientationMode(orientation);
  pipeline.Accumulate->SetSmoothNormals(smooth);
  return pipeline.Update();
}

// Mean and largest distance to the axis of a tube along z, over vertices away from the ends.
void AxisError(vtkPolyData* graph, double zmin, double zmax, double& meanY, double& worst)
{
  double sum = 0;
  int n = 0;
  worst = 0;
  for (vtkIdType i = 0; i < graph->GetNumberOfPoints(); ++i)
  {
    double p[3];
    graph->GetPoint(i, p);
    if (p[2] > zmin && p[2] < zmax)
    {
      sum += p[1];
      worst = std::max(worst, std::hypot(p[0], p[1]));
      ++n;
    }
  }
  meanY = n ? sum / n : 1e9;
}

// A confidence image made by hand, in the plane k = 10 of a grid of unit voxels:
// voxels set with Confident() have confidence 1, the given radius and count
// (votes = count); all others 0.
struct ConfidentImage
{
  vtkNew<vtkImageData> Image;
  vtkNew<vtkFloatArray> Confidence, Radius;
  vtkNew<vtkUnsignedIntArray> Accumulation;
  ConfidentImage(int nx, int ny)
  {
    this->Image->SetDimensions(nx, ny, 20);
    this->Image->SetSpacing(1, 1, 1);
    this->Confidence->SetName("Confidence");
    this->Radius->SetName("Radius");
    this->Accumulation->SetName("Accumulation");
    for (vtkDataArray* a :
      std::initializer_list<vtkDataArray*>{ this->Confidence, this->Radius, this->Accumulation })
    {
      a->SetNumberOfTuples(this->Image->GetNumberOfPoints());
      a->FillComponent(0, 0);
      this->Image->GetPointData()->AddArray(a);
    }
  }
  void Confident(int i, int j, double radius, vtkTypeUInt32 count = 10)
  {
    int ijk[3] = { i, j, 10 };
    const vtkIdType v = this->Image->ComputePointId(ijk);
    this->Confidence->SetValue(v, 1.f);
    this->Radius->SetValue(v, static_cast<float>(radius));
    this->Accumulation->SetValue(v, count);
  }
};

constexpr double R = 5.0;    // tube radius
constexpr double Dacc = 8.0; // ray length, so the voxel is 1
constexpr double Voxel = Dacc / 8;
}

TEST(GeodesicCenterlineGraph, StraightCylinderGivesItsAxis)
{
  const auto axis = StraightAxis(R, 40);
  auto graph = Centerline(TubeSurface(axis, 0.5), Dacc);
  const GraphStats s = Analyze(graph);
  EXPECT_EQ(s.Components, 1);
  EXPECT_EQ(s.Ends, 2);
  EXPECT_EQ(s.Junctions, 0);
  EXPECT_EQ(s.Loops, 0);
  EXPECT_GE(s.Vertices, 10); // one vertex per 3 voxels along 40
  EXPECT_LT(MaxDistanceToAxis(graph, axis), 0.5 * Voxel);
  // One branch, as long as the axis up to about a band at each end.
  ASSERT_EQ(graph->GetNumberOfLines(), 1);
  const double length = graph->GetCellData()->GetArray("Length")->GetTuple1(0);
  EXPECT_GT(length, 40 - 2 * 3 * Voxel);
  EXPECT_LT(length, 40 + 2 * R);
}

TEST(GeodesicCenterlineGraph, RadiusIsTheTubeRadius)
{
  auto graph = Centerline(TubeSurface(StraightAxis(R, 40), 0.5), Dacc);
  vtkDataArray* radius = graph->GetPointData()->GetArray("Radius");
  ASSERT_NE(radius, nullptr);
  // Vertices away from the caps: the mean distance from their axis to the voting
  // rays' origins.
  int checked = 0;
  for (vtkIdType i = 0; i < graph->GetNumberOfPoints(); ++i)
  {
    double p[3];
    graph->GetPoint(i, p);
    if (p[2] > R + 3 && p[2] < 40 - R - 3)
    {
      EXPECT_NEAR(radius->GetTuple1(i), R, 0.1 * R) << "vertex at z = " << p[2];
      ++checked;
    }
  }
  EXPECT_GT(checked, 5);
}

TEST(GeodesicCenterlineGraph, RadiusOfAThinTubeIsNotTheDistanceAlongItsBand)
{
  // A tube two voxels in radius (the octaves take a tube as resolved from there): a
  // vertex's voters start anywhere along its band, three voxels long, so their
  // distance to it holds up to 1.5 voxels along the axis (sqrt(r^2 + a^2): about 9%
  // more than r). The radius is their distance to its axis. With noise too, whose
  // normals tilt the rays along the axis.
  const double r = 2;
  const auto axis = StraightAxis(r, 40);
  for (const double noise : { 0.0, 0.1 })
  {
    auto surface = TubeSurface(axis, 0.25);
    if (noise > 0)
    {
      surface = Noisy(surface, noise * r);
    }
    auto graph = Centerline(surface, Dacc);
    vtkDataArray* radius = graph->GetPointData()->GetArray("Radius");
    ASSERT_NE(radius, nullptr);
    std::vector<double> errors;
    for (vtkIdType i = 0; i < graph->GetNumberOfPoints(); ++i)
    {
      double p[3];
      graph->GetPoint(i, p);
      if (p[2] > r + 3 && p[2] < 40 - r - 3)
      {
        errors.push_back(std::abs(radius->GetTuple1(i) - r) / r);
      }
    }
    ASSERT_GT(errors.size(), 5u) << noise;
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    EXPECT_LT(errors[errors.size() / 2], 0.03) << "noise " << noise;
  }
}

TEST(GeodesicCenterlineGraph, OneSidedCylinderGivesItsAxis)
{
  const auto axis = StraightAxis(R, 40);
  auto graph = Centerline(OneSided(TubeSurface(axis, 0.5), { 0, 1, 0 }), Dacc);
  const GraphStats s = Analyze(graph);
  EXPECT_EQ(s.Components, 1);
  EXPECT_EQ(s.Ends, 2);
  EXPECT_EQ(s.Junctions, 0);
  EXPECT_LT(MaxDistanceToAxis(graph, axis), 1.0 * Voxel);
}

TEST(GeodesicCenterlineGraph, TorusGivesOneClosedLoop)
{
  const auto axis = TorusAxis(20, R);
  auto graph = Centerline(TubeSurface(axis, 0.5), Dacc);
  const GraphStats s = Analyze(graph);
  EXPECT_EQ(s.Components, 1);
  EXPECT_EQ(s.Loops, 1);
  EXPECT_EQ(s.Ends, 0);
  EXPECT_EQ(s.Junctions, 0);
  EXPECT_LT(MaxDistanceToAxis(graph, axis), 0.5 * Voxel);
  // A loop without junction is one polyline closed on itself.
  ASSERT_EQ(graph->GetNumberOfLines(), 1);
  auto it = vtk::TakeSmartPointer(graph->GetLines()->NewIterator());
  it->GoToFirstCell();
  vtkIdType n;
  const vtkIdType* ids;
  it->GetCurrentCell(n, ids);
  EXPECT_EQ(ids[0], ids[n - 1]);
}

TEST(GeodesicCenterlineGraph, OneSidedTorusGivesOneClosedLoop)
{
  const auto axis = TorusAxis(20, R);
  auto graph = Centerline(OneSided(TubeSurface(axis, 0.5), { 0, 0, 1 }), Dacc);
  const GraphStats s = Analyze(graph);
  EXPECT_EQ(s.Components, 1);
  EXPECT_EQ(s.Loops, 1);
  EXPECT_EQ(s.Ends, 0);
  EXPECT_LT(MaxDistanceToAxis(graph, axis), 1.0 * Voxel);
}

TEST(GeodesicCenterlineGraph, YHasOneJunctionOfDegreeThree)
{
  const auto axis = YAxis(R, 30);
  auto graph = Centerline(TubeSurface(axis, 0.5), Dacc);
  const GraphStats s = Analyze(graph);
  EXPECT_EQ(s.Components, 1);
  EXPECT_EQ(s.Ends, 3);
  EXPECT_EQ(s.Junctions, 1);
  EXPECT_EQ(s.MaxDegree, 3);
  EXPECT_EQ(s.Loops, 0);
  EXPECT_EQ(graph->GetNumberOfLines(), 3);
  EXPECT_LT(MaxDistanceToAxis(graph, axis, 0, 2), 0.5 * Voxel);
  // The junction where the three axes meet.
  EXPECT_LT(MaxJunctionDistance(graph, { 0, 0, 0 }), 0.5 * Voxel);
}

TEST(GeodesicCenterlineGraph, OneSidedYHasOneJunctionOfDegreeThree)
{
  const auto axis = YAxis(R, 30);
  auto graph = Centerline(OneSided(TubeSurface(axis, 0.5), { 0, 0, 1 }), Dacc);
  const GraphStats s = Analyze(graph);
  EXPECT_EQ(s.Components, 1);
  EXPECT_EQ(s.Ends, 3);
  EXPECT_EQ(s.Junctions, 1);
  EXPECT_EQ(s.MaxDegree, 3);
  EXPECT_LT(MaxDistanceToAxis(graph, axis, 0, 2), 1.0 * Voxel);
  EXPECT_LT(MaxJunctionDistance(graph, { 0, 0, 0 }), 2.0 * Voxel);
}

TEST(GeodesicCenterlineGraph, TwoSeparateTubesGiveTwoComponents)
{
  auto first = TubeSurface(StraightAxis(R, 30), 0.5);
  auto second = Translated(first, { 30, 0, 0 });
  auto graph = Centerline(Merged(first, second), Dacc);
  const GraphStats s = Analyze(graph);
  EXPECT_EQ(s.Components, 2);
  EXPECT_EQ(s.Ends, 4);
  EXPECT_EQ(s.Junctions, 0);
}

TEST(GeodesicCenterlineGraph, OrientedPointCloudGivesTheAxis)
{
  const auto axis = StraightAxis(R, 40);
  auto graph = Centerline(PointCloud(TubeSurface(axis, 0.5)), Dacc);
  const GraphStats s = Analyze(graph);
  EXPECT_EQ(s.Components, 1);
  EXPECT_EQ(s.Ends, 2);
  EXPECT_EQ(s.Junctions, 0);
  EXPECT_LT(MaxDistanceToAxis(graph, axis), 0.5 * Voxel);
}

// The points of `mesh`'s cloud alone, their normals thrown away.
vtkSmartPointer<vtkPolyData> Bare(vtkPolyData* mesh)
{
  auto cloud = PointCloud(mesh);
  cloud->GetPointData()->SetNormals(nullptr);
  return cloud;
}

TEST(GeodesicCenterlineGraph, BarePointCloudsGiveTheirAxes)
{
  // Normals estimated from the points (the plane of the nearest), their side left to
  // the automatic orientation: the same graph as the oriented cloud, within a voxel.
  const auto y = YAxis(R, 30);
  const auto torus = TorusAxis(20, R);
  struct Case
  {
    const char* Name;
    vtkSmartPointer<vtkPolyData> Mesh;
    const std::vector<Segment>* Axis;
    int Ends, Junctions, Loops;
  };
  for (const Case& c : { Case{ "Y", TubeSurface(y, 0.5), &y, 3, 1, 0 },
         Case{ "one-sided Y", OneSided(TubeSurface(y, 0.5), { 0, 0, 1 }), &y, 3, 1, 0 },
         Case{ "torus", TubeSurface(torus, 0.5), &torus, 0, 0, 1 } })
  {
    auto graph = Centerline(Bare(c.Mesh), Dacc);
    const GraphStats s = Analyze(graph);
    EXPECT_EQ(s.Components, 1) << c.Name;
    EXPECT_EQ(s.Ends, c.Ends) << c.Name;
    EXPECT_EQ(s.Junctions, c.Junctions) << c.Name;
    EXPECT_EQ(s.Loops, c.Loops) << c.Name;
    EXPECT_LT(MaxDistanceToAxis(graph, *c.Axis, 0, 2), Voxel) << c.Name;
  }
}

TEST(GeodesicCenterlineGraph, FlippedNormalsAreRepairedByAutomaticMode)
{
  const auto axis = YAxis(R, 30);
  auto surface = TubeSurface(axis, 0.5);
  for (double share : { 1.0, 0.2 })
  {
    auto graph = Centerline(Reversed(surface, share), Dacc, vtkNormalAccumulation::AUTOMATIC);
    const GraphStats s = Analyze(graph);
    EXPECT_EQ(s.Components, 1) << share;
    EXPECT_EQ(s.Ends, 3) << share;
    EXPECT_EQ(s.Junctions, 1) << share;
    EXPECT_LT(MaxDistanceToAxis(graph, axis, 0, 2), 0.5 * Voxel) << share;
    EXPECT_LT(MaxJunctionDistance(graph, { 0, 0, 0 }), 2.0 * Voxel) << share;
  }
}

TEST(GeodesicCenterlineGraph, WrongOrientationModeBreaksTheGraph)
{
  // Shows that the orientation matters, so that the test above can fail: rays
  // cast outward from a closed tube never meet on its axis.
  const auto axis = StraightAxis(R, 40);
  auto graph = Centerline(TubeSurface(axis, 0.5), Dacc, vtkNormalAccumulation::INWARD);
  EXPECT_GT(graph->GetNumberOfPoints() > 0 ? MaxDistanceToAxis(graph, axis) : 1e9, R / 2);
}

TEST(GeodesicCenterlineGraph, MetresAndMillimetresGiveTheSameCenterline)
{
  auto surface = TubeSurface(YAxis(R, 30), 0.5);
  auto metres = Centerline(surface, Dacc);
  auto millimetres = Centerline(Scaled(surface, 1000), 1000 * Dacc);
  ASSERT_EQ(metres->GetNumberOfPoints(), millimetres->GetNumberOfPoints());
  ASSERT_EQ(metres->GetNumberOfLines(), millimetres->GetNumberOfLines());
  for (vtkIdType i = 0; i < metres->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    metres->GetPoint(i, a);
    millimetres->GetPoint(i, b);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(1000 * a[k], b[k], 1e-3 * Voxel * 1000);
    }
  }
}

TEST(GeodesicCenterlineGraph, OneSidedTreeHasItsEndsAndJunctions)
{
  // A trunk (radius 5) that forks twice, seen from one side (the accuracy
  // benchmark's tree; its one-sided case there also checks that the pieces a wide
  // junction is cut into become one junction).
  std::vector<Segment> axis;
  auto grow = [&](auto&& self, Vec3 start, double angle, double r, double length, int level) -> void
  {
    const Vec3 end = { start[0] + length * std::cos(angle), start[1] + length * std::sin(angle),
      0 };
    axis.push_back({ start, end, r, level == 2 ? 0.75 * r : r });
    if (level < 2)
    {
      for (int side : { -1, 1 })
      {
        self(self, end, angle + 0.6 * side, 0.75 * r, 0.75 * length, level + 1);
      }
    }
  };
  grow(grow, { 0, 0, 0 }, vtkMath::Pi() / 2, R, 40, 0);
  auto graph = Centerline(OneSided(TubeSurface(axis, 0.8), { 0, 0, 1 }), 7.5);
  const GraphStats s = Analyze(graph);
  EXPECT_EQ(s.Components, 1);
  EXPECT_EQ(s.Ends, 5);
  EXPECT_EQ(s.Junctions, 3);
  EXPECT_EQ(s.Loops, 0);
}

TEST(GeodesicCenterlineGraph, SpursShorterThanTwoRadiiArePruned)
{
  // A tube along z with a real side branch (16 long, radius 3) and a stub that
  // pokes 2.5 out of the wall (7 long from the axis, radius 2.5).
  std::vector<Segment> axis = StraightAxis(R, 60);
  axis.push_back({ { 0, 0, 20 }, { 16, 0, 20 }, 3, 3 });
  axis.push_back({ { 0, 0, 40 }, { 0, 7.5, 40 }, 2.5, 2.5 });
  auto surface = TubeSurface(axis, 0.5);
  Pipeline pipeline(surface, Dacc, false);
  vtkGeodesicCenterlineGraph* graph = pipeline.Graph;
  graph->SetSpurLength(0); // keep everything: the stub shows
  graph->Update();
  GraphStats all = Analyze(graph->GetOutput());
  EXPECT_EQ(all.Ends, 4);
  EXPECT_EQ(all.Junctions, 2);
  graph->SetSpurLength(2); // the default
  graph->Update();
  GraphStats pruned = Analyze(graph->GetOutput());
  EXPECT_EQ(pruned.Components, 1);
  EXPECT_EQ(pruned.Ends, 3);
  EXPECT_EQ(pruned.Junctions, 1);
  EXPECT_LT(MaxDistanceToAxis(graph->GetOutput(), axis, 0, 2), 1.0 * Voxel);
}

// A hole all round a tube cuts its confident axis in two; the two ends face each
// other across the gap and are joined again.
TEST(GeodesicCenterlineGraph, AnAxisBrokenByAHoleIsJoinedAgain)
{
  const auto axis = StraightAxis(R, 60);
  auto surface = WithoutBox(TubeSurface(axis, 0.5), { -10, -10, 27 }, { 10, 10, 33 });
  Pipeline pipeline(surface, Dacc);
  vtkGeodesicCenterlineGraph* graph = pipeline.Graph;
  graph->SetGapLength(0); // as the votes fall: the axis in two
  graph->Update();
  EXPECT_EQ(Analyze(graph->GetOutput()).Components, 2);
  graph->SetGapLength(2); // the default
  graph->Update();
  const GraphStats s = Analyze(graph->GetOutput());
  EXPECT_EQ(s.Components, 1);
  EXPECT_EQ(s.Ends, 2);
  EXPECT_EQ(s.Junctions, 0);
  EXPECT_LT(MaxDistanceToAxis(graph->GetOutput(), axis), 0.5 * Voxel);
}

// A side branch whose axis stops short of the main one (the scan missed where it
// leaves the main tube): the branch's free end points at the main axis, a gap of
// 6 voxels in tubes of radius 4, and is joined to it, at a junction.
TEST(GeodesicCenterlineGraph, ABranchBrokenOffNearItsJunctionIsJoinedToIt)
{
  ConfidentImage image(40, 40);
  for (int i = 2; i <= 37; ++i)
  {
    image.Confident(i, 5, 4, i == 2 ? 11 : 10); // the main axis along x, its seed at its start
  }
  for (int j = 11; j <= 37; ++j)
  {
    image.Confident(20, j, 4); // the branch along y, from 6 voxels off the main axis
  }
  vtkNew<vtkGeodesicCenterlineGraph> graph;
  graph->SetInputData(image.Image);
  graph->SetDilationRadius(1);
  graph->SetGapLength(0);
  graph->Update();
  EXPECT_EQ(Analyze(graph->GetOutput()).Components, 2);
  graph->SetGapLength(2); // the default
  graph->Update();
  const GraphStats s = Analyze(graph->GetOutput());
  EXPECT_EQ(s.Components, 1);
  EXPECT_EQ(s.Ends, 3);
  EXPECT_EQ(s.Junctions, 1);
  EXPECT_LT(MaxJunctionDistance(graph->GetOutput(), { 20, 5, 10 }), 2.0);
}

// A ring broken by a hole: the two ends of its one piece face each other, and
// the loop they close is much longer than the tube's circumference.
TEST(GeodesicCenterlineGraph, ARingBrokenByAHoleIsClosedAgain)
{
  auto surface = WithoutBox(TubeSurface(TorusAxis(20, 4), 0.5), { 10, -3.5, -10 }, { 30, 3.5, 10 });
  Pipeline pipeline(surface, Dacc);
  vtkGeodesicCenterlineGraph* graph = pipeline.Graph;
  graph->SetGapLength(0);
  graph->Update();
  const GraphStats open = Analyze(graph->GetOutput());
  EXPECT_EQ(open.Ends, 2);
  EXPECT_EQ(open.Loops, 0);
  graph->SetGapLength(2);
  graph->Update();
  const GraphStats s = Analyze(graph->GetOutput());
  EXPECT_EQ(s.Components, 1);
  EXPECT_EQ(s.Ends, 0);
  EXPECT_EQ(s.Loops, 1);
}

// Two tubes end to end, their axes 3 radii apart: two shapes, not one broken tube.
TEST(GeodesicCenterlineGraph, TubesFurtherApartThanTheGapLengthStayApart)
{
  auto first = TubeSurface(StraightAxis(R, 30), 0.5);
  auto second = Translated(first, { 0, 0, 30 + 3 * R });
  auto graph = Centerline(Merged(first, second), Dacc);
  const GraphStats s = Analyze(graph);
  EXPECT_EQ(s.Components, 2);
  EXPECT_EQ(s.Ends, 4);
}

TEST(GeodesicCenterlineGraph, SameGraphOnOneAndManyThreads)
{
  auto surface = OneSided(TubeSurface(YAxis(R, 30), 0.5), { 0, 0, 1 });
  vtkSMPTools::Initialize(1);
  ASSERT_EQ(vtkSMPTools::GetEstimatedNumberOfThreads(), 1);
  auto one = Centerline(surface, Dacc);
  vtkSMPTools::Initialize(4);
  ASSERT_GT(vtkSMPTools::GetEstimatedNumberOfThreads(), 1);
  for (int repeat = 0; repeat < 5; ++repeat)
  {
    auto many = Centerline(surface, Dacc);
    ASSERT_EQ(one->GetNumberOfPoints(), many->GetNumberOfPoints());
    for (vtkIdType i = 0; i < one->GetNumberOfPoints(); ++i)
    {
      double a[3], b[3];
      one->GetPoint(i, a);
      many->GetPoint(i, b);
      ASSERT_EQ(a[0], b[0]);
      ASSERT_EQ(a[1], b[1]);
      ASSERT_EQ(a[2], b[2]);
    }
  }
  vtkSMPTools::Initialize(0);
}

TEST(GeodesicCenterlineGraph, VerticesAreSubVoxelWithTheSurface)
{
  // The grid starts at the bounds minus the ray length: with a radius of 5.3 the
  // axis falls 0.3 voxel off the voxel centres. Barycentres of voxels are then
  // off by up to half a voxel; vertices placed on the rays are not.
  const auto shifted = StraightAxis(5.3, 40);
  auto surface = TubeSurface(shifted, 0.5);
  const double onRays = MaxDistanceToAxis(Centerline(surface, Dacc), shifted);
  const double barycentres =
    MaxDistanceToAxis(Centerline(surface, Dacc, vtkNormalAccumulation::AUTOMATIC, false), shifted);
  EXPECT_LT(onRays, 0.1 * Voxel);
  EXPECT_GT(barycentres, 2 * onRays); // the refinement is what does it
}

TEST(GeodesicCenterlineGraph, EndsSitAtTheCapCentres)
{
  // The rays of a round cap point at its centre from one radius away: the end
  // vertices are there, within a tenth of the radius (not where the rays of the
  // walls around them start). The same with the tube's axis off the voxel centres
  // and off the grid's directions, and for a scan of one side.
  const Vec3 tilt = { 0.3, 0.2, 1.0 };
  const double n = std::sqrt(tilt[0] * tilt[0] + tilt[1] * tilt[1] + tilt[2] * tilt[2]);
  for (const Vec3& end :
    { Vec3{ 0, 0, 40 }, Vec3{ 40 * tilt[0] / n + 0.37, 40 * tilt[1] / n, 40 * tilt[2] / n } })
    for (const bool oneSided : { false, true })
    {
      const Vec3 start = { end[0] > 1 ? 0.37 : 0.0, 0, 0 };
      auto surface = TubeSurface({ { start, end, R, R } }, 0.5);
      auto graph = Centerline(oneSided ? OneSided(surface, { 0, 1, 0 }) : surface, Dacc);
      for (const Vec3& cap : { start, end })
      {
        double nearest = 1e9;
        for (vtkIdType i = 0; i < graph->GetNumberOfPoints(); ++i)
        {
          const double* p = graph->GetPoint(i);
          nearest = std::min(nearest,
            std::sqrt((p[0] - cap[0]) * (p[0] - cap[0]) + (p[1] - cap[1]) * (p[1] - cap[1]) +
              (p[2] - cap[2]) * (p[2] - cap[2])));
        }
        EXPECT_LT(nearest, 0.1 * R)
          << cap[0] << " " << cap[1] << " " << cap[2] << " one-sided " << oneSided;
      }
    }
}

TEST(GeodesicCenterlineGraph, EndsSitAtTheCentresOfFlatCaps)
{
  // A can: a tube closed by flat caps, as VMTK caps a vessel's cut ends. Its cap's
  // rays all point back along the tube from the cap's plane and never meet: the
  // end is on that plane, at the cap's centre, not a radius short of it (where a
  // round cap's rays would meet). Closed, and scanned from one side.
  const vtkSmartPointer<vtkPolyData> surface = Can(R, 40); // (along y, centred at 0)
  for (const bool oneSided : { false, true })
  {
    auto graph = Centerline(oneSided ? OneSided(surface, { 0, 0, 1 }) : surface, Dacc);
    const GraphStats s = Analyze(graph);
    EXPECT_EQ(s.Ends, 2) << oneSided;
    EXPECT_EQ(s.Junctions, 0) << oneSided;
    for (const double y : { -20.0, 20.0 })
    {
      EXPECT_LT(NearestVertex(graph, { 0, y, 0 }), 0.1 * R)
        << "cap at " << y << " one-sided " << oneSided;
    }
  }
}

TEST(GeodesicCenterlineGraph, EndsOfACanWiderThanLongSitAtItsCaps)
{
  // A can of radius 10 and height 16, wider than long (bench/accuracy/multiscale.py's
  // wide cap), its ray length 1.5 times its radius: its walls hold nine tenths of an
  // end's voters, and the rays of its caps' rims, tilted by the fitted normals, start
  // below the caps' planes: one end stayed 2.5 short of its cap. Each end is within a
  // tenth of a radius of its cap's centre, closed and scanned from one side.
  constexpr double wide = 2 * R, height = 3.2 * R;
  const vtkSmartPointer<vtkPolyData> surface = Can(wide, height); // (along y, centred at 0)
  for (const bool oneSided : { false, true })
  {
    auto graph = Centerline(oneSided ? OneSided(surface, { 0, 0, 1 }) : surface, 1.5 * wide);
    const GraphStats s = Analyze(graph);
    EXPECT_EQ(s.Ends, 2) << oneSided;
    EXPECT_EQ(s.Junctions, 0) << oneSided;
    for (const double y : { -height / 2, height / 2 })
    {
      EXPECT_LT(NearestVertex(graph, { 0, y, 0 }), 0.1 * wide)
        << "cap at " << y << " one-sided " << oneSided;
    }
  }
}

TEST(GeodesicCenterlineGraph, EndsOfNoisyScansSitAtTheirCapCentres)
{
  // Vertex noise of a tenth of the radius, on the whole tube and on a scan of one
  // side, three draws each: the last band past a cap's base is often a sliver that
  // a few noisy rays voted for, and was an end of its own up to a fifth of a
  // radius from the cap's centre; the end is within a tenth of it.
  const Vec3 start = { 0, 0, 0 }, end = { 0, 0, 40 };
  auto tube = TubeSurface({ { start, end, R, R } }, 0.5);
  for (const bool oneSided : { false, true })
    for (const unsigned seed : { 1u, 2u, 3u })
    {
      auto scan = Noisy(oneSided ? OneSided(tube, { 0, 1, 0 }) : tube, 0.1 * R, seed);
      auto graph = Centerline(scan, Dacc);
      for (const Vec3& cap : { start, end })
      {
        EXPECT_LT(NearestVertex(graph, cap), 0.1 * R)
          << "cap at z " << cap[2] << ", one-sided " << oneSided << ", seed " << seed;
      }
    }
}

TEST(GeodesicCenterlineGraph, EndsOfAThinTubeScannedOnAnArcReachItsCaps)
{
  // A tube of two voxels' radius scanned over a quarter and over a half of its
  // circumference: its caps are seen in part, and at some ends too few of their
  // rays come back into the tube to place the end by. Such an end stayed in the
  // middle of its band, 0.6 and 0.7 radius short of the cap's centre; it goes
  // where the walls end, within 0.45 radius of it, and no vertex goes past a cap's
  // centre by more than a tenth of the radius (the half scan's went a quarter past,
  // to where its walls would have ended on the tilted axis, beyond the last).
  constexpr double thin = 1.2, dacc = 0.6 * Dacc; // voxel 0.6
  const Vec3 start = { 0, 0, 0 }, end = { 0, 0, 20 };
  auto tube = TubeSurface({ { start, end, thin, thin } }, 0.2);
  for (const double degrees : { 90.0, 180.0 })
  {
    const double half = 0.5 * degrees * vtkMath::Pi() / 180;
    auto scan =
      WithFacesWhere(tube, [&](const Vec3& c) { return std::abs(std::atan2(c[0], c[1])) < half; });
    auto graph = Centerline(scan, dacc);
    for (const Vec3& cap : { start, end })
    {
      EXPECT_LT(NearestVertex(graph, cap), 0.45 * thin)
        << "cap at z " << cap[2] << ", an arc of " << degrees << " degrees";
    }
    for (vtkIdType i = 0; i < graph->GetNumberOfPoints(); ++i)
    {
      const double z = graph->GetPoint(i)[2];
      EXPECT_LT(std::max(-z, z - end[2]), 0.1 * thin) << "an arc of " << degrees << " degrees";
    }
  }
}

TEST(GeodesicCenterlineGraph, EndsOfAnOpenTubeSitAtTheCentresOfItsRims)
{
  // A tube cut open at both ends (no caps: a pipe, a vessel cut at its inlet): its
  // ends have no cap's rays, and its walls' rays hold an end at their mean height,
  // half a band short of the rim; the end is at the rim's centre, within a tenth
  // of the radius, and no vertex lies beyond the rims. The same with the axis off
  // the voxel centres, and for a scan of one side (as a cap not seen).
  for (const double offset : { 0.0, 0.37 })
    for (const bool oneSided : { false, true })
    {
      const Vec3 start = { offset, 0, 0 }, end = { offset, 0, 40 };
      auto surface = WithoutBox(WithoutBox(TubeSurface({ { start, end, R, R } }, 0.5),
                                  { -1e3, -1e3, -1e3 }, { 1e3, 1e3, 0 }),
        { -1e3, -1e3, 40 }, { 1e3, 1e3, 1e3 });
      auto graph = Centerline(oneSided ? OneSided(surface, { 0, 1, 0 }) : surface, Dacc);
      ASSERT_GT(graph->GetNumberOfPoints(), 10);
      double low = 1e9, high = -1e9;
      for (vtkIdType i = 0; i < graph->GetNumberOfPoints(); ++i)
      {
        low = std::min(low, graph->GetPoint(i)[2]);
        high = std::max(high, graph->GetPoint(i)[2]);
      }
      EXPECT_NEAR(low, 0, 0.1 * R) << "offset " << offset << " one-sided " << oneSided;
      EXPECT_NEAR(high, 40, 0.1 * R) << "offset " << offset << " one-sided " << oneSided;
      for (vtkIdType i = 0; i < graph->GetNumberOfPoints(); ++i)
      {
        const double* p = graph->GetPoint(i);
        EXPECT_LT(std::hypot(p[0] - offset, p[1]), 0.1 * R) << "vertex at z " << p[2];
      }
    }
}

TEST(GeodesicCenterlineGraph, EndsOfAnObliquelyCutTubeSitAtItsRimsCentres)
{
  // A tube cut open by planes at 35 degrees to its cross-sections (a vessel cut
  // obliquely at its inlet): each rim is an ellipse whose centre is on the axis;
  // the ends are there, within a twentieth of the radius (the walls' rays end
  // unevenly along the tube there, from one side of the rim to the other).
  const double tilt = std::tan(35.0 * vtkMath::Pi() / 180.0);
  auto surface = WithFacesWhere(TubeSurface({ { { 0, 0, -10 }, { 0, 0, 50 }, R, R } }, 0.5),
    [&](const Vec3& c) { return c[2] > tilt * c[0] && c[2] < 40 + tilt * c[0]; });
  auto graph = Centerline(surface, Dacc);
  vtkDataArray* degree = graph->GetPointData()->GetArray("Degree");
  ASSERT_NE(degree, nullptr);
  for (const double height : { 0.0, 40.0 })
  {
    double best = 1e9;
    for (vtkIdType i = 0; i < graph->GetNumberOfPoints(); ++i)
    {
      const double* p = graph->GetPoint(i);
      if (degree->GetComponent(i, 0) == 1)
      {
        best = std::min(best, std::hypot(p[0], p[1], p[2] - height));
      }
    }
    EXPECT_LT(best, 0.05 * R) << "the rim at height " << height;
  }
}

TEST(GeodesicCenterlineGraph, EndsOfAnOpenYSitOnItsArmsAtTheirRims)
{
  // A Y whose arms are cut open by a sphere about the junction: each arm's end is
  // on its axis, within a tenth of the radius, at its rim's centre. Where the cut
  // leaves a sliver of a band past the last full one (a voxel or two that one or
  // two rays voted for: cut at 27 here), that sliver is no end of its own,
  // placed nowhere, wherever its vote fell.
  const auto axis = YAxis(R, 40);
  const auto whole = TubeSurface(axis, 0.5);
  for (const double cut : { 26.0, 27.0, 28.0, 29.0, 30.0 })
  {
    auto graph = Centerline(WithinBall(whole, { 0, 0, 0 }, cut), 7.5);
    const GraphStats stats = Analyze(graph);
    ASSERT_EQ(stats.Ends, 3) << "cut " << cut;
    const double rim = std::sqrt(cut * cut - R * R); // along the arm: its rim's centre
    for (const Segment& arm : axis)
    {
      const Vec3 u = { arm.B[0] / 40, arm.B[1] / 40, arm.B[2] / 40 };
      double best = 1e9, along = 0, across = 0; // of the end nearest its rim's centre
      vtkDataArray* degree = graph->GetPointData()->GetArray("Degree");
      ASSERT_NE(degree, nullptr);
      for (vtkIdType i = 0; i < graph->GetNumberOfPoints(); ++i)
      {
        if (degree->GetComponent(i, 0) != 1)
        {
          continue;
        }
        const double* p = graph->GetPoint(i);
        const double t = p[0] * u[0] + p[1] * u[1] + p[2] * u[2];
        const double off = std::hypot(p[0] - t * u[0], p[1] - t * u[1], p[2] - t * u[2]);
        if (std::abs(t - rim) + off < best)
        {
          best = std::abs(t - rim) + off;
          along = t;
          across = off;
        }
      }
      EXPECT_LT(across, 0.1 * R) << "cut " << cut << ": the end off its arm's axis";
      EXPECT_NEAR(along, rim, 0.1 * R) << "cut " << cut;
    }
  }
}

TEST(GeodesicCenterlineGraph, AnEndWhoseCapHasAHoleIsNotTakenForARim)
{
  // A round cap with a hole in it (a third of the cap's faces gone) still sends
  // some rays back into the tube: its end is at the cap's centre, not pushed past
  // it as if the walls ended at an open rim (their rays near the cap's base reach a
  // fifth of a radius into the cap).
  const Vec3 start = { 0, 0, 0 }, end = { 0, 0, 40 };
  for (const double hole : { 0.5 * R, 0.8 * R })
  {
    auto surface = WithoutBox(
      TubeSurface({ { start, end, R, R } }, 0.5), { -1e3, -1e3, 40 + hole }, { 1e3, 1e3, 1e3 });
    auto graph = Centerline(surface, Dacc);
    double high = -1e9;
    for (vtkIdType i = 0; i < graph->GetNumberOfPoints(); ++i)
    {
      high = std::max(high, graph->GetPoint(i)[2]);
    }
    EXPECT_NEAR(high, 40, 0.1 * R) << "hole from " << 40 + hole;
  }
}

TEST(GeodesicCenterlineGraph, NoisyOneSidedScanIsNotPulledToTheScannedSide)
{
  // Vertex noise of 2% of the radius tilts face normals by about 15 degrees;
  // tilted rays meet nearer the scanned side (+y). Smoothed normals do not.
  auto scan = Noisy(OneSided(TubeSurface(StraightAxis(R, 40), 0.6), { 0, 1, 0 }), 0.02 * R);
  double meanY, worst;
  AxisError(Centerline(scan, Dacc), 5, 35, meanY, worst);
  EXPECT_LT(std::abs(meanY), 0.02 * R);
  EXPECT_LT(worst, 0.1 * R);
  double rawMeanY, rawWorst;
  AxisError(Centerline(scan, Dacc, vtkNormalAccumulation::AUTOMATIC, true, false), 5, 35, rawMeanY,
    rawWorst);
  EXPECT_GT(rawMeanY, 0.04 * R); // without smoothing, the bias this test is about
}

TEST(GeodesicCenterlineGraph, ADifferentSurfaceForTheVerticesIsRefused)
{
  auto surface = TubeSurface(StraightAxis(R, 40), 0.5);
  Pipeline pipeline(surface, Dacc, false);
  vtkGeodesicCenterlineGraph* graph = pipeline.Graph;
  graph->SetSurfaceData(TubeSurface(StraightAxis(R, 20), 0.5));
  MessageLog log;
  log.Watch(graph);
  graph->Update();
  EXPECT_NE(log.Errors().find("same surface"), std::string::npos) << log.Errors();
  EXPECT_EQ(graph->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(GeodesicCenterlineGraph, EmptyImageGivesEmptyGraph)
{
  vtkNew<vtkImageData> empty;
  vtkNew<vtkGeodesicCenterlineGraph> graph;
  graph->SetInputData(empty);
  MessageLog log;
  log.Watch(graph);
  graph->Update();
  EXPECT_EQ(graph->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_TRUE(log.Errors().empty()) << log.Errors();
}

TEST(GeodesicCenterlineGraph, ImageWithoutConfidenceIsRefused)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 4, 4);
  image->AllocateScalars(VTK_FLOAT, 1);
  vtkNew<vtkGeodesicCenterlineGraph> graph;
  graph->SetInputData(image);
  MessageLog log;
  log.Watch(graph);
  graph->Update();
  EXPECT_EQ(graph->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_NE(log.Errors().find("Confidence"), std::string::npos) << log.Errors();
}

TEST(GeodesicCenterlineGraph, SmallComponentsAreDropped)
{
  auto surface = TubeSurface(StraightAxis(R, 40), 0.5);
  Pipeline pipeline(surface, Dacc, false);
  vtkGeodesicCenterlineGraph* graph = pipeline.Graph;
  graph->Update();
  ASSERT_GT(graph->GetOutput()->GetNumberOfPoints(), 0);
  graph->SetMinimumComponentSize(100000); // more than the tube has
  graph->Update();
  EXPECT_EQ(graph->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(GeodesicCenterlineGraph, AGridOverTheLimitIsHeldInBlocksWithTheSameGraph)
{
  // A thin pipe along the diagonal of its bounding box: most of the grid is far
  // from any ray. Over MaximumNumberOfVoxels the maps are held in blocks where
  // rays go, and the graph must be the one of the whole grid, bit for bit.
  const std::vector<Segment> axis = { { { 0, 0, 0 }, { 80, 80, 80 }, 3, 3 } };
  auto surface = OneSided(TubeSurface(axis, 0.6), { 1, -1, 0 });
  Pipeline whole(surface, 5);
  vtkSmartPointer<vtkPolyData> expected = vtkSmartPointer<vtkPolyData>::New();
  expected->DeepCopy(whole.Update());
  const vtkIdType voxels = whole.Accumulate->GetOutput()->GetNumberOfPoints();
  ASSERT_GT(voxels, 1500000);
  ASSERT_NE(whole.Accumulate->GetOutput()->GetPointData()->GetArray("Accumulation"), nullptr);

  Pipeline blocks(surface, 5);
  blocks.Accumulate->SetMaximumNumberOfVoxels(voxels / 4);
  MessageLog log;
  log.Watch(blocks.Accumulate);
  log.Watch(blocks.Vote);
  log.Watch(blocks.Graph);
  vtkPolyData* graph = blocks.Update();
  EXPECT_TRUE(log.Errors().empty()) << log.Errors();
  vtkImageData* image = blocks.Vote->GetOutput();
  EXPECT_EQ(image->GetNumberOfPoints(), voxels) << "the image keeps its grid";
  EXPECT_EQ(image->GetPointData()->GetArray("Accumulation"), nullptr) << "no whole-grid arrays";
  vtkDataArray* held =
    vtkDataArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("Confidence"));
  ASSERT_NE(held, nullptr);
  EXPECT_LT(held->GetNumberOfTuples(), voxels / 4) << "blocks hold a small share of the grid";

  ASSERT_EQ(graph->GetNumberOfPoints(), expected->GetNumberOfPoints());
  ASSERT_GT(graph->GetNumberOfPoints(), 30);
  for (vtkIdType i = 0; i < graph->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    graph->GetPoint(i, a);
    expected->GetPoint(i, b);
    ASSERT_EQ(vtkMath::Distance2BetweenPoints(a, b), 0.0) << "vertex " << i;
  }
  EXPECT_EQ(graph->GetNumberOfLines(), expected->GetNumberOfLines());
  EXPECT_LT(MaxDistanceToAxis(graph, axis), 0.25 * 3);
}

TEST(GeodesicCenterlineGraph, APieceTouchingTheRestOnlyAlongAnEdgeIsAPartOfItsOwn)
{
  // Two rows of confident voxels; dilated by one voxel, they touch only along
  // edges. The fast marching moves through faces: the second row must be a part
  // of its own, with its own seed, not a piece the marching from the first cannot
  // reach (which was dropped without a word).
  ConfidentImage image(32, 24);
  for (int i = 5; i <= 14; ++i)
  {
    image.Confident(i, 10, 1, i == 5 ? 11 : 10); // the first row, its seed at its start
    image.Confident(i + 11, 12, 1);              // the second, one voxel up and past its end
  }
  vtkNew<vtkGeodesicCenterlineGraph> graph;
  graph->SetInputData(image.Image);
  graph->SetDilationRadius(1);
  graph->SetSpurLength(0);
  graph->SetGapLength(0); // the parts as they are
  graph->Update();
  vtkPolyData* out = graph->GetOutput();
  EXPECT_EQ(Analyze(out).Components, 2);
  double lo = VTK_DOUBLE_MAX, hi = -VTK_DOUBLE_MAX;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    lo = std::min(lo, p[0]);
    hi = std::max(hi, p[0]);
  }
  EXPECT_LT(lo, 8) << "the first row is there";
  EXPECT_GT(hi, 22) << "and the second";
  graph->SetGapLength(2); // the default: one row carries on where the other stops
  graph->Update();
  EXPECT_EQ(Analyze(graph->GetOutput()).Components, 1);
}

TEST(GeodesicCenterlineGraph, ALoopShorterThanTheTubeIsAroundIsOneVertex)
{
  // A row of confident voxels that opens into a ring of radius 6 voxels and goes
  // on (as the bands can cut a wide junction region). In a tube of radius 8 that
  // ring is shorter than the tube's circumference: no hole fits in it, so it is
  // one vertex. In a tube of radius 0.5 it is a real loop, as a torus is.
  for (const double tubeRadius : { 8.0, 0.5 })
  {
    ConfidentImage image(40, 24);
    for (int i = 2; i <= 13; ++i)
    {
      image.Confident(i, 12, tubeRadius, i == 2 ? 11 : 10);
      image.Confident(i + 24, 12, tubeRadius);
    }
    for (int k = 0; k < 64; ++k)
    {
      const double a = 2 * vtkMath::Pi() * k / 64;
      image.Confident(static_cast<int>(std::lround(19.5 + 6 * std::cos(a))),
        static_cast<int>(std::lround(12 + 6 * std::sin(a))), tubeRadius);
    }
    vtkNew<vtkGeodesicCenterlineGraph> graph;
    graph->SetInputData(image.Image);
    graph->SetDilationRadius(1);
    graph->SetSpurLength(0);
    graph->Update();
    const GraphStats s = Analyze(graph->GetOutput());
    EXPECT_EQ(s.Components, 1) << tubeRadius;
    EXPECT_EQ(s.Ends, 2) << tubeRadius;
    if (tubeRadius > 1)
    {
      EXPECT_EQ(s.Loops, 0) << tubeRadius;
      EXPECT_EQ(s.Junctions, 0) << tubeRadius;
    }
    else
    {
      EXPECT_EQ(s.Loops, 1) << tubeRadius;
      EXPECT_EQ(s.Junctions, 2) << tubeRadius;
    }
  }
}

TEST(GeodesicCenterlineGraph, SpursOfTubesThinnerThanAStepArePrunedAtTheStepsScale)
{
  // A tube of radius 0.5 voxel (thinner than the graph resolves: its vertices are
  // 3 voxels apart) with a stub of 5 voxels at its middle. Twice the radius is 1
  // voxel, and the stub is longer than that; but it is shorter than two steps,
  // the shortest side branch the graph can tell from noise.
  for (const bool stub : { false, true })
  {
    ConfidentImage image(40, 24);
    for (int i = 2; i <= 37; ++i)
    {
      image.Confident(i, 12, 0.5, i == 2 ? 11 : 10);
    }
    for (int j = 13; stub && j <= 17; ++j)
    {
      image.Confident(20, j, 0.5);
    }
    vtkNew<vtkGeodesicCenterlineGraph> graph;
    graph->SetInputData(image.Image);
    graph->SetDilationRadius(1);
    graph->SetSpurLength(0); // keep all: the stub shows
    graph->Update();
    EXPECT_EQ(Analyze(graph->GetOutput()).Ends, stub ? 3 : 2);
    graph->SetSpurLength(2); // the default
    graph->Update();
    const GraphStats s = Analyze(graph->GetOutput());
    EXPECT_EQ(s.Ends, 2) << stub;
    EXPECT_EQ(s.Junctions, 0) << stub;
  }
}

TEST(GeodesicCenterlineGraph, BranchesAreSmoothedWithoutShrinking)
{
  // A noisy one-sided point cloud of a torus (circle of radius 20, tube radius 4):
  // noise scatters the vertices about the circle; smoothing brings them closer to
  // it, and does not pull the loop inwards (a plain average of the neighbours
  // would, by about step^2 / (4 x 20) = 0.1 voxel per pass).
  const auto axis = TorusAxis(20, 4);
  auto surface = PointCloud(Noisy(OneSided(TubeSurface(axis, 0.5), { 0, 0, 1 }), 0.4));
  Pipeline pipeline(surface, Dacc);
  vtkGeodesicCenterlineGraph* graph = pipeline.Graph;
  auto spread = [&](double& rms, double& meanRadius)
  {
    graph->Update();
    vtkPolyData* out = graph->GetOutput();
    double sum2 = 0, sum = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double p[3];
      out->GetPoint(i, p);
      const double d = DistanceToAxis(axis, p);
      sum2 += d * d;
      sum += std::hypot(p[0], p[1]);
    }
    rms = std::sqrt(sum2 / out->GetNumberOfPoints());
    meanRadius = sum / out->GetNumberOfPoints();
  };
  double rough, roughRadius, smooth, smoothRadius;
  graph->SetBranchSmoothing(0);
  spread(rough, roughRadius);
  graph->SetBranchSmoothing(3); // the default
  spread(smooth, smoothRadius);
  EXPECT_EQ(Analyze(graph->GetOutput()).Loops, 1);
  EXPECT_LT(smooth, 0.9 * rough); // measured: 0.13 against 0.17 voxel
  EXPECT_LT(std::abs(smoothRadius - 20), std::abs(roughRadius - 20) + 0.02);
}

TEST(GeodesicCenterlineGraph, TwoClosedTubesSideBySideStayTwo)
{
  // Their surfaces part by less than a mesh edge (0.5), or by two: a gap the surface
  // is too coarse to show joins pieces, but here its faces lie between the two
  // axes all along (two bodies, not one).
  for (const double gap : { 0.3, 2.0 })
  {
    auto first = TubeSurface(StraightAxis(R, 30), 0.5);
    auto second = Translated(first, { 2 * R + gap, 0, 0 });
    const GraphStats s = Analyze(Centerline(Merged(first, second), Dacc));
    EXPECT_EQ(s.Components, 2) << "gap " << gap;
    EXPECT_EQ(s.Ends, 4) << "gap " << gap;
  }
}
