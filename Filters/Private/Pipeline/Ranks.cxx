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

void Ranks::Sum(vtkTypeUInt32* values, vtkIdType n) const
{
  this->Reduce(values, n, vtkCommunicator::SUM_OP);
}

void Ranks::Or(vtkTypeUInt32* values, vtkIdType n) const
{
  this->Reduce(values, n, vtkCommunicator::BITWISE_OR_OP);
}

void Ranks::Reduce(vtkTypeUInt32* values, vtkIdType n, int operation) const
{
  if (!this->Parallel())
  {
    return;
  }
  std::vector<unsigned int> all(static_cast<size_t>(std::min(n, Slice)));
  for (vtkIdType begin = 0; begin < n; begin += Slice)
  {
    const vtkIdType length = std::min(Slice, n - begin);
    this->Controller->AllReduce(
      reinterpret_cast<unsigned int*>(values + begin), all.data(), length, operation);
    std::copy(all.begin(), all.begin() + length, values + begin);
  }
}

void Ranks::Sum(double* values, vtkIdType n) const
{
  if (!this->Parallel())
  {
    return;
  }
  std::vector<double> sum(static_cast<size_t>(std::min(n, Slice)));
  for (vtkIdType begin = 0; begin < n; begin += Slice)
  {
    const vtkIdType length = std::min(Slice, n - begin);
    this->Controller->AllReduce(values + begin, sum.data(), length, vtkCommunicator::SUM_OP);
    std::copy(sum.begin(), sum.begin() + length, values + begin);
  }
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
// Every process's values, concatenated in rank order, on every process.
template <typename T>
std::vector<T> GatherAll(vtkMultiProcessController* controller, const std::vector<T>& mine)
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
  return all;
}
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
