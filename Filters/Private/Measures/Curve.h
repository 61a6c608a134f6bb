// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * The differential geometry of one branch of a centerline (vtkCenterlineGeometry):
 * a polyline's points in, its abscissa, Frenet frame, curvature, torsion and a
 * parallel-transport frame out; and the smoothing of a branch along its length.
 * Plain C++: no pipeline types.
 */
#ifndef CenterlineVoteMeasuresCurve_h
#define CenterlineVoteMeasuresCurve_h

#include <array>
#include <vector>

namespace centerlinevote
{
namespace measures
{

using Point = std::array<double, 3>;

/** What Differentiate finds at each point of a branch. */
struct CurveFrame
{
  std::vector<double> Abscissa;  // arc length from the first point (world units)
  std::vector<Point> Tangent;    // unit r'
  std::vector<Point> Normal;     // unit Frenet normal (0 where the curvature vanishes)
  std::vector<Point> Binormal;   // unit r' x r'' (0 where the curvature vanishes)
  std::vector<double> Curvature; // |r' x r''| / |r'|^3 (1 / world units)
  std::vector<double> Torsion;   // (r' x r'') . r''' / |r' x r''|^2 (1 / world units)
  std::vector<Point> Transport;  // unit normal moved along by parallel transport
};

/**
 * The frame of the polyline `p` (consecutive points distinct). Derivatives with
 * respect to arc length by central differences that are exact to second order on
 * uneven spacing (r' and r'' from the two neighbours, r''' from the neighbours'
 * r''); the first and last points take their neighbour's values. A closed loop (first
 * point equal to the last) is differentiated across its seam. The torsion is 0
 * where the curvature is below 1e-9 of 1 / the branch's length (a straight
 * piece has no osculating plane). The parallel-transport normal starts
 * perpendicular to the first tangent, towards the world axis least aligned with it,
 * and is carried point to point by the rotation-minimising double reflection
 * (Wang et al. 2008): it turns with the curve and never flips where the curvature
 * vanishes, unlike the Frenet normal.
 */
CurveFrame Differentiate(const std::vector<Point>& p);

/**
 * `p` smoothed along its length: each point replaced by the Gaussian-weighted
 * mean (standard deviation `sigma`, world units, over the arc length) of the
 * points within 3 sigma. The ends stay where they are: beyond an end the branch is
 * continued by its point reflection through that end, which keeps straight pieces
 * straight and ends in place. A closed loop wraps around. sigma <= 0: unchanged.
 */
std::vector<Point> Smooth(const std::vector<Point>& p, double sigma);

} // namespace measures
} // namespace centerlinevote

#endif
