// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Rays/Counts.h"

#include "Private/Rays/RayWalk.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>

namespace centerlinevote
{
namespace
{
static_assert(sizeof(std::atomic<vtkTypeUInt32>) == sizeof(vtkTypeUInt32) &&
    std::atomic<vtkTypeUInt32>::is_always_lock_free,
  "the accumulation is counted with lock-free atomics in place");

// Walks sample s's ray along its normal, against it, or both ways when
// `alongNormal` is null (1 per sample: along, 0: against).
template <typename Visitor>
void WalkSample(const VoxelGrid& grid, const RaySamples& samples, double length,
  const std::vector<char>* alongNormal, vtkIdType s, Visitor&& visit)
{
  const float* n = &samples.Normals[3 * s];
  const double* o = &samples.Origins[3 * s];
  if (!alongNormal || (*alongNormal)[s])
  {
    WalkRay(grid, o, n, length, visit);
  }
  if (!alongNormal || !(*alongNormal)[s])
  {
    const float against[3] = { -n[0], -n[1], -n[2] };
    WalkRay(grid, o, against, length, visit);
  }
}

// Counts every ray once in each voxel it crosses. Increments commute, so the
// image is the same whatever the number of threads or the order of rays.
struct AccumulateFunctor
{
  const VoxelGrid& Grid;
  const VoxelLayout& Layout;
  const RaySamples& Samples;
  const double Length;
  // Per sample, 1 when the ray goes along the normal, 0 against it; null: both.
  const std::vector<char>* AlongNormal;
  std::atomic<vtkTypeUInt32>* Counts;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    auto count = [this](vtkIdType v, int i, int j, int k)
    {
      const vtkIdType at = this->Layout.Index(v, i, j, k);
      if (at >= 0) // always, once the blocks rays cross are held
      {
        this->Counts[at].fetch_add(1, std::memory_order_relaxed);
      }
      return true;
    };
    for (vtkIdType s = begin; s < end; ++s)
    {
      WalkSample(this->Grid, this->Samples, this->Length, this->AlongNormal, s, count);
    }
  }
};

// For the automatic orientation: a tube's rays converge inside it and diverge
// outside, so of a sample's two rays the inward one meets the larger count.
struct ChooseFunctor
{
  const VoxelGrid& Grid;
  const VoxelLayout& Layout;
  const RaySamples& Samples;
  const double Length;
  const std::atomic<vtkTypeUInt32>* Counts;
  std::vector<char>& AlongNormal;

  vtkTypeUInt32 MaximumOnRay(const double* o, const float* d) const
  {
    vtkTypeUInt32 best = 0;
    WalkRay(this->Grid, o, d, this->Length,
      [&](vtkIdType v, int i, int j, int k)
      {
        const vtkIdType at = this->Layout.Index(v, i, j, k);
        best = std::max(best, at < 0 ? 0u : this->Counts[at].load(std::memory_order_relaxed));
        return true;
      });
    return best;
  }

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType s = begin; s < end; ++s)
    {
      const float* n = &this->Samples.Normals[3 * s];
      const float against[3] = { -n[0], -n[1], -n[2] };
      const double* o = &this->Samples.Origins[3 * s];
      // A tie keeps the usual convention of meshes: normals point outward.
      this->AlongNormal[s] = this->MaximumOnRay(o, n) > this->MaximumOnRay(o, against);
    }
  }
};

// For a grid held in blocks: marks the blocks the rays cross (both ways unless
// the orientation is given). Stores of 1 commute: the same for any threads.
struct MarkFunctor
{
  const VoxelGrid& Grid;
  const VoxelLayout& Layout; // its block dimensions
  const RaySamples& Samples;
  const double Length;
  const std::vector<char>* AlongNormal; // null: both ways
  std::atomic<vtkTypeUInt32>* Touched;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType s = begin; s < end; ++s)
    {
      vtkIdType last = -1; // consecutive voxels are mostly in one block
      WalkSample(this->Grid, this->Samples, this->Length, this->AlongNormal, s,
        [&](vtkIdType, int i, int j, int k)
        {
          const vtkIdType b = this->Layout.BlockOf(i, j, k);
          if (b != last)
          {
            this->Touched[b].store(1, std::memory_order_relaxed);
            last = b;
          }
          return true;
        });
    }
  }
};

} // namespace

bool MarkBlocks(const VoxelGrid& grid, const VoxelLayout& shape, const RaySamples& samples,
  double length, const std::vector<char>* alongNormal, std::vector<vtkTypeUInt32>& touched,
  const StageProgress& progress)
{
  return ForInBatches(samples.GetNumberOfSamples(),
    MarkFunctor{ grid, shape, samples, length, alongNormal,
      reinterpret_cast<std::atomic<vtkTypeUInt32>*>(touched.data()) },
    progress);
}

bool AccumulateRays(const VoxelGrid& grid, const VoxelLayout& layout, const RaySamples& samples,
  double length, const std::vector<char>* alongNormal, vtkTypeUInt32* counts,
  const StageProgress& progress)
{
  return ForInBatches(samples.GetNumberOfSamples(),
    AccumulateFunctor{ grid, layout, samples, length, alongNormal,
      reinterpret_cast<std::atomic<vtkTypeUInt32>*>(counts) },
    progress);
}

bool ChooseDirections(const VoxelGrid& grid, const VoxelLayout& layout, const RaySamples& samples,
  double length, const vtkTypeUInt32* counts, std::vector<char>& alongNormal,
  const StageProgress& progress)
{
  return ForInBatches(samples.GetNumberOfSamples(),
    ChooseFunctor{ grid, layout, samples, length,
      reinterpret_cast<const std::atomic<vtkTypeUInt32>*>(counts), alongNormal },
    progress);
}

} // namespace centerlinevote
