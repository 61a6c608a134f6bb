// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "vtkCenterlineGeometry.h"

#include "Private/Measures/Curve.h"
#include "Private/Measures/Junctions.h"
#include "Private/Measures/Sections.h"
#include "Private/Pipeline/Requests.h"

#include "vtkCardinalSpline.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSplineFilter.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <map>
#include <memory>
#include <vector>

namespace
{
namespace measures = centerlinevote::measures;
using measures::Point;

vtkSmartPointer<vtkDoubleArray> NewArray(const char* name, int components, vtkIdType tuples)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  a->Fill(0.0);
  return a;
}

// The input's lines, each with points of its own, repeated points dropped; the
// point and cell data copied. `ends` gets, per output line, the input points of its
// first and last point.
vtkSmartPointer<vtkPolyData> SplitLines(vtkPolyData* input, std::vector<vtkIdType>& ends)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkPointData* inPD = input->GetPointData();
  vtkCellData* inCD = input->GetCellData();
  out->GetPointData()->CopyAllocate(inPD);
  out->GetCellData()->CopyAllocate(inCD);
  const vtkIdType firstLine = input->GetNumberOfVerts();
  vtkIdType cell = firstLine;
  auto it = vtk::TakeSmartPointer(input->GetLines()->NewIterator());
  std::vector<vtkIdType> kept;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    kept.clear();
    double last[3] = { 0, 0, 0 };
    for (vtkIdType k = 0; k < n; ++k)
    {
      double x[3];
      input->GetPoint(ids[k], x);
      if (!kept.empty() && x[0] == last[0] && x[1] == last[1] && x[2] == last[2])
      {
        continue;
      }
      kept.push_back(ids[k]);
      last[0] = x[0];
      last[1] = x[1];
      last[2] = x[2];
    }
    if (kept.size() < 2)
    {
      continue; // a point, not a line
    }
    lines->InsertNextCell(static_cast<vtkIdType>(kept.size()));
    for (vtkIdType id : kept)
    {
      const vtkIdType q = points->InsertNextPoint(input->GetPoint(id));
      out->GetPointData()->CopyData(inPD, id, q);
      lines->InsertCellPoint(q);
    }
    out->GetCellData()->CopyData(inCD, cell, lines->GetNumberOfCells() - 1);
    ends.push_back(kept.front());
    ends.push_back(kept.back());
  }
  out->SetPoints(points);
  out->SetLines(lines);
  return out;
}

// The points of each line of `lines` (each its own, in order), by line.
std::vector<std::pair<vtkIdType, vtkIdType>> LineRanges(vtkPolyData* lines)
{
  std::vector<std::pair<vtkIdType, vtkIdType>> ranges;
  auto it = vtk::TakeSmartPointer(lines->GetLines()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    ranges.emplace_back(n > 0 ? ids[0] : 0, n);
  }
  return ranges;
}

std::vector<Point> LinePoints(vtkPoints* points, vtkIdType first, vtkIdType n)
{
  std::vector<Point> p(n);
  for (vtkIdType k = 0; k < n; ++k)
  {
    points->GetPoint(first + k, p[k].data());
  }
  return p;
}
} // namespace

vtkStandardNewMacro(vtkCenterlineGeometry);

//------------------------------------------------------------------------------
vtkCenterlineGeometry::vtkCenterlineGeometry()
{
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Radius");
}

vtkCenterlineGeometry::~vtkCenterlineGeometry() = default;

//------------------------------------------------------------------------------
int vtkCenterlineGeometry::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkCenterlineGeometry::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* surface =
    this->GetNumberOfInputConnections(1) > 0 ? vtkPolyData::GetData(inputVector[1], 0) : nullptr;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  if (!input || !input->GetLines() || input->GetLines()->GetNumberOfCells() == 0)
  {
    return 1; // no line, nothing to measure
  }
  for (vtkIdType i = 0, n = input->GetNumberOfPoints(); i < n; ++i)
  {
    double x[3];
    input->GetPoint(i, x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      vtkErrorMacro("point " << i << " of the centerline is not finite (" << x[0] << ", " << x[1]
                             << ", " << x[2] << "): nothing measured");
      return 0;
    }
  }
  if (surface && surface->GetNumberOfPoints() > 0 && surface->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro("the surface (port 1) has no polygons to cut sections from: give a mesh, or "
                  "disconnect it to measure without sections");
    return 0;
  }
  vtkDataArray* radius = this->GetInputArrayToProcess(0, inputVector);
  if (!radius)
  {
    radius = input->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  }
  const std::string radiusName = radius && radius->GetName() ? radius->GetName() : "";
  const centerlinevote::StageProgress progress(this, 0.0, 1.0, true);

  // 1. Lines with points of their own; 2. smoothed; 3. resampled.
  std::vector<vtkIdType> ends;
  vtkSmartPointer<vtkPolyData> lines = SplitLines(input, ends);
  if (this->SmoothingLength > 0)
  {
    vtkPoints* points = lines->GetPoints();
    const auto ranges = LineRanges(lines);
    vtkSMPTools::For(0, static_cast<vtkIdType>(ranges.size()),
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType l = b; l < e; ++l)
        {
          const auto& r = ranges[l];
          const std::vector<Point> smooth =
            measures::Smooth(LinePoints(points, r.first, r.second), this->SmoothingLength);
          for (vtkIdType k = 0; k < r.second; ++k)
          {
            points->SetPoint(r.first + k, smooth[k].data());
          }
        }
      });
  }
  if (this->Spacing > 0)
  {
    vtkNew<vtkSplineFilter> resample;
    vtkNew<vtkCardinalSpline> spline;
    resample->SetSpline(spline);
    resample->SetSubdivideToLength();
    resample->SetLength(this->Spacing);
    resample->SetInputData(lines);
    resample->Update();
    lines = resample->GetOutput();
  }
  if (!progress.Report(0.2))
  {
    return 1;
  }

  // 4. The frame, curvature and torsion of each line.
  const vtkIdType nPoints = lines->GetNumberOfPoints();
  const auto ranges = LineRanges(lines);
  const vtkIdType nLines = static_cast<vtkIdType>(ranges.size());
  auto abscissa = NewArray("Abscissas", 1, nPoints);
  auto tangent = NewArray("FrenetTangent", 3, nPoints);
  auto normal = NewArray("FrenetNormal", 3, nPoints);
  auto binormal = NewArray("FrenetBinormal", 3, nPoints);
  auto curvature = NewArray("Curvature", 1, nPoints);
  auto torsion = NewArray("Torsion", 1, nPoints);
  auto transport = NewArray("ParallelTransportNormals", 3, nPoints);
  auto length = NewArray("Length", 1, nLines);
  auto chord = NewArray("Chord", 1, nLines);
  auto tortuosity = NewArray("Tortuosity", 1, nLines);
  auto meanCurvature = NewArray("MeanCurvature", 1, nLines);
  auto maxCurvature = NewArray("MaxCurvature", 1, nLines);
  vtkPoints* points = lines->GetPoints();
  vtkSMPTools::For(0, nLines,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType l = b; l < e; ++l)
      {
        const vtkIdType first = ranges[l].first, n = ranges[l].second;
        const std::vector<Point> p = LinePoints(points, first, n);
        const measures::CurveFrame f = measures::Differentiate(p);
        double weighted = 0, maximum = 0;
        for (vtkIdType k = 0; k < n; ++k)
        {
          const vtkIdType q = first + k;
          abscissa->SetValue(q, f.Abscissa[k]);
          tangent->SetTypedTuple(q, f.Tangent[k].data());
          normal->SetTypedTuple(q, f.Normal[k].data());
          binormal->SetTypedTuple(q, f.Binormal[k].data());
          curvature->SetValue(q, f.Curvature[k]);
          torsion->SetValue(q, f.Torsion[k]);
          transport->SetTypedTuple(q, f.Transport[k].data());
          // Each point stands for half of each segment beside it.
          const double share = 0.5 *
            ((k > 0 ? f.Abscissa[k] - f.Abscissa[k - 1] : 0) +
              (k + 1 < n ? f.Abscissa[k + 1] - f.Abscissa[k] : 0));
          weighted += share * f.Curvature[k];
          maximum = std::max(maximum, f.Curvature[k]);
        }
        const double l0 = f.Abscissa.back();
        double c2 = 0;
        for (int j = 0; j < 3; ++j)
        {
          c2 += (p.back()[j] - p.front()[j]) * (p.back()[j] - p.front()[j]);
        }
        const double c = std::sqrt(c2);
        length->SetValue(l, l0);
        chord->SetValue(l, c);
        // A closed loop has no chord: its tortuosity is not a number.
        tortuosity->SetValue(l, c > 0 ? l0 / c - 1 : std::nan(""));
        meanCurvature->SetValue(l, l0 > 0 ? weighted / l0 : 0.0);
        maxCurvature->SetValue(l, maximum);
      }
    });
  if (!progress.Report(0.3))
  {
    return 1;
  }

  // 5. Sections of the surface by the normal planes.
  vtkSmartPointer<vtkDoubleArray> sectionRadius;
  vtkPointData* pd = lines->GetPointData();
  if (surface && surface->GetNumberOfPolys() > 0)
  {
    const measures::SectionCutter cutter(surface);
    auto area = NewArray("CenterlineSectionArea", 1, nPoints);
    sectionRadius = NewArray("CenterlineSectionRadius", 1, nPoints);
    auto minSize = NewArray("CenterlineSectionMinSize", 1, nPoints);
    auto maxSize = NewArray("CenterlineSectionMaxSize", 1, nPoints);
    auto shape = NewArray("CenterlineSectionShape", 1, nPoints);
    auto arc = NewArray("CenterlineSectionArc", 1, nPoints);
    auto offset = NewArray("CenterlineSectionOffset", 1, nPoints);
    vtkNew<vtkUnsignedCharArray> closed;
    closed->SetName("CenterlineSectionClosed");
    closed->SetNumberOfTuples(nPoints);
    // Pieces of at most 256 points of a line, each cut in order from its first point: a
    // section is looked for near the one before (the pieces do not depend on the threads).
    std::vector<std::pair<vtkIdType, vtkIdType>> pieces;
    for (const auto& r : ranges)
    {
      for (vtkIdType k = 0; k < r.second; k += 256)
      {
        pieces.emplace_back(r.first + k, std::min<vtkIdType>(256, r.second - k));
      }
    }
    vtkSMPThreadLocal<std::shared_ptr<measures::SectionCutter::Scratch>> scratch;
    auto cut = [&](vtkIdType b, vtkIdType e)
    {
      std::shared_ptr<measures::SectionCutter::Scratch>& s = scratch.Local();
      if (!s)
      {
        s = cutter.MakeScratch();
      }
      for (vtkIdType piece = b; piece < e; ++piece)
      {
        vtkIdType hint = -1;
        for (vtkIdType q = pieces[piece].first; q < pieces[piece].first + pieces[piece].second; ++q)
        {
          Point x, t, u;
          points->GetPoint(q, x.data());
          tangent->GetTypedTuple(q, t.data());
          transport->GetTypedTuple(q, u.data());
          const measures::Section c = cutter.Cut(x, t, u, *s, hint);
          area->SetValue(q, c.Area);
          sectionRadius->SetValue(q, c.Radius);
          minSize->SetValue(q, c.MinSize);
          maxSize->SetValue(q, c.MaxSize);
          shape->SetValue(q, c.MaxSize > 0 ? c.MinSize / c.MaxSize : 0.0);
          arc->SetValue(q, c.Arc);
          offset->SetValue(q, c.Offset);
          closed->SetValue(q, c.Closed ? 1 : 0);
        }
      }
    };
    if (!centerlinevote::ForInBatches(
          static_cast<vtkIdType>(pieces.size()), cut, progress.Part(0.3, 0.95)))
    {
      return 1;
    }
    for (vtkDataArray* a :
      { static_cast<vtkDataArray*>(area), static_cast<vtkDataArray*>(sectionRadius),
        static_cast<vtkDataArray*>(minSize), static_cast<vtkDataArray*>(maxSize),
        static_cast<vtkDataArray*>(shape), static_cast<vtkDataArray*>(closed),
        static_cast<vtkDataArray*>(arc), static_cast<vtkDataArray*>(offset) })
    {
      pd->AddArray(a);
    }
  }

  // Mean radius per line: of the radius array, else of the sections.
  vtkDataArray* r = !radiusName.empty() ? pd->GetArray(radiusName.c_str()) : nullptr;
  if (!r)
  {
    r = sectionRadius;
  }
  vtkSmartPointer<vtkDoubleArray> meanRadius;
  if (r)
  {
    meanRadius = NewArray("MeanRadius", 1, nLines);
    for (vtkIdType l = 0; l < nLines; ++l)
    {
      const vtkIdType first = ranges[l].first, n = ranges[l].second;
      double sum = 0, total = 0;
      for (vtkIdType k = 0; k < n; ++k)
      {
        const double s0 =
          k > 0 ? abscissa->GetValue(first + k) - abscissa->GetValue(first + k - 1) : 0;
        const double s1 =
          k + 1 < n ? abscissa->GetValue(first + k + 1) - abscissa->GetValue(first + k) : 0;
        sum += 0.5 * (s0 + s1) * r->GetComponent(first + k, 0);
        total += 0.5 * (s0 + s1);
      }
      meanRadius->SetValue(l, total > 0 ? sum / total : r->GetComponent(first, 0));
    }
  }

  // 6. Junctions: where three or more line ends meet (same input point or same coordinates).
  vtkDataArray* branchIds = lines->GetCellData()->GetArray("BranchId");
  std::map<std::array<double, 3>, int64_t> junctionOf;
  std::vector<int64_t> endJunction(ends.size());
  std::vector<int> endsAt;
  for (size_t i = 0; i < ends.size(); ++i)
  {
    std::array<double, 3> x;
    input->GetPoint(ends[i], x.data());
    auto found = junctionOf.emplace(x, static_cast<int64_t>(endsAt.size()));
    if (found.second)
    {
      endsAt.push_back(0);
    }
    endJunction[i] = found.first->second;
    ++endsAt[found.first->second];
  }
  std::vector<measures::Departure> departures;
  for (vtkIdType l = 0; l < nLines; ++l)
  {
    const vtkIdType first = ranges[l].first, n = ranges[l].second;
    const std::vector<Point> p = LinePoints(points, first, n);
    std::vector<double> s(n);
    for (vtkIdType k = 0; k < n; ++k)
    {
      s[k] = abscissa->GetValue(first + k);
    }
    for (int end = 0; end < 2; ++end)
    {
      const int64_t j = endJunction[2 * l + end];
      if (endsAt[j] < 3)
      {
        continue;
      }
      const vtkIdType q = end == 0 ? first : first + n - 1;
      double distance = this->AngleDistance;
      if (!(distance > 0) && r && r != sectionRadius.Get())
      {
        distance = 2 * r->GetComponent(q, 0);
      }
      Point t;
      tangent->GetTypedTuple(q, t.data());
      const int64_t branch =
        branchIds ? static_cast<int64_t>(branchIds->GetComponent(l, 0)) : static_cast<int64_t>(l);
      departures.push_back(measures::Departure{
        j, branch, measures::DepartureDirection(p, s, end == 1, distance, t) });
    }
  }
  const std::vector<measures::JunctionAngle> angles = measures::JunctionAngles(departures);
  vtkNew<vtkIdTypeArray> junctionId, branchA, branchB;
  junctionId->SetName("JunctionId");
  branchA->SetName("JunctionBranchA");
  branchB->SetName("JunctionBranchB");
  auto junctionPoint = NewArray("JunctionPoint", 3, static_cast<vtkIdType>(angles.size()));
  auto junctionAngle = NewArray("JunctionAngle", 1, static_cast<vtkIdType>(angles.size()));
  std::map<int64_t, vtkIdType> numbered; // junctions numbered 0, 1, ... in order
  std::vector<std::array<double, 3>> where(endsAt.size());
  for (const auto& kv : junctionOf)
  {
    where[kv.second] = kv.first;
  }
  for (size_t i = 0; i < angles.size(); ++i)
  {
    const auto& a = angles[i];
    const vtkIdType id =
      numbered.emplace(a.Junction, static_cast<vtkIdType>(numbered.size())).first->second;
    junctionId->InsertNextValue(id);
    branchA->InsertNextValue(a.BranchA);
    branchB->InsertNextValue(a.BranchB);
    junctionPoint->SetTypedTuple(static_cast<vtkIdType>(i), where[a.Junction].data());
    junctionAngle->SetValue(static_cast<vtkIdType>(i), a.Angle);
  }

  output->ShallowCopy(lines);
  vtkPointData* outPD = output->GetPointData();
  for (vtkDataArray* a : { abscissa.Get(), tangent.Get(), normal.Get(), binormal.Get(),
         curvature.Get(), torsion.Get(), transport.Get() })
  {
    outPD->AddArray(a);
  }
  outPD->SetActiveScalars("Curvature");
  vtkCellData* outCD = output->GetCellData();
  for (vtkDataArray* a :
    { length.Get(), chord.Get(), tortuosity.Get(), meanCurvature.Get(), maxCurvature.Get() })
  {
    outCD->AddArray(a);
  }
  if (meanRadius)
  {
    outCD->AddArray(meanRadius);
  }
  vtkNew<vtkFieldData> field;
  for (vtkAbstractArray* a : { static_cast<vtkAbstractArray*>(junctionId),
         static_cast<vtkAbstractArray*>(junctionPoint), static_cast<vtkAbstractArray*>(branchA),
         static_cast<vtkAbstractArray*>(branchB), static_cast<vtkAbstractArray*>(junctionAngle) })
  {
    field->AddArray(a);
  }
  output->SetFieldData(field);
  progress.Report(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkCenterlineGeometry::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Spacing: " << this->Spacing << "\n";
  os << indent << "SmoothingLength: " << this->SmoothingLength << "\n";
  os << indent << "AngleDistance: " << this->AngleDistance << "\n";
}
