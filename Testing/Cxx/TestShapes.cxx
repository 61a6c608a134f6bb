// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "TestShapes.h"

#include "vtkAppendPolyData.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCylinderSource.h"
#include "vtkFloatArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTriangleFilter.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <random>
#include <set>

namespace testshapes
{
namespace
{
// Distance from p to segment s, and the radius there.
double SegmentDistance(const Segment& s, const double p[3], double& r)
{
  double d[3], w[3];
  for (int a = 0; a < 3; ++a)
  {
    d[a] = s.B[a] - s.A[a];
    w[a] = p[a] - s.A[a];
  }
  const double dd = vtkMath::Dot(d, d);
  double t = dd > 0 ? vtkMath::Dot(w, d) / dd : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  r = s.RA + t * (s.RB - s.RA);
  double q[3];
  for (int a = 0; a < 3; ++a)
  {
    q[a] = w[a] - t * d[a];
  }
  return vtkMath::Norm(q);
}

double SignedVolume(vtkPolyData* mesh)
{
  double volume = 0;
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    double a[3], b[3], c[3], bc[3];
    mesh->GetPoint(ids[0], a);
    for (vtkIdType k = 1; k + 1 < n; ++k)
    {
      mesh->GetPoint(ids[k], b);
      mesh->GetPoint(ids[k + 1], c);
      vtkMath::Cross(b, c, bc);
      volume += vtkMath::Dot(a, bc) / 6.0;
    }
  }
  return volume;
}

void FaceNormal(vtkPolyData* mesh, vtkIdType n, const vtkIdType* ids, double normal[3])
{
  double a[3], b[3], c[3], e1[3], e2[3];
  mesh->GetPoint(ids[0], a);
  mesh->GetPoint(ids[1], b);
  mesh->GetPoint(ids[n - 1], c);
  vtkMath::Subtract(b, a, e1);
  vtkMath::Subtract(c, a, e2);
  vtkMath::Cross(e1, e2, normal);
  vtkMath::Normalize(normal);
}

vtkSmartPointer<vtkPolyData> WithPolys(vtkPolyData* mesh, vtkCellArray* polys)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(mesh->GetPoints());
  out->SetPolys(polys);
  return out;
}
} // namespace

vtkSmartPointer<vtkPolyData> TubeSurface(const std::vector<Segment>& axis, double edge)
{
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  for (const Segment& s : axis)
  {
    const double r = std::max(s.RA, s.RB);
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min({ lo[a], s.A[a] - r, s.B[a] - r });
      hi[a] = std::max({ hi[a], s.A[a] + r, s.B[a] + r });
    }
  }
  vtkNew<vtkImageData> field;
  int dims[3];
  for (int a = 0; a < 3; ++a)
  {
    lo[a] -= 2 * edge;
    dims[a] = static_cast<int>(std::ceil((hi[a] + 2 * edge - lo[a]) / edge)) + 1;
  }
  field->SetDimensions(dims);
  field->SetOrigin(lo);
  field->SetSpacing(edge, edge, edge);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(field->GetNumberOfPoints());
  vtkSMPTools::For(0, field->GetNumberOfPoints(),
    [&](vtkIdType b, vtkIdType e)
    {
      double p[3], r;
      for (vtkIdType i = b; i < e; ++i)
      {
        field->GetPoint(i, p);
        double f = 1e300;
        for (const Segment& s : axis)
        {
          f = std::min(f, SegmentDistance(s, p, r) - r);
        }
        values->SetValue(i, static_cast<float>(f));
      }
    });
  field->GetPointData()->SetScalars(values);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(field);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(contour->GetOutput()->GetPoints());
  mesh->SetPolys(contour->GetOutput()->GetPolys());
  if (SignedVolume(mesh) < 0)
  {
    return Reversed(mesh);
  }
  return mesh;
}

std::vector<Segment> StraightAxis(double radius, double length)
{
  return { { { 0, 0, 0 }, { 0, 0, length }, radius, radius } };
}

std::vector<Segment> TorusAxis(double major, double minor, int pieces)
{
  std::vector<Segment> axis;
  for (int k = 0; k < pieces; ++k)
  {
    const double a0 = 2 * vtkMath::Pi() * k / pieces;
    const double a1 = 2 * vtkMath::Pi() * (k + 1) / pieces;
    axis.push_back({ { major * std::cos(a0), major * std::sin(a0), 0 },
      { major * std::cos(a1), major * std::sin(a1), 0 }, minor, minor });
  }
  return axis;
}

std::vector<Segment> YAxis(double radius, double length)
{
  std::vector<Segment> axis;
  for (int k = 0; k < 3; ++k)
  {
    const double a = vtkMath::Pi() / 2 + 2 * vtkMath::Pi() * k / 3;
    axis.push_back(
      { { 0, 0, 0 }, { length * std::cos(a), length * std::sin(a), 0 }, radius, radius });
  }
  return axis;
}

double DistanceToAxis(const std::vector<Segment>& axis, const double p[3])
{
  double best = 1e300, r;
  for (const Segment& s : axis)
  {
    best = std::min(best, SegmentDistance(s, p, r));
  }
  return best;
}

// The mesh with the faces for which keep(n, ids) is true.
vtkSmartPointer<vtkPolyData> KeptFaces(
  vtkPolyData* mesh, const std::function<bool(vtkIdType, const vtkIdType*)>& keep)
{
  vtkNew<vtkCellArray> kept;
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (keep(n, ids))
    {
      kept->InsertNextCell(n, ids);
    }
  }
  return WithPolys(mesh, kept);
}

vtkSmartPointer<vtkPolyData> OneSided(vtkPolyData* mesh, const Vec3& direction)
{
  return KeptFaces(mesh,
    [&](vtkIdType n, const vtkIdType* ids)
    {
      double normal[3];
      FaceNormal(mesh, n, ids, normal);
      return normal[0] * direction[0] + normal[1] * direction[1] + normal[2] * direction[2] > 0;
    });
}

// The centre of a face (the mean of its points).
Vec3 FaceCentre(vtkPolyData* mesh, vtkIdType n, const vtkIdType* ids)
{
  Vec3 centre{ 0, 0, 0 };
  for (vtkIdType k = 0; k < n; ++k)
  {
    double p[3];
    mesh->GetPoint(ids[k], p);
    for (int a = 0; a < 3; ++a)
    {
      centre[a] += p[a] / n;
    }
  }
  return centre;
}

vtkSmartPointer<vtkPolyData> WithFacesWhere(
  vtkPolyData* mesh, const std::function<bool(const Vec3& centre)>& keep)
{
  return KeptFaces(
    mesh, [&](vtkIdType n, const vtkIdType* ids) { return keep(FaceCentre(mesh, n, ids)); });
}

vtkSmartPointer<vtkPolyData> WithinBall(vtkPolyData* mesh, const Vec3& centre, double radius)
{
  return WithFacesWhere(mesh,
    [&](const Vec3& c)
    { return std::hypot(c[0] - centre[0], c[1] - centre[1], c[2] - centre[2]) <= radius; });
}

vtkSmartPointer<vtkPolyData> WithoutBox(vtkPolyData* mesh, const Vec3& low, const Vec3& high)
{
  return WithFacesWhere(mesh,
    [&](const Vec3& c)
    {
      bool inside = true;
      for (int a = 0; a < 3; ++a)
      {
        inside = inside && c[a] >= low[a] && c[a] <= high[a];
      }
      return !inside;
    });
}

vtkSmartPointer<vtkPolyData> Scaled(vtkPolyData* mesh, double factor)
{
  vtkNew<vtkTransform> t;
  t->Scale(factor, factor, factor);
  vtkNew<vtkTransformPolyDataFilter> f;
  f->SetInputData(mesh);
  f->SetTransform(t);
  f->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  f->Update();
  return f->GetOutput();
}

vtkSmartPointer<vtkPolyData> Translated(vtkPolyData* mesh, const Vec3& offset)
{
  vtkNew<vtkTransform> t;
  t->Translate(offset[0], offset[1], offset[2]);
  vtkNew<vtkTransformPolyDataFilter> f;
  f->SetInputData(mesh);
  f->SetTransform(t);
  f->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  f->Update();
  return f->GetOutput();
}

vtkSmartPointer<vtkPolyData> Reversed(vtkPolyData* mesh, double share)
{
  vtkNew<vtkCellArray> polys;
  const int every = share >= 1.0 ? 1 : std::max(1, static_cast<int>(std::lround(1.0 / share)));
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    std::vector<vtkIdType> cell(ids, ids + n);
    if (it->GetCurrentCellId() % every == 0)
    {
      std::reverse(cell.begin(), cell.end());
    }
    polys->InsertNextCell(n, cell.data());
  }
  return WithPolys(mesh, polys);
}

vtkSmartPointer<vtkPolyData> PointCloud(vtkPolyData* mesh)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    double c[3] = { 0, 0, 0 }, p[3], normal[3];
    for (vtkIdType k = 0; k < n; ++k)
    {
      mesh->GetPoint(ids[k], p);
      vtkMath::Add(c, p, c);
    }
    vtkMath::MultiplyScalar(c, 1.0 / n);
    FaceNormal(mesh, n, ids, normal);
    if (!std::isfinite(normal[0]) || vtkMath::Norm(normal) < 0.5)
    {
      continue; // a degenerate face: no point for it
    }
    points->InsertNextPoint(c);
    normals->InsertNextTuple(normal);
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->GetPointData()->SetNormals(normals);
  return cloud;
}

vtkSmartPointer<vtkPolyData> Noisy(vtkPolyData* mesh, double sigma, unsigned seed)
{
  std::mt19937 engine(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(mesh);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    for (double& x : p)
    {
      x += noise(engine);
    }
    out->GetPoints()->SetPoint(i, p);
  }
  return out;
}

vtkSmartPointer<vtkPolyData> Merged(vtkPolyData* a, vtkPolyData* b)
{
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(a);
  append->AddInputData(b);
  append->Update();
  return append->GetOutput();
}

GraphStats Analyze(vtkPolyData* graph)
{
  GraphStats stats;
  stats.Vertices = static_cast<int>(graph->GetNumberOfPoints());
  std::vector<int> parent(stats.Vertices);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int i)
  { return parent[i] == i ? i : parent[i] = find(parent[i]); };
  std::map<std::pair<vtkIdType, vtkIdType>, int> edges;
  std::vector<int> degree(stats.Vertices, 0);
  auto it = vtk::TakeSmartPointer(graph->GetLines()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    for (vtkIdType k = 1; k < n; ++k)
    {
      const auto e = std::minmax(ids[k - 1], ids[k]);
      if (edges.emplace(e, 1).second)
      {
        ++degree[e.first];
        ++degree[e.second];
        parent[find(static_cast<int>(e.first))] = find(static_cast<int>(e.second));
      }
    }
  }
  for (int v = 0; v < stats.Vertices; ++v)
  {
    stats.Components += find(v) == v;
    stats.Ends += degree[v] == 1;
    stats.Junctions += degree[v] >= 3;
    stats.MaxDegree = std::max(stats.MaxDegree, degree[v]);
  }
  stats.Loops = static_cast<int>(edges.size()) - stats.Vertices + stats.Components;
  return stats;
}

namespace
{
std::vector<int> Degrees(vtkPolyData* graph)
{
  std::vector<int> degree(graph->GetNumberOfPoints(), 0);
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  auto it = vtk::TakeSmartPointer(graph->GetLines()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    for (vtkIdType k = 1; k < n; ++k)
    {
      if (edges.insert(std::minmax(ids[k - 1], ids[k])).second)
      {
        ++degree[ids[k - 1]];
        ++degree[ids[k]];
      }
    }
  }
  return degree;
}
}

double MaxDistanceToAxis(
  vtkPolyData* graph, const std::vector<Segment>& axis, int minDegree, int maxDegree)
{
  const std::vector<int> degree = Degrees(graph);
  double worst = 0, p[3];
  for (vtkIdType i = 0; i < graph->GetNumberOfPoints(); ++i)
  {
    if (degree[i] >= minDegree && degree[i] <= maxDegree)
    {
      graph->GetPoint(i, p);
      worst = std::max(worst, DistanceToAxis(axis, p));
    }
  }
  return worst;
}

double MaxJunctionDistance(vtkPolyData* graph, const Vec3& point)
{
  const std::vector<int> degree = Degrees(graph);
  double worst = 0, p[3];
  for (vtkIdType i = 0; i < graph->GetNumberOfPoints(); ++i)
  {
    if (degree[i] >= 3)
    {
      graph->GetPoint(i, p);
      worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(p, point.data())));
    }
  }
  return worst;
}

vtkSmartPointer<vtkPolyData> Can(double radius, double height)
{
  vtkNew<vtkCylinderSource> can;
  can->SetRadius(radius);
  can->SetHeight(height);
  can->SetResolution(96);
  can->CappingOn();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(can->GetOutputPort());
  triangles->Update();
  return triangles->GetOutput();
}

double NearestVertex(vtkPolyData* graph, const Vec3& point)
{
  double nearest = 1e9;
  for (vtkIdType i = 0; i < graph->GetNumberOfPoints(); ++i)
  {
    const double* p = graph->GetPoint(i);
    nearest = std::min(nearest, std::hypot(p[0] - point[0], p[1] - point[1], p[2] - point[2]));
  }
  return nearest;
}

Pipeline::Pipeline(vtkPolyData* surface, double dacc, bool refine)
{
  this->Accumulate->SetInputData(surface);
  this->Accumulate->SetAccumulationDistance(dacc);
  this->Vote->SetInputConnection(this->Accumulate->GetOutputPort());
  this->Vote->SetSurfaceData(surface);
  this->Graph->SetInputConnection(this->Vote->GetOutputPort());
  if (refine)
  {
    this->Graph->SetSurfaceData(surface);
  }
}

vtkPolyData* Pipeline::Update()
{
  this->Graph->Update();
  return this->Graph->GetOutput();
}

std::string TempPath(const std::string& name)
{
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string own = test ? std::string(test->name()) + "-" : std::string();
  // (A parameterised test's name has slashes: one file name, not folders.)
  std::replace_if(
    own.begin(), own.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); },
    '_');
  return ::testing::TempDir() + own + std::to_string(static_cast<long>(getpid())) + "-" + name;
}

MessageLog::MessageLog()
{
  vtkNew<vtkCallbackCommand> command;
  command->SetClientData(this);
  command->SetCallback(
    [](vtkObject*, unsigned long event, void* self, void* text)
    {
      auto* log = static_cast<MessageLog*>(self);
      (event == vtkCommand::ErrorEvent ? log->ErrorText : log->WarningText) +=
        static_cast<const char*>(text);
    });
  this->Command = command;
}

void MessageLog::Watch(vtkAlgorithm* algorithm)
{
  algorithm->AddObserver(vtkCommand::ErrorEvent, this->Command);
  algorithm->AddObserver(vtkCommand::WarningEvent, this->Command);
}
}
