// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * @class   vtkNormalAccumulation
 * @brief   count, in every voxel, the rays cast inward from a surface along its normals
 *
 * The first step of the centerline extraction by confidence vote (Kerautret,
 * Kr&auml;henb&uuml;hl, Debled-Rennesson and Lachaud). Rays of length
 * AccumulationDistance are cast from the input along its inward normals; the
 * output image counts, in each voxel, the rays that cross it. Rays of a tube meet
 * on its axis, so the count peaks there, even for a partial (one-sided) scan.
 *
 * Input: a vtkPolyData, either
 * - a surface (polygons or triangle strips): rays start from samples spread evenly
 *   over its area, SamplingDensity per voxel face area, so that the result does not
 *   depend on how the surface is triangulated; the normal of a face is its cell-data
 *   normals array when there is one, else the winding (v1 - v0) x (v2 - v0); or
 * - a point cloud (points, no faces), with a point-data normals array or without
 *   (the normals then estimated from the points): one ray per point, a dense cloud
 *   thinned to three times SamplingDensity rays per voxel face area.
 *
 * Output: a vtkImageData over the bounding box of the input padded by
 * AccumulationDistance, voxels of VoxelSize (world units), with the point-data array
 * `Accumulation` (unsigned int, active scalars). Every ray is walked exactly, voxel
 * by voxel, and counts once in each voxel it crosses. The field data carries what
 * vtkAccumulationConfidence and vtkGeodesicCenterlineGraph need to walk the same
 * rays again without sampling the surface again: `AccumulationDistance`,
 * `SamplingDensity`, `NormalSmoothingRadius`, `RayOrigins` and `RayNormals` (3
 * components per ray; the origins are floats when the input's points are, the rays
 * then cast from their positions rounded to floats, doubles otherwise), `RayAlongNormal` (one bit
 * per ray: 1 when the ray went along its normal, 0 against it) and `AccumulatedSurface` (the
 * numbers of points and cells of the input, to check that the next filters get the same surface).
 *
 * OrientationMode says which way the normals point. INWARD and OUTWARD trust them;
 * AUTOMATIC (the default) decides for every ray on its own: rays of a tube converge
 * on the inside and diverge on the outside, so it first accumulates both directions,
 * then keeps for each sample the direction whose ray meets the larger count. This
 * repairs flipped and inconsistent normals, for meshes and point clouds alike.
 * Where both rays meet the same largest count, a mesh's ray goes against its
 * normal (the convention of meshes: faces wound outward) and a point cloud's
 * where it meets more counts in all, so that a cloud's rays do not depend on
 * which way its normals point, or whether it has any.
 *
 * The work is multi-threaded with vtkSMPTools; the image does not depend on the
 * number of threads. It holds 4 bytes per voxel.
 *
 * @sa vtkAccumulationConfidence vtkGeodesicCenterlineGraph vtkCenterlineExtraction
 */
#ifndef vtkNormalAccumulation_h
#define vtkNormalAccumulation_h

#include "CenterlineVoteFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include "vtkTimeStamp.h" // for EstimateTime

#include <string> // for Estimate

class vtkPolyData;

class vtkMultiProcessController;

class CENTERLINEVOTEFILTERS_EXPORT vtkNormalAccumulation : public vtkImageAlgorithm
{
public:
  static vtkNormalAccumulation* New();
  vtkTypeMacro(vtkNormalAccumulation, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Which way the input normals point. */
  enum OrientationModes
  {
    INWARD = 0,
    OUTWARD = 1,
    AUTOMATIC = 2
  };

  ///@{
  /**
   * Length of every ray, in world units: set it larger than the radius of the
   * widest tube. 0 (the default) estimates it with EstimateAccumulationDistance
   * (vtkCenterlineExtraction then halves it for the thinner tubes, by octaves).
   * When it is estimated from the walls of a closed surface, a ray that meets no
   * wall within it goes on across space wider than it is long (a cavity, or open
   * space between two parts, which it then bridges), up to 8 times it, to the wall
   * across; the output's field data RayLengths then holds each ray's. A length set
   * here overrides both: it is every ray's, and the composite runs one scale.
   */
  vtkSetClampMacro(AccumulationDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(AccumulationDistance, double);
  ///@}

  ///@{
  /**
   * Edge of a voxel, in world units. 0 (the default) chooses AccumulationDistance / 8,
   * so the same shape in metres and in millimetres gives the same centerline.
   */
  vtkSetClampMacro(VoxelSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(VoxelSize, double);
  ///@}

  /** The ray length of the last run: AccumulationDistance, or its estimate. */
  vtkGetMacro(EffectiveAccumulationDistance, double);

  /** The voxel size of the last run: VoxelSize, or its automatic value. */
  double GetEffectiveVoxelSize() const
  {
    return this->ResolveVoxelSize(this->EffectiveAccumulationDistance);
  }

  /**
   * An AccumulationDistance for `surface`, in its units, from the data's own scale:
   * 1.5 times the local radius below which 90% of the surface lies, the local radius
   * being half the distance from a face to the opposite wall along its normal
   * (every face up to 50 000, a sample of faces beyond). When fewer than half of
   * the faces see an opposite wall (a scan of one side, a point cloud), 1.5 times
   * the radius that 90% of the axis votes are within in a first, coarse pass (rays
   * of a quarter of the bounding-box diagonal, voxels of 1/128 of it); there, tubes
   * thinner than about 1/100 of the diagonal need a value set by hand. 0 when
   * neither finds one.
   */
  static double EstimateAccumulationDistance(vtkPolyData* surface);

  ///@{
  /**
   * Rays cast per voxel face area (VoxelSize squared) of surface, in [0.01, 1000];
   * default 4. A point cloud casts one ray per point where it is sparser than three
   * times this (its points are noisy, a mesh's samples lie on its faces), and is
   * thinned to about that density where it is denser.
   */
  vtkSetClampMacro(SamplingDensity, double, 0.01, 1000.0);
  vtkGetMacro(SamplingDensity, double);
  ///@}

  ///@{
  /**
   * Re-estimate each ray's normal as the normal at its origin of the quadric that
   * fits the ray origins within NormalSmoothingRadius best (world units; 0, the
   * default, means 0.18 times the accumulation distance, about a quarter of the
   * widest tube's radius), turned to agree with the ray's own; the quadric's slopes
   * are shrunk towards those of the neighbours' plane by their signal to noise. On
   * by default: the noise of a scan tilts face normals, and tilted rays meet off the
   * axis, towards the scanned side. (A plane through the neighbours would be tilted
   * at the edges of a partial scan, where they all lie on one side.)
   */
  vtkSetMacro(SmoothNormals, bool);
  vtkGetMacro(SmoothNormals, bool);
  vtkBooleanMacro(SmoothNormals, bool);
  vtkSetClampMacro(NormalSmoothingRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(NormalSmoothingRadius, double);
  ///@}

  ///@{
  /** Which way the normals point: INWARD, OUTWARD or AUTOMATIC (default). */
  vtkSetClampMacro(OrientationMode, int, INWARD, AUTOMATIC);
  vtkGetMacro(OrientationMode, int);
  void SetOrientationModeToInward() { this->SetOrientationMode(INWARD); }
  void SetOrientationModeToOutward() { this->SetOrientationMode(OUTWARD); }
  void SetOrientationModeToAutomatic() { this->SetOrientationMode(AUTOMATIC); }
  const char* GetOrientationModeAsString() const;
  ///@}

  ///@{
  /**
   * Memory guard: the most voxels the maps hold (default 268435456, i.e. 1 GiB of
   * counts). A grid within it is held whole: the images have point-data arrays.
   * A larger grid is held in blocks of 4^3 voxels, only those some ray counts
   * (a tube network touches a small share of its bounding box): the images then
   * keep their grid but no point-data arrays, and carry the maps in field data
   * (with `AccumulationBlocks`, the list of blocks, and `AccumulationBlockSize`, 4),
   * which the next filters read. A grid whose blocks hold more than this, or that
   * has more than a 64th of this many pages of 16^3 blocks (at the default, grids
   * of up to about 1.1e12 voxels are accepted), is refused with an error naming its
   * size; raise VoxelSize or this limit.
   */
  vtkSetClampMacro(MaximumNumberOfVoxels, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(MaximumNumberOfVoxels, vtkIdType);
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
  vtkNormalAccumulation();
  ~vtkNormalAccumulation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double ResolveVoxelSize(double accumulationDistance) const;
  /** Where the voxel size comes from, for messages: "" when VoxelSize is set. */
  std::string VoxelSizeOrigin() const;
  /** AccumulationDistance, or its estimate for `input` (kept while nothing changes). */
  double ResolveAccumulationDistance(vtkPolyData* input, std::string& error);
  /**
   * EstimateAccumulationDistance, with the error of the input when it cannot give
   * rays, and whether it came from the walls of a closed surface (`fromWalls`).
   */
  static double Estimate(vtkPolyData* surface, std::string& error,
    vtkMultiProcessController* controller, bool* fromWalls = nullptr);

  double AccumulationDistance = 0.0;
  double EffectiveAccumulationDistance = 0.0;
  double Estimated = 0.0;
  bool EstimatedFromWalls = false;
  std::string EstimateError;
  vtkPolyData* EstimatedFor = nullptr; // compared, never dereferenced
  vtkTimeStamp EstimateTime;
  double VoxelSize = 0.0;
  double SamplingDensity = 4.0;
  bool SmoothNormals = true;
  double NormalSmoothingRadius = 0.0;
  int OrientationMode = AUTOMATIC;
  vtkIdType MaximumNumberOfVoxels = vtkIdType(1) << 28;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkNormalAccumulation(const vtkNormalAccumulation&) = delete;
  void operator=(const vtkNormalAccumulation&) = delete;
};

#endif
