// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * A k-d tree over points, for the neighbour queries of a bare cloud's normals
 * (RaySamples; the normal fitting has buckets of its radius, NormalFitting).
 * A k-d tree, not vtkStaticPointLocator: uniform bins over the bounding box hold
 * thousands of points each where thin tubes cross a wide box (a neuron).
 */
#ifndef CenterlineVotePointTree_h
#define CenterlineVotePointTree_h

#include "vtkDoubleArray.h"
#include "vtkKdTreePointLocator.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

namespace centerlinevote
{

/**
 * The tree of `n` points (3 coordinates each), built on this thread: its queries
 * are then thread safe. The points are read where they are, not copied (a copy was
 * 24 bytes a ray of a neuron, a seventh of the memory while the normals were
 * fitted): they must outlive the tree, unchanged.
 */
inline vtkSmartPointer<vtkKdTreePointLocator> PointTree(const double* xyz, vtkIdType n)
{
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  // (Only read: the array does not own them, and nothing writes through it.)
  coordinates->SetArray(const_cast<double*>(xyz), 3 * n, /*save=*/1);
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  auto locator = vtkSmartPointer<vtkKdTreePointLocator>::New();
  locator->SetDataSet(cloud); // (the locator keeps it)
  locator->BuildLocator();
  return locator;
}

} // namespace centerlinevote

#endif
