// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Rays/NormalFitting.h"

#include "Private/Geometry.h"
#include "Private/Pipeline/Ranks.h"

#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtk_eigen.h"
#include VTK_EIGEN(Eigenvalues)

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace centerlinevote
{
namespace
{
// The samples of the other processes' pieces within `radius` of this one's
// (origins and normals, 6 per sample), for smoothing across the cuts.
std::vector<double> GhostSamples(const RaySamples& samples, double radius, const Ranks& ranks)
{
  constexpr double inf = std::numeric_limits<double>::infinity();
  const vtkIdType n = samples.GetNumberOfSamples();
  std::vector<double> box = { inf, -inf, inf, -inf, inf, -inf };
  for (vtkIdType s = 0; s < n; ++s)
  {
    for (int a = 0; a < 3; ++a)
    {
      box[2 * a] = std::min(box[2 * a], samples.Origins[3 * s + a] - radius);
      box[2 * a + 1] = std::max(box[2 * a + 1], samples.Origins[3 * s + a] + radius);
    }
  }
  const std::vector<double> boxes = ranks.Gather(box);
  auto inside = [&](int rank, const double* x)
  {
    const double* b = &boxes[6 * rank];
    return b[0] <= x[0] && x[0] <= b[1] && b[2] <= x[1] && x[1] <= b[3] && b[4] <= x[2] &&
      x[2] <= b[5];
  };
  std::vector<double> exported;
  for (vtkIdType s = 0; s < n; ++s)
  {
    const double* x = &samples.Origins[3 * s];
    for (int r = 0; r < ranks.Count(); ++r)
    {
      if (r != ranks.Rank() && inside(r, x))
      {
        exported.insert(exported.end(), x, x + 3);
        exported.insert(exported.end(), &samples.Normals[3 * s], &samples.Normals[3 * s] + 3);
        break;
      }
    }
  }
  const std::vector<double> sizes = ranks.Gather({ static_cast<double>(exported.size()) });
  const std::vector<double> all = ranks.Gather(exported);
  std::vector<double> ghosts;
  size_t begin = 0;
  for (int r = 0; r < ranks.Count(); ++r)
  {
    const size_t end = begin + static_cast<size_t>(sizes[r]);
    for (size_t k = begin; r != ranks.Rank() && k < end; k += 6)
    {
      if (inside(ranks.Rank(), &all[k]))
      {
        ghosts.insert(ghosts.end(), &all[k], &all[k] + 6);
      }
    }
    begin = end;
  }
  return ghosts;
}

// The cells of side `side`, anchored at the world's origin, that span the `n` points
// `xyz`: the first one's indices and how many along each axis; `side` doubles
// until fewer than `limit` cells do (wider cells in the unlikely case that so many
// would not span them). No points: one cell.
struct CellSpan
{
  double Side = 1;
  double First[3] = { 0, 0, 0 };
  double Count[3] = { 1, 1, 1 };

  /** The indices of the cell that holds `x` (the nearest cell, outside the span). */
  void Place(const double* x, int64_t at[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      const double cell = std::floor(x[a] / this->Side) - this->First[a];
      at[a] = static_cast<int64_t>(std::min(std::max(cell, 0.0), this->Count[a] - 1));
    }
  }
  /** The cell's key: its indices in mixed radix, i (Count[1] Count[2]) + j Count[2] + k. */
  uint64_t Key(const int64_t at[3]) const
  {
    return (static_cast<uint64_t>(at[0]) * static_cast<uint64_t>(this->Count[1]) +
             static_cast<uint64_t>(at[1])) *
      static_cast<uint64_t>(this->Count[2]) +
      static_cast<uint64_t>(at[2]);
  }
  uint64_t Key(const double* x) const
  {
    int64_t at[3];
    this->Place(x, at);
    return this->Key(at);
  }
};
CellSpan SpanCells(const double* xyz, vtkIdType n, double& side, double limit)
{
  CellSpan span;
  span.Side = side;
  if (n == 0)
  {
    return span;
  }
  constexpr double inf = std::numeric_limits<double>::infinity();
  double low[3] = { inf, inf, inf }, high[3] = { -inf, -inf, -inf };
  for (vtkIdType s = 0; s < n; ++s)
  {
    for (int a = 0; a < 3; ++a)
    {
      low[a] = std::min(low[a], xyz[3 * s + a]);
      high[a] = std::max(high[a], xyz[3 * s + a]);
    }
  }
  for (;;)
  {
    double cells = 1;
    for (int a = 0; a < 3; ++a)
    {
      span.First[a] = std::floor(low[a] / side);
      span.Count[a] = std::floor(high[a] / side) - span.First[a] + 1;
      cells *= span.Count[a];
    }
    if (cells < limit)
    {
      span.Side = side;
      return span;
    }
    side *= 2;
  }
}
} // namespace

std::vector<std::pair<uint64_t, vtkIdType>> SortIntoCells(
  const double* xyz, vtkIdType n, double& side, const StageProgress& progress, uint64_t* strides)
{
  // A cell's key: its indices in mixed radix over the cells that span the samples,
  // in 64 bits.
  const CellSpan span = SpanCells(xyz, n, side, 0x1p63);
  const double* count = span.Count;
  const uint64_t stride[3] = { static_cast<uint64_t>(count[1]) * static_cast<uint64_t>(count[2]),
    static_cast<uint64_t>(count[2]), 1 };
  if (strides)
  {
    std::copy(stride, stride + 3, strides);
  }
  std::vector<std::pair<uint64_t, vtkIdType>> keys(n);
  if (!ForInBatches(
        n,
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType s = begin; s < end; ++s)
          {
            keys[s] = { span.Key(&xyz[3 * s]), s };
          }
        },
        progress.Part(0, 0.1)))
  {
    return {};
  }
  // By cell, then by sample: a stable radix sort of the keys (the samples are in
  // order to begin with), digit by digit from the lowest, each pass in parallel
  // over fixed chunks (counts, their offsets, then each chunk's keys scattered in
  // order), so the same for any threads; the user is heard between sweeps of 16
  // chunks (a single sort of 9 million keys took 1 s, 5 s under the sanitizers, that
  // nothing could interrupt; a comparison sort in chunks then merged took about
  // 3 s for 16 million keys on 2 cores, this 1.3 s).
  uint64_t largest = 0;
  for (int a = 0; a < 3; ++a)
  {
    largest += stride[a] * static_cast<uint64_t>(count[a] - 1);
  }
  int bits = 0;
  while (bits < 64 && (largest >> bits) != 0)
  {
    ++bits;
  }
  constexpr int digit = 11;
  constexpr uint64_t buckets = uint64_t(1) << digit;
  const int passes = (bits + digit - 1) / digit;
  const vtkIdType chunk = std::max<vtkIdType>(vtkIdType(1) << 16, (n + 255) / 256);
  const vtkIdType chunks = (n + chunk - 1) / chunk;
  std::vector<std::pair<uint64_t, vtkIdType>> other(passes > 0 ? n : 0);
  std::vector<vtkIdType> offsets(static_cast<size_t>(chunks) * buckets);
  // A sweep over the chunks, 16 at a time (a million keys: 0.05 s, 5 times that
  // under the sanitizers), the user heard between two.
  auto sweep = [&](auto&& functor, const StageProgress& part)
  {
    for (vtkIdType c = 0; c < chunks; c += 16)
    {
      vtkSMPTools::For(c, std::min(chunks, c + 16), functor);
      if (!part.Report(static_cast<double>(std::min(chunks, c + 16)) / chunks))
      {
        return false;
      }
    }
    return true;
  };
  for (int pass = 0; pass < passes; ++pass)
  {
    const int shift = digit * pass;
    const double done = static_cast<double>(pass) / passes, share = 0.9 / passes;
    const bool counted = sweep(
      [&](vtkIdType c0, vtkIdType c1)
      {
        for (vtkIdType c = c0; c < c1; ++c)
        {
          vtkIdType* counts = &offsets[c * buckets];
          std::fill(counts, counts + buckets, 0);
          for (vtkIdType k = c * chunk; k < std::min(n, (c + 1) * chunk); ++k)
          {
            ++counts[(keys[k].first >> shift) & (buckets - 1)];
          }
        }
      },
      progress.Part(0.1 + 0.9 * done, 0.1 + 0.9 * done + share / 2));
    if (!counted)
    {
      return {};
    }
    vtkIdType at = 0;
    for (uint64_t b = 0; b < buckets; ++b)
    {
      for (vtkIdType c = 0; c < chunks; ++c)
      {
        const vtkIdType here = offsets[c * buckets + b];
        offsets[c * buckets + b] = at;
        at += here;
      }
    }
    const bool scattered = sweep(
      [&](vtkIdType c0, vtkIdType c1)
      {
        for (vtkIdType c = c0; c < c1; ++c)
        {
          vtkIdType* next = &offsets[c * buckets];
          for (vtkIdType k = c * chunk; k < std::min(n, (c + 1) * chunk); ++k)
          {
            other[next[(keys[k].first >> shift) & (buckets - 1)]++] = keys[k];
          }
        }
      },
      progress.Part(0.1 + 0.9 * done + share / 2, 0.1 + 0.9 * done + share));
    if (!scattered)
    {
      return {};
    }
    keys.swap(other);
  }
  return keys;
}

std::vector<vtkIdType> CellStarts(const std::vector<std::pair<uint64_t, vtkIdType>>& keys)
{
  const vtkIdType n = static_cast<vtkIdType>(keys.size());
  // (Counted first: grown by doubling, the list took up to twice its size, 7 MB of
  // a neuron's peak.)
  vtkIdType cells = 0;
  for (vtkIdType k = 0; k < n; ++k)
  {
    cells += k == 0 || keys[k].first != keys[k - 1].first ? 1 : 0;
  }
  std::vector<vtkIdType> starts;
  starts.reserve(cells + 1);
  for (vtkIdType k = 0; k < n; ++k)
  {
    if (k == 0 || keys[k].first != keys[k - 1].first)
    {
      starts.push_back(k);
    }
  }
  starts.push_back(n);
  return starts;
}

namespace
{
// Samples gathered in cells: each cell's centroid, its count of samples, the sum
// of their normals (each turned to agree with the cell's first sample) and which
// samples it holds.
struct SampleCells
{
  std::vector<double> Centroids;  // 3 per cell
  std::vector<float> Weights;     // the samples in the cell (exact below 2^24)
  std::vector<float> Normals;     // 3 per cell, summed, not normalised (read where a fit has
                                  // too few cells: floats, as the samples' normals)
  std::vector<vtkIdType> Members; // the samples, cell by cell, each cell's in increasing order
  std::vector<vtkIdType> Starts;  // where each cell's members start, and the end
  vtkIdType GetNumberOfCells() const { return static_cast<vtkIdType>(this->Weights.size()); }
};

// The cells of side `side` (anchored at the world's origin, so that they do not
// depend on which samples a process holds) that hold any of the `n` samples.
bool GatherCells(const double* xyz, const float* normals, vtkIdType n, double side,
  SampleCells& cells, const StageProgress& progress)
{
  const std::vector<std::pair<uint64_t, vtkIdType>> keys =
    SortIntoCells(xyz, n, side, progress.Part(0, 0.7));
  if (static_cast<vtkIdType>(keys.size()) != n)
  {
    return false; // stopped
  }
  // The cells in parallel (each reads its samples wherever they are: the time goes
  // there, for a dense cloud's millions).
  cells.Starts = CellStarts(keys);
  const vtkIdType nCells = static_cast<vtkIdType>(cells.Starts.size()) - 1;
  cells.Members.resize(n);
  cells.Centroids.resize(3 * nCells);
  cells.Normals.resize(3 * nCells);
  cells.Weights.resize(nCells);
  return ForInBatches(
    nCells,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType c = begin; c < end; ++c)
      {
        const vtkIdType first = cells.Starts[c], last = cells.Starts[c + 1];
        double centroid[3] = { 0, 0, 0 }, normal[3] = { 0, 0, 0 };
        const float* reference = normals + 3 * keys[first].second; // the first non-zero normal
        for (vtkIdType j = first;
             j < last && reference[0] == 0 && reference[1] == 0 && reference[2] == 0; ++j)
        {
          reference = normals + 3 * keys[j].second;
        }
        for (vtkIdType j = first; j < last; ++j)
        {
          const vtkIdType s = keys[j].second;
          cells.Members[j] = s;
          const float* own = normals + 3 * s;
          const double sign =
            own[0] * reference[0] + own[1] * reference[1] + own[2] * reference[2] < 0 ? -1 : 1;
          for (int a = 0; a < 3; ++a)
          {
            centroid[a] += xyz[3 * s + a];
            normal[a] += sign * own[a];
          }
        }
        const double weight = static_cast<double>(last - first);
        for (int a = 0; a < 3; ++a)
        {
          cells.Centroids[3 * c + a] = centroid[a] / weight;
          cells.Normals[3 * c + a] = static_cast<float>(normal[a]);
        }
        cells.Weights[c] = static_cast<float>(weight);
      }
    },
    progress.Part(0.7, 1));
}

// The quadric that fits the cells around a centre best, each weighted by its
// samples: a jet of order 2 in the frame of their plane (PCA; columns: the normal,
// then the directions of middle and largest spread), w = a + b u + c v + d u^2 +
// e u v + f v^2, lengths in units of the fit's radius. The plane of the neighbours
// is tilted where they lie on one side of the centre (at the edge of a partial
// scan, on a curved surface: the rays from there miss the axis); the quadric is not.
struct Jet
{
  Eigen::Vector3d Centre;
  Eigen::Matrix3d Frame;
  double Radius = 1;
  bool Valid = false; // false where the fit is degenerate: the plane's normal then
  Eigen::Matrix<double, 6, 1> Coefficients;
  Eigen::LDLT<Eigen::Matrix<double, 6, 6>> Solver; // of the normal equations
  double Residual = 0;                             // variance per sample

  // The quadric's normal at `x` (a point near the centre), its slopes shrunk
  // towards the plane's by their signal to noise s^2 / (s^2 + var(s)), var(s) from
  // the residuals: noise makes a quadric's slopes uncertain, most where the
  // neighbours are one-sided.
  Eigen::Vector3d NormalAt(const Eigen::Vector3d& x) const
  {
    const Eigen::Vector3d plane = this->Frame.col(0);
    if (!this->Valid)
    {
      return plane;
    }
    const Eigen::Vector3d d = (x - this->Centre) / this->Radius;
    const double u = d.dot(this->Frame.col(2)), v = d.dot(this->Frame.col(1));
    Eigen::Matrix<double, 6, 1> du, dv; // the slopes' rows: d/du and d/dv of the jet's terms
    du << 0, 1, 0, 2 * u, v, 0;
    dv << 0, 0, 1, 0, u, 2 * v;
    double slope[2];
    const Eigen::Matrix<double, 6, 1>* rows[2] = { &du, &dv };
    for (int k = 0; k < 2; ++k)
    {
      // (Solved for the two rows, not through the inverse: a mesh's cell has one
      // sample, whose two solves cost a third of the inverse's six.)
      const double s = rows[k]->dot(this->Coefficients);
      const double var = this->Residual * rows[k]->dot(this->Solver.solve(*rows[k]));
      slope[k] = s * s + var > 0 ? s * s * s / (s * s + var) : 0.0;
    }
    const Eigen::Vector3d n = plane - slope[0] * this->Frame.col(2) - slope[1] * this->Frame.col(1);
    return n.allFinite() && n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : plane;
  }
};

// The samples a fit wants: where the radius holds fewer, it reaches further. A
// quadric has 6 coefficients: 8 samples do for a mesh's, drawn evenly over its faces
// at the sampling density (about 26 within the radius). A cloud's points are each
// off the surface by the scan's noise, and fewer within the radius where the scan is
// sparse: fitted to the 9 its radius held at the edge of bench/accuracy's straight
// tube as a one-sided cloud (noise of a tenth of its radius), spread as much across
// the surface as along it, the normal came out 45 degrees off, and the rays of
// several such went outward and met (a spur two radii out of the tube). Measured on
// the 112 noisy one-sided clouds of bench/accuracy (7 shapes, 16 noise seeds),
// passes and median p95: at least 8 points 108, 0.111 radius; 16: 108, 0.101; 24:
// 108, 0.083; 32: 111, 0.074; 48: 0.068, at most as many passes. (For meshes too,
// 32 moved the thin tree's ends by up to a radius and failed the tree as a 126-degree
// arc: their samples are not observations, their faces are.)
constexpr int MeshFitSamples = 8, CloudFitSamples = 32;

// The jet of the cells `ids` (at least 8 samples in all) around `centre`.
Jet FitJet(const SampleCells& cells, vtkIdList* ids, const Eigen::Vector3d& centre, double radius)
{
  const vtkIdType m = ids->GetNumberOfIds();
  Jet jet;
  jet.Centre = centre;
  jet.Radius = radius;
  double weight = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (vtkIdType k = 0; k < m; ++k)
  {
    const vtkIdType c = ids->GetId(k);
    mean += static_cast<double>(cells.Weights[c]) *
      Eigen::Map<const Eigen::Vector3d>(&cells.Centroids[3 * c]);
    weight += cells.Weights[c];
  }
  mean /= weight;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (vtkIdType k = 0; k < m; ++k)
  {
    const vtkIdType c = ids->GetId(k);
    const Eigen::Vector3d d = Eigen::Map<const Eigen::Vector3d>(&cells.Centroids[3 * c]) - mean;
    cov += static_cast<double>(cells.Weights[c]) * d * d.transpose();
  }
  jet.Frame = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors();
  // The normal equations from the weighted moments of the neighbours' (u, v) up to
  // degree 4 and of w times those up to degree 2: 22 sums a neighbour instead of the
  // 43 of the products of its terms (the fits were a fifth of a neuron's time).
  double moments[5][5] = {}; // sum of weight u^i v^j, i + j <= 4
  double heights[3][3] = {}; // sum of weight w u^i v^j, i + j <= 2
  double btb = 0;
  for (vtkIdType k = 0; k < m; ++k)
  {
    const vtkIdType c = ids->GetId(k);
    const double w = cells.Weights[c];
    const Eigen::Vector3d d =
      (Eigen::Map<const Eigen::Vector3d>(&cells.Centroids[3 * c]) - centre) / radius;
    const double x = d.dot(jet.Frame.col(2)), y = d.dot(jet.Frame.col(1)),
                 z = d.dot(jet.Frame.col(0));
    const double xs[5] = { w, w * x, w * x * x, w * x * x * x, w * x * x * x * x };
    const double ys[5] = { 1, y, y * y, y * y * y, y * y * y * y };
    for (int i = 0; i < 5; ++i)
    {
      for (int j = 0; i + j < 5; ++j)
      {
        moments[i][j] += xs[i] * ys[j];
      }
    }
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; i + j < 3; ++j)
      {
        heights[i][j] += z * xs[i] * ys[j];
      }
    }
    btb += w * z * z;
  }
  // The terms 1, u, v, u^2, u v, v^2 as powers of u and of v.
  constexpr int pu[6] = { 0, 1, 0, 2, 1, 0 }, pv[6] = { 0, 0, 1, 0, 1, 2 };
  Eigen::Matrix<double, 6, 6> ata;
  Eigen::Matrix<double, 6, 1> atb;
  for (int a = 0; a < 6; ++a)
  {
    for (int b = 0; b < 6; ++b)
    {
      ata(a, b) = moments[pu[a] + pu[b]][pv[a] + pv[b]];
    }
    atb[a] = heights[pu[a]][pv[a]];
  }
  jet.Solver.compute(ata);
  if (jet.Solver.info() != Eigen::Success || !(jet.Solver.rcond() > 1e-6))
  {
    return jet;
  }
  jet.Valid = true;
  jet.Coefficients = jet.Solver.solve(atb);
  // (The cells' spread within is not seen: their centroids stand in for their samples.)
  jet.Residual = weight > 6 ? std::max(0.0, btb - jet.Coefficients.dot(atb)) / (weight - 6) : 0.0;
  return jet;
}

// Points in buckets of side `side` (or more, see SpanCells), anchored at the
// world's origin, hashed: only the buckets that hold points are made, however wide
// the box (a neuron's at its normal fits' radius would be 700 million), at 8 bytes
// a point and a bucket's entry (sorted keys, or a k-d tree, took twice that: the
// normal fits' peak was a neuron's).
class Buckets
{
public:
  Buckets(const double* xyz, vtkIdType n, double side)
    : Span(SpanCells(xyz, n, side, 0x1p62))
    , Next(n, -1)
  {
    // Each bucket's points linked from its head, in decreasing order (a point's
    // next is the one before it in the bucket).
    for (vtkIdType p = 0; p < n; ++p)
    {
      const uint64_t key = this->Span.Key(&xyz[3 * p]);
      const auto inserted = this->Head.emplace(key, p);
      if (inserted.second)
      {
        this->Keys.push_back(key);
      }
      else
      {
        this->Next[p] = inserted.first->second;
        inserted.first->second = p;
      }
    }
  }

  /** The buckets that hold points, in the order of their first points. */
  vtkIdType GetNumberOfBuckets() const { return static_cast<vtkIdType>(this->Keys.size()); }

  /** The points of bucket b (0 to GetNumberOfBuckets()), into `points` (cleared). */
  void Members(vtkIdType b, std::vector<vtkIdType>& points) const
  {
    points.clear();
    for (vtkIdType p = this->Head.at(this->Keys[b]); p >= 0; p = this->Next[p])
    {
      points.push_back(p);
    }
  }

  /**
   * The points of the buckets within `span` buckets along each axis of the one
   * that would hold `x`, into `points` (cleared), in increasing order: with span
   * 1, all those within the buckets' side of x (and more).
   */
  void Around(const double* x, int span, std::vector<vtkIdType>& points) const
  {
    int64_t at[3];
    this->Span.Place(x, at);
    points.clear();
    int64_t b[3];
    for (b[0] = at[0] - span; b[0] <= at[0] + span; ++b[0])
    {
      for (b[1] = at[1] - span; b[1] <= at[1] + span; ++b[1])
      {
        for (b[2] = at[2] - span; b[2] <= at[2] + span; ++b[2])
        {
          if (b[0] < 0 || b[1] < 0 || b[2] < 0 || b[0] >= this->Span.Count[0] ||
            b[1] >= this->Span.Count[1] || b[2] >= this->Span.Count[2])
          {
            continue;
          }
          const auto found = this->Head.find(this->Span.Key(b));
          for (vtkIdType p = found == this->Head.end() ? -1 : found->second; p >= 0;
               p = this->Next[p])
          {
            points.push_back(p);
          }
        }
      }
    }
    std::sort(points.begin(), points.end());
  }

private:
  CellSpan Span;
  std::unordered_map<uint64_t, vtkIdType> Head; // bucket key: its last point
  std::vector<vtkIdType> Next;                  // per point: the bucket's point before it, or -1
  std::vector<uint64_t> Keys;                   // the buckets, in the order of their first points
};

} // namespace

bool SmoothNormals(RaySamples& samples, double radius, const Ranks& ranks,
  const StageProgress& progress, const std::vector<char>* keep)
{
  if (!(radius > 0))
  {
    return true;
  }
  // The samples are fitted cell by cell, cells of a sixteenth of the radius: one
  // jet per cell, fitted to the cells (their centroids, weighted) within the radius
  // of its centroid, gives the normal of each of its samples at the sample; only
  // the cells where a ray starts (`keep`) are fitted. A fit per sample over every
  // sample within the radius cost in proportion to the density (a 400 000-point
  // cloud took 92 s, 12 times a 100 000-point one); here a fit sees at most the
  // cells within the radius, however dense the samples. A mesh's samples are
  // sparser than the cells: a cell of one sample is fitted at the sample, as before
  // (cells of radius/8 merged a few samples of noisy meshes: a Y with 10% noise went
  // from p95 0.146 to 0.215 radius). The ghosts reach twice the radius (the
  // fallback's, below) and two cells further, so that every cell within that of a
  // cell here is whole.
  const double side = radius / 16;
  const int fitSamples = samples.FromPointCloud ? CloudFitSamples : MeshFitSamples;
  const std::vector<double> ghosts = ranks.Parallel()
    ? GhostSamples(samples, 2 * radius + 2 * std::sqrt(3.0) * side, ranks)
    : std::vector<double>();
  const vtkIdType n = samples.GetNumberOfSamples();
  const vtkIdType nGhosts = static_cast<vtkIdType>(ghosts.size() / 6);
  if (n == 0 || n + nGhosts < 2)
  {
    return true;
  }
  SampleCells cells;
  const StageProgress gathering = progress.Part(0, 0.2);
  if (nGhosts == 0) // (no copy of the samples: a dense cloud's are most of the memory)
  {
    if (!GatherCells(samples.Origins.data(), samples.Normals.data(), n, side, cells, gathering))
    {
      return false;
    }
  }
  else
  {
    std::vector<double> xyz(samples.Origins.begin(), samples.Origins.end());
    std::vector<float> normals(samples.Normals.begin(), samples.Normals.end());
    for (vtkIdType g = 0; g < nGhosts; ++g)
    {
      xyz.insert(xyz.end(), &ghosts[6 * g], &ghosts[6 * g] + 3);
      normals.insert(normals.end(), &ghosts[6 * g + 3], &ghosts[6 * g + 3] + 3);
    }
    if (!GatherCells(xyz.data(), normals.data(), n + nGhosts, side, cells, gathering))
    {
      return false;
    }
  }
  // Each sample's normal is written in place, once read: a sample is in one cell,
  // and the fits read the cells' normals, not the samples' (a copy of the normals
  // was 12 bytes a point of a dense cloud).
  std::vector<float>& normals = samples.Normals.Own();
  // Whether cell c holds a sample to fit (not a ghost, kept).
  const auto toFit = [&](vtkIdType c)
  {
    for (vtkIdType j = cells.Starts[c]; j < cells.Starts[c + 1] && cells.Members[j] < n; ++j)
    {
      if (!keep || (*keep)[cells.Members[j]])
      {
        return true;
      }
    }
    return false;
  };
  // The normals of cell c's samples from the cells `ids` (in increasing order, of
  // `weight` samples in all) within `reach` of its centroid.
  const auto fit = [&](vtkIdType c, vtkIdList* ids, double weight, double reach)
  {
    const Eigen::Map<const Eigen::Vector3d> centroid(&cells.Centroids[3 * c]);
    const vtkIdType m = ids->GetNumberOfIds();
    Jet jet;
    if (weight >= 8) // else too few for a plane: the average of their normals
    {
      jet = FitJet(cells, ids, centroid, reach);
    }
    for (vtkIdType j = cells.Starts[c]; j < cells.Starts[c + 1] && cells.Members[j] < n; ++j)
    {
      const vtkIdType s = cells.Members[j];
      if (keep && !(*keep)[s])
      {
        continue;
      }
      const float* own = &samples.Normals[3 * s];
      double sum[3] = { 0, 0, 0 };
      if (weight >= 8)
      {
        const Eigen::Vector3d nrm =
          jet.NormalAt(Eigen::Map<const Eigen::Vector3d>(&samples.Origins[3 * s]));
        const double sign = own[0] * nrm[0] + own[1] * nrm[1] + own[2] * nrm[2] < 0 ? -1 : 1;
        for (int a = 0; a < 3; ++a)
        {
          sum[a] = sign * nrm[a];
        }
      }
      else
      {
        for (vtkIdType k = 0; k < m; ++k)
        {
          const float* other = &cells.Normals[3 * ids->GetId(k)];
          const double sign =
            own[0] * other[0] + own[1] * other[1] + own[2] * other[2] < 0 ? -1 : 1;
          for (int a = 0; a < 3; ++a)
          {
            sum[a] += sign * other[a];
          }
        }
      }
      if (!Normalize(sum))
      {
        std::copy(own, own + 3, sum);
      }
      for (int a = 0; a < 3; ++a)
      {
        normals[3 * s + a] = static_cast<float>(sum[a]);
      }
    }
  };

  // The cells within the radius of each cell's centroid, found bucket by bucket
  // (buckets of side `radius`), the candidates of a bucket's cells those of the 27
  // buckets around it, gathered once. (A k-d tree's query per cell took 1.8 s of a
  // neuron's 12 s, on one thread.)
  const vtkIdType nCells = cells.GetNumberOfCells();
  const Buckets buckets(cells.Centroids.data(), nCells, radius);
  const vtkIdType nBuckets = buckets.GetNumberOfBuckets();
  const double r2 = radius * radius;
  std::vector<char> tooFew(nCells, 0); // cells whose radius holds under fitSamples samples
  vtkSMPThreadLocalObject<vtkIdList> neighbours;
  vtkSMPThreadLocal<std::vector<vtkIdType>> candidateLists, memberLists;
  const bool found = ForInBatches(
    nBuckets,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkIdList* ids = neighbours.Local();
      std::vector<vtkIdType>& candidates = candidateLists.Local();
      std::vector<vtkIdType>& members = memberLists.Local();
      for (vtkIdType b = begin; b < end; ++b)
      {
        buckets.Members(b, members);
        if (std::none_of(members.begin(), members.end(), toFit))
        {
          continue;
        }
        buckets.Around(&cells.Centroids[3 * members[0]], 1, candidates);
        for (const vtkIdType c : members)
        {
          if (!toFit(c))
          {
            continue;
          }
          const double* centroid = &cells.Centroids[3 * c];
          ids->Reset();
          double weight = 0;
          for (const vtkIdType other : candidates)
          {
            if (vtkMath::Distance2BetweenPoints(centroid, &cells.Centroids[3 * other]) <= r2)
            {
              ids->InsertNextId(other);
              weight += cells.Weights[other];
            }
          }
          if (weight < fitSamples)
          {
            tooFew[c] = 1; // fitted below, farther
            continue;
          }
          fit(c, ids, weight, radius);
        }
      }
    },
    progress.Part(0.3, 0.9),
    /*first=*/1); // (a bucket of a dense cloud's cells is hundreds of fits: 256 of them
                  // took seconds that a request to stop waited for)
  if (!found)
  {
    return false;
  }
  // Too few to pin a quadric down against noise within the radius (a sparse scan,
  // its edges): the nearest fitSamples cells within twice the radius (the ghosts'
  // reach: the 125 buckets around), the fit's reach as far as the farthest
  // (averaging their normals instead turned a bare cloud's rays there by up to 60
  // degrees: its normals are planes of 16 points, tilted at an edge).
  std::vector<vtkIdType> farther;
  for (vtkIdType c = 0; c < nCells; ++c)
  {
    if (tooFew[c])
    {
      farther.push_back(c);
    }
  }
  return ForInBatches(
    static_cast<vtkIdType>(farther.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkIdList* ids = neighbours.Local();
      std::vector<vtkIdType>& candidates = candidateLists.Local();
      std::vector<std::pair<double, vtkIdType>> nearest;
      for (vtkIdType f = begin; f < end; ++f)
      {
        const vtkIdType c = farther[f];
        const double* centroid = &cells.Centroids[3 * c];
        buckets.Around(centroid, 2, candidates);
        nearest.clear();
        for (const vtkIdType other : candidates)
        {
          const double d2 = vtkMath::Distance2BetweenPoints(centroid, &cells.Centroids[3 * other]);
          if (d2 <= 4 * r2)
          {
            nearest.emplace_back(d2, other);
          }
        }
        const size_t kept = std::min<size_t>(fitSamples, nearest.size());
        std::partial_sort(nearest.begin(), nearest.begin() + kept, nearest.end());
        std::sort(nearest.begin(), nearest.begin() + kept,
          [](const std::pair<double, vtkIdType>& p, const std::pair<double, vtkIdType>& q)
          { return p.second < q.second; });
        ids->Reset();
        double weight = 0, reach = 0;
        for (size_t k = 0; k < kept; ++k)
        {
          ids->InsertNextId(nearest[k].second);
          weight += cells.Weights[nearest[k].second];
          reach = std::max(reach, std::sqrt(nearest[k].first));
        }
        fit(c, ids, weight, reach > 0 ? reach : radius);
      }
    },
    progress.Part(0.9, 1));
}

} // namespace centerlinevote
