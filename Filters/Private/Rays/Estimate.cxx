// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Rays/Estimate.h"

#include "Private/Geometry.h"
#include "Private/Pipeline/InnerErrors.h"
#include "Private/Pipeline/Ranks.h"
#include "Private/Rays/FaceLocator.h"
#include "Private/Rays/Faces.h"
#include "Private/Rays/RayCasting.h"
#include "Private/Rays/RaySamples.h"
#include "Private/Rays/Votes.h"
#include "Private/Rays/VoxelGrid.h"

#include "vtkGenericCell.h"
#include "vtkImageData.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkNormalAccumulation.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <utility>
#include <vector>

namespace centerlinevote
{
namespace
{
// Rays cast from every face, up to this many faces, measure the walls' distances
// (the result is then exactly that of the same shape in other units); from about
// this many faces drawn among more.
constexpr double WallSamples = 50000;

// The points of a cloud that its first look (the coarse pass) sees, at most.
constexpr vtkIdType FirstLookPoints = vtkIdType(1) << 18;

// The distance from each ray's origin (rays: 7 numbers each, origin and unit
// direction first) to the nearest wall of the whole surface (`locator`: this
// piece's faces, null without any), along the direction
// and against it (2 per ray; infinite: none). Each process measures every ray on
// its piece; the nearest over the processes is the nearest on the surface.
// Collective.
std::vector<double> NearestWalls(vtkStaticCellLocator* locator, const std::vector<double>& rays,
  double diagonal, const Ranks& ranks)
{
  const size_t m = rays.size() / 7;
  // Each ray's distance to a wall of this piece, along +n and -n (infinite: none).
  constexpr double none = std::numeric_limits<double>::infinity();
  std::vector<double> hits(2 * m, none);
  if (locator && m > 0)
  {
    // One thread: VTK 9.1's cell locators do not promise thread-safe line queries.
    vtkNew<vtkGenericCell> cell;
    {
      for (vtkIdType r = 0; r < static_cast<vtkIdType>(m); ++r)
      {
        for (int side = 0; side < 2; ++side)
        {
          const double sign = side == 0 ? 1 : -1;
          double p0[3], p1[3], x[3], pc[3], t;
          int sub;
          vtkIdType id;
          for (int k = 0; k < 3; ++k)
          {
            p0[k] = rays[7 * r + k] + sign * rays[7 * r + 3 + k] * 1e-6 * diagonal;
            p1[k] = rays[7 * r + k] + sign * rays[7 * r + 3 + k] * diagonal;
          }
          if (locator->IntersectWithLine(p0, p1, 0.0, t, x, pc, sub, id, cell))
          {
            const double d[3] = { x[0] - rays[7 * r], x[1] - rays[7 * r + 1],
              x[2] - rays[7 * r + 2] };
            hits[2 * r + side] = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
          }
        }
      }
    }
  }
  const std::vector<double> all = ranks.Gather(hits); // every process's, in rank order
  std::vector<double> nearest(2 * m, none);
  for (size_t k = 0; k < all.size(); ++k)
  {
    nearest[k % (2 * m)] = std::min(nearest[k % (2 * m)], all[k]);
  }
  return nearest;
}

// The value below which `share` of the total weight lies, of (value, weight) pairs
// (sorted here); `total` is their weight, summed as the caller gathered them.
double WeightedQuantile(std::vector<std::pair<double, double>>& pairs, double total, double share)
{
  std::sort(pairs.begin(), pairs.end());
  double running = 0;
  for (const auto& [value, weight] : pairs)
  {
    running += weight;
    if (running >= share * total)
    {
      return value;
    }
  }
  return pairs.back().first;
}

/**
 * The ray length from the walls: from a sample of the faces (FaceHash::Draw),
 * the distance along the face's normal, both ways, to the nearest other wall of the
 * whole surface (each process measures all the sample's rays on its piece; the
 * nearest over the processes is the nearest on the surface). The way inward is the
 * one that meets a wall on more faces; the local radius is half the distance to the
 * opposite wall that way, and the ray length 1.5 times the radius below which 90%
 * of the sampled area lies. 0 when fewer than half of the faces see an opposite
 * wall (a scan of one side, open sheets): the coarse pass decides then. Collective.
 */
double FromTheWalls(vtkPolyData* surface, const double bounds[6], double diagonal,
  const Ranks& ranks, double& faceSize)
{
  faceSize = 0;
  // The faces as the sampling reads them (Faces.h): strips triangulated, polygons fanned.
  const bool faces = surface && surface->GetNumberOfPolys() + surface->GetNumberOfStrips() > 0;
  const vtkSmartPointer<vtkPolyData> mesh =
    faces ? WithoutStrips(surface) : vtkSmartPointer<vtkPolyData>(surface);
  std::unique_ptr<Triangles> tri(faces ? new Triangles(mesh) : nullptr);
  const double total = static_cast<double>(ranks.Sum(tri ? tri->Count : 0));
  if (ranks.Any(!faces) || !(total > 0))
  {
    return 0; // a point cloud, or faces on some pieces only: the coarse pass
  }
  const double share = total <= WallSamples ? 1.0 : WallSamples / total;
  // Cells coarse enough that float rounding of a scaled copy rarely moves a centre
  // to another: the same faces measure in millimetres and in metres.
  const double cellsPerUnit = 4096 / diagonal;
  const double corner[3] = { bounds[0], bounds[2], bounds[4] };
  std::vector<double> mine;  // per sampled face: centre, unit normal, area
  std::vector<double> draws; // and its draw
  const PointReader points(mesh->GetPoints());
  for (vtkIdType t = 0; t < tri->Count; ++t)
  {
    double a[3], b[3], c[3], n[3], twice;
    if (!TriangleGeometry(points, nullptr, *tri, t, a, b, c, twice, n)) // the winding's normal
    {
      continue;
    }
    const double draw = FaceHash::Draw(a, b, c, corner, cellsPerUnit);
    if (draw < share)
    {
      mine.insert(mine.end(),
        { (a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3, n[0], n[1],
          n[2], 0.5 * twice });
      draws.push_back(draw);
    }
  }
  // This piece's faces, built once for both passes, bins about two faces across.
  vtkSmartPointer<vtkStaticCellLocator> locator;
  if (mesh->GetNumberOfPolys() > 0)
  {
    std::vector<double> sizes;
    for (size_t f = 0; f < mine.size() / 7; ++f)
    {
      sizes.push_back(std::sqrt(mine[7 * f + 6]));
    }
    double size = 0;
    if (!sizes.empty())
    {
      std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
      size = sizes[sizes.size() / 2];
    }
    locator = FaceLocator(mesh, size);
  }
  vtkStaticCellLocator* walls = locator.Get();
  // A probe of about a thousand of them first: a scan of one side (few walls seen)
  // goes to the coarse pass without measuring every face.
  const double probeShare = std::min(1.0, 1000 / total);
  std::vector<double> probe;
  for (size_t f = 0; f < draws.size(); ++f)
  {
    if (draws[f] < probeShare)
    {
      probe.insert(probe.end(), &mine[7 * f], &mine[7 * f] + 7);
    }
  }
  {
    const std::vector<double> rays = ranks.Gather(probe);
    // The faces' size (the probe's median: an edge of a face of that area), for
    // the coarse pass.
    std::vector<double> areas;
    for (size_t r = 0; r < rays.size() / 7; ++r)
    {
      areas.push_back(rays[7 * r + 6]);
    }
    if (!areas.empty())
    {
      std::nth_element(areas.begin(), areas.begin() + areas.size() / 2, areas.end());
      faceSize = std::sqrt(2 * areas[areas.size() / 2]);
    }
    const std::vector<double> nearest = NearestWalls(walls, rays, diagonal, ranks);
    size_t seen = 0;
    for (size_t r = 0; r < nearest.size() / 2; ++r)
    {
      seen += std::isfinite(nearest[2 * r]) || std::isfinite(nearest[2 * r + 1]);
    }
    if (2 * seen < nearest.size() / 2)
    {
      return 0;
    }
  }
  const std::vector<double> rays = ranks.Gather(mine);
  const size_t m = rays.size() / 7;
  const std::vector<double> nearest = NearestWalls(walls, rays, diagonal, ranks);
  // The way inward: along the normals or against them, where walls are met alone.
  size_t along = 0, against = 0;
  for (size_t r = 0; r < m; ++r)
  {
    along += std::isfinite(nearest[2 * r]) && !std::isfinite(nearest[2 * r + 1]);
    against += std::isfinite(nearest[2 * r + 1]) && !std::isfinite(nearest[2 * r]);
  }
  const int inward = along > against ? 0 : 1;
  std::vector<std::pair<double, double>> radii; // (half the distance, area)
  double area = 0;
  for (size_t r = 0; r < m; ++r)
  {
    if (std::isfinite(nearest[2 * r + inward]))
    {
      radii.emplace_back(0.5 * nearest[2 * r + inward], rays[7 * r + 6]);
      area += rays[7 * r + 6];
    }
  }
  if (m == 0 || radii.size() < 0.5 * m || !(area > 0))
  {
    return 0;
  }
  return 1.5 * WeightedQuantile(radii, area, 0.9);
}

/**
 * The ray length from a coarse accumulation and vote of `surface` at voxels of
 * `voxel` and rays of `length`: 1.5 times the radius within which 90% of the
 * confident voxels' votes lie; 0 when none (with `error` when the input cannot
 * give rays). Collective.
 */
double CoarsePass(vtkPolyData* surface, double voxel, double length, double diagonal,
  vtkMultiProcessController* controller, std::string& error)
{
  const Ranks ranks(controller);
  vtkNew<vtkPolyData> copy;
  if (surface)
  {
    copy->ShallowCopy(surface);
  }
  vtkNew<vtkNormalAccumulation> accumulate;
  accumulate->SetController(controller);
  accumulate->SetInputData(copy);
  accumulate->SetAccumulationDistance(length);
  accumulate->SetVoxelSize(voxel);
  // Its rays are much longer than the tubes are wide: smooth over one voxel only,
  // not a share of the ray length (that would span whole tubes).
  accumulate->SetNormalSmoothingRadius(voxel);
  accumulate->SetMaximumNumberOfVoxels(vtkIdType(1) << 26); // a first look: 256 MB at most
  InnerErrors errors;
  errors.Watch(accumulate);
  accumulate->Update();
  error = errors.Messages;
  vtkImageData* image = accumulate->GetOutput();
  if (image->GetNumberOfPoints() == 0)
  {
    if (error.find("too small for voxels") != std::string::npos)
    {
      std::ostringstream why;
      why << "AccumulationDistance could not be estimated: the input's faces are too small for "
          << "its extent (bounding-box diagonal " << diagonal
          << ": separate parts far apart, or thin tubes over a large extent). Set "
          << "AccumulationDistance, in the input's units, larger than the widest tube's radius.";
      error = why.str();
    }
    return 0;
  }
  // The coarse vote, as vtkAccumulationConfidence would cast it (with its default
  // minimum count, 2): the radius of the confident voxels.
  RayCasting casting;
  std::string voteError;
  PrepareRayCasting(image, copy, casting, voteError, ranks);
  voteError = ranks.FirstError(voteError);
  if (!voteError.empty())
  {
    error += "Cannot vote: " + voteError + ".";
    return 0;
  }
  casting.MinimumCount = 2;
  std::vector<vtkTypeUInt64> keys = FindVotes(casting);
  const std::vector<Tally> tallies = TallyVotes(casting, keys, ranks);
  const VoxelLayout& layout = casting.Layout;
  std::vector<float> confidence(layout.NumberOfValues), radius(layout.NumberOfValues);
  VoteMaps(casting, tallies, confidence.data(), radius.data());
  std::vector<double> held; // (voxel, radius, votes) of the confident voxels held here
  for (vtkIdType v = 0; v < layout.NumberOfValues; ++v) // held values: 0 elsewhere
  {
    const double c = confidence[v];
    if (c >= 0.5)
    {
      held.insert(held.end(),
        { static_cast<double>(layout.VoxelAt(v)), static_cast<double>(radius[v]),
          c * static_cast<double>(casting.Counts[v]) });
    }
  }
  if (ranks.Parallel())
  {
    // Each process holds the blocks its rays cross, with all rays' values there:
    // a voxel that several hold is taken once.
    const std::vector<double> all = ranks.Gather(held);
    std::vector<std::array<double, 3>> triples(all.size() / 3);
    for (size_t k = 0; k < triples.size(); ++k)
    {
      triples[k] = { all[3 * k], all[3 * k + 1], all[3 * k + 2] };
    }
    std::sort(triples.begin(), triples.end());
    triples.erase(std::unique(triples.begin(), triples.end(),
                    [](const auto& a, const auto& b) { return a[0] == b[0]; }),
      triples.end());
    held.clear();
    for (const auto& t : triples)
    {
      held.insert(held.end(), t.begin(), t.end());
    }
  }
  std::vector<std::pair<double, double>> votes; // (radius, votes)
  double total = 0;
  for (size_t k = 0; k < held.size(); k += 3)
  {
    votes.emplace_back(held[k + 1], held[k + 2]);
    total += held[k + 2];
  }
  if (votes.empty() || !(total > 0))
  {
    return 0;
  }
  return 1.5 * WeightedQuantile(votes, total, 0.9);
}

} // namespace

double EstimateAccumulationDistance(
  vtkPolyData* surface, std::string& error, vtkMultiProcessController* controller, bool* fromWalls)
{
  if (fromWalls)
  {
    *fromWalls = false;
  }
  const Ranks ranks(controller);
  const vtkIdType points = ranks.Sum(surface ? surface->GetNumberOfPoints() : vtkIdType(0));
  if (points == 0)
  {
    return 0;
  }
  double bounds[6];
  ranks.Bounds(surface, bounds);
  const double diagonal = Diagonal(bounds);
  if (!(diagonal > 0) || !std::isfinite(diagonal))
  {
    error = "Cannot cast rays: the input's faces have no area (all points at one place).";
    return 0;
  }
  // A closed (or nearly closed) surface: its walls give each tube's radius.
  double faceSize = 0;
  const double walls = FromTheWalls(surface, bounds, diagonal, ranks, faceSize);
  if (walls > 0)
  {
    if (fromWalls)
    {
      *fromWalls = true;
    }
    return walls;
  }
  // Otherwise a coarse accumulation and vote over the whole shape: at voxels of
  // four faces (rays of 32 voxels), so that thin tubes over a wide extent (a
  // neuron scanned from one side) are seen; at a 128th of the extent (rays of a
  // quarter of it) when that finds no axis, or without faces. A cloud of more than
  // FirstLookPoints points is looked at through a draw of that many: its points all
  // inform the normal fitting, whose cost grows with them, and a first look at a
  // 128th of the extent does not need them (16 million points: 26 s; drawn to a
  // million, 2 s; to 2^18, a million-point cloud's whole run went from 3.3 s to
  // 2.4 s, the ray length within 0.1%).
  vtkSmartPointer<vtkPolyData> drawn;
  if (surface && surface->GetNumberOfPolys() + surface->GetNumberOfStrips() == 0 &&
    points > FirstLookPoints)
  {
    drawn = DrawPoints(surface, FirstLookPoints / static_cast<double>(points));
    surface = drawn;
  }
  const double extentVoxel = diagonal / 128;
  if (faceSize > 0 && 4 * faceSize < extentVoxel)
  {
    std::string ignored;
    const double fine =
      CoarsePass(surface, 4 * faceSize, 32 * 4 * faceSize, diagonal, controller, ignored);
    if (fine > 0)
    {
      return fine;
    }
  }
  return CoarsePass(surface, extentVoxel, diagonal / 4, diagonal, controller, error);
}

} // namespace centerlinevote
