// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "TestShapes.h"

#include "vtkBitArray.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCenterlineExtraction.h"
#include "vtkCylinderSource.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkNormalAccumulation.h"
#include "vtkOFFReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedIntArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>

using namespace testshapes;

namespace
{
vtkSmartPointer<vtkImageData> Accumulate(vtkPolyData* surface, double dacc,
  int orientation = vtkNormalAccumulation::AUTOMATIC, double voxel = 0)
{
  vtkNew<vtkNormalAccumulation> accumulate;
  accumulate->SetInputData(surface);
  accumulate->SetAccumulationDistance(dacc);
  accumulate->SetOrientationMode(orientation);
  accumulate->SetVoxelSize(voxel);
  accumulate->Update();
  return accumulate->GetOutput();
}

vtkUnsignedIntArray* Counts(vtkImageData* image)
{
  return vtkUnsignedIntArray::SafeDownCast(image->GetPointData()->GetArray("Accumulation"));
}

vtkSmartPointer<vtkPolyData> OneRay(const double origin[3], const double normal[3])
{
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(origin);
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  normals->InsertNextTuple(normal);
  cloud->SetPoints(points);
  cloud->GetPointData()->SetNormals(normals);
  return cloud;
}

// In a slice across a straight tube along z, the voxel of largest count.
void PeakOfSlice(vtkImageData* image, double z, double peak[3])
{
  int dims[3];
  image->GetDimensions(dims);
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  const int k = static_cast<int>(std::lround((z - origin[2]) / spacing[2]));
  vtkUnsignedIntArray* counts = Counts(image);
  vtkTypeUInt32 best = 0;
  for (int j = 0; j < dims[1]; ++j)
    for (int i = 0; i < dims[0]; ++i)
    {
      int ijk[3] = { i, j, k };
      const vtkIdType id = image->ComputePointId(ijk);
      if (counts->GetValue(id) > best)
      {
        best = counts->GetValue(id);
        image->GetPoint(id, peak);
      }
    }
}
}

TEST(NormalAccumulation, CountsPeakOnTheAxisOfACylinder)
{
  auto image = Accumulate(TubeSurface(StraightAxis(5, 40), 0.5), 8);
  ASSERT_NE(Counts(image), nullptr);
  EXPECT_EQ(image->GetPointData()->GetScalars(), Counts(image));
  double spacing[3];
  image->GetSpacing(spacing);
  EXPECT_DOUBLE_EQ(spacing[0], 1.0); // dacc / 8
  double peak[3];
  PeakOfSlice(image, 20, peak);
  EXPECT_LE(std::hypot(peak[0], peak[1]), 0.5 * std::sqrt(2.0) + 1e-9);
}

TEST(NormalAccumulation, GridCoversTheInputPaddedByTheRayLength)
{
  auto surface = TubeSurface(StraightAxis(5, 40), 0.5);
  auto image = Accumulate(surface, 8);
  double in[6], out[6];
  surface->GetBounds(in);
  image->GetBounds(out);
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_LE(out[2 * a], in[2 * a] - 8);
    EXPECT_GE(out[2 * a + 1], in[2 * a + 1] + 8);
    EXPECT_LT(out[2 * a + 1] - out[2 * a], in[2 * a + 1] - in[2 * a] + 16 + 2.0);
  }
}

TEST(NormalAccumulation, ARayCountsOnceInEveryVoxelItCrosses)
{
  // A ray from inside a voxel in a generic direction: it crosses one voxel more
  // than the number of grid planes (between voxels) it meets.
  const double origin[3] = { 0.1, 0.2, 0.3 };
  double dir[3] = { 0.8, 0.5, -0.33 };
  const double norm = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  for (double& d : dir)
  {
    d /= norm;
  }
  const double dacc = 10, voxel = 1;
  auto image = Accumulate(OneRay(origin, dir), dacc, vtkNormalAccumulation::INWARD, voxel);
  double gridOrigin[3];
  image->GetOrigin(gridOrigin);
  int crossings = 0;
  for (int a = 0; a < 3; ++a)
  {
    // Planes between voxels sit half a voxel off the centres.
    const double u0 = (origin[a] - gridOrigin[a]) / voxel + 0.5;
    const double u1 = u0 + dir[a] * dacc / voxel;
    crossings += std::abs(static_cast<int>(std::floor(u1)) - static_cast<int>(std::floor(u0)));
  }
  vtkUnsignedIntArray* counts = Counts(image);
  vtkIdType nonZero = 0;
  for (vtkIdType v = 0; v < counts->GetNumberOfTuples(); ++v)
  {
    ASSERT_LE(counts->GetValue(v), 1u);
    nonZero += counts->GetValue(v);
  }
  EXPECT_EQ(nonZero, crossings + 1);
}

TEST(NormalAccumulation, SameImageOnOneAndManyThreads)
{
  auto surface = Reversed(TubeSurface(YAxis(5, 25), 0.5), 0.2);
  vtkSMPTools::Initialize(1);
  ASSERT_EQ(vtkSMPTools::GetEstimatedNumberOfThreads(), 1);
  auto one = Accumulate(surface, 8);
  vtkSMPTools::Initialize(4);
  ASSERT_GT(vtkSMPTools::GetEstimatedNumberOfThreads(), 1);
  auto many = Accumulate(surface, 8);
  vtkSMPTools::Initialize(0);
  ASSERT_EQ(Counts(one)->GetNumberOfTuples(), Counts(many)->GetNumberOfTuples());
  for (vtkIdType v = 0; v < Counts(one)->GetNumberOfTuples(); ++v)
  {
    ASSERT_EQ(Counts(one)->GetValue(v), Counts(many)->GetValue(v)) << "voxel " << v;
  }
}

TEST(NormalAccumulation, AutomaticOrientationFindsInwardForEveryRay)
{
  auto surface = TubeSurface(StraightAxis(5, 40), 0.5); // normals point outward
  for (bool flipped : { false, true })
  {
    auto image = Accumulate(flipped ? Reversed(surface).GetPointer() : surface.GetPointer(), 8);
    auto* along =
      vtkBitArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("RayAlongNormal"));
    ASSERT_NE(along, nullptr);
    vtkIdType alongCount = 0;
    for (vtkIdType s = 0; s < along->GetNumberOfTuples(); ++s)
    {
      alongCount += along->GetValue(s);
    }
    // Outward normals: every ray goes against its normal; flipped: along it.
    const double share = static_cast<double>(alongCount) / along->GetNumberOfTuples();
    EXPECT_NEAR(share, flipped ? 1.0 : 0.0, 0.01) << (flipped ? "flipped" : "outward");
  }
}

TEST(NormalAccumulation, SamplingDoesNotDependOnTheTriangulation)
{
  // An open cylinder of 64 long thin faces (40 long, 0.5 wide) against a fine
  // mesh of the same tube: the same number of rays and the same peak.
  vtkNew<vtkCylinderSource> cylinder;
  cylinder->SetRadius(5);
  cylinder->SetHeight(40);
  cylinder->SetResolution(64);
  cylinder->CappingOff();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(cylinder->GetOutputPort());
  triangles->Update();
  vtkPolyData* coarse = triangles->GetOutput();
  coarse->GetPointData()->Initialize(); // rely on the winding only
  ASSERT_EQ(coarse->GetNumberOfPolys(), 128);
  auto coarseImage = Accumulate(coarse, 8);
  // The same tube sampled finely everywhere: compare the counts on the axis.
  vtkNew<vtkCylinderSource> fine;
  fine->SetRadius(5);
  fine->SetHeight(40);
  fine->SetResolution(512);
  fine->CappingOff();
  vtkNew<vtkTriangleFilter> fineTriangles;
  fineTriangles->SetInputConnection(fine->GetOutputPort());
  fineTriangles->Update();
  fineTriangles->GetOutput()->GetPointData()->Initialize();
  auto fineImage = Accumulate(fineTriangles->GetOutput(), 8);
  const double axis[3] = { 0, 0, 0 };
  const vtkIdType ca = coarseImage->FindPoint(const_cast<double*>(axis));
  const vtkIdType fa = fineImage->FindPoint(const_cast<double*>(axis));
  const double c = Counts(coarseImage)->GetValue(ca);
  const double f = Counts(fineImage)->GetValue(fa);
  EXPECT_GT(f, 100);
  EXPECT_NEAR(c / f, 1.0, 0.05);
}

TEST(NormalAccumulation, AnnouncesItsGridBeforeExecuting)
{
  // Image views (ParaView's slices and volumes) and image filters read the grid
  // from the pipeline information, before any data: it must be there and right.
  vtkNew<vtkOFFReader> reader;
  reader->SetFileName(CENTERLINEVOTE_DATA_DIR "/y-branch-partial.off");
  vtkNew<vtkNormalAccumulation> accumulate;
  accumulate->SetInputConnection(reader->GetOutputPort()); // nothing has run yet
  for (double dacc : { 8.0, 0.0 })                         // given, and estimated
  {
    accumulate->SetAccumulationDistance(dacc);
    accumulate->UpdateInformation();
    vtkInformation* info = accumulate->GetOutputInformation(0);
    ASSERT_TRUE(info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT())) << dacc;
    int announced[6];
    info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), announced);
    accumulate->Update();
    int extent[6];
    accumulate->GetOutput()->GetExtent(extent);
    for (int k = 0; k < 6; ++k)
    {
      EXPECT_EQ(announced[k], extent[k]) << dacc;
    }
    EXPECT_GT(extent[1], 0);
  }
  // The composite announces the grid of its image (port 1) the same way.
  vtkNew<vtkCenterlineExtraction> extract;
  extract->SetInputConnection(reader->GetOutputPort());
  extract->UpdateInformation();
  EXPECT_TRUE(
    extract->GetOutputInformation(1)->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()));
}

TEST(NormalAccumulation, EmptyInputGivesEmptyImage)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkNormalAccumulation> accumulate;
  accumulate->SetInputData(empty);
  accumulate->SetAccumulationDistance(1);
  MessageLog log;
  log.Watch(accumulate);
  accumulate->Update();
  EXPECT_EQ(accumulate->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_TRUE(log.Errors().empty()) << log.Errors();
}

namespace
{
std::string ErrorsFor(vtkPolyData* input, double dacc, double voxel = 0, vtkIdType maxVoxels = 0)
{
  vtkNew<vtkNormalAccumulation> accumulate;
  accumulate->SetInputData(input);
  accumulate->SetAccumulationDistance(dacc);
  accumulate->SetVoxelSize(voxel);
  if (maxVoxels > 0)
  {
    accumulate->SetMaximumNumberOfVoxels(maxVoxels);
  }
  MessageLog log;
  log.Watch(accumulate);
  accumulate->Update();
  EXPECT_EQ(accumulate->GetOutput()->GetNumberOfPoints(), 0) << "an error leaves an empty output";
  return log.Errors();
}
}

TEST(NormalAccumulation, UnsetAccumulationDistanceIsEstimated)
{
  vtkNew<vtkNormalAccumulation> accumulate;
  accumulate->SetInputData(TubeSurface(StraightAxis(5, 40), 0.5));
  accumulate->Update();
  EXPECT_NEAR(accumulate->GetEffectiveAccumulationDistance(), 7.5, 0.15 * 7.5);
  EXPECT_DOUBLE_EQ(
    accumulate->GetEffectiveVoxelSize(), accumulate->GetEffectiveAccumulationDistance() / 8);
  EXPECT_GT(accumulate->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(NormalAccumulation, AThinTubeScannedFromOneSideIsEstimatedAtItsOwnScale)
{
  // Radius 1 over a length of 1000, half its faces: no opposite walls, so the
  // coarse pass; at voxels of a 128th of the extent (8) it found no axis. At
  // voxels of four faces it finds the tube: a ray longer than its radius, of the
  // order of 1.5 times it.
  vtkSmartPointer<vtkPolyData> half =
    OneSided(TubeSurface(StraightAxis(1, 1000), 0.4), { 1, 0, 0 });
  const double estimate = vtkNormalAccumulation::EstimateAccumulationDistance(half);
  EXPECT_GT(estimate, 1.2);
  EXPECT_LT(estimate, 4);
}

TEST(NormalAccumulation, NoAxisToEstimateFromIsRefused)
{
  // Three rays that never meet: no tube, no estimate.
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  const double p[3][3] = { { 0, 0, 0 }, { 9, 0, 0 }, { 0, 9, 0 } };
  const double n[3][3] = { { 0, 0, 1 }, { 1, 0, 0 }, { 0, 1, 0 } };
  for (int k = 0; k < 3; ++k)
  {
    points->InsertNextPoint(p[k]);
    normals->InsertNextTuple(n[k]);
  }
  cloud->SetPoints(points);
  cloud->GetPointData()->SetNormals(normals);
  EXPECT_NE(ErrorsFor(cloud, 0).find("could not be estimated"), std::string::npos);
}

TEST(NormalAccumulation, GridOverTheMemoryGuardIsRefused)
{
  auto surface = TubeSurface(StraightAxis(5, 10), 1);
  const std::string errors = ErrorsFor(surface, 8, 0.01);
  EXPECT_NE(errors.find("MaximumNumberOfVoxels"), std::string::npos) << errors;
  EXPECT_NE(errors.find(" x "), std::string::npos) << "names the grid size: " << errors;
  EXPECT_NE(ErrorsFor(surface, 8, 0, 1000).find("MaximumNumberOfVoxels"), std::string::npos);
}

TEST(NormalAccumulation, PointCloudTooSmallToEstimateNormalsIsRefused)
{
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  cloud->SetPoints(points);
  const std::string errors = ErrorsFor(cloud, 2);
  EXPECT_NE(errors.find("too few points to estimate them from (2"), std::string::npos) << errors;
}

TEST(NormalAccumulation, BarePointCloudNeedsTheAutomaticOrientation)
{
  // Normals estimated from the points have no side: inward or outward would be a guess.
  auto cloud = PointCloud(TubeSurface(StraightAxis(5, 10), 1));
  cloud->GetPointData()->SetNormals(nullptr);
  for (int mode : { vtkNormalAccumulation::INWARD, vtkNormalAccumulation::OUTWARD })
  {
    vtkNew<vtkNormalAccumulation> accumulate;
    accumulate->SetInputData(cloud);
    accumulate->SetAccumulationDistance(8);
    accumulate->SetOrientationMode(mode);
    MessageLog log;
    log.Watch(accumulate);
    accumulate->Update();
    EXPECT_EQ(accumulate->GetOutput()->GetNumberOfPoints(), 0);
    EXPECT_NE(log.Errors().find("use the automatic orientation"), std::string::npos)
      << log.Errors();
  }
  vtkNew<vtkNormalAccumulation> automatic;
  automatic->SetInputData(cloud);
  automatic->SetAccumulationDistance(8);
  automatic->Update();
  EXPECT_GT(automatic->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(NormalAccumulation, NonFiniteCoordinatesAreRefused)
{
  auto surface = TubeSurface(StraightAxis(5, 10), 1);
  vtkNew<vtkPolyData> broken;
  broken->DeepCopy(surface);
  broken->GetPoints()->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  EXPECT_NE(ErrorsFor(broken, 8).find("non-finite"), std::string::npos);
}

TEST(NormalAccumulation, DegenerateFacesAreSkippedSilently)
{
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(2, 0, 0); // collinear: no area, no normal
  points->InsertNextPoint(0, 1, 0);
  mesh->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  const vtkIdType flat[3] = { 0, 1, 2 }, good[3] = { 0, 1, 3 };
  polys->InsertNextCell(3, flat);
  polys->InsertNextCell(3, good);
  mesh->SetPolys(polys);
  vtkNew<vtkNormalAccumulation> accumulate;
  accumulate->SetInputData(mesh);
  accumulate->SetAccumulationDistance(1);
  accumulate->SetVoxelSize(0.1);
  MessageLog log;
  log.Watch(accumulate);
  accumulate->Update();
  EXPECT_TRUE(log.Errors().empty()) << log.Errors();
  EXPECT_TRUE(log.Warnings().empty()) << log.Warnings();
  auto* along = accumulate->GetOutput()->GetFieldData()->GetAbstractArray("RayAlongNormal");
  ASSERT_NE(along, nullptr);
  // Rays come from the good face only: 0.5 area / 0.01 voxel area * 4 per voxel area.
  EXPECT_EQ(along->GetNumberOfTuples(), 200);
}

TEST(NormalAccumulation, ZeroCellNormalsAreSkippedWithAWarning)
{
  auto surface = TubeSurface(StraightAxis(5, 10), 1);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(surface->GetNumberOfCells());
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    const float n[3] = { 0, 0, c == 0 ? 0.f : 1.f };
    normals->SetTypedTuple(c, n);
  }
  surface->GetCellData()->SetNormals(normals);
  vtkNew<vtkNormalAccumulation> accumulate;
  accumulate->SetInputData(surface);
  accumulate->SetAccumulationDistance(8);
  MessageLog log;
  log.Watch(accumulate);
  accumulate->Update();
  EXPECT_TRUE(log.Errors().empty()) << log.Errors();
  EXPECT_NE(log.Warnings().find("1 faces were skipped"), std::string::npos) << log.Warnings();
}

namespace
{
// The faces of `mesh` for which keep(face) is true, in reverse order and each
// with its vertex list rotated by one (same face, same winding): a piece of the
// surface as a partitioner could hand it to one rank.
vtkSmartPointer<vtkPolyData> Piece(vtkPolyData* mesh, const std::function<bool(vtkIdType)>& keep)
{
  auto piece = vtkSmartPointer<vtkPolyData>::New();
  piece->SetPoints(mesh->GetPoints());
  vtkNew<vtkCellArray> polys;
  for (vtkIdType c = mesh->GetNumberOfCells() - 1; c >= 0; --c)
  {
    if (!keep(c))
    {
      continue;
    }
    vtkNew<vtkIdList> ids;
    mesh->GetCellPoints(c, ids);
    const vtkIdType n = ids->GetNumberOfIds();
    std::vector<vtkIdType> rotated(n);
    for (vtkIdType k = 0; k < n; ++k)
    {
      rotated[k] = ids->GetId((k + 1) % n);
    }
    polys->InsertNextCell(n, rotated.data());
  }
  piece->SetPolys(polys);
  return piece;
}

// The rays of an accumulation as sorted (origin, normal) tuples.
std::vector<std::array<double, 6>> SortedRays(vtkImageData* image)
{
  auto* origins = vtkDataArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("RayOrigins"));
  auto* normals =
    vtkFloatArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("RayNormals"));
  std::vector<std::array<double, 6>> rays;
  for (vtkIdType s = 0; origins && normals && s < origins->GetNumberOfTuples(); ++s)
  {
    std::array<double, 6> r;
    origins->GetTuple(s, r.data());
    normals->GetTuple(s, r.data() + 3);
    rays.push_back(r);
  }
  std::sort(rays.begin(), rays.end());
  return rays;
}
}

TEST(NormalAccumulation, RaysDoNotDependOnTheOrderOrSplitOfTheFaces)
{
  // A surface split among ranks, or its faces listed in another order, must give
  // the same rays: each face is sampled from its own geometry only.
  auto surface = TubeSurface(YAxis(5, 25), 0.5);
  auto rays = [](vtkPolyData* mesh)
  {
    vtkNew<vtkNormalAccumulation> accumulate;
    accumulate->SetInputData(mesh);
    accumulate->SetAccumulationDistance(8);
    accumulate->SetVoxelSize(1);
    accumulate->SmoothNormalsOff(); // smoothing looks across the cut (ghosts: see MPI tests)
    accumulate->Update();
    return SortedRays(accumulate->GetOutput());
  };
  const auto whole = rays(surface);
  ASSERT_GT(whole.size(), 1000u);
  // Cut unevenly: about 70% of the faces, interleaved, against the rest.
  auto first = [](vtkIdType c) { return (c * 2654435761u) % 100 < 70; };
  auto a = rays(Piece(surface, first));
  auto b = rays(Piece(surface, [&](vtkIdType c) { return !first(c); }));
  EXPECT_GT(a.size(), 2 * b.size());
  a.insert(a.end(), b.begin(), b.end());
  std::sort(a.begin(), a.end());
  ASSERT_EQ(a.size(), whole.size());
  EXPECT_TRUE(a == whole);
  EXPECT_TRUE(rays(Piece(surface, [](vtkIdType) { return true; })) == whole);
}

TEST(NormalAccumulation, RaysFromTheEdgeOfAPartialScanPassThroughTheAxis)
{
  // Half a cylinder of radius 5 along z. At the scan's edges the neighbours of a
  // sample all lie on one side of it: the plane through them is tilted by about
  // half the smoothing radius over the radius, and its rays would miss the axis
  // by about half the smoothing radius (0.7 here, 0.14 radius). The normals must
  // follow the curved surface right up to the edge.
  constexpr double radius = 5, dacc = 8;
  auto half = OneSided(TubeSurface(StraightAxis(radius, 60), 0.5), { 0, 1, 0 });
  auto image = Accumulate(half, dacc);
  auto* origins = vtkDataArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("RayOrigins"));
  auto* normals =
    vtkFloatArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("RayNormals"));
  ASSERT_TRUE(origins && normals);
  double worstEdge = 0;
  int edgeRays = 0;
  for (vtkIdType s = 0; s < origins->GetNumberOfTuples(); ++s)
  {
    double p[3], d[3];
    origins->GetTuple(s, p);
    normals->GetTuple(s, d);
    if (p[2] < 10 || p[2] > 50 || p[1] > 1.0) // the side walls' last millimetre only
    {
      continue;
    }
    // Distance between the ray's line and the z axis: |p . (d x z)| / |d x z|.
    const double cross[2] = { d[1], -d[0] };
    const double norm = std::hypot(cross[0], cross[1]);
    worstEdge = std::max(worstEdge, std::abs(p[0] * cross[0] + p[1] * cross[1]) / norm);
    ++edgeRays;
  }
  EXPECT_GT(edgeRays, 100);
  EXPECT_LT(worstEdge, 0.03 * radius);
}

TEST(NormalAccumulation, ABareSparseCloudCastsTheRaysOfTheSameCloudWithItsNormals)
{
  // 3 000 points over half a cylinder of radius 5 and length 60 (3 a unit area, 1%
  // of the radius of noise): about 20 within the smoothing radius (1.44), fewer than
  // 8 at places near the scan's edges, too few for a quadric there; each casts a ray
  // (3 a voxel face, under the 12 a cloud keeps). Without its
  // normals (estimated: planes of 16 points, tilted at the edges) every ray must
  // still go the way it goes with them, to within 3 degrees.
  constexpr double radius = 5, dacc = 8;
  uint64_t state = 99;
  auto uniform = [&](double low, double high)
  {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return low + (high - low) * static_cast<double>(state >> 11) * 0x1p-53;
  };
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> given;
  given->SetName("Normals");
  given->SetNumberOfComponents(3);
  for (int i = 0; i < 3000; ++i)
  {
    const double a = uniform(0, vtkMath::Pi()), z = uniform(0, 60);
    const double r = radius * (1 + 0.01 * uniform(-1.7, 1.7));
    points->InsertNextPoint(r * std::cos(a), r * std::sin(a), z);
    given->InsertNextTuple3(std::cos(a), std::sin(a), 0);
  }
  vtkNew<vtkPolyData> withNormals, bare;
  withNormals->SetPoints(points);
  withNormals->GetPointData()->SetNormals(given);
  bare->SetPoints(points);
  auto a = Accumulate(withNormals, dacc);
  auto b = Accumulate(bare, dacc);
  auto* na = vtkFloatArray::SafeDownCast(a->GetFieldData()->GetAbstractArray("RayNormals"));
  auto* nb = vtkFloatArray::SafeDownCast(b->GetFieldData()->GetAbstractArray("RayNormals"));
  ASSERT_TRUE(na && nb);
  const vtkIdType rays = na->GetNumberOfTuples(); // (each point's: a sparse cloud)
  ASSERT_EQ(rays, 3000);
  ASSERT_EQ(nb->GetNumberOfTuples(), rays);
  double worst = 0;
  for (vtkIdType s = 0; s < rays; ++s)
  {
    double u[3], v[3];
    na->GetTuple(s, u);
    nb->GetTuple(s, v);
    worst = std::max(worst, std::acos(std::min(1.0, std::abs(vtkMath::Dot(u, v)))));
  }
  EXPECT_LT(vtkMath::DegreesFromRadians(worst), 3.0);
}

TEST(NormalAccumulation, TheAutomaticOrientationDoesNotDependOnTheNormalsSigns)
{
  // A bare cloud's estimated normals point either way; where a sample's two rays
  // meet the same largest count, the choice must not fall to its normal's sign,
  // or the cloud with half its normals reversed casts other rays than with them
  // all outward. A thin noisy Y scanned from one side, its rays long for its
  // radius (as a thin tree's twigs are for the ray length of its trunk): ties.
  auto cloud = PointCloud(Noisy(OneSided(TubeSurface(YAxis(1, 10), 0.2), { 0, 0, 1 }), 0.1, 5));
  auto halfReversed = vtkSmartPointer<vtkPolyData>::New();
  halfReversed->DeepCopy(cloud);
  auto* normals = vtkFloatArray::SafeDownCast(halfReversed->GetPointData()->GetNormals());
  ASSERT_NE(normals, nullptr);
  for (vtkIdType s = 0; s < normals->GetNumberOfTuples(); s += 2)
  {
    float* n = normals->GetPointer(3 * s);
    n[0] = -n[0];
    n[1] = -n[1];
    n[2] = -n[2];
  }
  for (double voxel : { 0.0, 0.3 })
  {
    auto a = Accumulate(cloud, 4.5, vtkNormalAccumulation::AUTOMATIC, voxel);
    auto b = Accumulate(halfReversed, 4.5, vtkNormalAccumulation::AUTOMATIC, voxel);
    vtkUnsignedIntArray* ca = Counts(a);
    vtkUnsignedIntArray* cb = Counts(b);
    ASSERT_TRUE(ca && cb);
    ASSERT_EQ(ca->GetNumberOfTuples(), cb->GetNumberOfTuples());
    vtkIdType differ = 0;
    for (vtkIdType v = 0; v < ca->GetNumberOfTuples(); ++v)
    {
      differ += ca->GetValue(v) != cb->GetValue(v);
    }
    EXPECT_EQ(differ, 0) << "voxel " << voxel;
  }
}

TEST(NormalAccumulation, AGridHeldInBlocksHoldsOnlyBlocksThatRaysCount)
{
  // A thin pipe along the diagonal of its box, over MaximumNumberOfVoxels: held in
  // blocks where rays go. The automatic orientation walks every ray both ways
  // before it chooses; the blocks only the rejected way crosses hold nothing after
  // and must not be held (they were a quarter of a neuron's maps).
  const std::vector<Segment> axis = { { { 0, 0, 0 }, { 80, 80, 80 }, 3, 3 } };
  vtkNew<vtkNormalAccumulation> accumulate;
  accumulate->SetInputData(OneSided(TubeSurface(axis, 0.6), { 1, -1, 0 }));
  accumulate->SetAccumulationDistance(5);
  accumulate->SetMaximumNumberOfVoxels(400000);
  MessageLog log;
  log.Watch(accumulate);
  accumulate->Update();
  ASSERT_TRUE(log.Errors().empty()) << log.Errors();
  vtkFieldData* fields = accumulate->GetOutput()->GetFieldData();
  vtkAbstractArray* blocks = fields->GetAbstractArray("AccumulationBlocks");
  auto* counts = vtkUnsignedIntArray::SafeDownCast(fields->GetAbstractArray("Accumulation"));
  ASSERT_NE(blocks, nullptr);
  ASSERT_NE(counts, nullptr);
  const vtkIdType slots = blocks->GetNumberOfTuples();
  ASSERT_GT(slots, 10);
  ASSERT_EQ(counts->GetNumberOfTuples() % slots, 0);
  const vtkIdType perSlot = counts->GetNumberOfTuples() / slots;
  vtkIdType empty = 0;
  for (vtkIdType s = 0; s < slots; ++s)
  {
    const unsigned int* first = counts->GetPointer(s * perSlot);
    empty += std::all_of(first, first + perSlot, [](unsigned int c) { return c == 0; }) ? 1 : 0;
  }
  EXPECT_EQ(empty, 0) << "of " << slots << " blocks held";
}
