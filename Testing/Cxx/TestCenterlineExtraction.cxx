// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "TestShapes.h"

#include "vtkAccumulationConfidence.h"
#include "vtkCellArray.h"
#include "vtkCenterlineExtraction.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkGeodesicCenterlineGraph.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkNormalAccumulation.h"
#include "vtkOFFReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkXMLPolyDataReader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace testshapes;

namespace
{
// The graph of Data/y-branch-partial.off (a one-sided noisy scan of a Y, see
// Data/README.md) at accumulation distance 8.
vtkSmartPointer<vtkPolyData> SampleGraph()
{
  vtkNew<vtkOFFReader> reader;
  reader->SetFileName(CENTERLINEVOTE_DATA_DIR "/y-branch-partial.off");
  vtkNew<vtkCenterlineExtraction> extract;
  extract->SetInputConnection(reader->GetOutputPort());
  extract->SetAccumulationDistance(8);
  extract->Update();
  return extract->GetOutput();
}
}

TEST(CenterlineExtraction, SameGraphAsTheThreeFiltersChained)
{
  auto surface = OneSided(TubeSurface(YAxis(5, 30), 0.5), { 0, 0, 1 });
  Pipeline pipeline(surface, 8);
  vtkGeodesicCenterlineGraph* graph = pipeline.Graph;
  graph->Update();

  vtkNew<vtkCenterlineExtraction> extract;
  extract->SetInputData(surface);
  extract->SetAccumulationDistance(8);
  extract->Update();
  vtkPolyData* one = extract->GetOutput();
  ASSERT_GT(one->GetNumberOfPoints(), 0);
  ASSERT_EQ(one->GetNumberOfPoints(), graph->GetOutput()->GetNumberOfPoints());
  EXPECT_EQ(one->GetNumberOfLines(), graph->GetOutput()->GetNumberOfLines());
  for (vtkIdType i = 0; i < one->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    one->GetPoint(i, a);
    graph->GetOutput()->GetPoint(i, b);
    EXPECT_EQ(a[0], b[0]);
    EXPECT_EQ(a[1], b[1]);
    EXPECT_EQ(a[2], b[2]);
  }
  // The second output is the confidence image.
  ASSERT_NE(extract->GetConfidenceImage(), nullptr);
  EXPECT_NE(extract->GetConfidenceImage()->GetPointData()->GetArray("Confidence"), nullptr);
}

// A trunk of radius 5 along z and, from its middle, a twig of radius 0.4 along x:
// at the trunk's automatic ray length (7.7, voxel 0.96) the twig is under a voxel
// across.
std::vector<Segment> TrunkAndTwig()
{
  return { { { 0, 0, 0 }, { 0, 0, 60 }, 5, 5 }, { { 0, 0, 30 }, { 24, 0, 30 }, 0.4, 0.4 } };
}

TEST(CenterlineExtraction, AThinBranchOfAThickTubeIsFoundAtItsOwnOctave)
{
  const std::vector<Segment> axis = TrunkAndTwig();
  auto surface = TubeSurface(axis, 0.25);
  vtkNew<vtkCenterlineExtraction> extract;
  extract->SetInputData(surface);
  extract->Update();
  vtkPolyData* graph = extract->GetOutput();
  const GraphStats s = Analyze(graph);
  EXPECT_EQ(s.Components, 1);
  EXPECT_EQ(s.Ends, 3);
  EXPECT_EQ(s.Junctions, 1);
  EXPECT_LT(MaxJunctionDistance(graph, { 0, 0, 30 }), 1.0);
  // The twig's axis, outside the trunk, is held within a quarter of its radius.
  const std::vector<Segment> twig = { axis[1] };
  int onTwig = 0;
  for (vtkIdType i = 0; i < graph->GetNumberOfPoints(); ++i)
  {
    const double* p = graph->GetPoint(i);
    if (p[0] > 7)
    {
      ++onTwig;
      EXPECT_LT(DistanceToAxis(twig, p), 0.1) << "vertex " << i;
    }
  }
  EXPECT_GT(onTwig, 10);
  // The octaves that found something, by their ray lengths, each half the one before.
  vtkDataArray* octaves = graph->GetFieldData()->GetArray("OctaveAccumulationDistances");
  ASSERT_NE(octaves, nullptr);
  ASSERT_GE(octaves->GetNumberOfTuples(), 2);
  EXPECT_EQ(octaves->GetComponent(0, 0), extract->GetEffectiveAccumulationDistance());
  EXPECT_EQ(octaves->GetComponent(1, 0), octaves->GetComponent(0, 0) / 2);
  // The joined graph is the one the composite hands out as its graph.
  EXPECT_EQ(extract->GetCenterlineGraph()->GetNumberOfPoints(), graph->GetNumberOfPoints());

  // One octave (the paper's single scale) does not hold it.
  extract->SetNumberOfOctaves(1);
  extract->Update();
  double worst = 0;
  for (vtkIdType i = 0; i < extract->GetOutput()->GetNumberOfPoints(); ++i)
  {
    const double* p = extract->GetOutput()->GetPoint(i);
    if (p[0] > 7)
    {
      worst = std::max(worst, DistanceToAxis(twig, p));
    }
  }
  EXPECT_TRUE(worst > 0.1 || Analyze(extract->GetOutput()).Ends != 3) << worst;
}

TEST(CenterlineExtraction, TwoThinTubesSideBySideOffAThickTrunkAreFoundApart)
{
  // A trunk tapering from radius 6 to 1 ends in a U of two arms of radius 1 whose
  // surfaces are 1 apart, along y from 0 to 30 at x = 0 and x = 3. At the trunk's
  // octave (voxel 1.1) the pair looked like one tube between them (its votes come
  // from their outer walls): one line in the gap, outside both, with the trunk's
  // branch, so kept as resolved and the arms never looked at again.
  std::vector<Segment> axis;
  const double gap = 1, r = 1, d = 2 * r + gap;
  Vec3 previous = { 0, 0, 0 };
  for (int k = 1; k <= 24; ++k)
  {
    const double a = vtkMath::Pi() * k / 24;
    const Vec3 next = { d / 2 - d / 2 * std::cos(a), -d / 2 * std::sin(a), 0 };
    axis.push_back({ previous, next, r, r });
    previous = next;
  }
  axis.push_back({ { 0, 0, 0 }, { 0, 30, 0 }, r, r });
  axis.push_back({ { d, 0, 0 }, { d, 30, 0 }, r, r });
  axis.push_back({ { d / 2, -d / 2, 0 }, { d / 2, -d / 2 - 36, 0 }, r, 6 });
  const auto mesh = TubeSurface(axis, 0.25);
  // The mesh, and its faces' centres with their normals as a cloud (whose distances
  // to the surface are taken to the rays' origins, not to faces).
  const auto cloud = PointCloud(mesh);
  for (vtkPolyData* surface : { mesh.Get(), cloud.Get() })
  {
    SCOPED_TRACE(surface->GetNumberOfPolys() > 0 ? "mesh" : "cloud");
    vtkNew<vtkCenterlineExtraction> extract;
    extract->SetInputData(surface);
    extract->Update();
    vtkPolyData* graph = extract->GetOutput();
    const GraphStats s = Analyze(graph);
    EXPECT_EQ(s.Components, 1);
    EXPECT_EQ(s.Ends, 3);
    EXPECT_EQ(s.Junctions, 1);
    EXPECT_EQ(s.Loops, 0);
    // Along the arms, every vertex on one of them (within a fifth of their radius),
    // and both arms held.
    const std::vector<Segment> left = { axis[24] }, right = { axis[25] };
    int onLeft = 0, onRight = 0;
    for (vtkIdType i = 0; i < graph->GetNumberOfPoints(); ++i)
    {
      const double* p = graph->GetPoint(i);
      if (p[1] > 2)
      {
        const double toLeft = DistanceToAxis(left, p), toRight = DistanceToAxis(right, p);
        EXPECT_LT(std::min(toLeft, toRight), 0.2 * r) << "vertex " << i << " at x " << p[0];
        onLeft += toLeft < 0.2 * r;
        onRight += toRight < 0.2 * r;
      }
    }
    EXPECT_GT(onLeft, 10);
    EXPECT_GT(onRight, 10);
  }
}

TEST(CenterlineExtraction, ACanWiderThanLongEndsAtItsCapsCentres)
{
  // A can of radius 10 and height 16 (bench/accuracy/multiscale.py's wide cap), at
  // the defaults. Its graph at the first octave is two ends, each on its cap's plane,
  // as near the surface as the cap: they were taken for thin (a clearance under half
  // the radius, as in the space between two tubes) and dropped, and the next octave
  // found vertices along the rims, the nearest 6.7 and 7.1 from the caps' centres.
  vtkNew<vtkCenterlineExtraction> extract;
  extract->SetInputData(Can(10, 16)); // (along y, centred at 0)
  extract->Update();
  vtkPolyData* graph = extract->GetOutput();
  const GraphStats s = Analyze(graph);
  EXPECT_EQ(s.Components, 1);
  EXPECT_EQ(s.Ends, 2);
  EXPECT_EQ(s.Junctions, 0);
  for (const double y : { -8.0, 8.0 })
  {
    EXPECT_LT(NearestVertex(graph, { 0, y, 0 }), 1.0) << "cap at " << y;
  }
}

TEST(CenterlineExtraction, OctavesApplyOnlyWhenTheScaleIsAutomatic)
{
  auto surface = TubeSurface(TrunkAndTwig(), 0.25);
  vtkNew<vtkCenterlineExtraction> extract;
  extract->SetInputData(surface);
  extract->SetAccumulationDistance(6);
  extract->Update();
  // Set, the ray length is every ray's: the graph is the graph filter's own.
  EXPECT_EQ(extract->GetOutput()->GetNumberOfPoints(),
    extract->GetGraphFilter()->GetOutput()->GetNumberOfPoints());
  extract->SetAccumulationDistance(0);
  extract->Update();
  EXPECT_GT(extract->GetOutput()->GetNumberOfPoints(),
    extract->GetGraphFilter()->GetOutput()->GetNumberOfPoints());
  // A tube of one radius needs no finer octave: its graph is the graph filter's.
  extract->SetInputData(TubeSurface(StraightAxis(3, 40), 0.5));
  extract->Update();
  ASSERT_GT(extract->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(extract->GetOutput()->GetNumberOfPoints(),
    extract->GetGraphFilter()->GetOutput()->GetNumberOfPoints());
  EXPECT_EQ(extract->GetOutput()->GetPoints()->GetData(),
    extract->GetGraphFilter()->GetOutput()->GetPoints()->GetData());
}

TEST(CenterlineExtraction, ParametersReachTheInnerFilters)
{
  auto surface = TubeSurface(StraightAxis(5, 40), 0.5);
  vtkNew<vtkCenterlineExtraction> extract;
  extract->SetInputData(surface);
  extract->SetAccumulationDistance(8);
  extract->Update();
  const vtkIdType byDefault = extract->GetOutput()->GetNumberOfPoints();
  extract->SetGeodesicStep(6); // twice the default band: about half the vertices
  extract->Update();
  const vtkIdType wider = extract->GetOutput()->GetNumberOfPoints();
  EXPECT_NEAR(static_cast<double>(wider) / byDefault, 0.5, 0.15);
  extract->SetVoxelSize(0.5);
  extract->Update();
  double spacing[3];
  extract->GetConfidenceImage()->GetSpacing(spacing);
  EXPECT_DOUBLE_EQ(spacing[0], 0.5);
}

TEST(CenterlineExtraction, AGraphParameterDoesNotSampleTheSurfaceAgain)
{
  auto surface = TubeSurface(StraightAxis(5, 40), 0.5);
  vtkNew<vtkCenterlineExtraction> extract;
  extract->SetInputData(surface);
  extract->Update(); // the ray length estimated
  vtkDataObject* counts = extract->GetAccumulationFilter()->GetOutputDataObject(0);
  vtkDataObject* votes = extract->GetConfidenceFilter()->GetOutputDataObject(0);
  const vtkMTimeType countsTime = counts->GetMTime(), votesTime = votes->GetMTime();
  const vtkMTimeType graphTime = extract->GetOutput()->GetMTime();
  extract->SetSpurLength(3);
  extract->Update();
  EXPECT_EQ(counts->GetMTime(), countsTime);
  EXPECT_EQ(votes->GetMTime(), votesTime);
  EXPECT_GT(extract->GetOutput()->GetMTime(), graphTime);
  // Set on the inner filter, it is the composite's parameter all the same.
  extract->GetGraphFilter()->SetSpurLength(4);
  EXPECT_GT(extract->GetMTime(), extract->GetOutput()->GetMTime());
  EXPECT_DOUBLE_EQ(extract->GetSpurLength(), 4);
  // A change of the input's points samples it again.
  surface->GetPoints()->Modified();
  extract->Update();
  EXPECT_GT(counts->GetMTime(), countsTime);
}

TEST(CenterlineExtraction, AccumulationDistanceIsEstimatedWhenNotSet)
{
  // 1.5 times the radius, from a coarse first pass: within 15% for these tubes.
  for (const auto& axis : { StraightAxis(5, 40), YAxis(5, 30), TorusAxis(20, 5) })
  {
    auto surface = TubeSurface(axis, 0.5);
    const double estimate = vtkNormalAccumulation::EstimateAccumulationDistance(surface);
    EXPECT_NEAR(estimate, 7.5, 0.15 * 7.5);
    // The same in millimetres.
    EXPECT_NEAR(vtkNormalAccumulation::EstimateAccumulationDistance(Scaled(surface, 1000)),
      1000 * estimate, 1e-6 * 1000 * estimate);
  }
  vtkNew<vtkCenterlineExtraction> extract;
  extract->SetInputData(TubeSurface(StraightAxis(5, 40), 0.5));
  extract->Update();
  EXPECT_NEAR(extract->GetEffectiveAccumulationDistance(), 7.5, 0.15 * 7.5);
  const GraphStats s = Analyze(extract->GetOutput());
  EXPECT_EQ(s.Components, 1);
  EXPECT_EQ(s.Ends, 2);
}

TEST(CenterlineExtraction, InnerErrorsAreReportedAndLeaveEmptyOutputs)
{
  auto surface = TubeSurface(StraightAxis(5, 40), 0.5);
  vtkNew<vtkCenterlineExtraction> extract;
  extract->SetInputData(surface);
  extract->SetAccumulationDistance(8);
  extract->SetMaximumNumberOfVoxels(1000);
  MessageLog log;
  log.Watch(extract);
  extract->Update();
  EXPECT_NE(log.Errors().find("MaximumNumberOfVoxels"), std::string::npos) << log.Errors();
  // One message, from the composite, not one per inner filter.
  EXPECT_EQ(log.Errors().find("ERROR: In"), log.Errors().rfind("ERROR: In")) << log.Errors();
  EXPECT_NE(log.Errors().find("vtkCenterlineExtraction"), std::string::npos) << log.Errors();
  EXPECT_EQ(extract->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(extract->GetConfidenceImage()->GetNumberOfPoints(), 0);
  // Run again with a graph parameter changed: the inner filters are kept, and
  // the same error is said again.
  MessageLog again;
  again.Watch(extract);
  extract->SetSpurLength(3);
  extract->Update();
  EXPECT_NE(again.Errors().find("MaximumNumberOfVoxels"), std::string::npos) << again.Errors();
  EXPECT_EQ(extract->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(CenterlineExtraction, SampleInDataLiesOnItsAxis)
{
  vtkSmartPointer<vtkPolyData> graph = SampleGraph();
  const GraphStats s = Analyze(graph);
  EXPECT_EQ(s.Components, 1);
  EXPECT_EQ(s.Ends, 3);
  EXPECT_EQ(s.Junctions, 1);
  // Noisy and one-sided: every vertex within 0.4 radius of the axis, on average
  // within 0.1 radius.
  const auto axis = YAxis(5, 30);
  EXPECT_LT(MaxDistanceToAxis(graph, axis), 2.0);
  double sum = 0;
  for (vtkIdType i = 0; i < graph->GetNumberOfPoints(); ++i)
  {
    sum += DistanceToAxis(axis, graph->GetPoint(i));
  }
  EXPECT_LT(sum / graph->GetNumberOfPoints(), 0.5);
}

TEST(CenterlineExtraction, SampleMatchesTheBaseline)
{
  // Testing/Data/y-branch-partial.graph.vtp is the graph of the sample at
  // accumulation distance 8; the Python tests compare to the same file, so C++
  // and Python give the same graph. After a deliberate change of the method,
  // regenerate it with:
  //   build/bin/centerlinevote Data/y-branch-partial.off -R 8 -o
  //   Testing/Data/y-branch-partial.graph.vtp
  vtkSmartPointer<vtkPolyData> got = SampleGraph();
  vtkNew<vtkXMLPolyDataReader> baseline;
  baseline->SetFileName(CENTERLINEVOTE_TEST_DATA_DIR "/y-branch-partial.graph.vtp");
  baseline->Update();
  vtkPolyData* expected = baseline->GetOutput();
  ASSERT_GT(expected->GetNumberOfPoints(), 0);
  ASSERT_EQ(got->GetNumberOfPoints(), expected->GetNumberOfPoints());
  for (vtkIdType i = 0; i < got->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    got->GetPoint(i, a);
    expected->GetPoint(i, b);
    EXPECT_LT(std::sqrt(vtkMath::Distance2BetweenPoints(a, b)), 1e-9) << "vertex " << i;
  }
  ASSERT_EQ(got->GetNumberOfLines(), expected->GetNumberOfLines());
  vtkIdType n1, n2;
  const vtkIdType *ids1, *ids2;
  for (vtkIdType c = 0; c < got->GetNumberOfLines(); ++c)
  {
    got->GetLines()->GetCellAtId(c, n1, ids1);
    expected->GetLines()->GetCellAtId(c, n2, ids2);
    ASSERT_EQ(std::vector<vtkIdType>(ids1, ids1 + n1), std::vector<vtkIdType>(ids2, ids2 + n2));
  }
}
