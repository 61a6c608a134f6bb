// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
//
// The graph's stages one at a time, on small graphs made by hand whose answer is
// plain: what each stage must remove, join, merge or move, and what it must leave.
#include "Private/Graph/ConfidentSet.h"
#include "Private/Graph/FastMarching.h"
#include "Private/Graph/Graph.h"
#include "Private/Graph/JoinGaps.h"
#include "Private/Graph/MergeJunctions.h"
#include "Private/Graph/Octaves.h"
#include "Private/Graph/PlaceJunctions.h"
#include "Private/Graph/PruneSpurs.h"
#include "Private/Graph/Seeds.h"
#include "Private/Graph/SmoothBranches.h"
#include "Private/Graph/TraceBranches.h"
#include "Private/Graph/TrimTips.h"

#include "vtkMath.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <random>
#include <vector>

using namespace centerlinevote::graph;

namespace
{
// A vertex at x with this radius and some votes (0: a piece no ray voted for).
Vertex At(double x, double y, double z, double radius = 1, double votes = 1)
{
  Vertex v;
  const double p[3] = { x, y, z };
  v.Place(p, radius);
  v.Votes = votes;
  return v;
}

// A path through `points` along x, spaced by `step`, starting at vertex `first`.
void AddPath(Graph& g, int count, double x0, double step, double y = 0, double radius = 1)
{
  const int32_t first = static_cast<int32_t>(g.Vertices.size());
  for (int k = 0; k < count; ++k)
  {
    g.Vertices.push_back(At(x0 + k * step, y, 0, radius));
    if (k > 0)
    {
      g.Edges.emplace_back(first + k - 1, first + k);
    }
  }
}

// A chain of vertices through `points` (radius 1), each joined to the one before.
void AddChain(Graph& g, const std::vector<std::array<double, 3>>& points)
{
  const int32_t first = static_cast<int32_t>(g.Vertices.size());
  for (size_t k = 0; k < points.size(); ++k)
  {
    g.Vertices.push_back(At(points[k][0], points[k][1], points[k][2]));
    if (k > 0)
    {
      g.Edges.emplace_back(first + static_cast<int32_t>(k) - 1, first + static_cast<int32_t>(k));
    }
  }
}

int CountDegree(const Graph& g, size_t degree)
{
  int n = 0;
  for (size_t d : g.Degrees())
  {
    n += d == degree;
  }
  return n;
}

// A T: a path of 11 vertices along x, and a side branch of `side` vertices along
// y from its middle vertex (5), spaced by 1.
Graph Tee(int side, double radius = 1)
{
  Graph g;
  AddPath(g, 11, 0, 1, 0, radius);
  for (int k = 1; k <= side; ++k)
  {
    g.Vertices.push_back(At(5, k, 0, radius));
    const int32_t v = static_cast<int32_t>(g.Vertices.size()) - 1;
    g.Edges.emplace_back(k == 1 ? 5 : v - 1, v);
  }
  g.SortEdges();
  return g;
}
} // namespace

TEST(GraphStages, VertexMergeAddsSumsAndForgetsPlacement)
{
  Vertex a, b;
  a.Votes = 1;
  a.VotedCentres[0] = 0;
  a.Voxels = 1;
  b.Votes = 3;
  b.VotedCentres[0] = 3 * 4.0;
  b.Voxels = 1;
  a.Place(b.VotedCentres, 7);
  a.Merge(b);
  double x[3];
  a.Position(x);
  EXPECT_FALSE(a.Placed);
  EXPECT_DOUBLE_EQ(x[0], 3.0); // (0 * 1 + 4 * 3) / 4
}

TEST(GraphStages, PathLengthStopsAtTheLimitAndCanAvoidTheDirectEdge)
{
  Graph g;
  AddPath(g, 4, 0, 1); // 0-1-2-3
  g.Edges.emplace_back(0, 3);
  g.SortEdges();
  const WeightedAdjacency adjacency = g.Adjacency();
  EXPECT_DOUBLE_EQ(PathLength(adjacency, 0, 3, 10, false), 3.0); // the edge (0, 3), 3 long
  EXPECT_DOUBLE_EQ(PathLength(adjacency, 0, 3, 10, true), 3.0);  // around: 0-1-2-3
  EXPECT_TRUE(std::isinf(PathLength(adjacency, 0, 2, 1.5, false)));
}

TEST(GraphStages, TrimTipsRemovesUnvotedEndsButKeepsUnvotedLinks)
{
  Graph g;
  AddPath(g, 6, 0, 1);
  g.Vertices[0].Votes = 0; // an unvoted tip
  g.Vertices[5].Votes = 0; // two unvoted vertices at the other end
  g.Vertices[4].Votes = 0;
  g.Vertices[2].Votes = 0; // an unvoted link between voted vertices
  for (Vertex& v : g.Vertices)
  {
    v.Votes = v.Votes > 0 ? 10 : 0; // enough to place each voted one
  }
  const std::vector<int32_t> renumber = TrimTips(g);
  EXPECT_EQ(g.GetNumberOfVertices(), 3u);
  EXPECT_EQ(g.Edges.size(), 2u);
  const std::vector<int32_t> expected{ -1, 0, 1, 2, -1, -1 };
  EXPECT_EQ(renumber, expected);
}

TEST(GraphStages, TrimTipsMergesTipsTooThinlyVotedToPlaceIntoTheirNeighbours)
{
  // 0-1-2-3-4 with 10 votes each but the tip 4 (1 vote: a sliver of a band), and
  // apart a pair 5-6 of 2 votes each (no neighbour with enough: both stay).
  Graph g;
  AddPath(g, 5, 0, 1);
  AddPath(g, 2, 10, 1);
  for (Vertex& v : g.Vertices)
  {
    v.Votes = 10;
  }
  g.Vertices[4].Votes = 1;
  g.Vertices[5].Votes = g.Vertices[6].Votes = 2;
  const std::vector<int32_t> renumber = TrimTips(g);
  EXPECT_EQ(g.GetNumberOfVertices(), 6u);
  EXPECT_EQ(renumber, (std::vector<int32_t>{ 0, 1, 2, 3, 3, 4, 5 })); // 4's voxels are 3's
  EXPECT_DOUBLE_EQ(g.Vertices[3].Votes, 11);                          // with its votes
  EXPECT_EQ(g.Edges.size(), 4u);
}

TEST(GraphStages, TrimTipsMergesASliverOfABandPastTheTubesLastIntoIt)
{
  // Three tubes of 100 votes a vertex. Their tips: 6 votes (a sliver of the last
  // band, past the cap: its rays a noisy few), merged; 25 votes (a short last band,
  // a real end), kept; and 6 votes off a junction (a twig's one vertex beside a
  // wide trunk's, not a sliver of it), kept.
  Graph sliver;
  AddPath(sliver, 5, 0, 1);
  Graph shortEnd = sliver;
  for (Graph* g : { &sliver, &shortEnd })
  {
    for (Vertex& v : g->Vertices)
    {
      v.Votes = 100;
    }
  }
  sliver.Vertices[4].Votes = 6;
  shortEnd.Vertices[4].Votes = 25;
  EXPECT_EQ(TrimTips(sliver), (std::vector<int32_t>{ 0, 1, 2, 3, 3 }));
  EXPECT_DOUBLE_EQ(sliver.Vertices[3].Votes, 106);
  EXPECT_EQ(TrimTips(shortEnd), (std::vector<int32_t>{ 0, 1, 2, 3, 4 }));

  Graph twig = Tee(1); // 0..10 along, 11 off the junction 5
  for (Vertex& v : twig.Vertices)
  {
    v.Votes = 100;
  }
  twig.Vertices.back().Votes = 6;
  const size_t before = twig.GetNumberOfVertices();
  TrimTips(twig);
  EXPECT_EQ(twig.GetNumberOfVertices(), before);
}

TEST(GraphStages, PruneSpursRemovesShortSideBranchesOnly)
{
  Graph shortSpur = Tee(1); // a side branch 1 long, radius 1: shorter than 2 radii
  const std::vector<int32_t> former = PruneSpurs(shortSpur, 2, 0.1);
  EXPECT_EQ(shortSpur.GetNumberOfVertices(), 11u);
  EXPECT_EQ(CountDegree(shortSpur, 3), 0);
  EXPECT_EQ(former, std::vector<int32_t>{ 5 });

  Graph longBranch = Tee(4); // 4 long: a branch
  EXPECT_TRUE(PruneSpurs(longBranch, 2, 0.1).empty());
  EXPECT_EQ(longBranch.GetNumberOfVertices(), 15u);
  EXPECT_EQ(CountDegree(longBranch, 3), 1);

  Graph thin = Tee(2, 0.1); // radius 0.1, but a branch 2 long is under 2 band steps of 1.5
  PruneSpurs(thin, 2, 1.5);
  EXPECT_EQ(CountDegree(thin, 3), 0);

  Graph none = Tee(1);
  PruneSpurs(none, 0, 0.1); // 0 keeps all
  EXPECT_EQ(CountDegree(none, 3), 1);
}

TEST(GraphStages, PruneSpursTakesTheLeastVotedOfTwoAtOneJunctionFirst)
{
  // A tube's end forked by noise: the last vertex of a path has two tips, both
  // shorter than two radii, the tube's own end (at its cap, where the cap's rays
  // vote) and a sliver beside it that a few noisy rays voted for. Pruning one
  // leaves the other a plain end: the one with fewer votes goes, whatever the
  // order of the vertices (a noisy tube of radius 0.7 at a ray length of 1.05 lost
  // its end so on one draw of the noise, the sliver kept, 1.55 radii off its cap).
  for (const bool endFirst : { true, false })
  {
    Graph g;
    AddPath(g, 11, 0, 1); // 0..10 along x
    const Vertex end = At(11, 0, 0, 1, 50), sliver = At(10.5, 0.8, 0, 1, 2);
    g.Vertices.push_back(endFirst ? end : sliver);
    g.Vertices.push_back(endFirst ? sliver : end);
    g.Edges.emplace_back(10, 11);
    g.Edges.emplace_back(10, 12);
    g.SortEdges();
    PruneSpurs(g, 2, 0.1);
    ASSERT_EQ(g.GetNumberOfVertices(), 12u) << endFirst;
    EXPECT_EQ(CountDegree(g, 3), 0) << endFirst;
    double x[3];
    g.Vertices.back().Position(x);
    EXPECT_DOUBLE_EQ(x[0], 11.0) << endFirst;
    EXPECT_DOUBLE_EQ(x[1], 0.0) << endFirst;
  }
}

TEST(GraphStages, StraightenFormerJunctionsPutsThemBackOnTheBranch)
{
  Graph g = Tee(1);
  g.Vertices[5].Place(std::array<double, 3>{ 5, 0.4, 0 }.data(), 1); // pulled towards the spur
  const std::vector<int32_t> former = PruneSpurs(g, 2, 0.1);
  StraightenFormerJunctions(g, former);
  double x[3];
  g.Vertices[5].Position(x);
  EXPECT_DOUBLE_EQ(x[1], 0.0);
  EXPECT_DOUBLE_EQ(x[0], 5.0);
}

TEST(GraphStages, JoinGapsJoinsFacingEndsWithinTheGapLength)
{
  Graph g;
  AddPath(g, 5, 0, 1);   // 0..4
  AddPath(g, 5, 6.5, 1); // 6.5..10.5: a gap of 2.5, radius 1
  g.SortEdges();
  Graph far = g;
  JoinGaps(g, 3, 0.1); // 3 radii reach past the gap
  EXPECT_EQ(g.Edges.size(), 9u);
  EXPECT_EQ(CountDegree(g, 1), 2);
  JoinGaps(far, 2, 0.1); // 2 radii do not
  EXPECT_EQ(far.Edges.size(), 8u);
}

TEST(GraphStages, JoinGapsTakesLoneVerticesButNotEndsThatPointAway)
{
  Graph lone;
  AddPath(lone, 5, 0, 1);                   // 0..4 along x
  lone.Vertices.push_back(At(4.0, 2.0, 0)); // alone, 2 beside the end: no direction
  lone.SortEdges();
  JoinGaps(lone, 3, 0.1);
  EXPECT_EQ(lone.Edges.size(), 5u);

  Graph side;
  AddPath(side, 5, 0, 1);
  AddPath(side, 5, 0, 1, 1.5); // beside it, 1.5 away: no end points at the other path
  side.SortEdges();
  JoinGaps(side, 1.9, 0.1);
  EXPECT_EQ(side.Edges.size(), 8u);
}

TEST(GraphStages, JoinGapsJoinsPiecesWhoseTubesComeWithinTheSurfacesResolution)
{
  // A piece leaving a path (radius 1 each) from 2.5 beside it: their tubes are
  // 0.5 apart, beyond the gap length (2 radii). A surface whose edges are 0.6
  // long cannot show that gap: one piece; with edges of 0.4 it shows it: two.
  // Two paths side by side (1.5 apart: their tubes overlap) stay two, whatever
  // the resolution: one runs alongside the other (for longer than its tube is
  // wide), it does not leave it.
  const auto leaving = []()
  {
    Graph g;
    AddPath(g, 11, 0, 1); // 0..10 along x
    AddChain(g, { { 5, 2.5, 0 }, { 5, 3.5, 0 }, { 5, 4.5, 0 }, { 5, 5.5, 0 } });
    g.SortEdges();
    return g;
  };
  Graph coarse = leaving(), fine = leaving(), none = leaving();
  JoinGaps(coarse, 2, 0.1, []() { return 0.6; });
  EXPECT_EQ(coarse.Edges.size(), 14u);
  EXPECT_EQ(CountDegree(coarse, 3), 1);
  JoinGaps(fine, 2, 0.1, []() { return 0.4; });
  EXPECT_EQ(fine.Edges.size(), 13u);
  JoinGaps(none, 2, 0.1);
  EXPECT_EQ(none.Edges.size(), 13u);

  Graph side;
  AddPath(side, 5, 0, 1);
  AddPath(side, 5, 0, 1, 1.5);
  side.SortEdges();
  JoinGaps(side, 1.9, 0.1, []() { return 1.0; });
  EXPECT_EQ(side.Edges.size(), 8u);

  // A piece shorter than its tube is wide (0.5 long, radius 1) cannot run
  // alongside anything: a fragment beside the path, one piece with it.
  Graph blob;
  AddPath(blob, 5, 0, 1);
  AddPath(blob, 2, 2, 0.5, 1.5);
  blob.SortEdges();
  JoinGaps(blob, 1.6, 0.1, []() { return 1.0; }); // (no end points at the path within 1.6)
  EXPECT_EQ(blob.Edges.size(), 6u);

  // One piece: the resolution (which reads every face) is not asked for.
  Graph one;
  AddPath(one, 5, 0, 1);
  one.SortEdges();
  int asked = 0;
  JoinGaps(one, 2, 0.1,
    [&]()
    {
      ++asked;
      return 1.0;
    });
  EXPECT_EQ(asked, 0);
}

TEST(GraphStages, JoinGapsJoinsPiecesSideBySideWhereNoSurfaceLiesBetweenThem)
{
  // Two paths side by side (1.5 apart, radius 1 each): two tubes where the surface
  // passes between their axes, one body where it does not (a fragment of axis in a
  // cell body beside the rest, navis' neurons): joined once, at the closest pair
  // the surface leaves open, so that no loop is made.
  const auto sideBySide = []()
  {
    Graph g;
    AddPath(g, 5, 0, 1);
    AddPath(g, 5, 0, 1, 1.5);
    g.SortEdges();
    return g;
  };
  const auto resolution = []() { return 1.0; };
  std::vector<std::array<double, 6>> asked;
  const auto walls = [&](bool wall)
  {
    return [&asked, wall](const std::vector<double>& segments)
    {
      for (size_t k = 0; k + 6 <= segments.size(); k += 6)
      {
        asked.push_back({ segments[k], segments[k + 1], segments[k + 2], segments[k + 3],
          segments[k + 4], segments[k + 5] });
      }
      return std::vector<char>(segments.size() / 6, wall ? 1 : 0);
    };
  };
  Graph walled = sideBySide();
  JoinGaps(walled, 1.9, 0.1, resolution, walls(true));
  EXPECT_EQ(walled.Edges.size(), 8u);
  EXPECT_FALSE(asked.empty()); // the pairs within reach were asked about
  Graph open = sideBySide();
  JoinGaps(open, 1.9, 0.1, resolution, walls(false));
  ASSERT_EQ(open.Edges.size(), 9u); // one piece, no loop
  const auto across = std::find_if(open.Edges.begin(), open.Edges.end(),
    [](const std::pair<int32_t, int32_t>& e) { return e.first < 5 && e.second >= 5; });
  ASSERT_NE(across, open.Edges.end());
  EXPECT_EQ(across->second - across->first, 5); // straight across: a closest pair
}

TEST(GraphStages, JoinGapsJoinsABranchWhoseEndLiesBesideItsParent)
{
  // A branch that lost its junction: it leaves its parent (a path along x) at 20
  // degrees, its end 1.8 beside it, within the parent's tube (radius 1 each), its
  // last edge along the parent, so that it faces no vertex of it within the gap
  // length (navis' neurons: such twigs were pieces of their own).
  Graph g;
  AddPath(g, 11, 0, 1);
  const double c = std::cos(vtkMath::RadiansFromDegrees(20.0));
  const double s = std::sin(vtkMath::RadiansFromDegrees(20.0));
  std::vector<std::array<double, 3>> branch = { { 5, 1.8, 0 } };
  for (int k = 0; k < 5; ++k)
  {
    branch.push_back({ 4 - k * c, 1.8 + k * s, 0 });
  }
  AddChain(g, branch);
  g.SortEdges();
  JoinGaps(g, 2, 0.1);
  EXPECT_EQ(g.Edges.size(), 16u);
  EXPECT_EQ(CountDegree(g, 3), 1);
}

TEST(GraphStages, JoinGapsClosesNoLoopShorterThanTheTubeThroughAnEarlierGap)
{
  // A ring of radius 0.8 (length 5.0, shorter than its tube's circumference, 6.3)
  // in two arcs, two gaps of 0.8 apart: the first joins the arcs, the second would
  // close the ring, which no hole fits in.
  Graph g;
  for (int arc = 0; arc < 2; ++arc)
  {
    std::vector<std::array<double, 3>> points;
    for (int k = 0; k < 5; ++k)
    {
      const double a = vtkMath::RadiansFromDegrees(30.0 * (6 * arc + k));
      points.push_back({ 0.8 * std::cos(a), 0.8 * std::sin(a), 0 });
    }
    AddChain(g, points);
  }
  g.SortEdges();
  JoinGaps(g, 2, 0.1);
  EXPECT_EQ(g.Edges.size(), 9u);
  EXPECT_EQ(CountDegree(g, 1), 2);
}

TEST(GraphStages, JoinGapsClosesALoopOnlyBetweenEndsThatFaceEachOther)
{
  // One piece with two free ends 1.6 apart, 32 apart along it (a loop that long
  // would be the shape's): an end at (10, 0) facing +x, at the other, and an end
  // at (11.5, 0.5) that came up from below, facing away from it (two twigs of a
  // neuron's tuft). A ring broken by a hole has its ends facing each other; these
  // are not one: no loop.
  std::vector<std::array<double, 3>> points;
  for (int k = 10; k >= 0; --k)
  {
    points.push_back({ double(k), 0, 0 });
  }
  for (int k = 1; k <= 5; ++k)
  {
    points.push_back({ 0, -double(k), 0 });
  }
  for (int k = 1; k <= 11; ++k)
  {
    points.push_back({ double(k), -5, 0 });
  }
  for (int k = -4; k <= 0; ++k)
  {
    points.push_back({ 11.5, double(k), 0 });
  }
  points.push_back({ 11.5, 0.5, 0 });
  Graph g;
  AddChain(g, points);
  g.SortEdges();
  const size_t edges = g.Edges.size();
  JoinGaps(g, 2, 0.1);
  EXPECT_EQ(g.Edges.size(), edges);

  // Facing each other across the same gap, they are joined.
  Graph ring;
  points.back() = { 11.5, 0.5, 0 };
  points[points.size() - 2] = { 12.5, 0.5, 0 };
  AddChain(ring, points);
  ring.SortEdges();
  JoinGaps(ring, 2, 0.1);
  EXPECT_EQ(ring.Edges.size(), edges + 1);
}

TEST(GraphStages, MergeJunctionsMergesShortJunctionEdgesAndSmallLoops)
{
  // Two junctions 0.5 apart, each with two branches of 3: an X cut in two.
  Graph g;
  g.Vertices.push_back(At(0, 0, 0));
  g.Vertices.push_back(At(0.5, 0, 0));
  g.Edges.emplace_back(0, 1);
  for (int side = 0; side < 2; ++side)
  {
    for (double dy : { -1.0, 1.0 })
    {
      int32_t previous = side;
      for (int k = 1; k <= 3; ++k)
      {
        g.Vertices.push_back(At(side == 0 ? -k : 0.5 + k, dy * k, 0));
        const int32_t v = static_cast<int32_t>(g.Vertices.size()) - 1;
        g.Edges.emplace_back(previous, v);
        previous = v;
      }
    }
  }
  g.SortEdges();
  MergeJunctions(g);
  EXPECT_EQ(g.GetNumberOfVertices(), 13u);
  EXPECT_EQ(CountDegree(g, 4), 1);

  // A square loop of side 1 in a tube of radius 1 (circumference 6.3): one vertex.
  Graph loop;
  loop.Vertices = { At(0, 0, 0), At(1, 0, 0), At(1, 1, 0), At(0, 1, 0) };
  loop.Edges = { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 0, 3 } };
  loop.SortEdges();
  Graph wide = loop;
  for (Vertex& v : wide.Vertices)
  {
    v.PointRadius = 0.1; // circumference 0.63: a loop of the shape
  }
  MergeJunctions(loop);
  EXPECT_EQ(loop.GetNumberOfVertices(), 1u);
  MergeJunctions(wide);
  EXPECT_EQ(wide.GetNumberOfVertices(), 4u);
}

TEST(GraphStages, KeepResolvedDropsThinBranchesButNotAThinVertexOfAWideOne)
{
  Graph g;
  AddPath(g, 11, 0, 1, 0, 3);                    // radius 3
  g.Vertices[5].Place(g.Vertices[5].Point, 0.5); // one thin vertex (a junction's, say)
  const int32_t junction = 5;
  const int32_t first = static_cast<int32_t>(g.Vertices.size());
  AddPath(g, 6, 5, 0, 0, 0.5); // a branch of radius 0.5 ...
  for (int k = 0; k < 6; ++k)
  {
    g.Vertices[first + k].Point[1] = 1 + k; // ... along y from the junction
  }
  g.Edges.emplace_back(junction, first);
  g.SortEdges();
  KeepResolved(g, 2.0, std::vector<double>(g.GetNumberOfVertices(), 10.0));
  EXPECT_EQ(g.GetNumberOfVertices(), 11u);
  EXPECT_EQ(g.Edges.size(), 10u);
  EXPECT_EQ(CountDegree(g, 1), 2);
}

TEST(GraphStages, KeepResolvedJudgesAlongABranchAndCountsVerticesBetweenTubesAsThin)
{
  const std::vector<double> clear(20, 10.0);
  // A tube of radius 3 that goes on as one of radius 1, in one branch: its thick
  // half stays, its thin half goes to the finer octave (judged by the branch's
  // median the whole branch stayed).
  // Vertices first..last - 1 of a graph given radius r where they are.
  auto setRadius = [](Graph& g, int first, int last, double r)
  {
    for (int k = first; k < last; ++k)
    {
      g.Vertices[k].Place(g.Vertices[k].Point, r);
    }
  };
  Graph tapered;
  AddPath(tapered, 20, 0, 1, 0, 3);
  setRadius(tapered, 10, 20, 1);
  KeepResolved(tapered, 2.0, clear);
  ASSERT_EQ(tapered.GetNumberOfVertices(), 10u);
  for (const Vertex& v : tapered.Vertices)
  {
    EXPECT_EQ(v.Radius(), 3);
  }
  // Radius 3 all along, but half of it nearer the surface than half its radius:
  // votes from walls farther than the nearest, between two tubes: that half goes.
  Graph between;
  AddPath(between, 20, 0, 1, 0, 3);
  std::vector<double> clearance = clear;
  std::fill(clearance.begin() + 10, clearance.end(), 1.0);
  KeepResolved(between, 2.0, clearance);
  EXPECT_EQ(between.GetNumberOfVertices(), 10u);
  // Five thick vertices in a thin branch are shorter than the window: no tube.
  Graph bump;
  AddPath(bump, 20, 0, 1, 0, 1);
  setRadius(bump, 8, 13, 3);
  KeepResolved(bump, 2.0, clear);
  EXPECT_EQ(bump.GetNumberOfVertices(), 0u);
}

TEST(GraphStages, JoinOctavesJoinsAFinerEndToTheNearestPointOfACoarserBranch)
{
  // A coarse branch along x (radius 4, voxel 1); a fine one (radius 0.5, voxel 0.25)
  // that starts 6.5 above x = 2.5 and goes on up, and another fine one far away.
  Graph g;
  AddPath(g, 6, 0, 5, 0, 4);
  AddPath(g, 5, 2.5, 0, 6.5, 0.5);
  AddPath(g, 5, 2.5, 0, 40, 0.5);
  for (int k = 0; k < 5; ++k)
  {
    g.Vertices[6 + k].Point[1] += k;
    g.Vertices[11 + k].Point[1] += k;
  }
  g.SortEdges();
  std::vector<double> voxel(g.GetNumberOfVertices(), 0.25);
  std::fill(voxel.begin(), voxel.begin() + 6, 1.0);
  JoinOctaves(g, voxel);
  ASSERT_EQ(g.GetNumberOfVertices(), 17u); // one new vertex, on the coarse branch
  double x[3];
  g.Vertices[16].Position(x);
  EXPECT_NEAR(x[0], 2.5, 1e-12);
  EXPECT_NEAR(x[1], 0, 1e-12);
  EXPECT_NEAR(g.Vertices[16].Radius(), 4, 1e-12);
  EXPECT_EQ(g.Degrees()[16], 3u);
  EXPECT_EQ(g.Edges.size(), 5u + 1 + 4 + 4 + 1);
  EXPECT_EQ(g.Degrees()[11], 1u); // the far branch stays apart
}

TEST(GraphStages, MarkExplainedKeepsTheSurfaceThatNoBranchHolds)
{
  Graph g;
  AddPath(g, 3, 0, 5, 0, 2); // along x from 0 to 10, radius 2
  const double points[] = { 5, 2, 0, 5, 3.4, 0, 5, 3.6, 0, 20, 0, 0 };
  std::vector<char> unexplained(4, 1);
  MarkExplained(g, points, 4, 1.5, 0.5, unexplained); // reach 1.5 x 2 + 0.5 = 3.5
  EXPECT_EQ(unexplained, (std::vector<char>{ 0, 0, 1, 1 }));
}

TEST(GraphStages, MarkExplainedHoldsWhatAnyBranchReachesNotOnlyTheNearest)
{
  // A thick branch (radius 4) along x to (10, 0), a thin one (radius 0.2) on from
  // there along y: (12.5, 5.5) is 2.5 from the thin branch, beyond its reach of
  // 0.8, but 6.04 from the thick one's end, within its reach of 6.5.
  Graph g;
  AddPath(g, 3, 0, 5, 0, 4);
  g.Vertices.push_back(At(10, 5, 0, 0.2));
  g.Vertices.push_back(At(10, 10, 0, 0.2));
  g.Edges.emplace_back(2, 3);
  g.Edges.emplace_back(3, 4);
  g.Vertices[2].Place(std::vector<double>{ 10, 0, 0 }.data(), 4);
  const double points[] = { 12.5, 5.5, 0, 12.5, 9.5, 0 };
  std::vector<char> unexplained(2, 1);
  MarkExplained(g, points, 2, 1.5, 0.5, unexplained);
  EXPECT_EQ(unexplained, (std::vector<char>{ 0, 1 }));
}

TEST(GraphStages, MarkExplainedAgreesWithTheDistanceToTheBranches)
{
  // A Y of three branches whose radius falls from 3 to 0.5, and 20 000 points in a
  // box around it: a point is explained when some point x of an edge is within
  // 1.5 r(x) + 0.5 of it (r interpolated along the edge), found here by brute force
  // over the edges sampled every 0.02; points within 0.15 of that reach's boundary
  // (where sampling the edges every half voxel may decide either way) are not judged.
  Graph g;
  g.Vertices.push_back(At(0, 0, 0, 3));
  g.Vertices.push_back(At(12, 1, 0, 2));
  g.Vertices.push_back(At(20, 8, 3, 0.5));
  g.Vertices.push_back(At(21, -6, -2, 1));
  g.Vertices.push_back(At(6, 0.2, 0.5, 2.5));
  g.Edges = { { 0, 4 }, { 4, 1 }, { 1, 2 }, { 1, 3 } };
  const vtkIdType n = 20000;
  std::vector<double> xyz(3 * n);
  uint64_t state = 12345;
  auto uniform = [&](double low, double high)
  {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return low + (high - low) * static_cast<double>(state >> 11) * 0x1p-53;
  };
  for (vtkIdType i = 0; i < n; ++i)
  {
    xyz[3 * i] = uniform(-6, 27);
    xyz[3 * i + 1] = uniform(-12, 14);
    xyz[3 * i + 2] = uniform(-7, 8);
  }
  std::vector<char> unexplained(n, 1);
  MarkExplained(g, xyz.data(), n, 1.5, 0.5, unexplained);
  vtkIdType judged = 0, held = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double slack = -1e300; // the largest reach - distance over the edges
    for (const Edge& e : g.Edges)
    {
      double a[3], b[3];
      g.Vertices[e.first].Position(a);
      g.Vertices[e.second].Position(b);
      const double ra = g.Vertices[e.first].Radius(), rb = g.Vertices[e.second].Radius();
      const int steps =
        static_cast<int>(std::ceil(std::sqrt(vtkMath::Distance2BetweenPoints(a, b)) / 0.02));
      for (int k = 0; k <= steps; ++k)
      {
        const double t = static_cast<double>(k) / steps;
        double d2 = 0;
        for (int c = 0; c < 3; ++c)
        {
          const double x = a[c] + t * (b[c] - a[c]) - xyz[3 * i + c];
          d2 += x * x;
        }
        slack = std::max(slack, 1.5 * (ra + t * (rb - ra)) + 0.5 - std::sqrt(d2));
      }
    }
    if (std::abs(slack) < 0.15)
    {
      continue;
    }
    ++judged;
    held += slack > 0;
    ASSERT_EQ(unexplained[i] == 0, slack > 0) << i << " slack " << slack;
  }
  EXPECT_GT(judged, 0.9 * n);
  EXPECT_GT(held, 0.05 * n);
}

TEST(GraphStages, SmoothBranchesKeepsEndsAndJunctionsAndFlattensZigzags)
{
  Graph g;
  AddPath(g, 9, 0, 1);
  for (size_t v = 1; v + 1 < 9; ++v)
  {
    g.Vertices[v].Point[1] = v % 2 ? 0.2 : -0.2;
  }
  g.Vertices[0].Point[1] = 0.3;
  SmoothBranches(g, 3);
  double x[3];
  g.Vertices[0].Position(x);
  EXPECT_DOUBLE_EQ(x[1], 0.3); // an end stays
  for (size_t v = 2; v + 2 < 9; ++v)
  {
    g.Vertices[v].Position(x);
    EXPECT_LT(std::abs(x[1]), 0.1) << v;
  }
}

TEST(GraphStages, PlaceJunctionsPutsAJunctionWhereTheAxesMeetAndDropsTheHookBehindIt)
{
  // A parent along x up to the fork, its last two vertices past the point (10, 0) where
  // the two children's axes (along +y and -y from x = 10) meet: the junction piece at
  // (11.5, 0), as bands put it, with the parent running on to it.
  Graph g;
  AddPath(g, 10, 0, 1);                   // 0..9, x = 0..9
  g.Vertices.push_back(At(10.6, 0.3, 0)); // 10: past the meeting point, behind it after
  g.Vertices.push_back(At(11.5, 0, 0));   // 11: the junction
  g.Edges.emplace_back(9, 10);
  g.Edges.emplace_back(10, 11);
  for (int side : { 1, -1 })
  {
    int32_t previous = 11;
    for (int k = 1; k <= 6; ++k)
    {
      g.Vertices.push_back(At(10, side * (1.0 + k), 0));
      const int32_t v = static_cast<int32_t>(g.Vertices.size()) - 1;
      g.Edges.emplace_back(previous, v);
      previous = v;
    }
  }
  g.SortEdges();
  PlaceJunctions(g, 3);
  ASSERT_EQ(CountDegree(g, 3), 1);
  const std::vector<size_t> degree = g.Degrees();
  int32_t junction = -1;
  for (size_t v = 0; v < degree.size(); ++v)
  {
    junction = degree[v] == 3 ? static_cast<int32_t>(v) : junction;
  }
  double x[3];
  g.Vertices[junction].Position(x);
  EXPECT_NEAR(x[0], 10, 1e-3); // (LinesMeet's pull towards the piece: 1e-3)
  EXPECT_NEAR(x[1], 0, 1e-3);
  // The hook is gone: every vertex left of the junction is on the parent, behind none.
  EXPECT_EQ(g.GetNumberOfVertices(), 24u - 1u); // 10 + the hook + the junction + 12
  for (const Vertex& v : g.Vertices)
  {
    v.Position(x);
    EXPECT_FALSE(x[0] > 10 + 1e-3) << x[0] << " " << x[1];
  }
  // The parent's last vertex (9, 0) now joins the junction.
  const std::vector<std::vector<int32_t>> neighbours = g.Neighbours();
  bool joined = false;
  for (int32_t w : neighbours[junction])
  {
    g.Vertices[w].Position(x);
    joined = joined || (std::abs(x[0] - 9) < 1e-9 && std::abs(x[1]) < 1e-9);
  }
  EXPECT_TRUE(joined);
}

TEST(GraphStages, PlaceJunctionsMergesALoopItMadeShorterThanTheCircumference)
{
  // A parent along x to a junction at (0, 0), a child along x from one at (4, 0), and
  // between them a loop of two paths of radius 1 whose first vertices aim at (1, 0) and
  // (3, 0): placed there, the junctions leave a loop of 5.98, under the circumference
  // 6.28 (9.25 as the bands made it, which MergeJunctions keeps).
  Graph g;
  AddPath(g, 6, -6, 1);              // 0..5: x = -6..-1
  g.Vertices.push_back(At(0, 0, 0)); // 6
  g.Vertices.push_back(At(4, 0, 0)); // 7
  AddPath(g, 6, 5, 1);               // 8..13: x = 5..10
  g.Edges.emplace_back(5, 6);
  g.Edges.emplace_back(7, 8);
  for (double side : { 1.0, -1.0 })
  {
    int32_t previous = 6;
    for (const auto& [x, y] :
      { std::pair<double, double>{ 1.2, 0.4 }, { 1.4, 0.8 }, { 2.6, 0.8 }, { 2.8, 0.4 } })
    {
      g.Vertices.push_back(At(x, side * y, 0));
      const int32_t v = static_cast<int32_t>(g.Vertices.size()) - 1;
      g.Edges.emplace_back(previous, v);
      previous = v;
    }
    g.Edges.emplace_back(previous, 7);
  }
  g.SortEdges();
  Graph unplaced = g;
  EXPECT_FALSE(MergeJunctions(unplaced));

  PlaceJunctions(g, 3);
  // One path from the parent to the child: no loop, no junction.
  EXPECT_EQ(g.Edges.size() + 1, g.GetNumberOfVertices());
  EXPECT_EQ(CountDegree(g, 3), 0);
  EXPECT_EQ(CountDegree(g, 1), 2);
  EXPECT_EQ(g.GetNumberOfVertices(), 13u); // 6 + the loop's one vertex + 6
}

TEST(GraphStages, PlaceJunctionsReachesAsFarAsTwoRadiiOfItsWidestBranch)
{
  // A trunk along x to (10, 0), where two children part at 60 degrees: tubes of
  // radius r part r / sin(30 degrees) = 2 r past the point where their axes meet,
  // and the junction's band piece lies there, (15, 0) for r = 2.5, beyond the move
  // allowed in bands (3). It goes to (10, 0) all the same; with tubes of radius 1 the
  // same move (5, 5 radii) is too far, and the junction stays.
  for (double radius : { 2.5, 1.0 })
  {
    Graph g;
    AddPath(g, 10, 0, 1, 0, radius); // 0..9, x = 0..9
    g.Vertices.push_back(At(15, 0, 0, radius));
    g.Edges.emplace_back(9, 10);
    for (int side : { 1, -1 })
    {
      int32_t previous = 10;
      for (int k = 0; k < 6; ++k)
      {
        const double t = 6 + 1.5 * k; // along the child from (10, 0)
        g.Vertices.push_back(At(
          10 + t * std::cos(vtkMath::Pi() / 6), side * t * std::sin(vtkMath::Pi() / 6), 0, radius));
        const int32_t v = static_cast<int32_t>(g.Vertices.size()) - 1;
        g.Edges.emplace_back(previous, v);
        previous = v;
      }
    }
    g.SortEdges();
    PlaceJunctions(g, 3);
    const std::vector<size_t> degree = g.Degrees();
    int32_t junction = -1;
    for (size_t v = 0; v < degree.size(); ++v)
    {
      junction = degree[v] == 3 ? static_cast<int32_t>(v) : junction;
    }
    ASSERT_GE(junction, 0);
    double x[3];
    g.Vertices[junction].Position(x);
    // (LinesMeet's pull towards the piece, 2e-3 of the lines' weight over a move of 5
    // against the children's hold along x, sin^2(30 degrees) each: 0.02.)
    EXPECT_NEAR(x[0], radius > 2 ? 10 : 15, 0.025) << radius;
    EXPECT_NEAR(x[1], 0, 1e-3) << radius;
  }
}

TEST(GraphStages, TrimBehindJunctionsLeavesBranchesThatGoAhead)
{
  Graph g = Tee(5);
  g.Vertices[5].Placed = true;
  EXPECT_FALSE(TrimBehindJunctions(g, 3));
  EXPECT_EQ(g.GetNumberOfVertices(), 16u);
}

TEST(GraphStages, TraceBranchesSplitsAtJunctionsAndKeepsRingsWhole)
{
  const Graph tee = Tee(3);
  const auto branches = TraceBranches(tee);
  ASSERT_EQ(branches.size(), 3u); // 0..5, 5..10, 5..side
  size_t edges = 0;
  for (const auto& b : branches)
  {
    edges += b.size() - 1;
    EXPECT_TRUE(b.front() == 5 || b.back() == 5);
  }
  EXPECT_EQ(edges, tee.Edges.size());

  Graph ring;
  for (int k = 0; k < 6; ++k)
  {
    ring.Vertices.push_back(At(std::cos(k), std::sin(k), 0));
    ring.Edges.emplace_back(k, (k + 1) % 6);
  }
  for (Edge& e : ring.Edges)
  {
    e = { std::min(e.first, e.second), std::max(e.first, e.second) };
  }
  ring.SortEdges();
  const auto loops = TraceBranches(ring);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 7u);
  EXPECT_EQ(loops[0].front(), loops[0].back());
}

TEST(GraphStages, ASetFindsTheNeighboursOfItsVoxelsInTheGrid)
{
  // A random half of the voxels of a 13 x 9 x 7 grid (rows cut by its faces):
  // every voxel's 26 neighbours, found through the rows, are those a search of the
  // whole set finds at its offsets, and none across the grid's faces; and all
  // of them at once.
  centerlinevote::VoxelGrid grid;
  grid.Dimensions[0] = 13;
  grid.Dimensions[1] = 9;
  grid.Dimensions[2] = 7;
  VoxelSet set;
  std::mt19937 random(5);
  for (vtkIdType v = 0; v < 13 * 9 * 7; ++v)
  {
    if (random() % 2 == 0)
    {
      set.Voxels.push_back(v);
    }
  }
  set.IndexRows(grid);
  vtkIdType found = 0;
  for (size_t i = 0; i < set.GetNumberOfVoxels(); ++i)
  {
    const vtkIdType v = set.Voxels[i];
    const int c[3] = { static_cast<int>(v % 13), static_cast<int>((v / 13) % 9),
      static_cast<int>(v / (13 * 9)) };
    std::vector<int32_t> expectedAll;
    for (int k = 0; k < 26; ++k)
    {
      const int* o = Neighbours26.Offset[k];
      const int x = c[0] + o[0], y = c[1] + o[1], z = c[2] + o[2];
      const bool inside = x >= 0 && y >= 0 && z >= 0 && x < 13 && y < 9 && z < 7;
      const int32_t expected = inside ? set.Find(x + 13 * (y + 9 * z)) : -1;
      ASSERT_EQ(set.Neighbour(static_cast<int32_t>(i), k), expected)
        << "voxel " << v << " offset " << o[0] << " " << o[1] << " " << o[2];
      found += expected >= 0;
      if (expected >= 0)
      {
        expectedAll.push_back(expected);
      }
    }
    // All of them at once, each once (in another order).
    std::vector<int32_t> visited;
    set.ForEachNeighbour(static_cast<int32_t>(i), [&](int32_t j) { visited.push_back(j); });
    std::sort(visited.begin(), visited.end());
    std::sort(expectedAll.begin(), expectedAll.end());
    ASSERT_EQ(visited, expectedAll) << "voxel " << v;
  }
  EXPECT_GT(found, 1000);
  // The first six share a face, 2 a + side.
  for (int a = 0; a < 3; ++a)
  {
    for (int side = 0; side < 2; ++side)
    {
      const int* o = Neighbours26.Offset[2 * a + side];
      EXPECT_EQ(std::abs(o[0]) + std::abs(o[1]) + std::abs(o[2]), 1);
      EXPECT_EQ(o[a], side == 0 ? -1 : 1);
    }
  }
}

TEST(GraphStages, SeedsKeepASmallPartThatMoreRaysVotedForThanTheMinimumsWorth)
{
  // A row of voxels: an axis of 20 confident voxels, 10 votes each; then parts of
  // one or two confident voxels. A part under the minimum of confident voxels is
  // noise, unless its rays converged on it: the centre of a noisy thin tube's round
  // cap, cut off from its axis by a gap where the noise spread the votes, held a
  // whole cap's votes in one voxel (multiscale.py's neuron-like tree: 3 of its 7
  // ends a radius short of their caps). Kept: a part with at least as many votes as
  // the minimum number of the set's median confident voxels.
  centerlinevote::VoxelGrid grid;
  grid.Dimensions[0] = 40;
  grid.Dimensions[1] = grid.Dimensions[2] = 1;
  VoxelSet set;
  const auto add = [&](vtkIdType v, double accumulation, double confidence)
  {
    set.Voxels.push_back(v);
    set.Confident.push_back(confidence >= 0.5);
    set.Accumulation.push_back(accumulation);
    set.Confidence.push_back(confidence);
    set.Radius.push_back(1);
  };
  for (vtkIdType v = 0; v < 20; ++v)
  {
    add(v, 20, 0.5); // 10 votes each, the median
  }
  add(25, 100, 1.0);                  // a cap's centre: 100 votes, over 4 x 10
  add(30, 6, 0.5);                    // noise: 3 votes
  add(34, 20, 0.5), add(35, 20, 0.5); // two ordinary voxels: 20 votes, under 40
  set.IndexRows(grid);
  EXPECT_EQ(Seeds(set, 4), (std::vector<int32_t>{ 0, 20 }));
  EXPECT_EQ(Seeds(set, 1), (std::vector<int32_t>{ 0, 20, 21, 22 })); // all kept
}

TEST(GraphStages, FastMarchingOnAStraightRowIsTheDistanceInVoxels)
{
  Maps maps;
  maps.Grid.Dimensions[0] = 20;
  maps.Grid.Dimensions[1] = maps.Grid.Dimensions[2] = 1;
  maps.Layout.Whole(maps.Grid);
  VoxelSet set;
  // No maps: build the set by hand, a row of 20 voxels along x.
  for (int i = 0; i < 20; ++i)
  {
    set.Voxels.push_back(i);
  }
  set.IndexRows(maps.Grid);
  const std::vector<double> t = FastMarching(set, { 3 });
  for (int i = 0; i < 20; ++i)
  {
    EXPECT_DOUBLE_EQ(t[i], std::abs(i - 3));
  }
}
