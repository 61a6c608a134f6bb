// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * Pipeline requests shared by the filters.
 */
#ifndef CenterlineVoteRequests_h
#define CenterlineVoteRequests_h

#include "vtkAlgorithm.h"
#include "vtkVersionMacros.h"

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

} // namespace centerlinevote

#endif
