// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * Steps 1 and 2 of the graph (vtkGeodesicCenterlineGraph): the voxels of
 * confidence at least the threshold, and their dilation by a ball, kept sparse
 * (the set is thin: the tubes' axes), with each voxel's neighbours in the set and
 * the values of the maps there, for the steps that follow.
 */
#ifndef CenterlineVoteConfidentSet_h
#define CenterlineVoteConfidentSet_h

#include "Private/Rays/VoxelGrid.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

class vtkDataArray;

namespace centerlinevote
{
class Ranks;

namespace graph
{

/** The maps of an image of vtkAccumulationConfidence, and where they hold each voxel. */
struct Maps
{
  VoxelGrid Grid;
  VoxelLayout Layout;
  vtkDataArray* Accumulation = nullptr;
  vtkDataArray* Confidence = nullptr;
  vtkDataArray* Radius = nullptr;

  /** The value of `map` at voxel v (0 where a grid held in blocks holds nothing). */
  double Value(vtkDataArray* map, vtkIdType v) const;
};

/**
 * The 26 neighbours of a voxel, as offsets (x, y, z): the 6 that share a face first
 * (2 a + side: along axis a, side 0 down, 1 up), then the others, z slowest.
 */
struct NeighbourOffsets
{
  int Offset[26][3] = {};
  constexpr NeighbourOffsets()
  {
    int n = 0;
    for (int a = 0; a < 3; ++a)
    {
      for (int side = -1; side <= 1; side += 2)
      {
        this->Offset[n][a] = side;
        ++n;
      }
    }
    for (int z = -1; z <= 1; ++z)
      for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x)
        {
          if ((x != 0) + (y != 0) + (z != 0) > 1)
          {
            this->Offset[n][0] = x;
            this->Offset[n][1] = y;
            this->Offset[n][2] = z;
            ++n;
          }
        }
  }
};
inline constexpr NeighbourOffsets Neighbours26;

/**
 * A sparse set of voxels of a grid. Its neighbours are found through its rows (its
 * voxels of one y and z, consecutive in the sorted ids): a voxel's row, a row's 8
 * neighbouring rows, and a search in the row there (a few voxels); about 10 bytes
 * a voxel, where a table of the 26 neighbours' places was 104 (the set's largest
 * part, and the graph stage's peak on a neuron).
 */
struct VoxelSet
{
  std::vector<vtkIdType> Voxels;                        // sorted voxel ids
  std::vector<char> Confident;                          // 1 for the voxels that were confident
  std::vector<double> Accumulation, Confidence, Radius; // the maps' values at each voxel

  size_t GetNumberOfVoxels() const { return this->Voxels.size(); }
  /** The place of voxel v in the set, or -1. */
  int32_t Find(vtkIdType v) const
  {
    auto it = std::lower_bound(this->Voxels.begin(), this->Voxels.end(), v);
    return it == this->Voxels.end() || *it != v ? -1
                                                : static_cast<int32_t>(it - this->Voxels.begin());
  }
  /** Index the rows of Voxels (sorted ids of `grid`'s voxels), for Neighbour. */
  void IndexRows(const VoxelGrid& grid);
  /**
   * The place of the k-th neighbour (Neighbours26) of the voxel at place i, or -1
   * where that voxel is not in the set or not in the grid. (After IndexRows.)
   */
  int32_t Neighbour(int32_t i, int k) const
  {
    const int* o = Neighbours26.Offset[k];
    const vtkIdType v = this->Voxels[i];
    if (o[1] == 0 && o[2] == 0)
    {
      // Along x, in the same row: next to it in the set, if there (the ids are
      // sorted and distinct; off the grid in x, the id is in another row).
      const int32_t j = i + o[0];
      return j >= 0 && static_cast<size_t>(j) < this->Voxels.size() &&
          this->Voxels[j] == v + o[0] && this->RowOf[j] == this->RowOf[i]
        ? j
        : -1;
    }
    const int32_t row =
      this->RowNeighbours[8 * static_cast<size_t>(this->RowOf[i]) + RowSlot(o[1], o[2])];
    if (row < 0)
    {
      return -1;
    }
    // (Off the grid in x, the id is in another row: not found in this one.)
    const vtkIdType w = v + o[0] + this->Nx * o[1] + this->Nxy * o[2];
    const auto first = this->Voxels.begin() + this->RowStarts[row];
    const auto last = this->Voxels.begin() + this->RowStarts[row + 1];
    const auto it = std::lower_bound(first, last, w);
    return it == last || *it != w ? -1 : static_cast<int32_t>(it - this->Voxels.begin());
  }

  /**
   * visit(j) for the place j of each of the 26 neighbours of the voxel at place i
   * that is in the set, row by row (not in Neighbours26's order): a search a row
   * instead of one a neighbour. (After IndexRows.)
   */
  template <typename Visit>
  void ForEachNeighbour(int32_t i, Visit&& visit) const
  {
    const vtkIdType v = this->Voxels[i];
    const vtkIdType x = v % this->Nx;
    const int32_t own = this->RowOf[i];
    for (int slot = 0; slot < 9; ++slot) // (dy, dz): slot = (dy + 1) + 3 (dz + 1)
    {
      const int dy = slot % 3 - 1, dz = slot / 3 - 1;
      const int32_t row =
        slot == 4 ? own : this->RowNeighbours[8 * static_cast<size_t>(own) + RowSlot(dy, dz)];
      if (row < 0)
      {
        continue;
      }
      // The row's voxels from x - 1 to x + 1, those in the grid.
      const vtkIdType at = v + this->Nx * dy + this->Nxy * dz;
      const vtkIdType lo = x > 0 ? at - 1 : at, hi = x + 1 < this->Nx ? at + 1 : at;
      const auto last = this->Voxels.begin() + this->RowStarts[row + 1];
      for (auto it = std::lower_bound(this->Voxels.begin() + this->RowStarts[row], last, lo);
           it != last && *it <= hi; ++it)
      {
        if (*it != v)
        {
          visit(static_cast<int32_t>(it - this->Voxels.begin()));
        }
      }
    }
  }

private:
  // The place among a row's 8 neighbours of the row at (y + dy, z + dz).
  static int RowSlot(int dy, int dz)
  {
    const int slot = (dy + 1) + 3 * (dz + 1); // 0 to 8, 4 being the row itself
    return slot < 4 ? slot : slot - 1;
  }
  std::vector<int32_t> RowOf;         // per voxel: its row
  std::vector<int32_t> RowStarts;     // per row: the place of its first voxel; then the end
  std::vector<int32_t> RowNeighbours; // 8 per row: the rows at y +-1 and z +-1, or -1
  vtkIdType Nx = 0, Nxy = 0;
};

/** Step 1: the voxels of confidence at least `threshold` (and above 0: voted), sorted. */
std::vector<vtkIdType> ThresholdConfidence(const Maps& maps, double threshold);

/**
 * Step 2: the `confident` voxels dilated by a ball of `radius` voxels (at least 1),
 * with neighbours and map values. False, with `error` set, when the set would have
 * too many voxels to number with 32 bits.
 */
bool Dilate(const std::vector<vtkIdType>& confident, const Maps& maps, double radius, VoxelSet& set,
  std::string& error);

/**
 * With several processes, each holding the blocks of the maps its own rays cross:
 * the maps' values on `set` (the same set on every process) from the processes
 * that hold each voxel (where a process does not hold one its values are 0;
 * where it does they are all rays': the largest is the value). Sent as the maps
 * hold them (32-bit counts, floats: exact). Collective.
 */
void ShareValues(VoxelSet& set, const Ranks& ranks);

} // namespace graph
} // namespace centerlinevote

#endif
