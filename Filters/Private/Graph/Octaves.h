// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * The octaves of vtkCenterlineExtraction: the graph of each ray length keeps the
 * tubes it resolves; the surface they explain is left out of the next octave (half
 * the ray length and voxel), which finds the thinner tubes; the graphs are then one.
 */
#ifndef CenterlineVoteOctaves_h
#define CenterlineVoteOctaves_h

#include "Private/Graph/Graph.h"

#include "vtkType.h"

#include <vector>

namespace centerlinevote
{
namespace graph
{

/**
 * Drop the vertices (and the edges left without them) where the tube is thinner
 * than `smallestRadius`: a tube thinner than two voxels is not resolved at that
 * voxel (its axis wanders by a radius or more, or breaks). A vertex nearer the
 * surface than half its radius (`clearance`, per vertex: its distance to the
 * nearest point of the surface) counts as thin: its votes came from walls farther
 * than the nearest, so it stands between two tubes that the voxel does not part
 * (two thin tubes side by side look like one tube between them), not on an axis.
 * Judged along each branch by the median over each vertex and the 3 on either side
 * (a branch of fewer than 7 vertices as a whole), stretches kept of fewer than 7
 * vertices dropped; a vertex goes when every branch through it drops it.
 */
void KeepResolved(Graph& graph, double smallestRadius, const std::vector<double>& clearance);

/** Add `other`'s vertices and edges to `graph` (renumbered after graph's own). */
void Append(Graph& graph, const Graph& other);

/**
 * Join the octaves' pieces where a thinner tube leaves a wider one. The end of a
 * piece found at a finer voxel than another piece lies about where the coarser
 * piece's explained surface stops (MarkExplained: 1.5 of its radius plus its
 * voxel from its axis), a band of its own voxel short. So an end joins the
 * nearest point of another octave's edges within the coarser side's margin plus
 * two radii and a band (3 voxels) of the finer side; that point becomes a vertex
 * of the branch (a junction). Joins are taken shortest first and
 * only between pieces not yet connected, so they close no loop. `voxel[v]` is the
 * voxel of the octave that found vertex v.
 */
void JoinOctaves(Graph& graph, const std::vector<double>& voxel);

/**
 * Clear `unexplained[i]` for each of the n points `xyz` (3 doubles each) within
 * reach of the graph: within `factor` times the radius plus `voxel` of some point
 * of its edges (or of a vertex without edges), the radius interpolated along each
 * edge, to within about a quarter voxel (the edges are sampled every half voxel):
 * the surface of a tube that the graph holds. The same for any threads.
 */
void MarkExplained(const Graph& graph, const double* xyz, vtkIdType n, double factor, double voxel,
  std::vector<char>& unexplained);

} // namespace graph
} // namespace centerlinevote

#endif
