// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
//
// Shapes whose centerline is known on paper, and helpers to check a graph
// against it. Shared by the C++ tests.
#ifndef TestShapes_h
#define TestShapes_h

#include "vtkAccumulationConfidence.h"
#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkGeodesicCenterlineGraph.h"
#include "vtkNew.h"
#include "vtkNormalAccumulation.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace testshapes
{
using Vec3 = std::array<double, 3>;

/** A piece of axis: a segment from A to B, radius going from RA to RB. */
struct Segment
{
  Vec3 A;
  Vec3 B;
  double RA;
  double RB;
};

/** The closed surface around the axis segments (round-capped tubes, their union),
 * triangulated at about `edge` world units, with outward winding. */
vtkSmartPointer<vtkPolyData> TubeSurface(const std::vector<Segment>& axis, double edge);

/** A can: a cylinder of `radius` along y from -height / 2 to height / 2, closed by flat
 * caps, 96 faces around, triangulated (vtkCylinderSource). */
vtkSmartPointer<vtkPolyData> Can(double radius, double height);

/** Axis of a straight tube along z from 0 to `length`. */
std::vector<Segment> StraightAxis(double radius, double length);
/** Axis of a torus in the plane z = 0: circle of radius `major`, tube radius `minor`. */
std::vector<Segment> TorusAxis(double major, double minor, int pieces = 96);
/** Axis of a Y: three arms of `length` from the origin in the plane z = 0, 120 degrees apart. */
std::vector<Segment> YAxis(double radius, double length);

/** Distance from p to the nearest axis segment. */
double DistanceToAxis(const std::vector<Segment>& axis, const double p[3]);

/** What a scanner looking along -direction sees: the faces whose normal has a positive
 * component along `direction`. */
vtkSmartPointer<vtkPolyData> OneSided(vtkPolyData* mesh, const Vec3& direction);
/** The mesh scaled by `factor` about the origin. */
vtkSmartPointer<vtkPolyData> Scaled(vtkPolyData* mesh, double factor);
/** The mesh with the winding of every face reversed, or of a `share` of them (every k-th). */
vtkSmartPointer<vtkPolyData> Reversed(vtkPolyData* mesh, double share = 1.0);
/** An oriented point cloud: the face centres with their (winding) normals, no faces
 * (degenerate faces give no point). */
vtkSmartPointer<vtkPolyData> PointCloud(vtkPolyData* mesh);
/** The mesh without the faces whose centre lies in the box from `low` to `high`: a hole. */
vtkSmartPointer<vtkPolyData> WithoutBox(vtkPolyData* mesh, const Vec3& low, const Vec3& high);
/** The mesh with only the faces whose centre `keep` accepts. */
vtkSmartPointer<vtkPolyData> WithFacesWhere(
  vtkPolyData* mesh, const std::function<bool(const Vec3& centre)>& keep);
/** The mesh with only the faces whose centre lies within `radius` of `centre`: tubes cut open. */
vtkSmartPointer<vtkPolyData> WithinBall(vtkPolyData* mesh, const Vec3& centre, double radius);
/** Translate the mesh by `offset`. */
vtkSmartPointer<vtkPolyData> Translated(vtkPolyData* mesh, const Vec3& offset);
/** The mesh with Gaussian noise of `sigma` on every vertex coordinate (seeded, repeatable). */
vtkSmartPointer<vtkPolyData> Noisy(vtkPolyData* mesh, double sigma, unsigned seed = 1);
/** Two meshes in one vtkPolyData. */
vtkSmartPointer<vtkPolyData> Merged(vtkPolyData* a, vtkPolyData* b);

/**
 * The three filters chained on `surface`, as a user would: the accumulation with
 * ray length `dacc`, the confidence, and the graph, which gets the surface too
 * (for sub-voxel vertices) unless `refine` is false. Nothing runs until Update.
 */
struct Pipeline
{
  vtkNew<vtkNormalAccumulation> Accumulate;
  vtkNew<vtkAccumulationConfidence> Vote;
  vtkNew<vtkGeodesicCenterlineGraph> Graph;
  Pipeline(vtkPolyData* surface, double dacc, bool refine = true);
  vtkPolyData* Update();
};

/** Topology of a graph made by vtkGeodesicCenterlineGraph. */
struct GraphStats
{
  int Vertices = 0;
  int Components = 0;
  int Ends = 0;      // degree 1
  int Junctions = 0; // degree 3 or more
  int MaxDegree = 0;
  int Loops = 0; // independent cycles: edges - vertices + components
};
GraphStats Analyze(vtkPolyData* graph);

/** Largest distance from a graph vertex to the axis; `minDegree`..`maxDegree` select the
 * vertices by their number of edges (all by default). */
double MaxDistanceToAxis(
  vtkPolyData* graph, const std::vector<Segment>& axis, int minDegree = 0, int maxDegree = 1 << 30);
/** Largest distance from a junction (degree 3 or more) to `point`. */
double MaxJunctionDistance(vtkPolyData* graph, const Vec3& point);
/** Distance from `point` to the graph vertex nearest it (1e9 without vertices). */
double NearestVertex(vtkPolyData* graph, const Vec3& point);

/** Records the error and warning messages of algorithms. */
class MessageLog
{
public:
  MessageLog();
  void Watch(vtkAlgorithm* algorithm);
  const std::string& Errors() const { return this->ErrorText; }
  const std::string& Warnings() const { return this->WarningText; }

private:
  std::string ErrorText;
  std::string WarningText;
  vtkSmartPointer<vtkCommand> Command;
};

/**
 * A path in the temporary folder for a file called `name`, unique to the running
 * test and process: tests run side by side (ctest -j, two clones on one machine).
 */
std::string TempPath(const std::string& name);

/** What a reader (vtkOFFReader, vtkPointListReader) made of `text` as the file `name`. */
struct ReadResult
{
  vtkSmartPointer<vtkPolyData> Output;
  std::string Errors;
};
template <typename Reader>
ReadResult ReadAsFile(const std::string& text, const std::string& name)
{
  const std::string path = TempPath(name);
  {
    std::ofstream file(path, std::ios::binary);
    file << text;
  }
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  MessageLog log;
  log.Watch(reader);
  reader->Update();
  std::remove(path.c_str());
  return { reader->GetOutput(), log.Errors() };
}
}

#endif
