// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Rays/Counts.h"

#include "Private/Rays/RayWalk.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <memory>
#include <utility>

namespace centerlinevote
{
namespace
{
static_assert(sizeof(std::atomic<vtkTypeUInt32>) == sizeof(vtkTypeUInt32) &&
    std::atomic<vtkTypeUInt32>::is_always_lock_free,
  "the accumulation is counted with lock-free atomics in place");

// Walks sample s's ray along its normal, against it, or both ways when
// `alongNormal` is null (1 per sample: along, 0: against); `length` unless the
// samples have their own lengths.
template <typename Visitor>
void WalkSample(const VoxelGrid& grid, const RaySamples& samples, double length,
  const std::vector<char>* alongNormal, vtkIdType s, Visitor&& visit)
{
  const float* n = &samples.Normals[3 * s];
  const double* o = &samples.Origins[3 * s];
  if (!alongNormal || (*alongNormal)[s])
  {
    WalkRay(grid, o, n, samples.Length(s, true, length), visit);
  }
  if (!alongNormal || !(*alongNormal)[s])
  {
    const float against[3] = { -n[0], -n[1], -n[2] };
    WalkRay(grid, o, against, samples.Length(s, false, length), visit);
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
// Where both meet the same largest count (a thin tube, its rays long for its
// radius), a surface keeps the convention of meshes, its faces' winding outward;
// a point cloud's normals have no such convention (estimated ones point either
// way, and a scan's own often do: those of bench/accuracy's noisy clouds point
// out of the tube for 58% of the points), so there the ray that meets more
// counts in all goes in, a choice from the ray's line, not its normal's sign: a
// bare cloud casts the rays of the same cloud with its normals.
struct ChooseFunctor
{
  const VoxelGrid& Grid;
  const VoxelLayout& Layout;
  const RaySamples& Samples;
  const double Length;
  const std::atomic<vtkTypeUInt32>* Counts;
  std::vector<char>& AlongNormal;

  /** The largest count on the ray, and the sum of its counts. */
  std::pair<vtkTypeUInt32, vtkTypeUInt64> CountsOnRay(
    const double* o, const float* d, double length) const
  {
    vtkTypeUInt32 best = 0;
    vtkTypeUInt64 sum = 0;
    WalkRay(this->Grid, o, d, length,
      [&](vtkIdType v, int i, int j, int k)
      {
        const vtkIdType at = this->Layout.Index(v, i, j, k);
        const vtkTypeUInt32 c = at < 0 ? 0u : this->Counts[at].load(std::memory_order_relaxed);
        best = std::max(best, c);
        sum += c;
        return true;
      });
    return { best, sum };
  }

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    const bool winding = !this->Samples.FromPointCloud;
    for (vtkIdType s = begin; s < end; ++s)
    {
      const float* n = &this->Samples.Normals[3 * s];
      const float against[3] = { -n[0], -n[1], -n[2] };
      const double* o = &this->Samples.Origins[3 * s];
      const auto along = this->CountsOnRay(o, n, this->Samples.Length(s, true, this->Length));
      const auto back = this->CountsOnRay(o, against, this->Samples.Length(s, false, this->Length));
      if (along.first != back.first)
      {
        this->AlongNormal[s] = along.first > back.first;
      }
      else
      {
        this->AlongNormal[s] = !winding && along.second > back.second;
      }
    }
  }
};

// For a grid held in blocks: the marks of the blocks rays cross, a byte per block
// of the pages they reach. A page is made by the first ray to reach it (a copy
// made at the same time by another thread is dropped); stores of 1 commute: the
// same marks for any threads.
class BlockMarks
{
public:
  BlockMarks(const VoxelLayout& shape, size_t pages, vtkIdType maximum)
    : Maximum(maximum)
    , Shape(shape)
    , Pages(new std::atomic<std::atomic<vtkTypeUInt8>*>[pages])
    , Count(pages)
  {
    for (size_t p = 0; p < pages; ++p)
    {
      this->Pages[p].store(nullptr, std::memory_order_relaxed);
    }
  }
  ~BlockMarks()
  {
    for (size_t p = 0; p < this->Count; ++p)
    {
      delete[] this->Pages[p].load(std::memory_order_relaxed);
    }
  }
  BlockMarks(const BlockMarks&) = delete;
  BlockMarks& operator=(const BlockMarks&) = delete;

  void Mark(int bi, int bj, int bk) const
  {
    int place;
    std::atomic<std::atomic<vtkTypeUInt8>*>& slot =
      this->Pages[this->Shape.PageOfBlock(bi, bj, bk, place)];
    std::atomic<vtkTypeUInt8>* page = slot.load(std::memory_order_acquire);
    if (!page)
    {
      auto* fresh = new std::atomic<vtkTypeUInt8>[VoxelLayout::PageBlocks];
      for (vtkIdType b = 0; b < VoxelLayout::PageBlocks; ++b)
      {
        fresh[b].store(0, std::memory_order_relaxed);
      }
      if (slot.compare_exchange_strong(page, fresh, std::memory_order_acq_rel))
      {
        page = fresh;
      }
      else
      {
        delete[] fresh; // another thread made it first: `page` is its
      }
    }
    if (page[place].exchange(1, std::memory_order_relaxed) == 0)
    {
      this->Marked.fetch_add(1, std::memory_order_relaxed);
    }
  }
  /** More than the maximum are marked. */
  bool Full() const { return this->Marked.load(std::memory_order_relaxed) > this->Maximum; }

  /** The marked blocks' ids, in increasing order. */
  std::vector<vtkIdType> List() const
  {
    constexpr int m = (1 << VoxelLayout::PageShift) - 1;
    const vtkIdType px = this->Shape.PageDimensions[0], py = this->Shape.PageDimensions[1];
    std::vector<vtkIdType> blocks;
    for (size_t p = 0; p < this->Count; ++p)
    {
      const std::atomic<vtkTypeUInt8>* page = this->Pages[p].load(std::memory_order_acquire);
      if (!page)
      {
        continue;
      }
      const vtkIdType pi = static_cast<vtkIdType>(p) % px;
      const vtkIdType pj = (static_cast<vtkIdType>(p) / px) % py;
      const vtkIdType pk = static_cast<vtkIdType>(p) / (px * py);
      for (int place = 0; place < VoxelLayout::PageBlocks; ++place)
      {
        if (page[place].load(std::memory_order_relaxed))
        {
          const vtkIdType bi = (pi << VoxelLayout::PageShift) + (place & m);
          const vtkIdType bj =
            (pj << VoxelLayout::PageShift) + ((place >> VoxelLayout::PageShift) & m);
          const vtkIdType bk =
            (pk << VoxelLayout::PageShift) + (place >> (2 * VoxelLayout::PageShift));
          blocks.push_back(bi +
            this->Shape.BlockDimensions[0] *
              (bj + static_cast<vtkIdType>(this->Shape.BlockDimensions[1]) * bk));
        }
      }
    }
    std::sort(blocks.begin(), blocks.end());
    return blocks;
  }

private:
  const vtkIdType Maximum;
  mutable std::atomic<vtkIdType> Marked{ 0 };
  const VoxelLayout& Shape;
  std::unique_ptr<std::atomic<std::atomic<vtkTypeUInt8>*>[]> Pages;
  size_t Count;
};

// Marks the blocks the rays cross (both ways unless the orientation is given).
struct MarkFunctor
{
  const VoxelGrid& Grid;
  const VoxelLayout& Layout; // its block dimensions
  const RaySamples& Samples;
  const double Length;
  const std::vector<char>* AlongNormal; // null: both ways
  const BlockMarks& Marks;
  std::atomic<vtkIdType>& Walked;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    constexpr int Shift = VoxelLayout::Shift;
    for (vtkIdType s = begin; s < end && !this->Marks.Full(); ++s)
    {
      this->Walked.fetch_add(1, std::memory_order_relaxed);
      vtkIdType last = -1; // consecutive voxels are mostly in one block
      WalkSample(this->Grid, this->Samples, this->Length, this->AlongNormal, s,
        [&](vtkIdType, int i, int j, int k)
        {
          const vtkIdType b = this->Layout.BlockOf(i, j, k);
          if (b != last)
          {
            this->Marks.Mark(i >> Shift, j >> Shift, k >> Shift);
            last = b;
          }
          return true;
        });
    }
  }
};

} // namespace

bool MarkBlocks(const VoxelGrid& grid, const VoxelLayout& shape, const RaySamples& samples,
  double length, const std::vector<char>* alongNormal, vtkIdType maximumBlocks,
  std::vector<vtkIdType>& blocks, const StageProgress& progress, vtkIdType* walked)
{
  std::atomic<vtkIdType> samplesWalked{ 0 };
  const BlockMarks marks(shape, static_cast<size_t>(VoxelLayout::CountPages(grid)), maximumBlocks);
  const bool done = ForInBatches(samples.GetNumberOfSamples(),
    MarkFunctor{ grid, shape, samples, length, alongNormal, marks, samplesWalked }, progress);
  blocks = marks.List();
  if (walked)
  {
    *walked = samplesWalked.load();
  }
  return done;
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
