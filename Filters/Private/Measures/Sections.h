// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * The cross-sections of a surface by the normal planes of a centerline
 * (vtkCenterlineGeometry, when the surface is given): the closed curve of the
 * plane and the surface around the centerline point, its area and sizes, or for an
 * open scan the arc nearest the point and the circle through it.
 */
#ifndef CenterlineVoteMeasuresSections_h
#define CenterlineVoteMeasuresSections_h

#include "Private/Measures/Curve.h"

#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkType.h"

#include <memory>
#include <vector>

class vtkPolyData;

namespace centerlinevote
{
namespace measures
{

/** One section. Lengths in world units, the area in their square. */
struct Section
{
  /** The curve encloses the centerline point (else it is the nearest open arc, or none). */
  bool Closed = false;
  /** The enclosed area (0 for an arc). */
  double Area = 0;
  /** sqrt(Area / pi) for a closed curve; for an arc, the radius of the circle fitted to it
   * (algebraic least squares); 0 when the plane meets no surface near the point. */
  double Radius = 0;
  /** The smallest and largest widths of the curve's convex hull (caliper diameters); for an
   * arc, 0 and the largest distance between two of its points. */
  double MinSize = 0;
  double MaxSize = 0;
  /** The angle the curve spans around its fitted circle's centre (degrees): 360 when
   * closed, 180 for a half-cylinder scan. */
  double Arc = 0;
  /** The distance from the centerline point to the section's centre: the centroid of the
   * enclosed area, or the centre of the arc's fitted circle (0 when there is none). */
  double Offset = 0;
};

/**
 * Cuts one surface by planes, from any thread once made (each thread with its own
 * Scratch). The surface's faces are its polygons (strips and lines are ignored).
 * A section is the curve of the plane followed from face to face across the edges
 * it crosses (an edge adjacency built once), from a face near the previous
 * section's or near the surface point nearest the centerline point. Where that
 * curve does not go round the point, the candidates are the faces of the surface
 * points within a radius of it (twice its distance to the nearest surface point,
 * to begin with), the radius doubling until the chosen curve is closed or ends on
 * the surface's own boundary, never where the candidates stop.
 */
class SectionCutter
{
public:
  explicit SectionCutter(vtkPolyData* surface);
  ~SectionCutter();

  /** What one thread reuses from cut to cut. */
  struct Scratch;
  std::shared_ptr<Scratch> MakeScratch() const;

  struct Plane;
  struct Crossing;
  struct Chain;

  /**
   * The section of the plane through `centre` perpendicular to the unit `tangent`; `u` is a unit
   * vector in the plane (the 2D frame of the section). The curve is looked for first through
   * the surface's face `hint` or near it (the previous section's, along a line), else (hint
   * -1) through the wall nearest `centre`; `hint` is then this section's face, or -1.
   */
  Section Cut(const Point& centre, const Point& tangent, const Point& u, Scratch& scratch,
    vtkIdType& hint) const;

private:
  vtkSmartPointer<vtkPolyData> Surface; // its points, and the locator's data set
  vtkNew<vtkStaticPointLocator> Locator;
  // Each point's first point of equal coordinates; the polygons over those (CSR), and for each
  // point the polygons that use it (CSR).
  std::vector<vtkIdType> Same;
  std::vector<vtkIdType> FaceOffsets, FacePoints, PointOffsets, PointFaces;
  // Per corner of each face (FacePoints' places): its face, and the face across the edge from
  // it to the next corner (-1: the boundary).
  std::vector<vtkIdType> SlotFace, Across;
  // The points' coordinates.
  std::vector<double> X;
  double Diagonal = 0;

  /** The crossings of the plane with the face's edges, in its order (a point on the plane
   * counts as above it, on every face alike, so that neighbours share their crossings); at
   * most 4 written, their number returned. */
  int Crossings(vtkIdType face, const Plane& plane, Crossing found[4]) const;
  /** The chain of the plane through `face` (which it crosses twice), followed from face to
   * face across the crossed edges both ways, until it closes or meets the boundary; false
   * when a face on the way is crossed more than twice. */
  bool Trace(vtkIdType face, const Plane& plane, Chain& chain) const;
  /** The section of a chain: closed around the point (`encloses`), or an arc. */
  static Section Measure(const Chain& chain, bool encloses);
};

/** The convex hull's smallest width and its diameter, of points in a plane (x, y pairs). */
void Calipers(std::vector<std::array<double, 2>> points, double& minimumWidth, double& diameter);

} // namespace measures
} // namespace centerlinevote

#endif
