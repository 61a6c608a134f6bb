// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * The normals of the ray samples, fitted to the samples around each.
 */
#ifndef CenterlineVoteNormalFitting_h
#define CenterlineVoteNormalFitting_h

#include "Private/Rays/RaySamples.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace centerlinevote
{

/**
 * Re-estimate every sample's normal from its neighbours within `radius` (world
 * units): the normal at the sample of the quadric fitted to their positions in
 * the frame of their plane (PCA), its slopes shrunk towards the plane's by their
 * signal to noise (a plane alone is tilted where the neighbours lie on one side,
 * at a scan's edge), turned to agree with the sample's own normal. Where the
 * radius holds too few for the fit (8 of a mesh's samples; 32 of a cloud's points,
 * each off the surface by the scan's noise), the nearest that many within twice the
 * radius; with fewer than 8 there, the average of their normals (each turned to
 * agree first).
 * Vertex noise on a scan tilts face normals by tens of degrees, and tilted rays
 * meet off the axis (the confident voxels then form a ring around it, and on a
 * partial scan move towards the scanned side); the positions of many samples pin
 * the plane down far better than their normals. With several processes, the
 * samples of the other pieces within `radius` of this one's are fetched first
 * (ghosts), so that the result is the same however the surface is split.
 * With `keep`, only the samples it marks get their normal fitted (all of them
 * inform the fits); the others keep theirs.
 * Reports `progress`; false (the normals as they were) when the user stopped it.
 */
bool SmoothNormals(RaySamples& samples, double radius, const Ranks& ranks,
  const StageProgress& progress = StageProgress(), const std::vector<char>* keep = nullptr);

/**
 * The `n` points `xyz` (3 per point) sorted by the cell of side `side` that holds
 * them, cells anchored at the world's origin (the same whichever points a process
 * holds): (the cell's key, the point), by key then by point, the same for any
 * number of threads. `side` grows (doubles) in the unlikely case that 2^63 cells
 * would not span the points. A key is the cell's indices in mixed radix: with
 * `strides`, it receives the radix of each axis (key = i strides[0] + j strides[1]
 * + k, strides[2] = 1; cells along j: strides[0] / strides[1], along k: strides[1]).
 * Reports `progress`; empty when the user stopped it.
 */
std::vector<std::pair<uint64_t, vtkIdType>> SortIntoCells(const double* xyz, vtkIdType n,
  double& side, const StageProgress& progress = StageProgress(), uint64_t* strides = nullptr);

/** Where each cell's points start in `keys` (SortIntoCells), and their end, n. */
std::vector<vtkIdType> CellStarts(const std::vector<std::pair<uint64_t, vtkIdType>>& keys);

} // namespace centerlinevote

#endif
