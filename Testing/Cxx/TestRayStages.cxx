// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
// The rays' stages alone (Filters/Private/Rays), on surfaces whose answer is known.
#include "Private/Pipeline/Ranks.h"
#include "Private/Rays/RaySamples.h"
#include "Private/Rays/VoxelGrid.h"
#include "Private/Rays/Walls.h"
#include "TestShapes.h"

#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <cmath>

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
