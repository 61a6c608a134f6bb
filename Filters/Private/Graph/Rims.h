// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * A placement of the graph (vtkGeodesicCenterlineGraph), when the surface is given
 * and has open rims: a tube cut open (a pipe, a vessel cut at its inlet) ends at
 * the loop of its boundary edges, whose centre is where its end belongs.
 */
#ifndef CenterlineVoteRims_h
#define CenterlineVoteRims_h

#include "Private/Graph/Graph.h"

#include <vector>

class vtkPolyData;

namespace centerlinevote
{
class Ranks;

namespace graph
{

/** An open rim of a surface: a closed loop of its boundary edges, flat and round enough. */
struct Rim
{
  double Centre[3]; // the loop's centroid (of its edges, by length)
  double Normal[3]; // of its best plane
  double Radius;    // the smallest distance from the centre to the loop
};

/**
 * Each of `ends` (ends without a cap's rays, as PlaceOnRays found them) at the
 * centre of the rim of its tube, when `surface` has one there. The rims are the loops of its
 * boundary edges near the ends (one pass over the faces), kept when flat (within a tenth of their
 * radius of a plane) and round (the largest distance from the centre at most 1.6 times the
 * smallest: a tube cut at up to about 50 degrees); with several processes, of all the pieces
 * together (an edge on the boundary of two pieces is a seam; collective). An end
 * takes a rim within one of its radii, its smallest radius within 10% of the
 * end's (a cap with a hole in it is narrower there), its plane across the end's
 * direction (within 45 degrees). Where the walls end unevenly (a cut oblique to
 * the tube) the walls' rays hold an end off the rim's centre; the rim does not.
 */
void PlaceEndsAtRims(
  Graph& graph, const std::vector<int32_t>& ends, vtkPolyData* surface, const Ranks& ranks);

} // namespace graph
} // namespace centerlinevote

#endif
