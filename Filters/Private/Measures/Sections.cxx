// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Measures/Sections.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include "vtk_eigen.h"
#include VTK_EIGEN(Dense)

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace centerlinevote
{
namespace measures
{
namespace
{
using P2 = std::array<double, 2>;

double Cross2(const P2& o, const P2& a, const P2& b)
{
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}
double Distance2(const P2& a, const P2& b)
{
  return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
}

// Twice the signed area of a closed polygon (its points once).
double TwiceArea(const std::vector<P2>& p)
{
  double a = 0;
  for (size_t i = 0, n = p.size(); i < n; ++i)
  {
    const P2& x = p[i];
    const P2& y = p[(i + 1) % n];
    a += x[0] * y[1] - x[1] * y[0];
  }
  return a;
}

// The centroid of the area of a closed polygon (its points once; signed area twiceArea).
P2 AreaCentroid(const std::vector<P2>& p, double twiceArea)
{
  P2 c{ 0, 0 };
  for (size_t i = 0, n = p.size(); i < n; ++i)
  {
    const P2& x = p[i];
    const P2& y = p[(i + 1) % n];
    const double w = x[0] * y[1] - x[1] * y[0];
    c[0] += (x[0] + y[0]) * w;
    c[1] += (x[1] + y[1]) * w;
  }
  return P2{ c[0] / (3 * twiceArea), c[1] / (3 * twiceArea) };
}

// Whether the closed polygon p winds around the origin.
bool Encloses(const std::vector<P2>& p)
{
  int winding = 0;
  for (size_t i = 0, n = p.size(); i < n; ++i)
  {
    const P2& a = p[i];
    const P2& b = p[(i + 1) % n];
    if (a[1] <= 0)
    {
      if (b[1] > 0 && Cross2(a, b, P2{ 0, 0 }) > 0)
      {
        ++winding;
      }
    }
    else if (b[1] <= 0 && Cross2(a, b, P2{ 0, 0 }) < 0)
    {
      --winding;
    }
  }
  return winding != 0;
}

// The distance from the origin to the polyline p (closed: back to its first point).
double DistanceToOrigin(const std::vector<P2>& p, bool closed)
{
  double best = std::sqrt(Distance2(p[0], P2{ 0, 0 }));
  const size_t n = p.size(), last = closed ? n : n - 1;
  for (size_t i = 0; i < last; ++i)
  {
    const P2& a = p[i];
    const P2& b = p[(i + 1) % n];
    const double dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
    double s = l2 > 0 ? -(a[0] * dx + a[1] * dy) / l2 : 0;
    s = std::max(0.0, std::min(1.0, s));
    best = std::min(best, std::hypot(a[0] + s * dx, a[1] + s * dy));
  }
  return best;
}

// The circle nearest the points by algebraic least squares (Kasa): x^2 + y^2 + D x + E y + F =
// 0. False when they are fewer than 3 or on a line.
bool FitCircle(const std::vector<P2>& p, P2& centre, double& radius)
{
  if (p.size() < 3)
  {
    return false;
  }
  // Centred for conditioning.
  P2 mean{ 0, 0 };
  for (const P2& x : p)
  {
    mean[0] += x[0] / p.size();
    mean[1] += x[1] / p.size();
  }
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const P2& x : p)
  {
    const double u = x[0] - mean[0], v = x[1] - mean[1];
    const Eigen::Vector3d row(u, v, 1);
    a += row * row.transpose();
    b -= row * (u * u + v * v);
  }
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(a);
  if (lu.rank() < 3)
  {
    return false;
  }
  const Eigen::Vector3d s = lu.solve(b);
  const double r2 = 0.25 * (s[0] * s[0] + s[1] * s[1]) - s[2];
  if (!(r2 > 0) || !std::isfinite(r2))
  {
    return false;
  }
  centre = P2{ mean[0] - 0.5 * s[0], mean[1] - 0.5 * s[1] };
  radius = std::sqrt(r2);
  return true;
}

// The angle (degrees) the points span around `centre`: 360 less the widest gap between them.
double Span(const std::vector<P2>& p, const P2& centre)
{
  std::vector<double> angles;
  angles.reserve(p.size());
  for (const P2& x : p)
  {
    angles.push_back(std::atan2(x[1] - centre[1], x[0] - centre[0]));
  }
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2 * vtkMath::Pi() - angles.back();
  for (size_t i = 1; i < angles.size(); ++i)
  {
    gap = std::max(gap, angles[i] - angles[i - 1]);
  }
  return (2 * vtkMath::Pi() - gap) * 180 / vtkMath::Pi();
}

uint64_t EdgeKey(vtkIdType a, vtkIdType b)
{
  const uint64_t lo = static_cast<uint64_t>(std::min(a, b));
  const uint64_t hi = static_cast<uint64_t>(std::max(a, b));
  return (hi << 32) ^ lo ^ (hi >> 32);
}
} // namespace

// The plane of a section: through Centre, normal Tangent; (U, W) its 2D frame.
struct SectionCutter::Plane
{
  Point Centre, Tangent, U, W;
  P2 In(const double x[3]) const
  {
    const double c[3] = { x[0] - Centre[0], x[1] - Centre[1], x[2] - Centre[2] };
    return P2{ c[0] * U[0] + c[1] * U[1] + c[2] * U[2], c[0] * W[0] + c[1] * W[1] + c[2] * W[2] };
  }
  double Side(const double x[3]) const
  {
    return (x[0] - Centre[0]) * Tangent[0] + (x[1] - Centre[1]) * Tangent[1] +
      (x[2] - Centre[2]) * Tangent[2];
  }
};

// Where a plane crosses a face's edge (a, b): the edge, as a key both faces share.
struct SectionCutter::Crossing
{
  uint64_t Key;
  vtkIdType A, B;
  vtkIdType Slot; // the face's corner the edge starts from (FacePoints' place)
  P2 X;
  double DA, DB; // the sides of A and B (signed distances to the plane)
};

// A chain of face segments: its points in the plane, closed or not, and for an open one
// the face and edge at each end.
struct SectionCutter::Chain
{
  std::vector<P2> Points;
  bool Closed = false;
  vtkIdType EndSlot[2] = { -1, -1 }; // an open end's crossed edge (see Crossing::Slot)
};

namespace
{
// One piece of the section: the segment of one face, between two crossings.
struct Segment
{
  SectionCutter::Crossing End[2];
};

} // namespace

//------------------------------------------------------------------------------
struct SectionCutter::Scratch
{
  std::vector<uint32_t> Seen; // per face: the cut that saw it last
  uint32_t Cut = 0;
  vtkNew<vtkIdList> Near;
  std::vector<Segment> Segments;
  std::vector<std::pair<uint64_t, size_t>> Ends; // (edge key, 2 segment + end)
  std::vector<SectionCutter::Chain> Chains;
  SectionCutter::Chain Traced;
  std::vector<vtkIdType> Ring;
};

std::shared_ptr<SectionCutter::Scratch> SectionCutter::MakeScratch() const
{
  auto s = std::make_shared<Scratch>();
  s->Seen.assign(this->FaceOffsets.empty() ? 0 : this->FaceOffsets.size() - 1, 0);
  return s;
}

//------------------------------------------------------------------------------
SectionCutter::SectionCutter(vtkPolyData* surface)
{
  this->Surface = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->ShallowCopy(surface->GetPoints() ? surface->GetPoints() : points.Get());
  this->Surface->SetPoints(points);
  const vtkIdType nPoints = surface->GetNumberOfPoints();
  // Points of equal coordinates are one (meshes made in pieces repeat their seams): faces
  // that meet there share their edges.
  std::vector<vtkIdType> same(nPoints);
  if (nPoints > 0)
  {
    this->Locator->SetDataSet(this->Surface);
    this->Locator->BuildLocator();
    this->Locator->MergePoints(0.0, same.data());
    double b[6];
    this->Surface->GetBounds(b);
    this->Diagonal = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4]));
  }
  this->Same = same;
  this->FaceOffsets.push_back(0);
  if (vtkCellArray* polys = surface->GetPolys())
  {
    auto it = vtk::TakeSmartPointer(polys->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      if (n < 3)
      {
        continue;
      }
      // Corners that merged are one (a face of zero area is no face).
      const size_t begin = this->FacePoints.size();
      for (vtkIdType k = 0; k < n; ++k)
      {
        const vtkIdType id = same[ids[k]];
        if (this->FacePoints.size() == begin || this->FacePoints.back() != id)
        {
          this->FacePoints.push_back(id);
        }
      }
      while (
        this->FacePoints.size() > begin + 1 && this->FacePoints.back() == this->FacePoints[begin])
      {
        this->FacePoints.pop_back();
      }
      if (this->FacePoints.size() - begin < 3)
      {
        this->FacePoints.resize(begin);
        continue;
      }
      this->FaceOffsets.push_back(static_cast<vtkIdType>(this->FacePoints.size()));
    }
  }
  const vtkIdType nFaces = static_cast<vtkIdType>(this->FaceOffsets.size()) - 1;
  this->X.resize(3 * nPoints);
  for (vtkIdType i = 0; i < nPoints; ++i)
  {
    this->Surface->GetPoint(i, &this->X[3 * i]);
  }
  this->PointOffsets.assign(nPoints + 1, 0);
  for (vtkIdType p : this->FacePoints)
  {
    ++this->PointOffsets[p + 1];
  }
  for (vtkIdType p = 0; p < nPoints; ++p)
  {
    this->PointOffsets[p + 1] += this->PointOffsets[p];
  }
  this->PointFaces.resize(this->FacePoints.size());
  std::vector<vtkIdType> next(this->PointOffsets.begin(), this->PointOffsets.end() - 1);
  for (vtkIdType f = 0; f < nFaces; ++f)
  {
    for (vtkIdType k = this->FaceOffsets[f]; k < this->FaceOffsets[f + 1]; ++k)
    {
      this->PointFaces[next[this->FacePoints[k]]++] = f;
    }
  }
  // Across each face's edge (from its corner k to the next), the face on the other side: the
  // first other face with that edge.
  const vtkIdType nSlots = static_cast<vtkIdType>(this->FacePoints.size());
  std::vector<std::pair<uint64_t, vtkIdType>> edges(nSlots);
  vtkSMPTools::For(0, nFaces,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType f = b; f < e; ++f)
      {
        const vtkIdType first = this->FaceOffsets[f], n = this->FaceOffsets[f + 1] - first;
        for (vtkIdType i = 0; i < n; ++i)
        {
          edges[first + i] = {
            EdgeKey(this->FacePoints[first + i], this->FacePoints[first + (i + 1) % n]), first + i
          };
        }
      }
    });
  vtkSMPTools::Sort(edges.begin(), edges.end());
  this->Across.assign(nSlots, -1);
  this->SlotFace.resize(nSlots);
  for (vtkIdType f = 0; f < nFaces; ++f)
  {
    std::fill(this->SlotFace.begin() + this->FaceOffsets[f],
      this->SlotFace.begin() + this->FaceOffsets[f + 1], f);
  }
  for (vtkIdType i = 0; i + 1 < nSlots;)
  {
    vtkIdType j = i + 1;
    while (j < nSlots && edges[j].first == edges[i].first)
    {
      ++j;
    }
    // Within a run of one edge each slot's other side is the run's next slot (cyclically):
    // two faces see each other, a non-manifold edge is crossed in turn.
    if (j - i >= 2)
    {
      for (vtkIdType k = i; k < j; ++k)
      {
        const vtkIdType other = edges[k + 1 < j ? k + 1 : i].second;
        this->Across[edges[k].second] = this->SlotFace[other];
      }
    }
    i = j;
  }
}

SectionCutter::~SectionCutter() = default;

//------------------------------------------------------------------------------
int SectionCutter::Crossings(vtkIdType face, const Plane& plane, Crossing found[4]) const
{
  const vtkIdType first = this->FaceOffsets[face], m = this->FaceOffsets[face + 1] - first;
  int count = 0;
  for (vtkIdType e = 0; e < m; ++e)
  {
    const vtkIdType a = this->FacePoints[first + e];
    const vtkIdType b = this->FacePoints[first + (e + 1) % m];
    const double* xa = &this->X[3 * a];
    const double* xb = &this->X[3 * b];
    const double da = plane.Side(xa), db = plane.Side(xb);
    if ((da >= 0) == (db >= 0))
    {
      continue;
    }
    if (count == 4)
    {
      return 5; // more than a simple face has
    }
    const double t = da / (da - db);
    const double c[3] = { xa[0] + t * (xb[0] - xa[0]), xa[1] + t * (xb[1] - xa[1]),
      xa[2] + t * (xb[2] - xa[2]) };
    found[count++] = Crossing{ EdgeKey(a, b), a, b, first + e, plane.In(c), da, db };
  }
  return count;
}

//------------------------------------------------------------------------------
bool SectionCutter::Trace(vtkIdType face, const Plane& plane, Chain& chain) const
{
  Crossing start[4];
  if (this->Crossings(face, plane, start) != 2)
  {
    return false;
  }
  const vtkIdType limit = static_cast<vtkIdType>(this->FaceOffsets.size());
  // From the start face out through `exit`, face to face; the points passed appended to
  // `points`; true when it came back to the start face.
  auto follow = [&](const Crossing& exit0, std::vector<P2>& points, int side)
  {
    Crossing exit = exit0;
    vtkIdType f = face;
    for (vtkIdType steps = 0; steps < limit; ++steps)
    {
      const vtkIdType g = this->Across[exit.Slot];
      if (g < 0)
      {
        chain.EndSlot[side] = exit.Slot;
        return 0; // the boundary
      }
      if (g == face)
      {
        return 1; // closed
      }
      const vtkIdType first = this->FaceOffsets[g];
      int opposite = -1;
      if (this->FaceOffsets[g + 1] - first == 3)
      {
        for (int i = 0; i < 3; ++i)
        {
          const vtkIdType q = this->FacePoints[first + i];
          if (q != exit.A && q != exit.B)
          {
            opposite = opposite < 0 ? i : 3; // 3: not a triangle on this edge
          }
        }
      }
      if (opposite >= 0 && opposite < 3)
      {
        // A triangle entered through an edge: it leaves through the edge from the corner
        // opposite to whichever end of the entry edge is on the other side of the plane.
        const vtkIdType o = this->FacePoints[first + opposite];
        const double* xo = &this->X[3 * o];
        const double dO = plane.Side(xo);
        const bool fromA = (dO >= 0) != (exit.DA >= 0);
        const vtkIdType a = fromA ? exit.A : exit.B;
        const double da = fromA ? exit.DA : exit.DB;
        const double* xa = &this->X[3 * a];
        const double t = da / (da - dO);
        const double c[3] = { xa[0] + t * (xo[0] - xa[0]), xa[1] + t * (xo[1] - xa[1]),
          xa[2] + t * (xo[2] - xa[2]) };
        // The edge (a, o) starts at o's corner or at a's, whichever comes first round the face.
        const int ia = this->FacePoints[first + (opposite + 1) % 3] == a ? (opposite + 1) % 3
                                                                         : (opposite + 2) % 3;
        const int start = (opposite + 1) % 3 == ia ? opposite : ia;
        exit = Crossing{ EdgeKey(a, o), a, o, first + start, plane.In(c), da, dO };
      }
      else
      {
        Crossing c[4];
        if (this->Crossings(g, plane, c) != 2)
        {
          return -1;
        }
        exit = c[0].Key == exit.Key ? c[1] : c[0];
      }
      points.push_back(exit.X);
      f = g;
    }
    return -1;
  };
  chain.Points.clear();
  chain.Points.push_back(start[0].X);
  chain.Points.push_back(start[1].X);
  const int forward = follow(start[1], chain.Points, 1);
  if (forward < 0)
  {
    return false;
  }
  if (forward == 1)
  {
    chain.Closed = true;
    chain.Points.pop_back(); // the start's first crossing again
    return true;
  }
  std::vector<P2> back;
  if (follow(start[0], back, 0) != 0)
  {
    return false;
  }
  chain.Closed = false;
  chain.Points.insert(chain.Points.begin(), back.rbegin(), back.rend());
  return true;
}

//------------------------------------------------------------------------------
Section SectionCutter::Measure(const Chain& chain, bool encloses)
{
  Section result;
  const std::vector<P2>& p = chain.Points;
  double width = 0, diameter = 0;
  Calipers(p, width, diameter);
  result.MaxSize = diameter;
  if (encloses)
  {
    result.Closed = true;
    const double twiceArea = TwiceArea(p);
    result.Area = 0.5 * std::abs(twiceArea);
    result.Radius = std::sqrt(result.Area / vtkMath::Pi());
    result.MinSize = width;
    result.Arc = 360;
    if (twiceArea != 0)
    {
      const P2 c = AreaCentroid(p, twiceArea);
      result.Offset = std::hypot(c[0], c[1]);
    }
  }
  else
  {
    P2 c;
    double r;
    if (FitCircle(p, c, r))
    {
      result.Radius = r;
      result.Arc = Span(p, c);
      result.Offset = std::hypot(c[0], c[1]);
    }
  }
  return result;
}

//------------------------------------------------------------------------------
Section SectionCutter::Cut(const Point& centre, const Point& tangent, const Point& u,
  Scratch& scratch, vtkIdType& hint) const
{
  Section result;
  if (this->FaceOffsets.size() < 2)
  {
    return result;
  }
  Plane plane;
  plane.Centre = centre;
  plane.Tangent = tangent;
  plane.U = u;
  plane.W = Point{ tangent[1] * u[2] - tangent[2] * u[1], tangent[2] * u[0] - tangent[0] * u[2],
    tangent[0] * u[1] - tangent[1] * u[0] };
  double d0 = -1; // the distance to the nearest surface point, once it is asked for
  bool usedHint = false;
  auto nearestPoint = [&]()
  {
    const vtkIdType nearest = this->Locator->FindClosestPoint(centre.data());
    const double* x = &this->X[3 * nearest];
    d0 = std::sqrt(vtkMath::Distance2BetweenPoints(x, centre.data()));
    return nearest;
  };

  // Most sections: the curve through the wall nearest the point, followed from face to
  // face. A face crossed by the plane near the nearest surface point, by rings of faces
  // around it.
  {
    if (++scratch.Cut == 0)
    {
      std::fill(scratch.Seen.begin(), scratch.Seen.end(), 0);
      scratch.Cut = 1;
    }
    std::vector<vtkIdType>& ring = scratch.Ring;
    ring.clear();
    usedHint = hint >= 0;
    if (hint >= 0)
    {
      ring.push_back(hint);
      scratch.Seen[hint] = scratch.Cut;
    }
    else
    {
      const vtkIdType v = this->Same[nearestPoint()];
      for (vtkIdType k = this->PointOffsets[v]; k < this->PointOffsets[v + 1]; ++k)
      {
        ring.push_back(this->PointFaces[k]);
        scratch.Seen[this->PointFaces[k]] = scratch.Cut;
      }
    }
    vtkIdType start = -1;
    for (size_t i = 0; i < ring.size() && i < 256 && start < 0; ++i)
    {
      const vtkIdType f = ring[i];
      Crossing c[4];
      if (this->Crossings(f, plane, c) == 2)
      {
        start = f;
        break;
      }
      for (vtkIdType k = this->FaceOffsets[f]; k < this->FaceOffsets[f + 1]; ++k)
      {
        const vtkIdType q = this->FacePoints[k];
        for (vtkIdType j = this->PointOffsets[q]; j < this->PointOffsets[q + 1]; ++j)
        {
          const vtkIdType g = this->PointFaces[j];
          if (scratch.Seen[g] != scratch.Cut)
          {
            scratch.Seen[g] = scratch.Cut;
            ring.push_back(g);
          }
        }
      }
    }
    Chain& chain = scratch.Traced;
    hint = -1;
    if (start >= 0 && this->Trace(start, plane, chain))
    {
      hint = start;
      if (chain.Closed && chain.Points.size() >= 3 && Encloses(chain.Points))
      {
        return Measure(chain, true);
      }
      if (!chain.Closed)
      {
        return Measure(chain, false); // an open scan's arc, through its nearest wall
      }
    }
  }

  if (usedHint)
  {
    hint = -1; // the curve near the previous section's is not this one: from the nearest wall
    return this->Cut(centre, tangent, u, scratch, hint);
  }

  // Else (the nearest wall's curve does not go round the point: near a junction, or a
  // surface crossed more than twice by a face): every curve of the plane within a
  // radius of the point, the radius doubling until the chosen one is whole.
  if (d0 < 0)
  {
    nearestPoint();
  }
  double radius = std::max(2 * d0, 1e-9 * this->Diagonal);
  for (;;)
  {
    if (++scratch.Cut == 0)
    {
      std::fill(scratch.Seen.begin(), scratch.Seen.end(), 0);
      scratch.Cut = 1;
    }
    this->Locator->FindPointsWithinRadius(radius, centre.data(), scratch.Near);
    scratch.Segments.clear();
    for (vtkIdType i = 0, n = scratch.Near->GetNumberOfIds(); i < n; ++i)
    {
      const vtkIdType p = this->Same[scratch.Near->GetId(i)];
      for (vtkIdType k = this->PointOffsets[p]; k < this->PointOffsets[p + 1]; ++k)
      {
        const vtkIdType f = this->PointFaces[k];
        if (scratch.Seen[f] == scratch.Cut)
        {
          continue;
        }
        scratch.Seen[f] = scratch.Cut;
        Crossing found[4];
        if (this->Crossings(f, plane, found) == 2)
        {
          scratch.Segments.push_back(Segment{ { found[0], found[1] } });
        }
      }
    }

    // Segments that share an edge join (the first two at a non-manifold edge).
    const size_t nSegments = scratch.Segments.size();
    scratch.Ends.clear();
    for (size_t s = 0; s < nSegments; ++s)
    {
      for (size_t e = 0; e < 2; ++e)
      {
        scratch.Ends.emplace_back(scratch.Segments[s].End[e].Key, 2 * s + e);
      }
    }
    std::sort(scratch.Ends.begin(), scratch.Ends.end());
    std::vector<size_t> partner(2 * nSegments, SIZE_MAX);
    for (size_t i = 0; i + 1 < scratch.Ends.size(); ++i)
    {
      if (scratch.Ends[i].first == scratch.Ends[i + 1].first &&
        (i == 0 || scratch.Ends[i - 1].first != scratch.Ends[i].first))
      {
        partner[scratch.Ends[i].second] = scratch.Ends[i + 1].second;
        partner[scratch.Ends[i + 1].second] = scratch.Ends[i].second;
      }
    }
    // Chains: from each free end first (open ones), then the loops left.
    scratch.Chains.clear();
    std::vector<char> used(nSegments, 0);
    auto walk = [&](size_t start, size_t startEnd)
    {
      Chain chain;
      const Crossing& c0 = scratch.Segments[start].End[startEnd];
      chain.Points.push_back(c0.X);
      chain.EndSlot[0] = c0.Slot;
      size_t s = start, e = startEnd;
      for (;;)
      {
        used[s] = 1;
        const size_t out = 1 - e;
        const Crossing& c = scratch.Segments[s].End[out];
        const size_t next = partner[2 * s + out];
        if (next == SIZE_MAX)
        {
          chain.Points.push_back(c.X);
          chain.EndSlot[1] = c.Slot;
          break;
        }
        if (used[next / 2])
        {
          chain.Closed = next / 2 == start; // back where it started
          if (!chain.Closed)
          {
            chain.Points.push_back(c.X);
          }
          break;
        }
        chain.Points.push_back(c.X);
        s = next / 2;
        e = next % 2;
      }
      scratch.Chains.push_back(std::move(chain));
    };
    for (size_t s = 0; s < nSegments; ++s)
    {
      for (size_t e = 0; e < 2 && !used[s]; ++e)
      {
        if (partner[2 * s + e] == SIZE_MAX)
        {
          walk(s, e);
        }
      }
    }
    for (size_t s = 0; s < nSegments; ++s)
    {
      if (!used[s])
      {
        walk(s, 0);
      }
    }

    // The smallest closed curve around the point, else the nearest curve.
    const Chain* chosen = nullptr;
    double best = 0;
    for (const Chain& c : scratch.Chains)
    {
      if (c.Closed && c.Points.size() >= 3 && Encloses(c.Points))
      {
        const double area = 0.5 * std::abs(TwiceArea(c.Points));
        if (!chosen || area < best)
        {
          chosen = &c;
          best = area;
        }
      }
    }
    const bool encloses = chosen != nullptr;
    if (!encloses)
    {
      for (const Chain& c : scratch.Chains)
      {
        const double d = DistanceToOrigin(c.Points, c.Closed);
        if (!chosen || d < best)
        {
          chosen = &c;
          best = d;
        }
      }
    }
    const bool everything = radius >= this->Diagonal + d0;
    if (!everything &&
      (!chosen ||
        (!chosen->Closed &&
          (this->Across[chosen->EndSlot[0]] >= 0 || this->Across[chosen->EndSlot[1]] >= 0))))
    {
      radius *= 2; // the curve may go on beyond the faces looked at
      continue;
    }
    if (!chosen)
    {
      return result;
    }

    return Measure(*chosen, encloses);
  }
}

//------------------------------------------------------------------------------
namespace
{
// The convex hull of a simple polyline (a section, in its order), counter-clockwise, in
// linear time (Melkman's algorithm); false when its first three points are on a line.
bool ChainHull(const std::vector<P2>& p, std::vector<P2>& hull)
{
  const size_t n = p.size();
  if (n < 3 || Cross2(p[0], p[1], p[2]) == 0)
  {
    return false;
  }
  // A deque in a buffer: [bottom, top], its ends the same point.
  std::vector<P2> d(2 * n + 1);
  size_t bottom = n, top = n + 3;
  if (Cross2(p[0], p[1], p[2]) > 0)
  {
    d[n] = p[2], d[n + 1] = p[0], d[n + 2] = p[1], d[n + 3] = p[2];
  }
  else
  {
    d[n] = p[2], d[n + 1] = p[1], d[n + 2] = p[0], d[n + 3] = p[2];
  }
  for (size_t i = 3; i < n; ++i)
  {
    const P2& x = p[i];
    if (Cross2(d[bottom], d[bottom + 1], x) > 0 && Cross2(d[top - 1], d[top], x) > 0)
    {
      continue; // inside
    }
    while (top - bottom > 2 && Cross2(d[bottom], d[bottom + 1], x) <= 0)
    {
      ++bottom;
    }
    d[--bottom] = x;
    while (top - bottom > 2 && Cross2(d[top - 1], d[top], x) <= 0)
    {
      --top;
    }
    d[++top] = x;
  }
  hull.assign(d.begin() + bottom, d.begin() + top); // the last is the first again
  return hull.size() >= 3;
}
} // namespace

void Calipers(std::vector<std::array<double, 2>> p, double& minimumWidth, double& diameter)
{
  minimumWidth = diameter = 0;
  std::vector<P2> h;
  if (!ChainHull(p, h))
  {
    std::sort(p.begin(), p.end());
    p.erase(std::unique(p.begin(), p.end()), p.end());
    const size_t n = p.size();
    if (n < 2)
    {
      return;
    }
    // The convex hull, counter-clockwise (Andrew's monotone chain).
    h.assign(2 * n, P2{ 0, 0 });
    size_t k = 0;
    for (size_t i = 0; i < n; ++i)
    {
      while (k >= 2 && Cross2(h[k - 2], h[k - 1], p[i]) <= 0)
      {
        --k;
      }
      h[k++] = p[i];
    }
    for (size_t i = n - 1, t = k + 1; i-- > 0;)
    {
      while (k >= t && Cross2(h[k - 2], h[k - 1], p[i]) <= 0)
      {
        --k;
      }
      h[k++] = p[i];
    }
    h.resize(k - 1);
  }
  const size_t m = h.size();
  if (m < 3)
  {
    diameter = std::sqrt(Distance2(p.front(), p.back()));
    return;
  }
  // Rotating calipers: for each edge its farthest vertex (the width across that edge), and
  // the antipodal pairs met on the way (the diameter).
  minimumWidth = HUGE_VAL;
  size_t j = 1;
  for (size_t i = 0; i < m; ++i)
  {
    const P2& a = h[i];
    const P2& b = h[(i + 1) % m];
    while (std::abs(Cross2(a, b, h[(j + 1) % m])) > std::abs(Cross2(a, b, h[j])))
    {
      j = (j + 1) % m;
    }
    const double edge = std::sqrt(Distance2(a, b));
    if (edge > 0)
    {
      minimumWidth = std::min(minimumWidth, std::abs(Cross2(a, b, h[j])) / edge);
    }
    diameter = std::max({ diameter, std::sqrt(Distance2(a, h[j])), std::sqrt(Distance2(b, h[j])) });
  }
  if (!std::isfinite(minimumWidth))
  {
    minimumWidth = 0;
  }
}

} // namespace measures
} // namespace centerlinevote
