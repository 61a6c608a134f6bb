// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * @class   vtkCenterlineExtraction
 * @brief   centerline graph of a tubular surface in one step
 *
 * Runs vtkNormalAccumulation, vtkAccumulationConfidence and
 * vtkGeodesicCenterlineGraph one after the other on its input, with the parameters
 * below (each documented on the filter it belongs to). Use the three filters when
 * you want to look at or reuse the intermediate images.
 *
 * Input: a surface or an oriented point cloud (vtkPolyData), as for
 * vtkNormalAccumulation. Output port 0: the centerline graph, as
 * vtkGeodesicCenterlineGraph makes it. Output port 1: the confidence image
 * (`Accumulation`, `Confidence`, `Radius`) the graph was extracted from.
 *
 * Errors of the inner filters are reported by this filter, and give empty outputs.
 *
 * @sa vtkNormalAccumulation vtkAccumulationConfidence vtkGeodesicCenterlineGraph
 */
#ifndef vtkCenterlineExtraction_h
#define vtkCenterlineExtraction_h

#include "CenterlineVoteFiltersModule.h" // for export macro
#include "vtkNew.h"                      // for members
#include "vtkPolyDataAlgorithm.h"

class vtkImageData;
class vtkNormalAccumulation;
class vtkAccumulationConfidence;
class vtkGeodesicCenterlineGraph;

class vtkMultiProcessController;

class CENTERLINEVOTEFILTERS_EXPORT vtkCenterlineExtraction : public vtkPolyDataAlgorithm
{
public:
  static vtkCenterlineExtraction* New();
  vtkTypeMacro(vtkCenterlineExtraction, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Ray length, world units (see vtkNormalAccumulation). 0 (the default) estimates
   * it from the data (vtkNormalAccumulation::EstimateAccumulationDistance).
   */
  vtkSetClampMacro(AccumulationDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(AccumulationDistance, double);
  ///@}
  ///@{
  /** Voxel edge, world units; 0 (default) = AccumulationDistance / 8. */
  vtkSetClampMacro(VoxelSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(VoxelSize, double);
  ///@}
  ///@{
  /** Rays per voxel face area of surface, in [0.01, 1000]; default 4. */
  vtkSetClampMacro(SamplingDensity, double, 0.01, 1000.0);
  vtkGetMacro(SamplingDensity, double);
  ///@}
  ///@{
  /**
   * Re-estimate the ray normals from the ray origins within NormalSmoothingRadius
   * (0 = 0.18 x the accumulation distance); on by default.
   */
  vtkSetMacro(SmoothNormals, bool);
  vtkGetMacro(SmoothNormals, bool);
  vtkBooleanMacro(SmoothNormals, bool);
  vtkSetClampMacro(NormalSmoothingRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(NormalSmoothingRadius, double);
  ///@}
  ///@{
  /** vtkNormalAccumulation::INWARD, OUTWARD or AUTOMATIC (default). */
  vtkSetClampMacro(OrientationMode, int, 0, 2);
  vtkGetMacro(OrientationMode, int);
  ///@}
  ///@{
  /**
   * The most voxels the maps hold; default 268435456. A larger grid is held in
   * blocks where rays go (see vtkNormalAccumulation::SetMaximumNumberOfVoxels).
   */
  vtkSetClampMacro(MaximumNumberOfVoxels, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(MaximumNumberOfVoxels, vtkIdType);
  ///@}
  ///@{
  /** Voxels crossed by fewer rays get confidence 0; default 2. */
  vtkSetClampMacro(MinimumAccumulation, int, 1, VTK_INT_MAX);
  vtkGetMacro(MinimumAccumulation, int);
  ///@}
  ///@{
  /** Confidence threshold of the axis set, in [0, 1]; default 0.5. */
  vtkSetClampMacro(ConfidenceThreshold, double, 0.0, 1.0);
  vtkGetMacro(ConfidenceThreshold, double);
  ///@}
  ///@{
  /** Dilation radius, world units; 0 (default) = 2 voxels. */
  vtkSetClampMacro(DilationRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(DilationRadius, double);
  ///@}
  ///@{
  /** Geodesic band width, world units; 0 (default) = 3 voxels. */
  vtkSetClampMacro(GeodesicStep, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(GeodesicStep, double);
  ///@}
  ///@{
  /** Parts with fewer confident voxels are dropped; default 8. */
  vtkSetClampMacro(MinimumComponentSize, int, 1, VTK_INT_MAX);
  vtkGetMacro(MinimumComponentSize, int);
  ///@}

  ///@{
  /** Free side branches shorter than this many radii are pruned; default 2. */
  vtkSetClampMacro(SpurLength, double, 0.0, 100.0);
  vtkGetMacro(SpurLength, double);
  ///@}

  ///@{
  /** Pieces of one axis broken by a gap shorter than this many radii are joined; default 2. */
  vtkSetClampMacro(GapLength, double, 0.0, 100.0);
  vtkGetMacro(GapLength, double);
  ///@}

  ///@{
  /** Passes of (non-shrinking) smoothing of the vertices inside branches; default 3. */
  vtkSetClampMacro(BranchSmoothing, int, 0, 100);
  vtkGetMacro(BranchSmoothing, int);
  ///@}

  /** The ray length used by the last run: AccumulationDistance or its estimate. */
  vtkGetMacro(EffectiveAccumulationDistance, double);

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
  /** The inner accumulation on a shallow copy (`surface`) of `input`, with this filter's parameters. */
  void SetUpAccumulation(vtkNormalAccumulation* accumulate, vtkPolyData* input, vtkPolyData* surface);
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double AccumulationDistance = 0.0;
  double VoxelSize = 0.0;
  double SamplingDensity = 4.0;
  bool SmoothNormals = true;
  double NormalSmoothingRadius = 0.0;
  int OrientationMode = 2;
  vtkIdType MaximumNumberOfVoxels = vtkIdType(1) << 28;
  int MinimumAccumulation = 2;
  double ConfidenceThreshold = 0.5;
  double DilationRadius = 0.0;
  double GeodesicStep = 0.0;
  int MinimumComponentSize = 8;
  double SpurLength = 2.0;
  double GapLength = 2.0;
  int BranchSmoothing = 3;
  double EffectiveAccumulationDistance = 0.0;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkCenterlineExtraction(const vtkCenterlineExtraction&) = delete;
  void operator=(const vtkCenterlineExtraction&) = delete;
};

#endif
