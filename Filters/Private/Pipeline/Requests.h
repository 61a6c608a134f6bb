// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * Pipeline requests shared by the filters: the whole image, the user's request to
 * stop, and the progress of a stage reported between batches of its work.
 */
#ifndef CenterlineVoteRequests_h
#define CenterlineVoteRequests_h

#include "vtkAlgorithm.h"
#include "vtkSMPTools.h"
#include "vtkVersionMacros.h"

#include <algorithm>
#include <chrono>

class vtkInformationVector;

namespace centerlinevote
{

/**
 * Ask the producer of the image on port 0 for all of it: rays cross the whole grid.
 * For RequestUpdateExtent of the filters that take an accumulation image.
 */
void RequestWholeImage(vtkInformationVector** inputVector);

/** True when the user asked the algorithm to stop (ParaView's abort button). */
inline bool AbortRequested(vtkAlgorithm* algorithm)
{
#if defined(VTK_VERSION_CHECK) && VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
  return algorithm->CheckAbort();
#else
  return algorithm->GetAbortExecute() != 0;
#endif
}

/**
 * A stage's share [Begin, End] of its filter's progress. Report(f), f in [0, 1],
 * between batches of the stage's work, updates the filter's progress (on the
 * calling thread: observers, ParaView's bar and a Python Ctrl-C run there) and
 * returns false when the user asked the filter to stop. With several processes a
 * stage never stops on its own (they decide together, at the filter's checks). A
 * default-made one reports nothing and never stops.
 */
class StageProgress
{
public:
  StageProgress() = default;
  StageProgress(vtkAlgorithm* algorithm, double begin, double end, bool alone)
    : Algorithm(algorithm)
    , Begin(begin)
    , End(end)
    , Alone(alone)
  {
  }
  bool Report(double fraction) const
  {
    if (!this->Algorithm)
    {
      return true;
    }
    this->Algorithm->UpdateProgress(this->Begin + (this->End - this->Begin) * fraction);
    return !(this->Alone && AbortRequested(this->Algorithm));
  }
  /** The share [from, to] of this one's. */
  StageProgress Part(double from, double to) const
  {
    const double w = this->End - this->Begin;
    return StageProgress(
      this->Algorithm, this->Begin + from * w, this->Begin + to * w, this->Alone);
  }

private:
  vtkAlgorithm* Algorithm = nullptr;
  double Begin = 0;
  double End = 1;
  bool Alone = true;
};

/**
 * vtkSMPTools::For(0, n, functor) in batches of about a tenth of a second each,
 * reporting `progress` after each, so that the bar moves and a request to stop is
 * heard within a second; false when it stopped early. The items must be
 * independent (the result does not depend on the batches), and the functor must not
 * have Initialize/Reduce (they would run once per batch). The first batch is of
 * `first` items, then twice or half as many as the last took under 0.05 s or over
 * 0.2 s: give 1 when an item can be long (a bucket of hundreds of fits).
 */
template <typename Functor>
bool ForInBatches(
  vtkIdType n, Functor&& functor, const StageProgress& progress, vtkIdType first = 256)
{
  using Clock = std::chrono::steady_clock;
  vtkIdType size = std::max<vtkIdType>(1, first);
  for (vtkIdType begin = 0; begin < n;)
  {
    const vtkIdType end = std::min(n, begin + size);
    const Clock::time_point start = Clock::now();
    vtkSMPTools::For(begin, end, functor);
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    begin = end;
    if (!progress.Report(static_cast<double>(end) / n))
    {
      return false;
    }
    size = seconds < 0.05 ? 2 * size : (seconds > 0.2 ? std::max<vtkIdType>(1, size / 2) : size);
  }
  return true;
}

} // namespace centerlinevote

#endif
