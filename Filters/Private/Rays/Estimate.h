// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * The automatic ray length (vtkNormalAccumulation, AccumulationDistance 0), from
 * the data's own scale: the distances from the faces to the opposite walls, or,
 * when most faces see none (one-sided scans, clouds), a coarse accumulation and vote
 * over the whole shape (see vtkNormalAccumulation::EstimateAccumulationDistance).
 */
#ifndef CenterlineVoteEstimate_h
#define CenterlineVoteEstimate_h

#include <string>

class vtkMultiProcessController;
class vtkPolyData;

namespace centerlinevote
{

/**
 * The estimated ray length of `surface` (its piece, on each of the processes of
 * `controller`: collective), 0 when none can be found; `error` then says why when
 * the input cannot give rays at all. `fromWalls` (if given): whether it came from
 * the distances to the opposite walls (a closed surface), not the coarse pass.
 */
double EstimateAccumulationDistance(vtkPolyData* surface, std::string& error,
  vtkMultiProcessController* controller, bool* fromWalls = nullptr);

} // namespace centerlinevote

#endif
