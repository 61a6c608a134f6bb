// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * @class   vtkGeodesicCenterlineGraph
 * @brief   the centerline graph of the confident voxels, by bands of geodesic distance
 *
 * The third step of the centerline extraction by confidence vote. The voxels of
 * confidence at least ConfidenceThreshold form thin sets along the tube axes; they
 * are dilated by a ball of DilationRadius so that the pieces of one axis join.
 * Every connected part of the dilated set with at least MinimumComponentSize
 * confident voxels (or as many votes as that many of the set's median confident
 * voxels: rays converged on it) gives its own part of the graph (two separate tubes give two
 * graphs): the geodesic distance inside the part is computed by fast marching from
 * its voxel of largest accumulation, and cut into bands of width GeodesicStep. Each
 * connected piece of a band is one vertex of the graph, at the barycentre of its
 * voxels weighted by their votes; two pieces of consecutive bands that touch are
 * joined by an edge. Where a tube closes a loop the bands meet and the graph closes
 * it too. With the surface on port 1, vertices then move onto the rays that voted
 * for them (sub-voxel, on the axis; ends at the centre of the end caps). Pieces of
 * one axis broken by a gap shorter than GapLength radii are joined (a ring broken
 * by a hole closes again); junctions joined by short edges, and loops shorter than
 * the tube's circumference, become one vertex; ends that no ray voted for (the
 * dilation's tips) and side branches shorter than SpurLength radii are pruned;
 * junctions go where their branches' axes meet, and the vertices inside branches
 * are smoothed (BranchSmoothing).
 *
 * Input: the image of vtkAccumulationConfidence, with point-data `Confidence`,
 * `Accumulation` and `Radius` and the rays in its field data; optionally, on port 1,
 * the surface it was computed from (see SetSurfaceConnection).
 *
 * Output: a vtkPolyData whose points are the graph vertices and whose cells are one
 * polyline per branch, from an end or a junction to the next end or junction
 * (junction points are shared, a closed loop without junction is one polyline that
 * ends where it starts; an isolated vertex is a vertex cell). Point data: `Radius`
 * (world units: the mean distance from the vertex's axis, the direction its rays'
 * lines leave free, to the origins of its rays; at a junction, or without the
 * surface, the vote-weighted mean of the voxels' radius), `Confidence`
 * (vote-weighted mean) and `Degree` (number of edges at the vertex: 1 at ends, 3 or more at
 * junctions). Cell data: `BranchId` (0, 1, ...) and `Length` (world units).
 *
 * @sa vtkNormalAccumulation vtkAccumulationConfidence vtkCenterlineExtraction
 */
#ifndef vtkGeodesicCenterlineGraph_h
#define vtkGeodesicCenterlineGraph_h

#include "CenterlineVoteFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkMultiProcessController;

class CENTERLINEVOTEFILTERS_EXPORT vtkGeodesicCenterlineGraph : public vtkPolyDataAlgorithm
{
public:
  static vtkGeodesicCenterlineGraph* New();
  vtkTypeMacro(vtkGeodesicCenterlineGraph, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Optional, port 1: the surface the accumulation was computed from. With it, each
   * vertex moves to the point nearest the lines of the rays that voted for it, a
   * sub-voxel position (on the axis of a tube, at the centre of an end cap), and
   * its radius is measured from there. Without it, vertices stay at the barycentres.
   */
  void SetSurfaceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSurfaceData(vtkDataObject* surface) { this->SetInputData(1, surface); }

  ///@{
  /** Voxels of at least this confidence (and one vote) form the axis set, in [0, 1]; default 0.5.
   */
  vtkSetClampMacro(ConfidenceThreshold, double, 0.0, 1.0);
  vtkGetMacro(ConfidenceThreshold, double);
  ///@}

  ///@{
  /**
   * Radius of the ball the confident voxels are dilated by, in world units. 0 (the
   * default) means 2 voxels, the paper's value; it is never less than one voxel.
   */
  vtkSetClampMacro(DilationRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(DilationRadius, double);
  ///@}

  ///@{
  /**
   * Width of the geodesic bands, so about the spacing of the graph vertices along a
   * branch, in world units. 0 (the default) means 3 voxels, the paper's value.
   */
  vtkSetClampMacro(GeodesicStep, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(GeodesicStep, double);
  ///@}

  ///@{
  /** Connected parts with fewer confident voxels than this are dropped as noise; default 4 (an
   * axis as short as half the ray length still counts: a wide, short can). A smaller part
   * with as many votes as this many of the set's median confident voxels is kept: rays
   * converged on it (the centre of a noisy round cap, cut off from its tube's axis). */
  vtkSetClampMacro(MinimumComponentSize, int, 1, VTK_INT_MAX);
  vtkGetMacro(MinimumComponentSize, int);
  ///@}

  ///@{
  /**
   * Side branches that end free and are shorter than SpurLength times the tube
   * radius at their junction (or the geodesic step, where the tube is thinner than
   * that) are removed as noise, in [0, 100]; default 2, 0 keeps all.
   */
  vtkSetClampMacro(SpurLength, double, 0.0, 100.0);
  vtkGetMacro(SpurLength, double);
  ///@}

  ///@{
  /**
   * Holes in a scan, or confidence that thins out, can break one tube's axis into
   * separate pieces. A free end that points (within 60 degrees) at a vertex of
   * another piece closer than GapLength times the local scale (the larger radius of
   * the two, or the geodesic step where tubes are thinner than that) is joined to it, nearest
   * gaps first; so is a free end within the other piece's tube (closer than their
   * radii together), whichever way it faces, where its piece leaves the other (a
   * branch that lost its junction). A gap within one piece closes a loop only
   * between two free ends that face each other, and if the loop is longer than the
   * tube's circumference. With the surface connected, pieces whose tubes come
   * closer than its median edge length (their axes closer than their radii and
   * that) are joined too, at their closest vertices: the surface cannot show a
   * narrower gap (a neuron's mesh of 30 to 90 pieces); not a piece that runs
   * alongside the other (every vertex that close to it, over more than its tube's
   * width). In [0, 100]; default 2, 0 joins nothing. Two separate tubes whose axes
   * come that close would be touching.
   */
  vtkSetClampMacro(GapLength, double, 0.0, 100.0);
  vtkGetMacro(GapLength, double);
  ///@}

  ///@{
  /**
   * Passes of Taubin smoothing (a step towards the mean of the two neighbours, then
   * a smaller one back, so that curves do not shrink) of the vertices inside
   * branches, ends and junctions fixed: noise scatters them about the axis. In
   * [0, 100]; default 3, 0 leaves them where their rays put them.
   */
  vtkSetClampMacro(BranchSmoothing, int, 0, 100);
  vtkGetMacro(BranchSmoothing, int);
  ///@}

  ///@{
  /**
   * The processes that run the pipeline together, each with a piece of the surface
   * (ParaView's parallel server, or a VTK script under MPI): they agree on the grid
   * and add up their counts and votes, so that the pieces give the same result as
   * the whole surface on one process. Defaults to the global controller; null, or
   * one process: this process alone.
   */
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkGeodesicCenterlineGraph();
  ~vtkGeodesicCenterlineGraph() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double ConfidenceThreshold = 0.5;
  double DilationRadius = 0.0;
  double GeodesicStep = 0.0;
  int MinimumComponentSize = 4;
  double SpurLength = 2.0;
  double GapLength = 2.0;
  int BranchSmoothing = 3;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkGeodesicCenterlineGraph(const vtkGeodesicCenterlineGraph&) = delete;
  void operator=(const vtkGeodesicCenterlineGraph&) = delete;
};

#endif
