// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * The vote (step 2 of the method): each ray votes for the voxel of largest count
 * along it; a voxel's confidence is its votes over its count. Used by
 * vtkAccumulationConfidence and by the automatic estimate of the ray length.
 */
#ifndef CenterlineVoteVotes_h
#define CenterlineVoteVotes_h

#include "Private/Pipeline/Requests.h"

#include "vtkType.h"

#include <limits>
#include <vector>

namespace centerlinevote
{
class Ranks;
struct RayCasting;

/** The votes of one voxel: how many, and the sum of the voters' distances to its centre. */
struct Tally
{
  vtkIdType Voxel;
  vtkIdType Votes;
  double Distance;
};

/** The key of a ray that votes for no voxel. */
constexpr vtkTypeUInt64 NoVote = std::numeric_limits<vtkTypeUInt64>::max();

/**
 * Each ray's vote as a key (where the maps hold the voxel << 32 | ray), NoVote
 * for none: no shared
 * writes, and sorting the keys groups the votes of a voxel in an order that does
 * not depend on the number of threads. Reports `progress`; stopped by the user, some
 * keys are left unset (the caller checks and gives up).
 */
std::vector<vtkTypeUInt64> FindVotes(
  const RayCasting& casting, const StageProgress& progress = StageProgress());

/**
 * The tallies of the voted voxels that this process holds, in voxel order, added
 * up over the processes (collective over `ranks`; each voted with its own rays,
 * and sends the tallies of the blocks it shares to the others that hold them).
 * Sorts `keys`; sums run over the voters in ray order, then over the processes in
 * rank order.
 */
std::vector<Tally> TallyVotes(
  const RayCasting& casting, std::vector<vtkTypeUInt64>& keys, const Ranks& ranks);

/**
 * The maps of the vote, held as casting.Layout holds the counts (NumberOfValues
 * each, 0 where nothing voted): confidence = votes / count, radius = the voters'
 * mean distance.
 */
void VoteMaps(
  const RayCasting& casting, const std::vector<Tally>& tallies, float* confidence, float* radius);

} // namespace centerlinevote

#endif
