// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * The voxel grid the rays are walked on, and where the maps hold its voxels:
 * whole, or in blocks of 4^3 where rays go.
 */
#ifndef CenterlineVoteVoxelGrid_h
#define CenterlineVoteVoxelGrid_h

#include "vtkType.h"

#include <cmath>

#include <vector>

namespace centerlinevote
{

/** An axis-aligned voxel grid: voxel (i, j, k) is centred on Origin + (i, j, k) Spacing. */
struct VoxelGrid
{
  double Origin[3] = { 0, 0, 0 };
  double Spacing = 1;
  int Dimensions[3] = { 0, 0, 0 };

  vtkIdType GetNumberOfVoxels() const
  {
    return static_cast<vtkIdType>(this->Dimensions[0]) * this->Dimensions[1] * this->Dimensions[2];
  }
  /** The voxel whose cell holds x (ijk), and whether it is in the grid. */
  bool VoxelOf(const double x[3], int ijk[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      ijk[a] = static_cast<int>(std::floor((x[a] - this->Origin[a]) / this->Spacing + 0.5));
    }
    return this->Contains(ijk[0], ijk[1], ijk[2]);
  }
  /** Whether (i, j, k) is a voxel of the grid. */
  bool Contains(int i, int j, int k) const
  {
    return i >= 0 && j >= 0 && k >= 0 && i < this->Dimensions[0] && j < this->Dimensions[1] &&
      k < this->Dimensions[2];
  }
  /** The id of voxel (i, j, k): i + nx (j + ny k). */
  vtkIdType Id(int i, int j, int k) const
  {
    const vtkIdType nx = this->Dimensions[0];
    return i + nx * j + nx * this->Dimensions[1] * k;
  }
  /** The (i, j, k) of voxel v. */
  void Coordinates(vtkIdType v, int c[3]) const
  {
    const vtkIdType nx = this->Dimensions[0], ny = this->Dimensions[1];
    c[0] = static_cast<int>(v % nx);
    c[1] = static_cast<int>((v / nx) % ny);
    c[2] = static_cast<int>(v / (nx * ny));
  }
  /** The centre of voxel v, in world units. */
  void Centre(vtkIdType v, double x[3]) const
  {
    int c[3];
    this->Coordinates(v, c);
    for (int a = 0; a < 3; ++a)
    {
      x[a] = this->Origin[a] + c[a] * this->Spacing;
    }
  }
};

/**
 * Where the maps of a grid (counts, confidence, radius) keep the value of voxel v:
 * at v, for a grid held whole; or, for a grid too large for that, in blocks of
 * 4^3 voxels, only those some ray counts in (a tube network touches a small share
 * of its bounding box), at slot * 64 + the voxel's place in its block. The
 * blocks' slots are found in two steps, so that a grid of many blocks (a neuron's
 * thin neurites over a wide box) costs what its held blocks need: a table with an
 * entry per page of 16^3 blocks, and the slots of the pages that hold a block.
 * (A neurite a few voxels across fills few of a large block's voxels: blocks of 8^3
 * held a neuron's maps in 7.5 million voxels, 5.5 million in blocks of 4^3, the
 * process 8% smaller at its peak in the same time; blocks of 16^3, 15% more than 8^3.
 * Pages of 16^3 blocks, 64^3 voxels: that neuron's grid of 2.6e9 voxels has a table
 * of 10 773 pages and 187 pages held, 3 MB of slots; pages of 32^3 blocks, 8.8 MB.)
 */
struct VoxelLayout
{
  static constexpr int Shift = 2; // blocks of 2^2 = 4 voxels a side
  static constexpr int BlockEdge = 1 << Shift;
  static constexpr vtkIdType BlockVoxels = vtkIdType(1) << (3 * Shift);
  static constexpr int PageShift = 4; // pages of 2^4 = 16 blocks a side
  static constexpr vtkIdType PageBlocks = vtkIdType(1) << (3 * PageShift);

  bool InBlocks = false;
  int Dimensions[3] = { 0, 0, 0 };      // the grid's
  int BlockDimensions[3] = { 0, 0, 0 }; // blocks a side
  int PageDimensions[3] = { 0, 0, 0 };  // pages a side
  std::vector<vtkTypeInt32> PageOf;     // per page: its place among the held pages, or -1
  std::vector<vtkTypeInt32> Slot;       // per held page, PageBlocks slots: -1 where not held
  std::vector<vtkIdType> BlockOfSlot;   // per slot: its block, in increasing order
  vtkIdType NumberOfValues = 0;         // held: voxels (whole) or slots x BlockVoxels

  /** The whole grid. */
  void Whole(const VoxelGrid& grid);
  /** Blocks of `grid`, none held yet: enough for BlockOf and PageOfBlock. */
  void Shape(const VoxelGrid& grid);
  /** The number of blocks that cover `grid` (as a double: it may be huge). */
  static double CountBlocks(const VoxelGrid& grid);
  /** The number of pages of blocks that cover `grid` (the size of the first table). */
  static double CountPages(const VoxelGrid& grid);
  /**
   * Blocks listed by `blockOfSlot` (increasing block ids, as MarkBlocks finds them
   * or an image's field data stores them); false when the list is not that.
   */
  bool Blocks(const VoxelGrid& grid, const vtkIdType* blockOfSlot, vtkIdType slots);
  /**
   * Held in blocks: drop the blocks whose `values` (as held, NumberOfValues of them)
   * are all 0, the others' moved down in place, in the same order. Returns the
   * values now held (the first of `values`). A whole grid is left as it is.
   */
  vtkIdType DropEmptyBlocks(const VoxelGrid& grid, vtkTypeUInt32* values);

  vtkIdType BlockOf(int i, int j, int k) const
  {
    return (i >> Shift) +
      this->BlockDimensions[0] *
      ((j >> Shift) + static_cast<vtkIdType>(this->BlockDimensions[1]) * (k >> Shift));
  }
  /** The page of the block (bi, bj, bk), and the block's place in it. */
  vtkIdType PageOfBlock(int bi, int bj, int bk, int& place) const
  {
    constexpr int m = (1 << PageShift) - 1;
    place = (bi & m) + ((bj & m) << PageShift) + ((bk & m) << (2 * PageShift));
    return (bi >> PageShift) +
      this->PageDimensions[0] *
      ((bj >> PageShift) + static_cast<vtkIdType>(this->PageDimensions[1]) * (bk >> PageShift));
  }
  /** Where voxel v = (i, j, k) is held, or -1 (not held: its value is 0). */
  vtkIdType Index(vtkIdType v, int i, int j, int k) const
  {
    if (!this->InBlocks)
    {
      return v;
    }
    int place;
    const vtkTypeInt32 page =
      this->PageOf[this->PageOfBlock(i >> Shift, j >> Shift, k >> Shift, place)];
    if (page < 0)
    {
      return -1;
    }
    const vtkTypeInt32 slot = this->Slot[static_cast<vtkIdType>(page) * PageBlocks + place];
    constexpr int m = (1 << Shift) - 1;
    return slot < 0 ? -1
                    : (static_cast<vtkIdType>(slot) << (3 * Shift)) + (i & m) + ((j & m) << Shift) +
        ((k & m) << (2 * Shift));
  }
  vtkIdType Index(vtkIdType v) const
  {
    const vtkIdType nx = this->Dimensions[0], ny = this->Dimensions[1];
    return this->Index(v, static_cast<int>(v % nx), static_cast<int>((v / nx) % ny),
      static_cast<int>(v / (nx * ny)));
  }
  /** The voxel held at `index`, or -1 when that place of a block is outside the grid. */
  vtkIdType VoxelAt(vtkIdType index) const;
};

/**
 * The grid over `bounds` padded by `padding` on every side (rays of that length
 * stay inside). Returns the number of voxels it would have as a double, so that a
 * caller can refuse a grid too large to index before building it.
 */
double PlanVoxelGrid(const double bounds[6], double spacing, double padding, VoxelGrid& grid);

} // namespace centerlinevote

#endif
