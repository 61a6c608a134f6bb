// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * @class   vtkCenterlineGeometry
 * @brief   measures along a centerline: length, curvature, torsion, frames, sections, angles
 *
 * Takes any centerline as polylines, CenterlineVote's graph or VMTK's centerlines,
 * and measures it. Each line of the input becomes one line of the output with
 * points of its own (a junction point shared by three branches is three points, one
 * on each, since tangents differ), repeated points dropped. Optionally each line
 * is smoothed along its length (SmoothingLength) and then resampled at an even
 * Spacing (a cardinal spline through its points, vtkSplineFilter; point data
 * interpolated).
 *
 * Point data added (lengths in world units):
 * - `Abscissas`: arc length from the line's first point;
 * - `FrenetTangent`, `FrenetNormal`, `FrenetBinormal`: the Frenet frame (normal and
 *   binormal 0 where the curvature vanishes);
 * - `Curvature` (1 / length) and `Torsion` (1 / length), from derivatives with respect
 *   to arc length by central differences exact to second order on uneven spacing;
 *   the first and last points of a line take their neighbour's values;
 * - `ParallelTransportNormals`: a unit normal carried along the line without twist
 *   (rotation-minimising frame): it does not flip where the curvature vanishes;
 * - with the surface on port 1, the cross-section of the surface by the plane normal
 *   to the line at each point: `CenterlineSectionArea` (length^2),
 *   `CenterlineSectionRadius` (sqrt(area / pi), or for an open section the radius of the
 *   circle fitted to its arc), `CenterlineSectionMinSize` and `CenterlineSectionMaxSize`
 *   (the smallest and largest caliper diameters), `CenterlineSectionShape` (their
 *   ratio, 1 for a circle), `CenterlineSectionClosed` (1 when the section is a closed
 *   curve around the point; 0 for the arc of an open scan, whose area and smallest
 *   size are then 0), `CenterlineSectionArc` (degrees the section spans around
 *   its circle: 360 closed, 180 for a half-cylinder) and `CenterlineSectionOffset`
 *   (the distance from the point to the section's centre: the centroid of the
 *   enclosed area, or the centre of the arc's circle; 0 on a round tube's axis).
 *
 * Cell data added, per line: `Length`, `Chord` (distance between its ends),
 * `Tortuosity` (Length / Chord - 1, VMTK's convention; 0 for a straight line),
 * `MeanCurvature` (length-weighted) and `MaxCurvature`, and `MeanRadius`
 * (length-weighted mean of the radius array, else of the section radius, when
 * there is one). The input's cell data (BranchId) are kept.
 *
 * Field data: the angles between branches where three or more line ends meet (at one
 * point, or at points of equal coordinates): one tuple per pair of branches,
 * `JunctionId`, `JunctionPoint` (3 components), `JunctionBranchA`, `JunctionBranchB`
 * (the branches' BranchId, or their line index when the input has none) and
 * `JunctionAngle` (degrees between the directions in which the two branches leave
 * the junction: 180 for a straight continuation). A branch's direction is towards
 * its point AngleDistance along it.
 *
 * The radius array is the input array to process 0 (default: point data `Radius`,
 * else `MaximumInscribedSphereRadius`, VMTK's).
 *
 * Bad input (NaN coordinates, a surface without polygons) gives an error and an
 * empty output. Runs on vtkSMPTools threads; the result does not depend on their
 * number.
 *
 * @sa vtkCenterlineExtraction vtkGeodesicCenterlineGraph vtkSplineFilter
 */
#ifndef vtkCenterlineGeometry_h
#define vtkCenterlineGeometry_h

#include "CenterlineVoteFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class CENTERLINEVOTEFILTERS_EXPORT vtkCenterlineGeometry : public vtkPolyDataAlgorithm
{
public:
  static vtkCenterlineGeometry* New();
  vtkTypeMacro(vtkCenterlineGeometry, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Optional, port 1: the surface to cut by the normal planes (the section arrays are
   * made only with it). A closed surface gives closed sections; an open scan, arcs.
   */
  void SetSurfaceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSurfaceData(vtkDataObject* surface) { this->SetInputData(1, surface); }

  ///@{
  /**
   * Resample each line at this arc-length spacing, in world units (a cardinal spline
   * through its points); 0 (the default) keeps the points as they are.
   */
  vtkSetClampMacro(Spacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Spacing, double);
  ///@}

  ///@{
  /**
   * Smooth each line before measuring it: a Gaussian along its length of this standard
   * deviation, in world units (its ends stay); 0 (the default) does not smooth.
   * Curvature is a second derivative: on a noisy line (a centerline traced on voxels)
   * a smoothing of about a radius makes it meaningful.
   */
  vtkSetClampMacro(SmoothingLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SmoothingLength, double);
  ///@}

  ///@{
  /**
   * How far along a branch its direction at a junction is taken, in world units: the
   * direction from the junction to the branch's point at this arc length (its far end
   * if shorter). 0 (the default): twice the radius at the junction (the radius array),
   * and without a radius array the tangent at the junction.
   */
  vtkSetClampMacro(AngleDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(AngleDistance, double);
  ///@}

protected:
  vtkCenterlineGeometry();
  ~vtkCenterlineGeometry() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Spacing = 0;
  double SmoothingLength = 0;
  double AngleDistance = 0;

private:
  vtkCenterlineGeometry(const vtkCenterlineGeometry&) = delete;
  void operator=(const vtkCenterlineGeometry&) = delete;
};

#endif
