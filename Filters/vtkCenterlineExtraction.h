// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * @class   vtkCenterlineExtraction
 * @brief   centerline graph of a tubular surface in one step
 *
 * Runs vtkNormalAccumulation, vtkAccumulationConfidence and
 * vtkGeodesicCenterlineGraph one after the other on its input, with the parameters
 * below (each documented on the filter it belongs to), and with ComputeGeometry or
 * ComputeSections vtkCenterlineGeometry on the graph. Use the filters one by one
 * when you want to look at or reuse the intermediate images.
 *
 * Input: a surface or a point cloud (vtkPolyData), as for vtkNormalAccumulation,
 * or a segmentation image (vtkImageData: a mask, label map or level set), whose
 * boundary vtkImageSurface makes first (ImageMode, ImageLabel, ImageIsoValue). Output port 0: the
 * centerline graph, as vtkGeodesicCenterlineGraph makes it, or with ComputeGeometry (or
 * ComputeSections) measured by vtkCenterlineGeometry (each branch with points of its own, and the
 * measures' arrays; the graph itself stays at GetCenterlineGraph()).
 * Output port 1: the confidence image
 * (`Accumulation`, `Confidence`, `Radius`) the graph was extracted from.
 *
 * Errors of the inner filters are reported by this filter, and give empty outputs.
 *
 * @sa vtkNormalAccumulation vtkAccumulationConfidence vtkGeodesicCenterlineGraph
 * vtkCenterlineGeometry
 */
#ifndef vtkCenterlineExtraction_h
#define vtkCenterlineExtraction_h

#include "CenterlineVoteFiltersModule.h" // for export macro
#include "vtkAccumulationConfidence.h"   // for members
#include "vtkCenterlineGeometry.h"       // for members
#include "vtkGeodesicCenterlineGraph.h"  // for members
#include "vtkImageSurface.h"             // for members
#include "vtkNew.h"                      // for members
#include "vtkNormalAccumulation.h"       // for members
#include "vtkPolyData.h"                 // for members
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class vtkImageData;

class vtkMultiProcessController;

class CENTERLINEVOTEFILTERS_EXPORT vtkCenterlineExtraction : public vtkPolyDataAlgorithm
{
public:
  static vtkCenterlineExtraction* New();
  vtkTypeMacro(vtkCenterlineExtraction, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // The parameters are those of the inner filters, forwarded: each keeps its
  // range and default in one place, the filter it belongs to.
  ///@{
  /** An image input: how its surface is found. See vtkImageSurface::SetImageMode (range,
   * default). */
  void SetImageMode(int value);
  int GetImageMode();
  ///@}
  ///@{
  /** An image input: the label inside; 0, every non-zero voxel. See
   * vtkImageSurface::SetImageLabel. */
  void SetImageLabel(int value);
  int GetImageLabel();
  ///@}
  ///@{
  /** An image input: the level set's value. See vtkImageSurface::SetImageIsoValue. */
  void SetImageIsoValue(double value);
  double GetImageIsoValue();
  ///@}
  ///@{
  /** Ray length, world units; 0: estimated from the data. See
   * vtkNormalAccumulation::SetAccumulationDistance (range, default). */
  void SetAccumulationDistance(double value);
  double GetAccumulationDistance();
  ///@}
  ///@{
  /** Voxel edge, world units; 0: AccumulationDistance / 8. See vtkNormalAccumulation::SetVoxelSize
   * (range, default). */
  void SetVoxelSize(double value);
  double GetVoxelSize();
  ///@}
  ///@{
  /** Rays per voxel face area of surface. See vtkNormalAccumulation::SetSamplingDensity (range,
   * default). */
  void SetSamplingDensity(double value);
  double GetSamplingDensity();
  ///@}
  ///@{
  /** Whether ray normals are fitted to the ray origins around each. See
   * vtkNormalAccumulation::SetSmoothNormals (range, default). */
  void SetSmoothNormals(bool value);
  bool GetSmoothNormals();
  void SmoothNormalsOn() { this->SetSmoothNormals(true); }
  void SmoothNormalsOff() { this->SetSmoothNormals(false); }
  ///@}
  ///@{
  /** Radius of that fit, world units; 0: a share of the ray length. See
   * vtkNormalAccumulation::SetNormalSmoothingRadius (range, default). */
  void SetNormalSmoothingRadius(double value);
  double GetNormalSmoothingRadius();
  ///@}
  ///@{
  /** vtkNormalAccumulation::INWARD, OUTWARD or AUTOMATIC. See
   * vtkNormalAccumulation::SetOrientationMode (range, default). */
  void SetOrientationMode(int value);
  int GetOrientationMode();
  ///@}
  ///@{
  /** The most voxels the maps hold whole; a larger grid is held in blocks. See
   * vtkNormalAccumulation::SetMaximumNumberOfVoxels (range, default). */
  void SetMaximumNumberOfVoxels(vtkIdType value);
  vtkIdType GetMaximumNumberOfVoxels();
  ///@}
  ///@{
  /** Voxels crossed by fewer rays get no vote. See
   * vtkAccumulationConfidence::SetMinimumAccumulation (range, default). */
  void SetMinimumAccumulation(int value);
  int GetMinimumAccumulation();
  ///@}
  ///@{
  /** Confidence of the axis set. See vtkGeodesicCenterlineGraph::SetConfidenceThreshold (range,
   * default). */
  void SetConfidenceThreshold(double value);
  double GetConfidenceThreshold();
  ///@}
  ///@{
  /** Dilation radius, world units; 0: 2 voxels. See vtkGeodesicCenterlineGraph::SetDilationRadius
   * (range, default). */
  void SetDilationRadius(double value);
  double GetDilationRadius();
  ///@}
  ///@{
  /** Geodesic band width, world units; 0: 3 voxels. See vtkGeodesicCenterlineGraph::SetGeodesicStep
   * (range, default). */
  void SetGeodesicStep(double value);
  double GetGeodesicStep();
  ///@}
  ///@{
  /** Parts with fewer confident voxels are dropped. See
   * vtkGeodesicCenterlineGraph::SetMinimumComponentSize (range, default). */
  void SetMinimumComponentSize(int value);
  int GetMinimumComponentSize();
  ///@}
  ///@{
  /** Free side branches shorter than this many radii are pruned. See
   * vtkGeodesicCenterlineGraph::SetSpurLength (range, default). */
  void SetSpurLength(double value);
  double GetSpurLength();
  ///@}
  ///@{
  /** Gaps shorter than this many radii are joined. See vtkGeodesicCenterlineGraph::SetGapLength
   * (range, default). */
  void SetGapLength(double value);
  double GetGapLength();
  ///@}
  ///@{
  /** Passes of smoothing of the vertices inside branches. See
   * vtkGeodesicCenterlineGraph::SetBranchSmoothing (range, default). */
  void SetBranchSmoothing(int value);
  int GetBranchSmoothing();
  ///@}

  /** The ray length used by the last run: AccumulationDistance or its estimate. */
  ///@{
  /** Resampling spacing of the measured branches, world units; 0: as they are. See
   * vtkCenterlineGeometry::SetSpacing (range, default). */
  void SetSpacing(double value);
  double GetSpacing();
  ///@}
  ///@{
  /** Smoothing of the measured branches, world units; 0: none. See
   * vtkCenterlineGeometry::SetSmoothingLength (range, default). */
  void SetSmoothingLength(double value);
  double GetSmoothingLength();
  ///@}
  ///@{
  /** How far along a branch its direction at a junction is taken, world units. See
   * vtkCenterlineGeometry::SetAngleDistance (range, default). */
  void SetAngleDistance(double value);
  double GetAngleDistance();
  ///@}

  ///@{
  /**
   * Octaves of ray length, for shapes whose tubes span many radii (a vessel tree, a
   * neuron). When the ray length and the voxel are automatic (AccumulationDistance
   * and VoxelSize 0), the graph keeps the tubes of at least two voxels' radius; the
   * surface that they do not explain is run again at half the ray length and voxel,
   * and so on, until every tube is held or NumberOfOctaves have run; the graphs are
   * then joined into one (gaps joined as GapLength says). 1: one scale, the paper's
   * method. Set AccumulationDistance or VoxelSize and there is one scale too. Default
   * 4. Output port 1 is the first octave's image; GetGraphFilter() holds its graph,
   * GetCenterlineGraph() the joined one.
   */
  vtkSetClampMacro(NumberOfOctaves, int, 1, 8);
  vtkGetMacro(NumberOfOctaves, int);
  ///@}

  ///@{
  /**
   * Measure the graph with vtkCenterlineGeometry (output port 0 is then the measured
   * centerline). Off by default: off costs nothing.
   */
  vtkSetMacro(ComputeGeometry, bool);
  vtkGetMacro(ComputeGeometry, bool);
  vtkBooleanMacro(ComputeGeometry, bool);
  ///@}

  ///@{
  /**
   * Also cut the input surface by the planes normal to the branches (section area,
   * radius, sizes; arcs for an open scan), which implies ComputeGeometry. Off by
   * default. With several processes each holds only a piece of the surface: the
   * sections are then not computed (a warning says so).
   */
  vtkSetMacro(ComputeSections, bool);
  vtkGetMacro(ComputeSections, bool);
  vtkBooleanMacro(ComputeSections, bool);
  ///@}

  double GetEffectiveAccumulationDistance();

  ///@{
  /**
   * The three inner filters, to read what they hold (the accumulation image of
   * the last run, for one). Parameters set on them directly are this filter's
   * parameters too (GetMTime follows them).
   */
  vtkImageSurface* GetImageSurfaceFilter() { return this->ImageSurface; }
  vtkNormalAccumulation* GetAccumulationFilter() { return this->Accumulation; }
  vtkAccumulationConfidence* GetConfidenceFilter() { return this->Confidence; }
  vtkGeodesicCenterlineGraph* GetGraphFilter() { return this->Graph; }
  vtkCenterlineGeometry* GetGeometryFilter() { return this->Geometry; }
  ///@}

  /** The latest modification of this filter or of its inner filters' parameters. */
  vtkMTimeType GetMTime() override;

  /**
   * The centerline graph of the last run, before any measures: the octaves' graphs
   * joined (see NumberOfOctaves), or with one octave the graph filter's output.
   */
  vtkPolyData* GetCenterlineGraph() { return this->CenterlineGraph; }

  /** The confidence image of the last run (output port 1). */
  vtkImageData* GetConfidenceImage();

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
  vtkCenterlineExtraction();
  ~vtkCenterlineExtraction() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /**
   * The inner filters' input: a shallow copy of `input` (a surface), or the surface of
   * `input` (an image), made again only when it changed. False, with `error` set,
   * when an image gives no surface.
   */
  bool UpdateSurface(vtkDataObject* input, std::string& error);
  /** True when NumberOfOctaves applies: more than one, the ray length and voxel automatic. */
  bool UsesOctaves();
  /**
   * The octaves after the first (which the inner filters have just run): their graphs
   * and the first one's, joined, into `output` (field data OctaveAccumulationDistances:
   * the ray lengths of the octaves that found something). False when stopped (abort);
   * `warning` says why an octave failed (the octave before it is then kept whole).
   */
  bool RunOctaves(vtkPolyData* output, std::string& warning);

  // The three steps, kept between runs: an unchanged step does not run again (a
  // change of a graph parameter does not sample the surface again).
  vtkNew<vtkImageSurface> ImageSurface; // for an image input
  vtkNew<vtkNormalAccumulation> Accumulation;
  vtkNew<vtkAccumulationConfidence> Confidence;
  vtkNew<vtkGeodesicCenterlineGraph> Graph;
  vtkNew<vtkCenterlineGeometry> Geometry;
  // The octaves after the first, on the surface that the coarser ones left.
  vtkNew<vtkPolyData> OctaveSurface;
  vtkNew<vtkNormalAccumulation> OctaveAccumulation;
  vtkNew<vtkAccumulationConfidence> OctaveConfidence;
  vtkNew<vtkGeodesicCenterlineGraph> OctaveGraph;
  int NumberOfOctaves = 4;
  vtkNew<vtkPolyData> CenterlineGraph; // the graph of the last run, before the measures
  bool ComputeGeometry = false;
  bool ComputeSections = false;
  vtkNew<vtkPolyData> Surface;
  vtkDataObject* SurfaceOf = nullptr; // the input Surface was made from, when
  vtkTimeStamp SurfaceTime;
  bool InnerFailed = false;
  vtkMultiProcessController* Controller = nullptr;

private:
  vtkCenterlineExtraction(const vtkCenterlineExtraction&) = delete;
  void operator=(const vtkCenterlineExtraction&) = delete;
};

#endif
