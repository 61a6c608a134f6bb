// SPDX-License-Identifier: BSD-3-Clause
// centerline_of FILE.off DACC: prints the number of vertices, branches, ends and junctions.
#include <vtkCenterlineExtraction.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkOFFReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::cerr << "usage: centerline_of FILE.off ACCUMULATION_DISTANCE\n";
    return 2;
  }
  vtkNew<vtkOFFReader> reader;
  reader->SetFileName(argv[1]);
  vtkNew<vtkCenterlineExtraction> extract;
  extract->SetInputConnection(reader->GetOutputPort());
  extract->SetAccumulationDistance(std::atof(argv[2]));
  extract->Update();
  vtkPolyData* graph = extract->GetOutput();
  vtkDataArray* degree = graph->GetPointData()->GetArray("Degree");
  int ends = 0, junctions = 0;
  for (vtkIdType i = 0; degree && i < degree->GetNumberOfTuples(); ++i)
  {
    ends += degree->GetTuple1(i) == 1;
    junctions += degree->GetTuple1(i) >= 3;
  }
  std::cout << graph->GetNumberOfPoints() << " vertices, " << graph->GetNumberOfLines()
            << " branches, " << ends << " ends, " << junctions << " junctions\n";
  return graph->GetNumberOfPoints() > 0 ? 0 : 1;
}
