// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * The angles between the branches of a centerline where they meet
 * (vtkCenterlineGeometry). Plain C++.
 */
#ifndef CenterlineVoteMeasuresJunctions_h
#define CenterlineVoteMeasuresJunctions_h

#include "Private/Measures/Curve.h"

#include <cstdint>
#include <vector>

namespace centerlinevote
{
namespace measures
{

/** A branch leaving a junction: which junction, which branch, which way (unit). */
struct Departure
{
  int64_t Junction;
  int64_t Branch;
  Point Direction;
};

/** The angle between two branches at one junction, in degrees (180: straight through). */
struct JunctionAngle
{
  int64_t Junction;
  int64_t BranchA, BranchB;
  double Angle;
};

/**
 * The direction in which the branch `p` (abscissa `s`) leaves its first point
 * (`fromEnd` false) or its last one: towards the point `distance` along it (its
 * other end if it is shorter); distance <= 0: the tangent there (`tangent`).
 */
Point DepartureDirection(const std::vector<Point>& p, const std::vector<double>& s, bool fromEnd,
  double distance, const Point& tangent);

/**
 * Every pair of departures at each junction with their angle, in the order of the
 * junctions' first departure, then of the departures.
 */
std::vector<JunctionAngle> JunctionAngles(const std::vector<Departure>& departures);

} // namespace measures
} // namespace centerlinevote

#endif
