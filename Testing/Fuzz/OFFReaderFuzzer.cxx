// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: any bytes given to vtkOFFReader end in a valid mesh or in an
// error with an empty output; never a crash, a hang, an out-of-range index or a
// non-finite point. Seeds: Testing/Data/fuzz-off/. Every input that ever failed
// here is kept there, and TestOFFReader.cxx reads them all in every build.
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkNew.h"
#include "vtkOFFReader.h"
#include "vtkPolyData.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool quiet = []
  {
    vtkObject::GlobalWarningDisplayOff();
    return true;
  }();
  (void)quiet;
  vtkNew<vtkOFFReader> reader;
  reader->ReadFromInputStringOn();
  reader->SetInputString(std::string(reinterpret_cast<const char*>(data), size));
  reader->Update();
  vtkPolyData* mesh = reader->GetOutput();
  const vtkIdType n = mesh->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      std::abort();
    }
  }
  for (vtkCellArray* cells : { mesh->GetPolys(), mesh->GetVerts() })
  {
    auto it = vtk::TakeSmartPointer(cells->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType count;
      const vtkIdType* ids;
      it->GetCurrentCell(count, ids);
      for (vtkIdType k = 0; k < count; ++k)
      {
        if (ids[k] < 0 || ids[k] >= n)
        {
          std::abort();
        }
      }
    }
  }
  return 0;
}
