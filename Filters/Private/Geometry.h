// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * Small geometry shared by the rays and the graph: a unit vector, a box's diagonal, the point
 * nearest a set of lines (where the rays of a tube, or the axes of branches, meet).
 */
#ifndef CenterlineVoteGeometry_h
#define CenterlineVoteGeometry_h

#include "vtk_eigen.h"
#include VTK_EIGEN(Dense)

#include <cmath>

namespace centerlinevote
{

/** Scale n to unit length; false (n unchanged) when its length is 0 or not finite. */
inline bool Normalize(double n[3])
{
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(len > 0) || !std::isfinite(len))
  {
    return false;
  }
  n[0] /= len;
  n[1] /= len;
  n[2] /= len;
  return true;
}

/** The length of the diagonal of the box `b` (xmin, xmax, ymin, ymax, zmin, zmax). */
inline double Diagonal(const double b[6])
{
  return std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
}

/**
 * The point nearest a set of lines, by least squares: the x that minimises the
 * sum of squared distances to the lines o + t d, i.e. sum (I - d d^T) x = sum
 * (I - d d^T) o. Add the lines, then Solve.
 */
struct LinesMeet
{
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d B = Eigen::Vector3d::Zero();

  /** The line through o along the unit vector d. */
  void Add(const Eigen::Vector3d& o, const Eigen::Vector3d& d)
  {
    const Eigen::Matrix3d p = Eigen::Matrix3d::Identity() - d * d.transpose();
    this->A += p;
    this->B += p * o;
  }
  /**
   * The point nearest the lines, held at `centre` along the directions they
   * leave free (parallel lines: along them) by a small pull towards it (1e-3 of
   * the lines' mean weight), so that it is always defined. Not finite when the
   * sums are not.
   */
  Eigen::Vector3d Solve(const Eigen::Vector3d& centre) const
  {
    const double pull = 1e-3 * this->A.trace() / 3;
    return (this->A + pull * Eigen::Matrix3d::Identity()).ldlt().solve(this->B + pull * centre);
  }
};

} // namespace centerlinevote

#endif
