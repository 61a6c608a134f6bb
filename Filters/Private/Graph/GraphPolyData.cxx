// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Graph/GraphPolyData.h"

#include "Private/Pipeline/ImageProtocol.h" // names

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>

namespace centerlinevote
{
namespace graph
{

void WriteGraph(
  const Graph& g, const std::vector<std::vector<vtkIdType>>& branches, vtkPolyData* output)
{
  const vtkIdType nNodes = static_cast<vtkIdType>(g.GetNumberOfVertices());
  const std::vector<size_t> degrees = g.Degrees();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nNodes);
  vtkNew<vtkDoubleArray> nodeRadius;
  nodeRadius->SetName(names::Radius);
  nodeRadius->SetNumberOfTuples(nNodes);
  vtkNew<vtkDoubleArray> nodeConfidence;
  nodeConfidence->SetName(names::Confidence);
  nodeConfidence->SetNumberOfTuples(nNodes);
  vtkNew<vtkIntArray> degree;
  degree->SetName("Degree");
  degree->SetNumberOfTuples(nNodes);
  for (vtkIdType v = 0; v < nNodes; ++v)
  {
    const Vertex& s = g.Vertices[v];
    double x[3];
    s.Position(x);
    points->SetPoint(v, x);
    nodeRadius->SetValue(v, s.Radius());
    nodeConfidence->SetValue(v, s.Confidence());
    degree->SetValue(v, static_cast<int>(degrees[v]));
  }
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdTypeArray> branchId;
  branchId->SetName("BranchId");
  vtkNew<vtkDoubleArray> length;
  length->SetName("Length");
  vtkIdType nextBranch = 0;
  for (vtkIdType v = 0; v < nNodes; ++v)
  {
    if (degrees[v] == 0)
    {
      verts->InsertNextCell(1, &v);
      branchId->InsertNextValue(nextBranch++);
      length->InsertNextValue(0.0);
    }
  }
  for (const auto& chain : branches)
  {
    lines->InsertNextCell(static_cast<vtkIdType>(chain.size()), chain.data());
    double l = 0;
    for (size_t k = 1; k < chain.size(); ++k)
    {
      double a[3], b[3];
      points->GetPoint(chain[k - 1], a);
      points->GetPoint(chain[k], b);
      l += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
    }
    branchId->InsertNextValue(nextBranch++);
    length->InsertNextValue(l);
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  output->SetLines(lines);
  output->GetPointData()->AddArray(nodeRadius);
  output->GetPointData()->AddArray(nodeConfidence);
  output->GetPointData()->AddArray(degree);
  output->GetPointData()->SetActiveScalars(names::Radius);
  output->GetCellData()->AddArray(branchId);
  output->GetCellData()->AddArray(length);
}

//------------------------------------------------------------------------------
Graph ReadGraph(vtkPolyData* input)
{
  Graph g;
  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  if (n == 0)
  {
    return g;
  }
  vtkDataArray* radius = input->GetPointData()->GetArray(names::Radius);
  vtkDataArray* confidence = input->GetPointData()->GetArray(names::Confidence);
  g.Vertices.resize(static_cast<size_t>(n));
  for (vtkIdType v = 0; v < n; ++v)
  {
    Vertex& s = g.Vertices[v];
    double x[3];
    input->GetPoint(v, x);
    const double r = radius ? radius->GetComponent(v, 0) : 0.0;
    s.Votes = 1;
    s.Voxels = 1;
    s.VotedRadius = r;
    s.VotedConfidence = confidence ? confidence->GetComponent(v, 0) : 0.0;
    for (int k = 0; k < 3; ++k)
    {
      s.VotedCentres[k] = s.Centres[k] = x[k];
    }
    s.Place(x, r);
  }
  vtkCellArray* lines = input->GetLines();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (lines->InitTraversal(); lines->GetNextCell(count, ids);)
  {
    for (vtkIdType k = 1; k < count; ++k)
    {
      const auto a = static_cast<int32_t>(ids[k - 1]), b = static_cast<int32_t>(ids[k]);
      if (a != b)
      {
        g.Edges.emplace_back(std::min(a, b), std::max(a, b));
      }
    }
  }
  g.SortEdges();
  return g;
}

} // namespace graph
} // namespace centerlinevote
