// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Rays/Votes.h"

#include "Private/Pipeline/Ranks.h"
#include "Private/Rays/RayCasting.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>

namespace centerlinevote
{
namespace
{

// Each ray finds the voxel of largest accumulation on it and writes its vote as a key (where the
// maps hold that voxel << 32 | ray: the maps hold fewer than 2^32 values, whatever the grid): no
// shared writes, and sorting the keys groups the votes of a voxel in an order that does not depend
// on the number of threads.
struct FindVotesFunctor
{
  const RayCasting& Casting;
  std::vector<vtkTypeUInt64>& Keys;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    thread_local std::vector<vtkIdType> visited;
    for (vtkIdType s = begin; s < end; ++s)
    {
      const vtkIdType winner = this->Casting.Vote(s, visited);
      const vtkIdType at = winner >= 0 ? this->Casting.Layout.Index(winner) : -1;
      this->Keys[s] =
        at >= 0 ? (static_cast<vtkTypeUInt64>(at) << 32) | static_cast<vtkTypeUInt64>(s) : NoVote;
    }
  }
};

// Turns each run of keys of one voxel (sorted keys: runs start where the voxel
// changes) into its tally; sums run over the voters in ray order. In voxel order.
std::vector<Tally> TallyKeys(const VoxelGrid& grid, const VoxelLayout& layout,
  const RaySamples& samples, const std::vector<vtkTypeUInt64>& keys)
{
  const vtkIdType n =
    static_cast<vtkIdType>(std::lower_bound(keys.begin(), keys.end(), NoVote) - keys.begin());
  std::vector<vtkIdType> starts;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (i == 0 || (keys[i - 1] >> 32) != (keys[i] >> 32))
    {
      starts.push_back(i);
    }
  }
  starts.push_back(n);
  std::vector<Tally> tallies(starts.size() - 1);
  vtkSMPTools::For(0, static_cast<vtkIdType>(tallies.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType r = begin; r < end; ++r)
      {
        const vtkIdType v = layout.VoxelAt(static_cast<vtkIdType>(keys[starts[r]] >> 32));
        double c[3];
        grid.Centre(v, c);
        double sum = 0;
        for (vtkIdType j = starts[r]; j < starts[r + 1]; ++j)
        {
          const std::array<double, 3> o =
            samples.Origins.Point(static_cast<vtkIdType>(keys[j] & 0xffffffffu));
          sum += std::sqrt((c[0] - o[0]) * (c[0] - o[0]) + (c[1] - o[1]) * (c[1] - o[1]) +
            (c[2] - o[2]) * (c[2] - o[2]));
        }
        tallies[r] = { v, starts[r + 1] - starts[r], sum };
      }
    });
  if (layout.InBlocks) // in block order: voxel order is what the callers expect
  {
    std::sort(tallies.begin(), tallies.end(),
      [](const Tally& a, const Tally& b) { return a.Voxel < b.Voxel; });
  }
  return tallies;
}

// The tallies of the voxels this process holds, added up over the processes
// that voted for them (each with its own rays), in rank order. A voted voxel is
// in a block of its voters' processes (a ray crosses the voxel it votes for):
// each process sends the tallies of the blocks it shares to the other processes
// that hold them, and only those.
std::vector<Tally> MergeTallies(const std::vector<Tally>& mine, const VoxelGrid& grid,
  const VoxelLayout& layout, const Ranks& ranks)
{
  if (!ranks.Parallel())
  {
    return mine;
  }
  const std::vector<vtkIdType>& blocks = layout.BlockOfSlot; // (in blocks under MPI)
  std::vector<vtkIdType> blockOf(mine.size());
  for (size_t t = 0; t < mine.size(); ++t)
  {
    int c[3];
    grid.Coordinates(mine[t].Voxel, c);
    blockOf[t] = layout.BlockOf(c[0], c[1], c[2]);
  }
  std::vector<std::vector<Tally>> byRank(static_cast<size_t>(ranks.Count()));
  byRank[ranks.Rank()] = mine;
  ranks.ExchangeShared(
    blocks,
    [&](int, const std::vector<vtkIdType>& places)
    {
      std::vector<vtkIdType> shared(places.size());
      for (size_t k = 0; k < places.size(); ++k)
      {
        shared[k] = blocks[places[k]]; // sorted, as `blocks`
      }
      std::vector<double> out;
      for (size_t t = 0; t < mine.size(); ++t)
      {
        if (std::binary_search(shared.begin(), shared.end(), blockOf[t]))
        {
          out.insert(out.end(),
            { static_cast<double>(mine[t].Voxel), static_cast<double>(mine[t].Votes),
              mine[t].Distance });
        }
      }
      return out;
    },
    [&](int q, const std::vector<double>& in)
    {
      std::vector<Tally>& theirs = byRank[q];
      theirs.resize(in.size() / 3);
      for (size_t k = 0; k < theirs.size(); ++k)
      {
        theirs[k] = { static_cast<vtkIdType>(in[3 * k]), static_cast<vtkIdType>(in[3 * k + 1]),
          in[3 * k + 2] };
      }
    });
  std::vector<Tally> tallies;
  for (const std::vector<Tally>& theirs : byRank)
  {
    tallies.insert(tallies.end(), theirs.begin(), theirs.end());
  }
  std::stable_sort(tallies.begin(), tallies.end(),
    [](const Tally& a, const Tally& b) { return a.Voxel < b.Voxel; });
  std::vector<Tally> merged;
  for (const Tally& t : tallies)
  {
    if (!merged.empty() && merged.back().Voxel == t.Voxel)
    {
      merged.back().Votes += t.Votes;
      merged.back().Distance += t.Distance;
    }
    else
    {
      merged.push_back(t);
    }
  }
  return merged;
}

} // namespace

std::vector<vtkTypeUInt64> FindVotes(const RayCasting& casting, const StageProgress& progress)
{
  std::vector<vtkTypeUInt64> keys(casting.Samples.GetNumberOfSamples());
  ForInBatches(static_cast<vtkIdType>(keys.size()), FindVotesFunctor{ casting, keys }, progress);
  return keys;
}

std::vector<Tally> TallyVotes(
  const RayCasting& casting, std::vector<vtkTypeUInt64>& keys, const Ranks& ranks)
{
  vtkSMPTools::Sort(keys.begin(), keys.end());
  return MergeTallies(TallyKeys(casting.Grid, casting.Layout, casting.Samples, keys), casting.Grid,
    casting.Layout, ranks);
}

void VoteMaps(
  const RayCasting& casting, const std::vector<Tally>& tallies, float* confidence, float* radius)
{
  const VoxelLayout& layout = casting.Layout;
  std::fill(confidence, confidence + layout.NumberOfValues, 0.f);
  std::fill(radius, radius + layout.NumberOfValues, 0.f);
  vtkSMPTools::For(0, static_cast<vtkIdType>(tallies.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType k = begin; k < end; ++k)
      {
        const Tally& t = tallies[k];
        const vtkIdType at = layout.Index(t.Voxel); // held: a ray voted there, it crossed it
        confidence[at] = static_cast<float>(static_cast<double>(t.Votes) / casting.Counts[at]);
        radius[at] = static_cast<float>(t.Distance / t.Votes);
      }
    });
}

} // namespace centerlinevote
