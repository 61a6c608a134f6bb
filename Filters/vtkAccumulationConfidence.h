// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * @class   vtkAccumulationConfidence
 * @brief   confidence that a voxel lies on a tube's axis: the votes of the rays through it
 *
 * The second step of the centerline extraction by confidence vote. Every ray of
 * vtkNormalAccumulation is walked again and gives one vote to the voxel of largest
 * accumulation along it (the first one, nearest the surface, on a tie). The
 * confidence of a voxel is the share of the rays crossing it that voted for it:
 * votes / accumulation, in [0, 1]. It is close to 1 on a tube's axis and low
 * elsewhere, whether the scan is complete or one-sided.
 *
 * Inputs: port 0, the image of vtkNormalAccumulation (its `Accumulation` array and
 * its rays in its field data); port 1, the surface or point cloud the accumulation
 * was computed from, which must be the same data: one of another size is refused.
 * (An image without the rays in its field data, e.g. from an older file, has them
 * rebuilt from the surface.)
 *
 * Output: the image of port 0 with, as point data, `Accumulation` (passed),
 * `Confidence` (float, votes / accumulation, 0 where the accumulation is below
 * MinimumAccumulation, active scalars) and `Radius` (float, world units: the mean
 * distance from the voxel to the origins of the rays that voted for it, an estimate
 * of the tube radius on the axis; 0 where no ray voted).
 *
 * Multi-threaded with vtkSMPTools; the output does not depend on the number of threads.
 *
 * @sa vtkNormalAccumulation vtkGeodesicCenterlineGraph vtkCenterlineExtraction
 */
#ifndef vtkAccumulationConfidence_h
#define vtkAccumulationConfidence_h

#include "CenterlineVoteFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class vtkMultiProcessController;

class CENTERLINEVOTEFILTERS_EXPORT vtkAccumulationConfidence : public vtkImageAlgorithm
{
public:
  static vtkAccumulationConfidence* New();
  vtkTypeMacro(vtkAccumulationConfidence, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The surface (or oriented point cloud) the accumulation was computed from, on port 1. */
  void SetSurfaceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSurfaceData(vtkDataObject* surface) { this->SetInputData(1, surface); }

  ///@{
  /**
   * Voxels crossed by fewer rays than this get confidence 0 (a count of rays, at
   * least 1; default 2, so that a voxel met by a single ray is never confident).
   */
  vtkSetClampMacro(MinimumAccumulation, int, 1, VTK_INT_MAX);
  vtkGetMacro(MinimumAccumulation, int);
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
  vtkAccumulationConfidence();
  ~vtkAccumulationConfidence() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int MinimumAccumulation = 2;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkAccumulationConfidence(const vtkAccumulationConfidence&) = delete;
  void operator=(const vtkAccumulationConfidence&) = delete;
};

#endif
