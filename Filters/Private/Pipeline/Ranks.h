// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * The processes that run one pipeline together (ParaView's pvbatch or pvserver
 * under MPI, or a VTK script with a vtkMPIController), each with a piece of the
 * surface: what the filters agree on across them. Without a controller, or with
 * one process, every call is a no-op on this process's data.
 *
 * Every call is collective: all processes make the same calls in the same order
 * (so a filter never returns early on one process on its local data alone: it
 * first agrees with the others, with Any, Sum or FirstError).
 */
#ifndef CenterlineVoteRanks_h
#define CenterlineVoteRanks_h

#include "vtkType.h"

#include <functional>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataObject;
class vtkInformation;
class vtkMultiProcessController;
class vtkPolyData;

namespace centerlinevote
{

class Ranks
{
public:
  explicit Ranks(vtkMultiProcessController* controller);

  bool Parallel() const { return this->Size > 1; }
  int Rank() const { return this->Id; }
  int Count() const { return this->Size; }

  /** Element-wise sums over the processes, in place (integer sums are exact). */
  void Sum(vtkTypeUInt32* values, vtkIdType n) const;
  void Sum(double* values, vtkIdType n) const;
  vtkIdType Sum(vtkIdType value) const;
  double Sum(double value) const;
  /** Element-wise maxima over the processes, in place. */
  void Max(vtkTypeUInt32* values, vtkIdType n) const;
  void Max(float* values, vtkIdType n) const;
  /** Element-wise maxima over the processes, onto process `root` only (the others' are left). */
  void MaxOnto(vtkTypeUInt32* values, vtkIdType n, int root) const;
  void MaxOnto(float* values, vtkIdType n, int root) const;
  /**
   * The sums over the processes of maps held in blocks, each process holding its
   * own blocks: `blocks` (sorted) are this process's, block k's `perBlock` values
   * at values + k perBlock. Every process ends with, in each of its blocks, the
   * sum of the values of all the processes that hold that block (integer sums:
   * exact, in any order). Only the blocks two processes share pass between them,
   * pair by pair; the others stay where they are.
   */
  void SumShared(
    const std::vector<vtkIdType>& blocks, vtkTypeUInt32* values, vtkIdType perBlock) const;
  /**
   * Pair by pair with each other process that holds some of the same blocks
   * (`blocks` sorted, this process's): `send(q, places)` gives what to send to
   * process q, `places` being where in `blocks` are the blocks both hold (in
   * block order); `receive(q, values)` takes what q sent. In rank order of q.
   */
  void ExchangeShared(const std::vector<vtkIdType>& blocks,
    const std::function<std::vector<double>(int, const std::vector<vtkIdType>&)>& send,
    const std::function<void(int, const std::vector<double>&)>& receive) const;
  /** Element-wise bitwise or over the processes, in place. */
  void Or(vtkTypeUInt32* values, vtkIdType n) const;
  /** True on every process when `value` is true on some process. */
  bool Any(bool value) const;
  /** The first non-empty message of the processes (in rank order), on every process. */
  std::string FirstError(const std::string& mine) const;
  /** The bounds of all the pieces' points (min > max when no process has any). */
  void Bounds(vtkPolyData* piece, double bounds[6]) const;
  /** Every process's values, concatenated in rank order, on every process. */
  std::vector<double> Gather(const std::vector<double>& mine) const;
  /** The sorted ids of all the processes, without repeats, on every process (`ids` sorted). */
  void Union(std::vector<vtkIdType>& ids) const;
  /** How many distinct ids the processes have together (`ids` sorted). */
  vtkIdType CountDistinct(const std::vector<vtkIdType>& ids) const;

  /**
   * For RequestUpdateExtent: ask the input for this process's piece (with
   * several processes; otherwise the request is left as the pipeline made it).
   */
  void RequestPiece(vtkInformation* inputInfo) const;
  /**
   * Bring input `port` of `consumer` up to date (this process's piece) and return
   * its data, for RequestInformation; null when nothing is connected.
   */
  vtkDataObject* UpdateInput(vtkAlgorithm* consumer, int port) const;

private:
  /**
   * Per process, where in `blocks` (sorted, this process's) are the blocks it
   * holds too (in block order, so that two processes list theirs alike; none for
   * this process).
   */
  std::vector<std::vector<vtkIdType>> SharedPlaces(const std::vector<vtkIdType>& blocks) const;
  /**
   * This process's partner in `round` (0 to Count() - 1) of a pairwise exchange:
   * process p meets (round - p) mod Count(), so that each pair meets once, in a
   * round both are in; itself when it sits the round out.
   */
  int Partner(int round) const
  {
    return ((round - this->Id) % this->Size + this->Size) % this->Size;
  }

  vtkMultiProcessController* Controller = nullptr;
  int Id = 0;
  int Size = 1;
};

} // namespace centerlinevote

#endif
