// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Rays/VoxelGrid.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace centerlinevote
{

double PlanVoxelGrid(const double bounds[6], double spacing, double padding, VoxelGrid& grid)
{
  grid.Spacing = spacing;
  double voxels = 1;
  for (int a = 0; a < 3; ++a)
  {
    const double lo = bounds[2 * a] - padding;
    const double hi = bounds[2 * a + 1] + padding;
    // One voxel more than the span so that both padded ends have a centre.
    const double n = std::floor((hi - lo) / spacing) + 2;
    grid.Origin[a] = lo;
    grid.Dimensions[a] = n < std::numeric_limits<int>::max() ? static_cast<int>(n) : 0;
    voxels *= n;
  }
  return voxels;
}

void VoxelLayout::Whole(const VoxelGrid& grid)
{
  *this = VoxelLayout();
  std::copy(grid.Dimensions, grid.Dimensions + 3, this->Dimensions);
  this->NumberOfValues = grid.GetNumberOfVoxels();
}

double VoxelLayout::CountBlocks(const VoxelGrid& grid)
{
  double blocks = 1;
  for (int a = 0; a < 3; ++a)
  {
    blocks *= std::ceil(grid.Dimensions[a] / static_cast<double>(1 << Shift));
  }
  return blocks;
}

double VoxelLayout::CountPages(const VoxelGrid& grid)
{
  double pages = 1;
  for (int a = 0; a < 3; ++a)
  {
    pages *= std::ceil(grid.Dimensions[a] / static_cast<double>(1 << (Shift + PageShift)));
  }
  return pages;
}

void VoxelLayout::Shape(const VoxelGrid& grid)
{
  *this = VoxelLayout();
  this->InBlocks = true;
  std::copy(grid.Dimensions, grid.Dimensions + 3, this->Dimensions);
  for (int a = 0; a < 3; ++a)
  {
    this->BlockDimensions[a] = (grid.Dimensions[a] + (1 << Shift) - 1) >> Shift;
    this->PageDimensions[a] = (this->BlockDimensions[a] + (1 << PageShift) - 1) >> PageShift;
  }
}

bool VoxelLayout::Blocks(const VoxelGrid& grid, const vtkIdType* blockOfSlot, vtkIdType slots)
{
  this->Shape(grid);
  const vtkIdType blocks = static_cast<vtkIdType>(CountBlocks(grid));
  this->PageOf.assign(static_cast<size_t>(CountPages(grid)), -1);
  this->BlockOfSlot.assign(blockOfSlot, blockOfSlot + slots);
  const vtkIdType nx = this->BlockDimensions[0], ny = this->BlockDimensions[1];
  for (vtkIdType s = 0; s < slots; ++s)
  {
    const vtkIdType b = blockOfSlot[s];
    if (b < 0 || b >= blocks || (s > 0 && b <= blockOfSlot[s - 1]) ||
      s >= std::numeric_limits<vtkTypeInt32>::max())
    {
      return false;
    }
    int place;
    const vtkIdType page = this->PageOfBlock(static_cast<int>(b % nx),
      static_cast<int>((b / nx) % ny), static_cast<int>(b / (nx * ny)), place);
    if (this->PageOf[page] < 0)
    {
      this->PageOf[page] = static_cast<vtkTypeInt32>(this->Slot.size() / PageBlocks);
      this->Slot.resize(this->Slot.size() + PageBlocks, -1);
    }
    this->Slot[static_cast<vtkIdType>(this->PageOf[page]) * PageBlocks + place] =
      static_cast<vtkTypeInt32>(s);
  }
  this->NumberOfValues = slots * BlockVoxels;
  return true;
}

vtkIdType VoxelLayout::DropEmptyBlocks(const VoxelGrid& grid, vtkTypeUInt32* values)
{
  if (!this->InBlocks)
  {
    return this->NumberOfValues;
  }
  const vtkIdType slots = static_cast<vtkIdType>(this->BlockOfSlot.size());
  std::vector<char> counted(slots, 0);
  vtkSMPTools::For(0, slots,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType s = begin; s < end; ++s)
      {
        const vtkTypeUInt32* first = values + s * BlockVoxels;
        counted[s] =
          std::any_of(first, first + BlockVoxels, [](vtkTypeUInt32 c) { return c != 0; });
      }
    });
  std::vector<vtkIdType> kept;
  kept.reserve(slots);
  for (vtkIdType s = 0; s < slots; ++s)
  {
    if (counted[s])
    {
      const vtkIdType to = static_cast<vtkIdType>(kept.size());
      if (to != s) // (to < s: the ranges do not overlap)
      {
        std::copy(
          values + s * BlockVoxels, values + (s + 1) * BlockVoxels, values + to * BlockVoxels);
      }
      kept.push_back(this->BlockOfSlot[s]);
    }
  }
  if (static_cast<vtkIdType>(kept.size()) < slots)
  {
    this->Blocks(grid, kept.data(), static_cast<vtkIdType>(kept.size())); // (a subset: valid)
  }
  return this->NumberOfValues;
}

vtkIdType VoxelLayout::VoxelAt(vtkIdType index) const
{
  if (!this->InBlocks)
  {
    return index;
  }
  const vtkIdType block = this->BlockOfSlot[index >> (3 * Shift)];
  constexpr int m = (1 << Shift) - 1;
  const vtkIdType bx = block % this->BlockDimensions[0];
  const vtkIdType by = (block / this->BlockDimensions[0]) % this->BlockDimensions[1];
  const vtkIdType bz =
    block / (static_cast<vtkIdType>(this->BlockDimensions[0]) * this->BlockDimensions[1]);
  const vtkIdType i = (bx << Shift) + (index & m);
  const vtkIdType j = (by << Shift) + ((index >> Shift) & m);
  const vtkIdType k = (bz << Shift) + ((index >> (2 * Shift)) & m);
  if (i >= this->Dimensions[0] || j >= this->Dimensions[1] || k >= this->Dimensions[2])
  {
    return -1;
  }
  return i + this->Dimensions[0] * (j + static_cast<vtkIdType>(this->Dimensions[1]) * k);
}

} // namespace centerlinevote
