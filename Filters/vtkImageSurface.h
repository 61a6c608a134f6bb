// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * @class   vtkImageSurface
 * @brief   the boundary surface of a segmentation image, for the rays
 *
 * Turns a 3D image into the surface vtkNormalAccumulation casts its rays from, by
 * VTK's own contouring (vtkFlyingEdges3D), so that segmentations from CT or MR (a
 * binary mask, a label map, a level set) give centerlines as meshes do:
 *
 * - MASK: the boundary of the voxels of ImageLabel, or of every non-zero voxel when
 *   ImageLabel is 0 (the default): the contour at 1/2 of the image that is 1 there and 0
 *   elsewhere (vtkImageThreshold), half a voxel out from the voxel centres;
 * - LEVEL_SET: the contour at ImageIsoValue (default 0) of the scalars, inside negative
 *   (a signed distance, VMTK's level sets);
 * - AUTOMATIC (the default): LEVEL_SET when the scalars are floating-point and some
 *   are negative, MASK otherwise.
 *
 * The image's point scalars are read (the active ones, or the first array). Its
 * origin and spacing are kept: the surface is in world coordinates. The
 * output has triangles only; their winding's normals point either way, and the
 * automatic orientation of vtkNormalAccumulation decides each ray's way.
 *
 * Errors, each with an empty output: no scalars, a 2D image, no voxel of the label
 * (or no non-zero voxel), a level set that never crosses ImageIsoValue.
 *
 * @sa vtkCenterlineExtraction (which takes an image directly) vtkNormalAccumulation
 */
#ifndef vtkImageSurface_h
#define vtkImageSurface_h

#include "CenterlineVoteFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkImageData;

class CENTERLINEVOTEFILTERS_EXPORT vtkImageSurface : public vtkPolyDataAlgorithm
{
public:
  static vtkImageSurface* New();
  vtkTypeMacro(vtkImageSurface, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    AUTOMATIC = 0,
    MASK = 1,
    LEVEL_SET = 2
  };

  ///@{
  /** How the image gives its surface (see above). Default AUTOMATIC. */
  vtkSetClampMacro(ImageMode, int, AUTOMATIC, LEVEL_SET);
  vtkGetMacro(ImageMode, int);
  void SetImageModeToAutomatic() { this->SetImageMode(AUTOMATIC); }
  void SetImageModeToMask() { this->SetImageMode(MASK); }
  void SetImageModeToLevelSet() { this->SetImageMode(LEVEL_SET); }
  const char* GetImageModeAsString() const;
  ///@}

  ///@{
  /** MASK: the label whose voxels are inside; 0 (default): every non-zero voxel. */
  vtkSetMacro(ImageLabel, int);
  vtkGetMacro(ImageLabel, int);
  ///@}

  ///@{
  /** LEVEL_SET: the value of the surface, in the scalars' units. Default 0. */
  vtkSetMacro(ImageIsoValue, double);
  vtkGetMacro(ImageIsoValue, double);
  ///@}

  /** The mode used for `image` (AUTOMATIC resolved), MASK when it has no scalars. */
  int ResolveMode(vtkImageData* image) const;

protected:
  vtkImageSurface() = default;
  ~vtkImageSurface() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int ImageMode = AUTOMATIC;
  int ImageLabel = 0;
  double ImageIsoValue = 0;

private:
  vtkImageSurface(const vtkImageSurface&) = delete;
  void operator=(const vtkImageSurface&) = delete;
};

#endif
