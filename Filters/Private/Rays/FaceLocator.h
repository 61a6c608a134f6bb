// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * A cell locator over a surface's faces, for the line queries of the ray-length
 * estimate (Estimate: where a ray meets the opposite wall) and of the graph
 * (whether a face lies between two pieces' axes). Its bins are about two faces
 * across: vtkStaticCellLocator's automatic bins divide the bounding box by the
 * number of faces, and over a sparse shape (a neuron: neurites of radius 20 over
 * 20 000) each then holds hundreds of faces for every line that crosses it to test.
 */
#ifndef CenterlineVoteFaceLocator_h
#define CenterlineVoteFaceLocator_h

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"

#include <algorithm>
#include <cmath>

namespace centerlinevote
{

/**
 * The locator of `mesh`'s cells, built, its bins twice `faceSize` across (a
 * typical face's size: its edge, or the root of its area; automatic bins when not
 * positive), at most 64 bins a cell and 4 million in all (32 MB).
 */
inline vtkSmartPointer<vtkStaticCellLocator> FaceLocator(vtkPolyData* mesh, double faceSize)
{
  auto locator = vtkSmartPointer<vtkStaticCellLocator>::New();
  locator->SetDataSet(mesh);
  const double cells = static_cast<double>(mesh->GetNumberOfCells());
  if (faceSize > 0 && std::isfinite(faceSize) && cells > 0)
  {
    double box[6];
    mesh->GetBounds(box);
    const double bin = 2 * faceSize;
    double divisions[3], product = 1;
    for (int a = 0; a < 3; ++a)
    {
      divisions[a] = std::max(1.0, std::ceil((box[2 * a + 1] - box[2 * a]) / bin));
      product *= divisions[a];
    }
    const double cap = std::min(64.0 * cells, 4194304.0);
    const double shrink = product > cap ? std::cbrt(cap / product) : 1.0;
    int bins[3];
    for (int a = 0; a < 3; ++a)
    {
      bins[a] = static_cast<int>(std::max(1.0, std::floor(divisions[a] * shrink)));
    }
    locator->AutomaticOff();
    locator->SetDivisions(bins);
  }
  locator->BuildLocator();
  return locator;
}

} // namespace centerlinevote

#endif
