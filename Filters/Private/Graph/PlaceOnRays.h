// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * A placement of the graph (vtkGeodesicCenterlineGraph), when the surface is given.
 */
#ifndef CenterlineVotePlaceOnRays_h
#define CenterlineVotePlaceOnRays_h

#include "Private/Graph/ConfidentSet.h"
#include "Private/Graph/Graph.h"

namespace centerlinevote
{
class Ranks;
struct RayCasting;

namespace graph
{

/** The fewest rays a vertex is placed on (fewer: it stays at its barycentre). */
constexpr double PlacementVoters = 3;

/**
 * Sub-voxel vertices. The rays that voted for the voxels of a vertex on a branch
 * or at an end all pass near one point of the axis: move the vertex to the point
 * nearest their lines (least squares: sum of (I - d d^T) over the rays), kept at
 * the barycentre along the directions the lines leave free (along the tube) by a
 * small pull towards it, unless that is farther than `maximumMove` from it. The
 * radius becomes the mean distance from that point to the rays' origins.
 * An end is then moved along its tube (the direction from its neighbour) to its
 * cap's centre when it has a round cap: the walls' rays, in the planes of their
 * origins, hold it at their mean height, half a band short; the cap's rays (those
 * that go back into the tube, at 60 degrees or less from its axis) point at the
 * centre from one radius away, the radius of the walls' rays across the tube. An
 * end without a cap (an open rim, or a cap not scanned), or with too few of its
 * rays to place it by (under a tenth of the end's), goes along its tube's axis
 * (the direction its rays' lines leave free) to where its walls end: the rays
 * square to the axis start evenly along it up to there, at their mean height +
 * sqrt(3) times their spread, and not past the last of them.
 * Junctions are left at their barycentre: there the rays of several tubes meet on
 * several axes, not at one point. A ray belongs to the vertex of the voxel it votes
 * for (`vertexOfVoxel`, per voxel of `set`). Sums run over rays in order, so the
 * result does not depend on the threads; with several processes, each sums its own
 * rays and the sums are added up (collective over `ranks`). Returns the ends
 * without a cap's rays (an open rim, or a cap not scanned).
 */
std::vector<int32_t> PlaceOnRays(Graph& graph, const RayCasting& casting, const VoxelSet& set,
  const std::vector<int32_t>& vertexOfVoxel, double maximumMove, const Ranks& ranks);

} // namespace graph
} // namespace centerlinevote

#endif
