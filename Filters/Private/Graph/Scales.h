// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * The lengths the stages of the graph (vtkGeodesicCenterlineGraph) work at: each
 * derived here, in one place, from the filter's parameters and the voxel size, so
 * that no stage sets a scale of its own.
 */
#ifndef CenterlineVoteGraphScales_h
#define CenterlineVoteGraphScales_h

namespace centerlinevote
{
namespace graph
{

struct Scales
{
  /** The voxel size (world units). */
  double Voxel = 1;
  /** The dilation's ball radius (voxels): DilationRadius, 0 meaning 2 voxels; Dilate keeps it at
   * least 1. */
  double Dilation = 2;
  /** The band width (voxels): GeodesicStep, 0 meaning 3 voxels. */
  double BandStep = 3;
  /** How far PlaceOnRays may move a vertex from its barycentre (world units): one band. */
  double PlacementMove = 3;
  /** The smallest scale of gaps and spurs (world units), where tubes are thinner than a band: one
   * band. */
  double SmallestRepair = 3;
  /** How far PlaceJunctions may move a junction (world units): two bands. */
  double JunctionMove = 6;

  /** The scales for `voxel`-sized voxels, of the filter's `dilationRadius` and `geodesicStep` (0:
   * default). */
  static Scales Of(double voxel, double dilationRadius, double geodesicStep)
  {
    Scales s;
    s.Voxel = voxel;
    s.Dilation = (dilationRadius > 0 ? dilationRadius : 2 * voxel) / voxel;
    s.BandStep = (geodesicStep > 0 ? geodesicStep : 3 * voxel) / voxel;
    const double band = s.BandStep * voxel;
    s.PlacementMove = band;
    s.SmallestRepair = band;
    s.JunctionMove = 2 * band;
    return s;
  }
};

} // namespace graph
} // namespace centerlinevote

#endif
