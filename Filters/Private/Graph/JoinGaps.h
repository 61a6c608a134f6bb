// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * A repair of the graph (vtkGeodesicCenterlineGraph).
 */
#ifndef CenterlineVoteJoinGaps_h
#define CenterlineVoteJoinGaps_h

#include "Private/Graph/Graph.h"

#include <functional>
#include <vector>

namespace centerlinevote
{
namespace graph
{

/**
 * Holes in a scan, or confidence that thins out for a few voxels, break one tube's
 * axis into pieces, each with free ends facing the gap. Join a free end to a vertex
 * that it points at (within 60 degrees), closer than `factor` times the scale
 * there: the larger radius of the two (a branch broken off where it leaves a wider
 * tube ends at least that tube's radius from its axis), or `minimumScale` (the band
 * step) where tubes are thinner than the graph resolves. The vertex is on another
 * piece, or on the same piece if it is a free end that faces back (a ring broken by
 * a hole has its ends facing each other; two twigs of a tuft that end side by side
 * do not) and the loop this closes is longer than the tube's circumference
 * (measured again when it is taken, since an earlier gap can have made two pieces
 * one). An end of a piece that lies within another piece's tube (closer than their
 * radii together) joins it whichever way it faces, when the piece leaves the other
 * there (three vertices further in, it is no longer that close): a branch that
 * lost its junction, its last edge along its parent. Gaps are taken shortest
 * first; a vertex without edges has no direction and joins the nearest piece in
 * reach. Then, with a `resolution` (the surface's median edge length, 0 for
 * none; asked for only when the graph is in more than one piece), pieces whose tubes come closer
 * than it (axes closer than their radii and the resolution) are joined at their closest vertices,
 * closest first: the surface cannot show a gap narrower than its own edges (navis' neurons: meshes
 * of 30 to 90 pieces whose neurites' surfaces part by less than an edge, a cell in 3 to 7 pieces of
 * graph); unless the smaller piece runs alongside the other, every vertex of it that close to it
 * (two tubes side by side), and is longer than its tube is wide (shorter, it is a fragment), and
 * the surface passes between them there: `walls` says, for segments between the axes (6
 * coordinates each), whether the surface crosses each (none given: it does). Where it does not,
 * the two lie in one body (a fragment of axis in a neuron's cell body beside the rest).
 */
using Walls = std::function<std::vector<char>(const std::vector<double>& segments)>;
void JoinGaps(Graph& graph, double factor, double minimumScale,
  const std::function<double()>& resolution = {}, const Walls& walls = {});

} // namespace graph
} // namespace centerlinevote

#endif
