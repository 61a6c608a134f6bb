// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped): the graph that
 * the stages of vtkGeodesicCenterlineGraph build and repair, one stage a file in
 * this folder. Plain C++ (no pipeline types), so that each stage can be tested on
 * a small graph made by hand.
 *
 * A vertex is a connected piece of a geodesic band: it keeps the sums of its
 * voxels (weighted by their votes) so that merged vertices add up, and, once a
 * stage has moved it off its barycentre, the point and radius it was given.
 */
#ifndef CenterlineVoteGraph_h
#define CenterlineVoteGraph_h

#include "vtkType.h"

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace centerlinevote
{
namespace graph
{

struct Vertex
{
  // Sums over the vertex's voxels; Merge adds them up.
  double Votes = 0;                     // votes its voxels got
  double VotedCentres[3] = { 0, 0, 0 }; // votes x voxel centre
  double Centres[3] = { 0, 0, 0 };      // voxel centres
  vtkIdType Voxels = 0;                 // voxels
  double VotedRadius = 0;               // votes x the radius map
  double VotedConfidence = 0;           // votes x confidence

  // Where a stage put it, instead of its barycentre (see Place).
  bool Placed = false;
  double Point[3] = { 0, 0, 0 };
  double PointRadius = 0;

  /** The vote-weighted mean of its voxel centres (the plain mean without votes). */
  void Barycentre(double x[3]) const;
  /** Where it is: the placed point, else the barycentre. */
  void Position(double x[3]) const;
  /** The placed radius, else the vote-weighted radius (0 without votes). */
  double Radius() const;
  /** The vote-weighted confidence (0 without votes). */
  double Confidence() const;
  /** Put it at x with this radius. */
  void Place(const double x[3], double radius);
  /** Add the other's sums; it is then at the barycentre of both (not placed). */
  void Merge(const Vertex& other);
};

/** An edge (a, b) with a < b. */
using Edge = std::pair<int32_t, int32_t>;

/** Per vertex, its neighbours and the lengths of the edges to them. */
using WeightedAdjacency = std::vector<std::vector<std::pair<int32_t, double>>>;

struct Graph
{
  std::vector<Vertex> Vertices;
  std::vector<Edge> Edges; // a < b, sorted, no repeats

  size_t GetNumberOfVertices() const { return this->Vertices.size(); }
  /** Each vertex's neighbours, in the order of the edges. */
  std::vector<std::vector<int32_t>> Neighbours() const;
  /** Each vertex's number of edges. */
  std::vector<size_t> Degrees() const;
  /**
   * Each vertex's neighbours with the lengths of the edges to them (between the
   * vertices' positions); `lengths`, if given, gets the length of every edge.
   */
  WeightedAdjacency Adjacency(std::vector<double>* lengths = nullptr) const;
  /**
   * Drop the vertices whose `removed` entry is not 0 and their edges; the others
   * keep their order. Returns each old vertex's new number (-1: removed).
   */
  std::vector<int32_t> Remove(const std::vector<char>& removed);
  /** Sort the edges and drop repeats. */
  void SortEdges();
};

/**
 * The length of the shortest path from a to b (without the edge (a, b) when
 * `detour`) if shorter than `limit`, infinity otherwise: Dijkstra, stopped at the
 * limit, so that it costs what the neighbourhood within `limit` holds.
 */
double PathLength(
  const WeightedAdjacency& adjacency, int32_t a, int32_t b, double limit, bool detour);

/**
 * Disjoint sets of 0..n-1 (union by smaller index, path halving): the roots do not
 * depend on the order of the unions.
 */
struct DisjointSets
{
  std::vector<int32_t> Parent;
  explicit DisjointSets(size_t n);
  int32_t Find(int32_t i);
  void Union(int32_t a, int32_t b);
};

} // namespace graph
} // namespace centerlinevote

#endif
