// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * A k-d tree over a copy of points, for the neighbour queries of the normal
 * fitting (NormalFitting, over cells) and of a bare cloud's normals (RaySamples).
 * A k-d tree, not vtkStaticPointLocator: uniform bins over the bounding box hold
 * thousands of points each where thin tubes cross a wide box (a neuron).
 */
#ifndef CenterlineVotePointTree_h
#define CenterlineVotePointTree_h

#include "vtkKdTreePointLocator.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>

namespace centerlinevote
{

/**
 * The tree of `n` points (3 coordinates each, copied), built on this thread: its
 * queries are then thread safe.
 */
inline vtkSmartPointer<vtkKdTreePointLocator> PointTree(const double* xyz, vtkIdType n)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  std::copy(xyz, xyz + 3 * n, static_cast<double*>(points->GetVoidPointer(0)));
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  auto locator = vtkSmartPointer<vtkKdTreePointLocator>::New();
  locator->SetDataSet(cloud); // (the locator keeps it)
  locator->BuildLocator();
  return locator;
}

} // namespace centerlinevote

#endif
