// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
// The rays' stages alone (Filters/Private/Rays), on surfaces whose answer is known.
#include "Private/Pipeline/Ranks.h"
#include "Private/Rays/NormalFitting.h"
#include "Private/Rays/RaySamples.h"
#include "Private/Rays/VoxelGrid.h"
#include "Private/Rays/Walls.h"
#include "TestShapes.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

using namespace testshapes;

namespace
{
// The samples of `surface` on a grid of `voxel` (padded by `length`, unsmoothed),
// their rays of `length` sent across the cavities within `reach`.
centerlinevote::RaySamples AcrossCavities(
  vtkPolyData* surface, double voxel, double length, double reach, double& spacing)
{
  double bounds[6];
  surface->GetBounds(bounds);
  centerlinevote::VoxelGrid grid;
  centerlinevote::PlanVoxelGrid(bounds, voxel, length, grid);
  spacing = grid.Spacing;
  const centerlinevote::Ranks alone(nullptr);
  centerlinevote::RaySamples samples;
  std::string error;
  EXPECT_TRUE(centerlinevote::BuildRaySamples(surface, grid, 4, 0, 1 << 30, samples, error, alone))
    << error;
  centerlinevote::WallMap walls;
  centerlinevote::BuildWallMap(grid, samples, alone, walls);
  EXPECT_TRUE(centerlinevote::CrossCavities(grid, walls, length, reach, samples));
  return samples;
}
} // namespace

TEST(RayStages, RaysGoOnAcrossACavityWiderThanTheirLength)
{
  // A ball of radius 5, rays of length 2: the inward ray (against the outward
  // winding) crosses the ball, 10 to the wall across; the outward one meets nothing.
  vtkSmartPointer<vtkPolyData> ball = TubeSurface({ { { 0, 0, 0 }, { 0, 0, 0 }, 5, 5 } }, 0.5);
  double voxel = 0;
  const centerlinevote::RaySamples samples = AcrossCavities(ball, 0.25, 2, 16, voxel);
  const vtkIdType n = samples.GetNumberOfSamples();
  ASSERT_GT(n, 1000);
  vtkIdType across = 0;
  for (vtkIdType s = 0; s < n; ++s)
  {
    EXPECT_EQ(samples.Length(s, true, 0), 2.0); // outward
    const double in = samples.Length(s, false, 0);
    across += std::fabs(in - 10) < 2 * voxel;
  }
  EXPECT_GT(across, 0.95 * n); // (the faceted ball's normals are the faces')
}

TEST(RayStages, RaysAlongATubeKeepTheirLength)
{
  // A capsule of radius 1 and length 30: the rays from the poles of its round caps
  // meet the other cap 30 away, but across the middle of their way the tube is 1
  // wide, not a quarter of 30: a tube seen along its axis, not a cavity. No ray
  // goes further than across the tube (a cap's oblique chords: under 4).
  vtkSmartPointer<vtkPolyData> tube = TubeSurface(StraightAxis(1, 30), 0.25);
  double voxel = 0;
  const centerlinevote::RaySamples samples = AcrossCavities(tube, 0.25, 2, 64, voxel);
  const vtkIdType n = samples.GetNumberOfSamples();
  ASSERT_GT(n, 1000);
  for (vtkIdType s = 0; s < n; ++s)
  {
    ASSERT_EQ(samples.Length(s, true, 0), 2.0) << s; // outward
    ASSERT_GE(samples.Length(s, false, 0), 2.0) << s;
    ASSERT_LT(samples.Length(s, false, 0), 4.0) << s;
  }
}

TEST(RayStages, TheMedianEdgeOfASurfaceIsItsFacesMostCommonEdge)
{
  // A plane of 40 x 30 squares of side 0.7, two triangles each: of each
  // triangle's three edges two are sides and one a diagonal, so the median is the
  // side (to the histogram's 1.1%), whatever the unit it is counted around. A
  // cloud, and nothing, have none.
  vtkNew<vtkPoints> points;
  for (int j = 0; j <= 30; ++j)
  {
    for (int i = 0; i <= 40; ++i)
    {
      points->InsertNextPoint(0.7 * i, 0.7 * j, 0);
    }
  }
  vtkNew<vtkCellArray> triangles;
  for (int j = 0; j < 30; ++j)
  {
    for (int i = 0; i < 40; ++i)
    {
      const vtkIdType a = i + 41 * j, b = a + 1, c = a + 41, d = c + 1;
      const vtkIdType first[3] = { a, b, d }, second[3] = { a, d, c };
      triangles->InsertNextCell(3, first);
      triangles->InsertNextCell(3, second);
    }
  }
  vtkNew<vtkPolyData> plane;
  plane->SetPoints(points);
  plane->SetPolys(triangles);
  const centerlinevote::Ranks alone(nullptr);
  for (double unit : { 0.7, 0.1, 30.0 })
  {
    EXPECT_NEAR(centerlinevote::MedianEdgeLength(plane, unit, alone), 0.7, 0.7 * 0.011) << unit;
  }
  // The same plane as triangle strips, a strip a row: the same edges.
  vtkNew<vtkCellArray> strips;
  for (int j = 0; j < 30; ++j)
  {
    std::vector<vtkIdType> strip;
    for (int i = 0; i <= 40; ++i)
    {
      strip.push_back(i + 41 * j);
      strip.push_back(i + 41 * (j + 1));
    }
    strips->InsertNextCell(static_cast<vtkIdType>(strip.size()), strip.data());
  }
  vtkNew<vtkPolyData> stripped;
  stripped->SetPoints(points);
  stripped->SetStrips(strips);
  EXPECT_NEAR(centerlinevote::MedianEdgeLength(stripped, 1.0, alone), 0.7, 0.7 * 0.011);
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  EXPECT_EQ(centerlinevote::MedianEdgeLength(cloud, 1.0, alone), 0.0);
  EXPECT_EQ(centerlinevote::MedianEdgeLength(nullptr, 1.0, alone), 0.0);
}

TEST(RayStages, SortIntoCellsOrdersByCellThenByPointForAnyThreads)
{
  // Three million points (several of the sort's chunks) in a slab of 40 x 40 x 3
  // cells of side 0.5, many to a cell, some on the cells' faces and some at negative
  // coordinates: sorted by cell, each cell's points in increasing order, every point
  // once, the same with one thread as with all.
  const vtkIdType n = 3000000;
  std::vector<double> xyz(3 * n);
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> uniform(-10, 10);
  for (vtkIdType s = 0; s < n; ++s)
  {
    xyz[3 * s] = uniform(random);
    xyz[3 * s + 1] = s % 5 == 0 ? std::floor(uniform(random)) * 0.5 : uniform(random);
    xyz[3 * s + 2] = 0.5 * (s % 3) + 0.25;
  }
  auto cell = [&](vtkIdType s)
  {
    return std::vector<double>{ std::floor(xyz[3 * s] / 0.5), std::floor(xyz[3 * s + 1] / 0.5),
      std::floor(xyz[3 * s + 2] / 0.5) };
  };
  std::vector<std::vector<std::pair<uint64_t, vtkIdType>>> sorted;
  for (int threads : { 1, 0 })
  {
    vtkSMPTools::Initialize(threads);
    double side = 0.5;
    sorted.push_back(centerlinevote::SortIntoCells(xyz.data(), n, side));
    EXPECT_EQ(side, 0.5);
  }
  vtkSMPTools::Initialize(0);
  const auto& keys = sorted[0];
  ASSERT_EQ(static_cast<vtkIdType>(keys.size()), n);
  EXPECT_TRUE(keys == sorted[1]);
  std::vector<char> seen(n, 0);
  vtkIdType cells = 1;
  for (vtkIdType k = 0; k < n; ++k)
  {
    const vtkIdType s = keys[k].second;
    ASSERT_GE(s, 0);
    ASSERT_LT(s, n);
    ASSERT_FALSE(seen[s]) << s;
    seen[s] = 1;
    if (k > 0)
    {
      const vtkIdType before = keys[k - 1].second;
      ASSERT_LE(keys[k - 1].first, keys[k].first) << k;
      ASSERT_EQ(keys[k - 1].first == keys[k].first, cell(before) == cell(s)) << k;
      if (keys[k - 1].first == keys[k].first)
      {
        ASSERT_LT(before, s) << k;
      }
      cells += keys[k - 1].first != keys[k].first;
    }
  }
  EXPECT_EQ(cells, 40 * 40 * 3);
}

TEST(RayStages, ADrawOfACloudKeepsItsShareTheSameWhateverTheOrder)
{
  // 200 000 points with a point-data array (their index): a draw of a tenth keeps
  // about a tenth, the same points when the cloud is given in reverse, their values
  // carried along.
  const vtkIdType n = 200000;
  vtkNew<vtkPoints> forward, backward;
  vtkNew<vtkFloatArray> index, reversedIndex;
  index->SetName("Index");
  reversedIndex->SetName("Index");
  forward->SetDataTypeToDouble();
  backward->SetDataTypeToDouble();
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> uniform(-1, 1);
  std::vector<double> xyz(3 * n);
  for (double& x : xyz)
  {
    x = uniform(random);
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    forward->InsertNextPoint(&xyz[3 * i]);
    index->InsertNextValue(static_cast<float>(i));
    backward->InsertNextPoint(&xyz[3 * (n - 1 - i)]);
    reversedIndex->InsertNextValue(static_cast<float>(n - 1 - i));
  }
  vtkNew<vtkPolyData> a, b;
  a->SetPoints(forward);
  a->GetPointData()->AddArray(index);
  b->SetPoints(backward);
  b->GetPointData()->AddArray(reversedIndex);
  vtkSmartPointer<vtkPolyData> da = centerlinevote::DrawPoints(a, 0.1);
  vtkSmartPointer<vtkPolyData> db = centerlinevote::DrawPoints(b, 0.1);
  const vtkIdType m = da->GetNumberOfPoints();
  EXPECT_NEAR(static_cast<double>(m), 0.1 * n, 0.01 * n);
  ASSERT_EQ(db->GetNumberOfPoints(), m);
  auto* ia = vtkFloatArray::SafeDownCast(da->GetPointData()->GetArray("Index"));
  auto* ib = vtkFloatArray::SafeDownCast(db->GetPointData()->GetArray("Index"));
  ASSERT_TRUE(ia && ib);
  for (vtkIdType k = 0; k < m; ++k)
  {
    const auto i = static_cast<vtkIdType>(ia->GetValue(k));
    const auto j = static_cast<vtkIdType>(ib->GetValue(m - 1 - k));
    ASSERT_EQ(i, j) << k;
    double x[3];
    da->GetPoint(k, x);
    EXPECT_EQ(x[0], xyz[3 * i]);
    EXPECT_EQ(x[2], xyz[3 * i + 2]);
  }
  EXPECT_EQ(centerlinevote::DrawPoints(a, 1.5)->GetNumberOfPoints(), n);
  EXPECT_EQ(centerlinevote::DrawPoints(a, 0)->GetNumberOfPoints(), 0);
}

namespace
{
// The cloud of `points` with their `normals`.
vtkSmartPointer<vtkPolyData> Cloud(vtkPoints* points, vtkDataArray* normals)
{
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->GetPointData()->SetNormals(normals);
  return cloud;
}

// The ray samples of a cloud, at the sampling density 4 on `grid`.
void CastFromCloud(
  vtkPolyData* cloud, const centerlinevote::VoxelGrid& grid, centerlinevote::RaySamples& samples)
{
  std::string error;
  ASSERT_TRUE(centerlinevote::BuildRaySamples(
    cloud, grid, 4, 0, 1 << 30, samples, error, centerlinevote::Ranks(nullptr)))
    << error;
}

// The grid of voxels of `voxel` over the points of `data`.
centerlinevote::VoxelGrid GridOver(vtkPolyData* data, double voxel)
{
  double bounds[6];
  data->GetBounds(bounds);
  centerlinevote::VoxelGrid grid;
  centerlinevote::PlanVoxelGrid(bounds, voxel, 1, grid);
  return grid;
}
} // namespace

TEST(RayStages, ADrawOfADenseCloudCastsAsManyRaysAsTheCloud)
{
  // A dense patch (a million points on a 4 x 4 square, 62 500 a unit area) is thinned
  // to three times the sampling density (12 a voxel face: about 3 000 rays at voxel
  // 0.25; 2 000 as this plane lies in one layer of cells, one a voxel face). A draw
  // of a quarter of its points is as dense as the thinning needs: it casts about as
  // many rays, not four times as many (the draw must not decide which points the
  // thinning keeps).
  const vtkIdType n = 1000000;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> uniform(0, 4);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->InsertNextPoint(uniform(random), uniform(random), 0);
    normals->InsertNextTuple3(0, 0, 1);
  }
  const vtkSmartPointer<vtkPolyData> cloud = Cloud(points, normals);
  const centerlinevote::VoxelGrid grid = GridOver(cloud, 0.25);
  std::vector<vtkIdType> rays;
  const vtkSmartPointer<vtkPolyData> drawn = centerlinevote::DrawPoints(cloud, 0.25);
  for (vtkPolyData* input : { cloud.Get(), drawn.Get() })
  {
    centerlinevote::RaySamples samples;
    CastFromCloud(input, grid, samples);
    rays.push_back(samples.GetNumberOfSamples());
  }
  EXPECT_GT(rays[0], 1500);
  EXPECT_LT(rays[0], 6000);
  EXPECT_NEAR(static_cast<double>(rays[1]), static_cast<double>(rays[0]), 0.15 * rays[0]);
}

TEST(RayStages, ACloudAsDenseAsAMeshsSamplesCastsARayFromEveryPoint)
{
  // A scan of a tube as dense as a mesh's samples, 4 points a voxel face (voxel 0.1),
  // a third of the 12 a cloud keeps (three times the sampling density): nothing to
  // thin. Its points fall unevenly into the voxel cells
  // (a cell the surface crosses by a corner holds few, one it crosses through the
  // middle several times as many), so a cell's own count is no measure of the
  // cloud's density: thinned by it, a noisy one-sided cloud of bench/accuracy's
  // loop (2 points a voxel face) lost a ray in ten, where its cells held more, and
  // its ring broke.
  const double voxel = 0.1, radius = 1, length = 10;
  const vtkIdType n = static_cast<vtkIdType>(
    4 * 2 * vtkMath::Pi() * radius * length / (voxel * voxel)); // 4 a voxel face area
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> turn(0, 2 * vtkMath::Pi()), along(0, length);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double a = turn(random);
    points->InsertNextPoint(radius * std::cos(a), radius * std::sin(a), along(random));
    normals->InsertNextTuple3(std::cos(a), std::sin(a), 0);
  }
  const vtkSmartPointer<vtkPolyData> cloud = Cloud(points, normals);
  centerlinevote::RaySamples samples;
  CastFromCloud(cloud, GridOver(cloud, voxel), samples);
  EXPECT_EQ(samples.GetNumberOfSamples(), n);
  EXPECT_EQ(samples.Thinned, 0);
}

namespace
{
// 400 points on a helix of radius 1, their points of `type`, with their normals
// (out of the helix; point `invalid`'s zero) or bare, and their ray samples.
vtkSmartPointer<vtkPoints> SampledHelix(
  int type, bool bare, int invalid, centerlinevote::RaySamples& samples)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataType(type);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  for (int i = 0; i < 400; ++i)
  {
    const double a = 0.1 * i, valid = i == invalid ? 0 : 1;
    points->InsertNextPoint(std::cos(a), std::sin(a), 0.01 * i);
    normals->InsertNextTuple3(valid * std::cos(a), valid * std::sin(a), 0);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  if (!bare)
  {
    cloud->GetPointData()->SetNormals(normals);
  }
  double bounds[6];
  cloud->GetBounds(bounds);
  centerlinevote::VoxelGrid grid;
  centerlinevote::PlanVoxelGrid(bounds, 0.1, 1, grid);
  const centerlinevote::Ranks alone(nullptr);
  std::string error;
  EXPECT_TRUE(centerlinevote::BuildRaySamples(cloud, grid, 4, 0, 1 << 30, samples, error, alone))
    << error;
  return points;
}
} // namespace

TEST(RayStages, ASparseNoisyCloudsNormalsHoldAtTheScansEdge)
{
  // One side of a tube of radius 5 as a cloud of 4 points a unit area, each off the
  // surface by up to a tenth of the radius (bench/accuracy's straight tube as a noisy
  // one-sided cloud): within the smoothing radius (1.35) of a point at the scan's
  // edge lie about 10 points, spread across the surface by the noise as much as
  // along it. The fit there must reach further: of the points within half a
  // smoothing radius of the edge, 90% have normals within 30 degrees of the tube's
  // (20; fitted to the 8 nearest 52, and rays from such went outward and met).
  const double radius = 5, length = 60, smoothing = 1.35;
  const vtkIdType n = static_cast<vtkIdType>(4 * vtkMath::Pi() * radius * length);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  std::mt19937_64 random(24);
  std::uniform_real_distribution<double> turn(0, vtkMath::Pi()), along(0, length), noise(-0.5, 0.5);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double a = turn(random), r = radius + noise(random);
    points->InsertNextPoint(r * std::cos(a), r * std::sin(a), along(random));
    normals->InsertNextTuple3(std::cos(a), std::sin(a), 0);
  }
  const vtkSmartPointer<vtkPolyData> cloud = Cloud(points, normals);
  centerlinevote::RaySamples samples;
  std::string error;
  ASSERT_TRUE(centerlinevote::BuildRaySamples(cloud, GridOver(cloud, 0.94), 4, smoothing, 1 << 30,
    samples, error, centerlinevote::Ranks(nullptr)))
    << error;
  ASSERT_EQ(samples.GetNumberOfSamples(), n); // (sparse: not thinned)
  std::vector<double> angles;                 // (degrees)
  for (vtkIdType s = 0; s < n; ++s)
  {
    const std::array<double, 3> x = samples.Origins.Point(s);
    if (x[1] > smoothing / 2 || x[2] < smoothing || x[2] > length - smoothing)
    {
      continue; // (not at the edges along the tube, at y = 0)
    }
    double radial[3] = { x[0], x[1], 0 };
    vtkMath::Normalize(radial);
    const float* v = &samples.Normals[3 * s];
    const double cosine = std::abs(radial[0] * v[0] + radial[1] * v[1]) /
      std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    angles.push_back(vtkMath::DegreesFromRadians(std::acos(std::min(1.0, cosine))));
  }
  ASSERT_GT(angles.size(), 200u);
  std::sort(angles.begin(), angles.end());
  EXPECT_LT(angles[angles.size() * 9 / 10], 30.0);
}

TEST(RayStages, ACloudOfDoublePointsLendsItsPointsToTheSamples)
{
  // A dense cloud's points are most of the memory: a cloud whose points are doubles
  // is sampled from its own array, not a copy of it; float points, or points some
  // of which cast no ray, are copied. Either way the samples are the points.
  for (const bool bare : { false, true })
  {
    for (const int type : { VTK_DOUBLE, VTK_FLOAT })
    {
      centerlinevote::RaySamples samples;
      const vtkSmartPointer<vtkPoints> points = SampledHelix(type, bare, -1, samples);
      ASSERT_EQ(samples.GetNumberOfSamples(), 400);
      ASSERT_EQ(samples.Origins.size(), 3u * 400);
      EXPECT_EQ(samples.Origins.data() == points->GetData()->GetVoidPointer(0), type == VTK_DOUBLE)
        << (bare ? "bare " : "") << (type == VTK_DOUBLE ? "double" : "float");
      for (int i = 0; i < 400; ++i)
      {
        double p[3];
        points->GetPoint(i, p);
        for (int a = 0; a < 3; ++a)
        {
          ASSERT_EQ(samples.Origins[3 * i + a], p[a]);
        }
      }
    }
  }
  // A cloud with an invalid normal: that point casts no ray, the others are copied.
  centerlinevote::RaySamples samples;
  const vtkSmartPointer<vtkPoints> points = SampledHelix(VTK_DOUBLE, false, 7, samples);
  ASSERT_EQ(samples.GetNumberOfSamples(), 399);
  EXPECT_NE(samples.Origins.data(), points->GetData()->GetVoidPointer(0));
  EXPECT_EQ(samples.Origins[3 * 7], std::cos(0.8));
}
