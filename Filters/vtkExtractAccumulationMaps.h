// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * @class   vtkExtractAccumulationMaps
 * @brief   the maps of an accumulation or confidence image as point data over a box of voxels
 *
 * The images of vtkNormalAccumulation and vtkAccumulationConfidence hold their maps
 * (`Accumulation`, `Confidence`, `Radius`) as point data when the grid is held
 * whole. A grid over their MaximumNumberOfVoxels, and every grid under MPI, is
 * held in blocks where rays go: the image keeps its grid but its maps are in field
 * data, which a slice or a volume view does not show. This filter gives them back
 * as an image with point data: over the box of voxels VOI (input indices, clamped
 * to the grid; default the whole grid), every SampleRate-th voxel along each axis,
 * as vtkExtractVOI does. The voxels no block holds are 0.
 *
 * Output: vtkImageData with the input's origin, a spacing of SampleRate voxels, and
 * the extent of the sampled voxels in those steps (voxel (i, j, k) of the input is
 * point (i, j, k) / SampleRate of the output); its point data are the maps the
 * input has, with their types (unsigned int counts, float confidence and radius),
 * the confidence (else the counts) as active scalars. An input that is no image of
 * these filters, a box outside the grid, or a box of more sampled voxels than
 * MaximumNumberOfVoxels gives an error and an empty image.
 *
 * Pieces: the output can be asked for any sub-extent, and under MPI each process
 * gives the piece of the box that the pipeline asks of it (ParaView's parallel
 * server: the image renders as pieces, slices and volumes work in parallel): its
 * values come from the processes that hold each block, whatever the cut of the
 * surface. Every process must update the filter together.
 *
 * @sa vtkNormalAccumulation vtkAccumulationConfidence vtkExtractVOI
 */
#ifndef vtkExtractAccumulationMaps_h
#define vtkExtractAccumulationMaps_h

#include "CenterlineVoteFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class vtkMultiProcessController;

class CENTERLINEVOTEFILTERS_EXPORT vtkExtractAccumulationMaps : public vtkImageAlgorithm
{
public:
  static vtkExtractAccumulationMaps* New();
  vtkTypeMacro(vtkExtractAccumulationMaps, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The box of voxels, in the input's voxel indices (imin, imax, jmin, jmax, kmin,
   * kmax), clamped to its grid. Default: 0 to VTK_INT_MAX on each axis, the whole grid.
   */
  vtkSetVector6Macro(VOI, int);
  vtkGetVector6Macro(VOI, int);
  ///@}

  ///@{
  /** Every how many voxels along i, j and k a voxel is kept (at least 1; default 1, 1, 1). */
  vtkSetVector3Macro(SampleRate, int);
  vtkGetVector3Macro(SampleRate, int);
  ///@}

  ///@{
  /**
   * Memory guard: the most voxels the output may have (the sampled box, all pieces
   * together; at least 1; default 268435456, 1 GiB of counts). A larger box is
   * refused with an error that says what to set.
   */
  vtkSetClampMacro(MaximumNumberOfVoxels, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(MaximumNumberOfVoxels, vtkIdType);
  ///@}

  ///@{
  /**
   * The processes that ran the pipeline together (see vtkNormalAccumulation):
   * each holds some of the blocks, and each gives its piece of the box. Defaults to
   * the global controller; null, or one process: this process alone.
   */
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkExtractAccumulationMaps();
  ~vtkExtractAccumulationMaps() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int VOI[6] = { 0, VTK_INT_MAX, 0, VTK_INT_MAX, 0, VTK_INT_MAX };
  int SampleRate[3] = { 1, 1, 1 };
  vtkIdType MaximumNumberOfVoxels = vtkIdType(1) << 28;
  vtkMultiProcessController* Controller = nullptr;

private:
  vtkExtractAccumulationMaps(const vtkExtractAccumulationMaps&) = delete;
  void operator=(const vtkExtractAccumulationMaps&) = delete;
};

#endif
