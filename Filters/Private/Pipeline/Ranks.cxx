// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Pipeline/Ranks.h"

#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCommunicator.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <limits>

namespace centerlinevote
{
namespace
{
// Reductions go in slices, so that the receiving buffer stays small next to a
// whole image of counts.
constexpr vtkIdType Slice = vtkIdType(1) << 22;
}

Ranks::Ranks(vtkMultiProcessController* controller)
{
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    this->Controller = controller;
    this->Id = controller->GetLocalProcessId();
    this->Size = controller->GetNumberOfProcesses();
  }
}

namespace
{
// Element-wise `operation` over the processes, in place, in slices: on every
// process, or onto `root` only (the others' values are left as they were).
template <typename T>
void Reduce(
  vtkMultiProcessController* controller, T* values, vtkIdType n, int operation, int root = -1)
{
  if (!controller)
  {
    return;
  }
  const bool mine = root < 0 || controller->GetLocalProcessId() == root;
  std::vector<T> all(static_cast<size_t>(std::min(n, Slice))); // (read where `mine`)
  for (vtkIdType begin = 0; begin < n; begin += Slice)
  {
    const vtkIdType length = std::min(Slice, n - begin);
    if (root < 0)
    {
      controller->AllReduce(values + begin, all.data(), length, operation);
    }
    else
    {
      controller->Reduce(values + begin, all.data(), length, operation, root);
    }
    if (mine)
    {
      std::copy(all.begin(), all.begin() + length, values + begin);
    }
  }
}
}

void Ranks::MaxOnto(vtkTypeUInt32* values, vtkIdType n, int root) const
{
  Reduce(this->Controller, values, n, vtkCommunicator::MAX_OP, root);
}

void Ranks::MaxOnto(float* values, vtkIdType n, int root) const
{
  Reduce(this->Controller, values, n, vtkCommunicator::MAX_OP, root);
}

void Ranks::Sum(vtkTypeUInt32* values, vtkIdType n) const
{
  Reduce(this->Controller, values, n, vtkCommunicator::SUM_OP);
}

void Ranks::Or(vtkTypeUInt32* values, vtkIdType n) const
{
  Reduce(this->Controller, values, n, vtkCommunicator::BITWISE_OR_OP);
}

void Ranks::Sum(double* values, vtkIdType n) const
{
  Reduce(this->Controller, values, n, vtkCommunicator::SUM_OP);
}

void Ranks::Max(vtkTypeUInt32* values, vtkIdType n) const
{
  Reduce(this->Controller, values, n, vtkCommunicator::MAX_OP);
}

void Ranks::Max(float* values, vtkIdType n) const
{
  Reduce(this->Controller, values, n, vtkCommunicator::MAX_OP);
}

vtkIdType Ranks::Sum(vtkIdType value) const
{
  if (!this->Parallel())
  {
    return value;
  }
  vtkIdType sum = 0;
  this->Controller->AllReduce(&value, &sum, 1, vtkCommunicator::SUM_OP);
  return sum;
}

double Ranks::Sum(double value) const
{
  this->Sum(&value, 1);
  return value;
}

bool Ranks::Any(bool value) const
{
  return this->Sum(static_cast<vtkIdType>(value)) > 0;
}

std::string Ranks::FirstError(const std::string& mine) const
{
  if (!this->Parallel())
  {
    return mine;
  }
  std::vector<double> lengths(this->Size, 0.0);
  lengths[this->Id] = static_cast<double>(mine.size());
  this->Sum(lengths.data(), this->Size);
  const auto first = std::find_if(lengths.begin(), lengths.end(), [](double l) { return l > 0; });
  if (first == lengths.end())
  {
    return std::string();
  }
  const int owner = static_cast<int>(first - lengths.begin());
  std::vector<char> text(static_cast<size_t>(*first));
  if (owner == this->Id)
  {
    std::copy(mine.begin(), mine.end(), text.begin());
  }
  this->Controller->Broadcast(text.data(), static_cast<vtkIdType>(text.size()), owner);
  return std::string(text.begin(), text.end());
}

void Ranks::Bounds(vtkPolyData* piece, double bounds[6]) const
{
  constexpr double inf = std::numeric_limits<double>::infinity();
  double lo[3] = { inf, inf, inf }, hi[3] = { -inf, -inf, -inf };
  if (piece && piece->GetNumberOfPoints() > 0)
  {
    double b[6];
    piece->GetBounds(b);
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = b[2 * a];
      hi[a] = b[2 * a + 1];
    }
  }
  if (this->Parallel())
  {
    double l[3], h[3];
    this->Controller->AllReduce(lo, l, 3, vtkCommunicator::MIN_OP);
    this->Controller->AllReduce(hi, h, 3, vtkCommunicator::MAX_OP);
    std::copy(l, l + 3, lo);
    std::copy(h, h + 3, hi);
  }
  for (int a = 0; a < 3; ++a)
  {
    bounds[2 * a] = lo[a];
    bounds[2 * a + 1] = hi[a];
  }
}

namespace
{
// Every process's values, concatenated in rank order, on every process; with
// `lengths` and `offsets`, where each process's are.
template <typename T>
std::vector<T> GatherAll(vtkMultiProcessController* controller, const std::vector<T>& mine,
  std::vector<vtkIdType>* lengthsOut = nullptr, std::vector<vtkIdType>* offsetsOut = nullptr)
{
  const int size = controller->GetNumberOfProcesses();
  vtkIdType length = static_cast<vtkIdType>(mine.size());
  std::vector<vtkIdType> lengths(size), offsets(size, 0);
  controller->AllGather(&length, lengths.data(), 1);
  for (int r = 1; r < size; ++r)
  {
    offsets[r] = offsets[r - 1] + lengths[r - 1];
  }
  std::vector<T> all(static_cast<size_t>(offsets.back() + lengths.back()));
  controller->AllGatherV(mine.data(), all.data(), length, lengths.data(), offsets.data());
  if (lengthsOut)
  {
    lengthsOut->swap(lengths);
  }
  if (offsetsOut)
  {
    offsetsOut->swap(offsets);
  }
  return all;
}

// The tag of the messages of SumShared.
constexpr int SharedBlocksTag = 731;
}

std::vector<double> Ranks::Gather(const std::vector<double>& mine) const
{
  return this->Parallel() ? GatherAll(this->Controller, mine) : mine;
}

void Ranks::Union(std::vector<vtkIdType>& ids) const
{
  if (!this->Parallel())
  {
    return;
  }
  std::vector<vtkIdType> all = GatherAll(this->Controller, ids);
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  ids.swap(all);
}

vtkIdType Ranks::CountDistinct(const std::vector<vtkIdType>& ids) const
{
  if (!this->Parallel())
  {
    return static_cast<vtkIdType>(ids.size());
  }
  std::vector<vtkIdType> all(ids);
  this->Union(all);
  return static_cast<vtkIdType>(all.size());
}

std::vector<std::vector<vtkIdType>> Ranks::SharedPlaces(const std::vector<vtkIdType>& blocks) const
{
  std::vector<std::vector<vtkIdType>> shared(this->Size);
  std::vector<vtkIdType> lengths, offsets;
  const std::vector<vtkIdType> all = GatherAll(this->Controller, blocks, &lengths, &offsets);
  const vtkIdType n = static_cast<vtkIdType>(blocks.size());
  for (int q = 0; q < this->Size; ++q)
  {
    const vtkIdType* theirs = all.data() + offsets[q];
    for (vtkIdType i = 0, j = 0; q != this->Id && i < n && j < lengths[q];)
    {
      if (blocks[i] < theirs[j])
      {
        ++i;
      }
      else if (theirs[j] < blocks[i])
      {
        ++j;
      }
      else
      {
        shared[q].push_back(i);
        ++i;
        ++j;
      }
    }
  }
  return shared;
}

void Ranks::SumShared(
  const std::vector<vtkIdType>& blocks, vtkTypeUInt32* values, vtkIdType perBlock) const
{
  if (!this->Parallel())
  {
    return;
  }
  // Only the lists of blocks go to every process (a block's id for its perBlock
  // values); what is received is kept apart until the end, so that every process
  // sends its own values, not sums.
  const std::vector<std::vector<vtkIdType>> shared = this->SharedPlaces(blocks);
  std::vector<vtkIdType> extraOf(blocks.size(), -1); // place in `received`
  vtkIdType nExtra = 0;
  for (const std::vector<vtkIdType>& places : shared)
  {
    for (const vtkIdType i : places)
    {
      extraOf[i] = extraOf[i] < 0 ? nExtra++ : extraOf[i];
    }
  }
  std::vector<vtkTypeUInt32> received(static_cast<size_t>(nExtra * perBlock), 0u);
  const vtkIdType chunkBlocks = std::max<vtkIdType>(1, Slice / perBlock);
  std::vector<unsigned int> out, in;
  for (int round = 0; round < this->Size; ++round)
  {
    const int q = this->Partner(round);
    const std::vector<vtkIdType>& places = shared[q]; // (none with itself)
    const vtkIdType nPlaces = static_cast<vtkIdType>(places.size());
    for (vtkIdType begin = 0; begin < nPlaces; begin += chunkBlocks)
    {
      const vtkIdType end = std::min(nPlaces, begin + chunkBlocks);
      const vtkIdType length = (end - begin) * perBlock;
      out.resize(static_cast<size_t>(length));
      in.resize(static_cast<size_t>(length));
      for (vtkIdType k = begin; k < end; ++k)
      {
        std::copy(values + places[k] * perBlock, values + (places[k] + 1) * perBlock,
          out.begin() + (k - begin) * perBlock);
      }
      if (this->Id < q) // the lower rank sends first
      {
        this->Controller->Send(out.data(), length, q, SharedBlocksTag);
        this->Controller->Receive(in.data(), length, q, SharedBlocksTag);
      }
      else
      {
        this->Controller->Receive(in.data(), length, q, SharedBlocksTag);
        this->Controller->Send(out.data(), length, q, SharedBlocksTag);
      }
      for (vtkIdType k = begin; k < end; ++k)
      {
        vtkTypeUInt32* sum = received.data() + extraOf[places[k]] * perBlock;
        const unsigned int* theirs = in.data() + (k - begin) * perBlock;
        for (vtkIdType v = 0; v < perBlock; ++v)
        {
          sum[v] += theirs[v];
        }
      }
    }
  }
  const vtkIdType n = static_cast<vtkIdType>(blocks.size());
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (extraOf[i] >= 0)
    {
      const vtkTypeUInt32* sum = received.data() + extraOf[i] * perBlock;
      for (vtkIdType v = 0; v < perBlock; ++v)
      {
        values[i * perBlock + v] += sum[v];
      }
    }
  }
}

void Ranks::ExchangeShared(const std::vector<vtkIdType>& blocks,
  const std::function<std::vector<double>(int, const std::vector<vtkIdType>&)>& send,
  const std::function<void(int, const std::vector<double>&)>& receive) const
{
  if (!this->Parallel())
  {
    return;
  }
  const std::vector<std::vector<vtkIdType>> shared = this->SharedPlaces(blocks);
  std::vector<std::vector<double>> from(this->Size);
  for (int round = 0; round < this->Size; ++round)
  {
    const int q = this->Partner(round);
    if (shared[q].empty()) // (none with itself; two processes know alike what they share)
    {
      continue;
    }
    const std::vector<double> out = send(q, shared[q]);
    vtkIdType length = static_cast<vtkIdType>(out.size()), theirs = 0;
    std::vector<double>& in = from[q];
    if (this->Id < q) // the lower rank sends first
    {
      this->Controller->Send(&length, 1, q, SharedBlocksTag);
      this->Controller->Receive(&theirs, 1, q, SharedBlocksTag);
    }
    else
    {
      this->Controller->Receive(&theirs, 1, q, SharedBlocksTag);
      this->Controller->Send(&length, 1, q, SharedBlocksTag);
    }
    in.resize(static_cast<size_t>(theirs));
    // (Both know both lengths: an empty message is not sent.)
    const auto sendValues = [&]()
    {
      if (length > 0)
      {
        this->Controller->Send(out.data(), length, q, SharedBlocksTag);
      }
    };
    const auto receiveValues = [&]()
    {
      if (theirs > 0)
      {
        this->Controller->Receive(in.data(), theirs, q, SharedBlocksTag);
      }
    };
    if (this->Id < q)
    {
      sendValues();
      receiveValues();
    }
    else
    {
      receiveValues();
      sendValues();
    }
  }
  for (int q = 0; q < this->Size; ++q)
  {
    if (!shared[q].empty())
    {
      receive(q, from[q]);
    }
  }
}

void Ranks::RequestPiece(vtkInformation* inputInfo) const
{
  if (this->Parallel() && inputInfo)
  {
    using SDDP = vtkStreamingDemandDrivenPipeline;
    inputInfo->Set(SDDP::UPDATE_PIECE_NUMBER(), this->Id);
    inputInfo->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), this->Size);
    inputInfo->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
}

vtkDataObject* Ranks::UpdateInput(vtkAlgorithm* consumer, int port) const
{
  if (consumer->GetNumberOfInputConnections(port) == 0)
  {
    return nullptr;
  }
  vtkAlgorithmOutput* connection = consumer->GetInputConnection(port, 0);
  vtkAlgorithm* producer = connection->GetProducer();
  const int index = connection->GetIndex();
  auto* executive = vtkStreamingDemandDrivenPipeline::SafeDownCast(producer->GetExecutive());
  if (this->Parallel() && executive)
  {
    vtkNew<vtkInformationVector> requests;
    requests->SetNumberOfInformationObjects(producer->GetNumberOfOutputPorts());
    this->RequestPiece(requests->GetInformationObject(index));
    executive->Update(index, requests);
  }
  else
  {
    producer->Update(index);
  }
  return producer->GetOutputDataObject(index);
}

} // namespace centerlinevote
