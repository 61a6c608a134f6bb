// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
//
// vtkCenterlineGeometry on curves and tubes whose measures are known on paper: a
// helix (curvature r / (r^2 + c^2), torsion c / (r^2 + c^2)), a circle (1 / R, 0),
// straight and elliptic tubes (section area, diameters), a half-cylinder scan (an arc
// of 180 degrees and its radius), a Y of known angles.
#include "TestShapes.h"

#include "Private/Measures/Sections.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCenterlineExtraction.h"
#include "vtkCenterlineGeometry.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

using namespace testshapes;

namespace
{
const double Pi = 3.14159265358979323846;

// Polylines through the points of each curve (a list of point lists), optionally with a
// point array Radius.
vtkSmartPointer<vtkPolyData> Lines(
  const std::vector<std::vector<Vec3>>& curves, double radius = 0, bool shareFirst = false)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble(); // finite differences of float coordinates are noisy
  vtkNew<vtkCellArray> lines;
  vtkIdType shared = -1;
  for (const auto& c : curves)
  {
    lines->InsertNextCell(static_cast<vtkIdType>(c.size()));
    for (size_t k = 0; k < c.size(); ++k)
    {
      vtkIdType id;
      if (k == 0 && shareFirst && shared >= 0)
      {
        id = shared;
      }
      else
      {
        id = points->InsertNextPoint(c[k].data());
      }
      if (k == 0 && shared < 0)
      {
        shared = id;
      }
      lines->InsertCellPoint(id);
    }
  }
  pd->SetPoints(points);
  pd->SetLines(lines);
  if (radius > 0)
  {
    vtkNew<vtkDoubleArray> r;
    r->SetName("Radius");
    r->SetNumberOfTuples(points->GetNumberOfPoints());
    r->Fill(radius);
    pd->GetPointData()->AddArray(r);
  }
  return pd;
}

std::vector<Vec3> Sampled(const std::function<Vec3(double)>& f, double t0, double t1, int n)
{
  std::vector<Vec3> p;
  for (int k = 0; k <= n; ++k)
  {
    p.push_back(f(t0 + (t1 - t0) * k / n));
  }
  return p;
}

struct Measured
{
  vtkNew<vtkCenterlineGeometry> Filter;
  MessageLog Log;
  vtkPolyData* Output = nullptr;
  Measured(vtkPolyData* lines, vtkPolyData* surface = nullptr)
  {
    this->Log.Watch(this->Filter);
    this->Filter->SetInputData(lines);
    if (surface)
    {
      this->Filter->SetSurfaceData(surface);
    }
  }
  vtkPolyData* Update()
  {
    this->Filter->Update();
    this->Output = this->Filter->GetOutput();
    return this->Output;
  }
  vtkDataArray* Point(const char* name) { return this->Output->GetPointData()->GetArray(name); }
  vtkDataArray* Cell(const char* name) { return this->Output->GetCellData()->GetArray(name); }
};

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
} // namespace

TEST(CenterlineGeometry, HelixCurvatureAndTorsionAsOnPaper)
{
  const double r = 2, c = 1;
  auto helix = Lines({ Sampled(
    [&](double t) {
      return Vec3{ r * std::cos(t), r * std::sin(t), c * t };
    },
    0, 4 * Pi, 2000) });
  Measured run(helix);
  vtkPolyData* out = run.Update();
  ASSERT_TRUE(run.Log.Errors().empty()) << run.Log.Errors();
  ASSERT_EQ(out->GetNumberOfPoints(), 2001);
  vtkDataArray* k = run.Point("Curvature");
  vtkDataArray* tau = run.Point("Torsion");
  vtkDataArray* s = run.Point("Abscissas");
  ASSERT_TRUE(k && tau && s);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    EXPECT_NEAR(k->GetComponent(i, 0), r / (r * r + c * c), 1e-4) << i;
    EXPECT_NEAR(tau->GetComponent(i, 0), c / (r * r + c * c), 1e-3) << i;
  }
  const double length = 4 * Pi * std::sqrt(r * r + c * c);
  EXPECT_NEAR(s->GetComponent(2000, 0), length, 1e-4 * length);
  EXPECT_NEAR(run.Cell("Length")->GetComponent(0, 0), length, 1e-4 * length);
  // Two turns: the chord is 4 pi c, the tortuosity length / chord - 1.
  EXPECT_NEAR(run.Cell("Chord")->GetComponent(0, 0), 4 * Pi * c, 1e-9);
  EXPECT_NEAR(run.Cell("Tortuosity")->GetComponent(0, 0), length / (4 * Pi * c) - 1, 1e-3);
  EXPECT_NEAR(run.Cell("MeanCurvature")->GetComponent(0, 0), 0.4, 1e-4);

  // The Frenet normal of a helix points at its axis.
  double n[3], x[3];
  run.Point("FrenetNormal")->GetTuple(700, n);
  out->GetPoint(700, x);
  const double toAxis[3] = { -x[0] / r, -x[1] / r, 0 };
  EXPECT_NEAR(Dot(n, toAxis), 1.0, 1e-4);
}

TEST(CenterlineGeometry, CircleIsClosedWithCurvatureOneOverRadiusAndNoTorsion)
{
  const double R = 5;
  std::vector<Vec3> circle = Sampled(
    [&](double t) {
      return Vec3{ R * std::cos(t), R * std::sin(t), 0 };
    },
    0, 2 * Pi, 400);
  circle.back() = circle.front(); // closed: the first point again
  Measured run(Lines({ circle }));
  vtkPolyData* out = run.Update();
  ASSERT_TRUE(run.Log.Errors().empty()) << run.Log.Errors();
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    // Every point, the seam too: a loop has no ends.
    EXPECT_NEAR(run.Point("Curvature")->GetComponent(i, 0), 1 / R, 1e-4) << i;
    EXPECT_NEAR(run.Point("Torsion")->GetComponent(i, 0), 0, 1e-9) << i;
  }
  EXPECT_NEAR(run.Cell("Length")->GetComponent(0, 0), 2 * Pi * R, 1e-3);
  EXPECT_TRUE(std::isnan(run.Cell("Tortuosity")->GetComponent(0, 0))); // no chord
}

TEST(CenterlineGeometry, ParallelTransportNormalTurnsWithTheCurveAndNeverFlips)
{
  // Straight, then a quarter circle, then straight: the Frenet normal is 0 on the straight
  // pieces; the transported one is unit, perpendicular to the tangent, continuous, and on
  // this plane curve keeps its angle to the plane's normal.
  std::vector<Vec3> p;
  for (int k = 0; k < 100; ++k)
  {
    p.push_back(Vec3{ 0.1 * k - 10, 0, 0 });
  }
  for (int k = 0; k <= 100; ++k)
  {
    const double a = 0.5 * Pi * k / 100;
    p.push_back(Vec3{ 5 * std::sin(a), 5 - 5 * std::cos(a), 0 });
  }
  for (int k = 1; k < 100; ++k)
  {
    p.push_back(Vec3{ 5, 5 + 0.1 * k, 0 });
  }
  Measured run(Lines({ p }));
  vtkPolyData* out = run.Update();
  vtkDataArray* u = run.Point("ParallelTransportNormals");
  vtkDataArray* t = run.Point("FrenetTangent");
  ASSERT_TRUE(u && t);
  const double z[3] = { 0, 0, 1 };
  double u0[3];
  u->GetTuple(0, u0);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3], previous[3];
    u->GetTuple(i, a);
    t->GetTuple(i, b);
    EXPECT_NEAR(Dot(a, a), 1, 1e-9);
    EXPECT_NEAR(Dot(a, b), 0, 1e-6) << i;
    EXPECT_NEAR(Dot(a, z), Dot(u0, z), 1e-6) << i;
    if (i > 0)
    {
      u->GetTuple(i - 1, previous);
      EXPECT_GT(Dot(a, previous), 0.99) << i;
    }
  }
}

TEST(CenterlineGeometry, ResamplesAtTheSpacingAndSmoothsWithoutMovingTheEnds)
{
  // A half circle of radius 10 with a wiggle of 0.05 at 40 periods: smoothed over about a
  // radius of the wiggle's wavelength, its curvature is the circle's.
  const double R = 10;
  auto wiggly = Lines({ Sampled(
    [&](double t)
    {
      const double r = R + 0.05 * std::sin(80 * t);
      return Vec3{ r * std::cos(t), r * std::sin(t), 0 };
    },
    0, Pi, 4000) });
  Measured run(wiggly);
  run.Filter->SetSmoothingLength(0.5);
  run.Filter->SetSpacing(0.25);
  vtkPolyData* out = run.Update();
  ASSERT_TRUE(run.Log.Errors().empty()) << run.Log.Errors();
  const vtkIdType n = out->GetNumberOfPoints();
  EXPECT_NEAR(n, Pi * R / 0.25, 3); // about the length over the spacing
  double a[3], b[3];
  out->GetPoint(0, a);
  out->GetPoint(n - 1, b);
  EXPECT_NEAR(a[0], R, 1e-9);
  EXPECT_NEAR(b[0], -R, 1e-9);
  EXPECT_NEAR(run.Cell("MeanCurvature")->GetComponent(0, 0), 1 / R, 0.005);
  // Unsmoothed, the wiggle's curvature (0.05 * 8^2 = 3.2) dominates.
  run.Filter->SetSmoothingLength(0);
  run.Update();
  EXPECT_GT(run.Cell("MaxCurvature")->GetComponent(0, 0), 1.0);
}

TEST(CenterlineGeometry, StraightTubeSectionIsItsDisc)
{
  const double r = 1;
  vtkSmartPointer<vtkPolyData> tube = TubeSurface(StraightAxis(r, 10), 0.1);
  auto axis = Lines({ Sampled([](double t) { return Vec3{ 0, 0, t }; }, 2, 8, 12) });
  Measured run(axis, tube);
  vtkPolyData* out = run.Update();
  ASSERT_TRUE(run.Log.Errors().empty()) << run.Log.Errors();
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    EXPECT_EQ(run.Point("CenterlineSectionClosed")->GetComponent(i, 0), 1) << i;
    EXPECT_NEAR(run.Point("CenterlineSectionArea")->GetComponent(i, 0), Pi * r * r, 0.01 * Pi) << i;
    EXPECT_NEAR(run.Point("CenterlineSectionRadius")->GetComponent(i, 0), r, 0.005) << i;
    EXPECT_NEAR(run.Point("CenterlineSectionMinSize")->GetComponent(i, 0), 2 * r, 0.01) << i;
    EXPECT_NEAR(run.Point("CenterlineSectionMaxSize")->GetComponent(i, 0), 2 * r, 0.01) << i;
    EXPECT_NEAR(run.Point("CenterlineSectionArc")->GetComponent(i, 0), 360, 1e-9) << i;
  }
  EXPECT_NEAR(run.Cell("MeanRadius")->GetComponent(0, 0), r, 0.005);
}

TEST(CenterlineGeometry, EllipticTubeHasItsTwoDiameters)
{
  // The unit tube stretched 1.5 times along x: diameters 3 and 2, area 1.5 pi.
  vtkSmartPointer<vtkPolyData> tube = TubeSurface(StraightAxis(1, 10), 0.1);
  vtkNew<vtkTransform> stretch;
  stretch->Scale(1.5, 1, 1);
  vtkNew<vtkTransformPolyDataFilter> apply;
  apply->SetTransform(stretch);
  apply->SetInputData(tube);
  apply->Update();
  auto axis = Lines({ Sampled([](double t) { return Vec3{ 0, 0, t }; }, 3, 7, 4) });
  Measured run(axis, apply->GetOutput());
  vtkPolyData* out = run.Update();
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    EXPECT_NEAR(run.Point("CenterlineSectionMinSize")->GetComponent(i, 0), 2, 0.01) << i;
    EXPECT_NEAR(run.Point("CenterlineSectionMaxSize")->GetComponent(i, 0), 3, 0.01) << i;
    EXPECT_NEAR(run.Point("CenterlineSectionArea")->GetComponent(i, 0), 1.5 * Pi, 0.015 * Pi) << i;
    EXPECT_NEAR(run.Point("CenterlineSectionShape")->GetComponent(i, 0), 2.0 / 3, 0.01) << i;
  }
}

TEST(CenterlineGeometry, HalfCylinderScanGivesAnArcAndItsCircle)
{
  const double r = 2;
  vtkSmartPointer<vtkPolyData> half = OneSided(TubeSurface(StraightAxis(r, 12), 0.1), { 1, 0, 0 });
  auto axis = Lines({ Sampled([](double t) { return Vec3{ 0, 0, t }; }, 3, 9, 6) });
  Measured run(axis, half);
  vtkPolyData* out = run.Update();
  ASSERT_TRUE(run.Log.Errors().empty()) << run.Log.Errors();
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    EXPECT_EQ(run.Point("CenterlineSectionClosed")->GetComponent(i, 0), 0) << i;
    EXPECT_NEAR(run.Point("CenterlineSectionRadius")->GetComponent(i, 0), r, 0.01 * r) << i;
    EXPECT_NEAR(run.Point("CenterlineSectionArc")->GetComponent(i, 0), 180, 6) << i;
    EXPECT_NEAR(run.Point("CenterlineSectionMaxSize")->GetComponent(i, 0), 2 * r, 0.02 * r) << i;
    EXPECT_EQ(run.Point("CenterlineSectionArea")->GetComponent(i, 0), 0) << i;
  }
}

TEST(CenterlineGeometry, SectionOffsetIsTheDistanceFromThePointToTheSectionsCentre)
{
  // A line 0.3 beside the unit tube's axis: its sections' centre (the disc's centroid) is
  // 0.3 away; on the axis, 0. For the half cylinder's arcs, the fitted circle's centre.
  const double r = 1;
  vtkSmartPointer<vtkPolyData> tube = TubeSurface(StraightAxis(r, 10), 0.1);
  for (double d : { 0.0, 0.3 })
  {
    auto line = Lines({ Sampled([d](double t) { return Vec3{ d, 0, t }; }, 2, 8, 6) });
    Measured run(line, tube);
    vtkPolyData* out = run.Update();
    ASSERT_TRUE(run.Log.Errors().empty()) << run.Log.Errors();
    ASSERT_NE(run.Point("CenterlineSectionOffset"), nullptr);
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      EXPECT_EQ(run.Point("CenterlineSectionClosed")->GetComponent(i, 0), 1) << d << " " << i;
      EXPECT_NEAR(run.Point("CenterlineSectionOffset")->GetComponent(i, 0), d, 0.005)
        << d << " " << i;
    }
  }
  vtkSmartPointer<vtkPolyData> half =
    OneSided(TubeSurface(StraightAxis(2 * r, 12), 0.1), { 1, 0, 0 });
  for (double d : { 0.0, 0.5 })
  {
    auto line = Lines({ Sampled([d](double t) { return Vec3{ 0, d, t }; }, 3, 9, 6) });
    Measured run(line, half);
    vtkPolyData* out = run.Update();
    ASSERT_TRUE(run.Log.Errors().empty()) << run.Log.Errors();
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      EXPECT_EQ(run.Point("CenterlineSectionClosed")->GetComponent(i, 0), 0) << d << " " << i;
      EXPECT_NEAR(run.Point("CenterlineSectionOffset")->GetComponent(i, 0), d, 0.02)
        << d << " " << i;
    }
  }
}

TEST(CenterlineGeometry, AnglesBetweenTheBranchesOfAJunction)
{
  // Three straight arms from a shared point at 0, 90 and 225 degrees: 90, 135 and 135.
  auto arm = [](double degrees)
  {
    const double a = degrees * Pi / 180;
    return Sampled([a](double t) { return Vec3{ t * std::cos(a), t * std::sin(a), 0 }; }, 0, 4, 8);
  };
  Measured run(Lines({ arm(0), arm(90), arm(225) }, 0.5, true));
  vtkPolyData* out = run.Update();
  ASSERT_TRUE(run.Log.Errors().empty()) << run.Log.Errors();
  EXPECT_EQ(out->GetNumberOfLines(), 3);
  EXPECT_EQ(out->GetNumberOfPoints(), 27); // the junction point once on each branch
  vtkFieldData* fd = out->GetFieldData();
  vtkDataArray* angle = fd->GetArray("JunctionAngle");
  vtkDataArray* a = fd->GetArray("JunctionBranchA");
  vtkDataArray* b = fd->GetArray("JunctionBranchB");
  ASSERT_TRUE(angle && a && b);
  ASSERT_EQ(angle->GetNumberOfTuples(), 3);
  const double expected[3][3] = { { 0, 1, 90 }, { 0, 2, 135 }, { 1, 2, 135 } };
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_EQ(a->GetComponent(i, 0), expected[i][0]);
    EXPECT_EQ(b->GetComponent(i, 0), expected[i][1]);
    EXPECT_NEAR(angle->GetComponent(i, 0), expected[i][2], 1e-9);
    EXPECT_EQ(fd->GetArray("JunctionId")->GetComponent(i, 0), 0);
  }
  EXPECT_NEAR(run.Cell("MeanRadius")->GetComponent(0, 0), 0.5, 1e-12);
}

TEST(CenterlineGeometry, BadInputGivesAnErrorAndAnEmptyOutput)
{
  {
    // No line: nothing to measure, no error.
    vtkNew<vtkPolyData> empty;
    Measured run(empty);
    EXPECT_EQ(run.Update()->GetNumberOfPoints(), 0);
    EXPECT_TRUE(run.Log.Errors().empty()) << run.Log.Errors();
  }
  {
    auto line = Lines({ { Vec3{ 0, 0, 0 }, Vec3{ 1, 0, 0 }, Vec3{ 2, 0, 0 } } });
    line->GetPoints()->SetPoint(1, std::numeric_limits<double>::quiet_NaN(), 0, 0);
    Measured run(line);
    EXPECT_EQ(run.Update()->GetNumberOfPoints(), 0);
    EXPECT_NE(run.Log.Errors().find("not finite"), std::string::npos) << run.Log.Errors();
  }
  {
    // A surface without polygons (a point cloud) cannot be cut.
    auto line = Lines({ { Vec3{ 0, 0, 0 }, Vec3{ 0, 0, 1 } } });
    Measured run(line, PointCloud(TubeSurface(StraightAxis(1, 4), 0.5)));
    EXPECT_EQ(run.Update()->GetNumberOfPoints(), 0);
    EXPECT_NE(run.Log.Errors().find("no polygons"), std::string::npos) << run.Log.Errors();
  }
  {
    // Repeated points are dropped; a line of one distinct point is no line.
    auto lines = Lines({ { Vec3{ 0, 0, 0 }, Vec3{ 0, 0, 0 }, Vec3{ 1, 0, 0 } },
      { Vec3{ 3, 3, 3 }, Vec3{ 3, 3, 3 } } });
    Measured run(lines);
    vtkPolyData* out = run.Update();
    EXPECT_EQ(out->GetNumberOfLines(), 1);
    EXPECT_EQ(out->GetNumberOfPoints(), 2);
  }
}

TEST(CenterlineGeometry, CalipersOfAPolygonInItsOrderOrNot)
{
  // An L-shaped hexagon (not convex). Its hull is a pentagon: 2 wide between its parallel
  // sides (the cut corner's side is 3 / sqrt(2) from the far corner), sqrt(8) across.
  const std::vector<std::array<double, 2>> l = { { 0, 0 }, { 2, 0 }, { 2, 1 }, { 1, 1 }, { 1, 2 },
    { 0, 2 } };
  double width = 0, diameter = 0;
  centerlinevote::measures::Calipers(l, width, diameter);
  EXPECT_NEAR(width, 2, 1e-12);
  EXPECT_NEAR(diameter, std::sqrt(8.0), 1e-12);
  // Starting on a straight run (three points on a line): the other hull, the same answer.
  const std::vector<std::array<double, 2>> run = { { 0, 0 }, { 1, 0 }, { 2, 0 }, { 2, 1 }, { 1, 1 },
    { 1, 2 }, { 0, 2 } };
  centerlinevote::measures::Calipers(run, width, diameter);
  EXPECT_NEAR(width, 2, 1e-12);
  EXPECT_NEAR(diameter, std::sqrt(8.0), 1e-12);
}

TEST(CenterlineGeometry, CompositeMeasuresItsGraphOnlyWhenAsked)
{
  // A torus (circle of radius 10, tube radius 2): its centerline's curvature is 1/10, its
  // sections discs of radius 2.
  vtkSmartPointer<vtkPolyData> torus = TubeSurface(TorusAxis(10, 2), 0.4);
  vtkNew<vtkCenterlineExtraction> extract;
  MessageLog log;
  log.Watch(extract);
  extract->SetInputData(torus);
  extract->SetAccumulationDistance(3);
  extract->Update();
  ASSERT_TRUE(log.Errors().empty()) << log.Errors();
  EXPECT_EQ(extract->GetOutput()->GetPointData()->GetArray("Curvature"), nullptr); // off: the graph
  const vtkIdType graphPoints = extract->GetOutput()->GetNumberOfPoints();

  extract->ComputeSectionsOn();
  extract->SetSpacing(0.5);
  extract->SetSmoothingLength(2);
  extract->Update();
  ASSERT_TRUE(log.Errors().empty()) << log.Errors();
  vtkPolyData* out = extract->GetOutput();
  vtkDataArray* k = out->GetPointData()->GetArray("Curvature");
  vtkDataArray* r = out->GetPointData()->GetArray("CenterlineSectionRadius");
  ASSERT_TRUE(k && r);
  EXPECT_GT(out->GetNumberOfPoints(), graphPoints); // resampled at 0.5 along 63
  std::vector<double> ks, rs;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    ks.push_back(k->GetComponent(i, 0));
    rs.push_back(r->GetComponent(i, 0));
  }
  std::sort(ks.begin(), ks.end());
  std::sort(rs.begin(), rs.end());
  EXPECT_NEAR(ks[ks.size() / 2], 0.1, 0.005);
  EXPECT_NEAR(rs[rs.size() / 2], 2, 0.04);
  // The graph itself is still there.
  EXPECT_EQ(extract->GetGraphFilter()->GetOutput()->GetNumberOfPoints(), graphPoints);
  EXPECT_EQ(extract->GetCenterlineGraph()->GetNumberOfPoints(), graphPoints);
}
