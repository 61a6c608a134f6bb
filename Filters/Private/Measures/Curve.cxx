// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "Private/Measures/Curve.h"

#include <algorithm>
#include <cmath>

namespace centerlinevote
{
namespace measures
{
namespace
{
Point Sub(const Point& a, const Point& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
Point Add(const Point& a, const Point& b)
{
  return { a[0] + b[0], a[1] + b[1], a[2] + b[2] };
}
Point Scale(const Point& a, double s)
{
  return { a[0] * s, a[1] * s, a[2] * s };
}
double Dot(const Point& a, const Point& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Point Cross(const Point& a, const Point& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
double Norm(const Point& a)
{
  return std::sqrt(Dot(a, a));
}
Point Unit(const Point& a)
{
  const double n = Norm(a);
  return n > 0 ? Scale(a, 1 / n) : Point{ 0, 0, 0 };
}

// The derivative at a point of values f (f_before, f_here, f_after) at arc lengths
// h0 before and h1 after it: exact for quadratics on uneven spacing.
Point First(const Point& before, const Point& here, const Point& after, double h0, double h1)
{
  const double d = h0 * h1 * (h0 + h1);
  return Scale(Add(Scale(Sub(after, here), h0 * h0), Scale(Sub(here, before), h1 * h1)), 1 / d);
}
Point Second(const Point& before, const Point& here, const Point& after, double h0, double h1)
{
  const double d = h0 * h1 * (h0 + h1);
  return Scale(Sub(Scale(Sub(after, here), h0), Scale(Sub(here, before), h1)), 2 / d);
}
} // namespace

//------------------------------------------------------------------------------
CurveFrame Differentiate(const std::vector<Point>& p)
{
  const size_t n = p.size();
  CurveFrame f;
  f.Abscissa.assign(n, 0.0);
  f.Tangent.assign(n, Point{ 0, 0, 0 });
  f.Normal = f.Binormal = f.Transport = f.Tangent;
  f.Curvature.assign(n, 0.0);
  f.Torsion.assign(n, 0.0);
  for (size_t i = 1; i < n; ++i)
  {
    f.Abscissa[i] = f.Abscissa[i - 1] + Norm(Sub(p[i], p[i - 1]));
  }
  if (n < 2)
  {
    return f;
  }
  const double length = f.Abscissa[n - 1];
  const bool closed = n >= 4 && p[0] == p[n - 1];
  // The points differentiated: 0 .. m-1, their neighbours across the seam of a loop.
  const size_t m = closed ? n - 1 : n;
  auto before = [&](size_t i) { return i > 0 ? i - 1 : m - 1; };
  auto after = [&](size_t i) { return i + 1 < m ? i + 1 : 0; };
  auto step = [&](size_t a, size_t b) { return Norm(Sub(p[b], p[a])); };
  const size_t first = closed ? 0 : 1, last = closed ? m : m - 1; // [first, last)

  std::vector<Point> d1(m, Point{ 0, 0, 0 }), d2(m, Point{ 0, 0, 0 }), d3(m, Point{ 0, 0, 0 });
  std::vector<double> h0(m, 0.0), h1(m, 0.0);
  for (size_t i = first; i < last; ++i)
  {
    h0[i] = step(before(i), i);
    h1[i] = step(i, after(i));
    d1[i] = First(p[before(i)], p[i], p[after(i)], h0[i], h1[i]);
    d2[i] = Second(p[before(i)], p[i], p[after(i)], h0[i], h1[i]);
  }
  // r''' from the neighbours' r'': where both neighbours have their own r''.
  const size_t first3 = closed ? 0 : 2, last3 = closed ? m : (m >= 2 ? m - 2 : 0);
  for (size_t i = first3; i < last3; ++i)
  {
    d3[i] = First(d2[before(i)], d2[i], d2[after(i)], h0[i], h1[i]);
  }
  const double flat = 1e-9 / (length > 0 ? length : 1.0);
  for (size_t i = first; i < last; ++i)
  {
    const Point c = Cross(d1[i], d2[i]);
    const double speed = Norm(d1[i]);
    f.Tangent[i] = Unit(d1[i]);
    f.Curvature[i] = speed > 0 ? Norm(c) / (speed * speed * speed) : 0.0;
    if (f.Curvature[i] > flat)
    {
      f.Binormal[i] = Unit(c);
      f.Normal[i] = Unit(Cross(f.Binormal[i], f.Tangent[i]));
      if (i >= first3 && i < last3)
      {
        f.Torsion[i] = Dot(c, d3[i]) / Dot(c, c);
      }
    }
  }
  if (!closed)
  {
    if (n == 2)
    {
      f.Tangent[0] = f.Tangent[1] = Unit(Sub(p[1], p[0]));
    }
    else
    {
      // The ends take their neighbour's values (one-sided differences are first order).
      auto copy = [&f](size_t to, size_t from)
      {
        f.Tangent[to] = f.Tangent[from];
        f.Normal[to] = f.Normal[from];
        f.Binormal[to] = f.Binormal[from];
        f.Curvature[to] = f.Curvature[from];
        f.Torsion[to] = f.Torsion[from];
      };
      if (n >= 5)
      {
        for (size_t i : { size_t(1), n - 2 })
        {
          f.Torsion[i] = f.Torsion[i == 1 ? 2 : n - 3];
        }
      }
      copy(0, 1);
      copy(n - 1, n - 2);
    }
  }
  else
  {
    f.Tangent[n - 1] = f.Tangent[0];
    f.Normal[n - 1] = f.Normal[0];
    f.Binormal[n - 1] = f.Binormal[0];
    f.Curvature[n - 1] = f.Curvature[0];
    f.Torsion[n - 1] = f.Torsion[0];
  }

  // Parallel transport: a normal perpendicular to the first tangent, towards the
  // world axis least aligned with it, then carried by double reflection.
  const Point& t0 = f.Tangent[0];
  int axis = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (std::abs(t0[k]) < std::abs(t0[axis]))
    {
      axis = k;
    }
  }
  Point e{ 0, 0, 0 };
  e[axis] = 1;
  Point r = Unit(Sub(e, Scale(t0, Dot(e, t0))));
  f.Transport[0] = r;
  for (size_t i = 0; i + 1 < n; ++i)
  {
    const Point v1 = Sub(p[i + 1], p[i]);
    const double c1 = Dot(v1, v1);
    Point rL = r, tL = f.Tangent[i];
    if (c1 > 0)
    {
      rL = Sub(r, Scale(v1, 2 * Dot(v1, r) / c1));
      tL = Sub(tL, Scale(v1, 2 * Dot(v1, tL) / c1));
    }
    const Point v2 = Sub(f.Tangent[i + 1], tL);
    const double c2 = Dot(v2, v2);
    Point next = c2 > 0 ? Sub(rL, Scale(v2, 2 * Dot(v2, rL) / c2)) : rL;
    // Against drift: perpendicular to the tangent, unit.
    const Point& t = f.Tangent[i + 1];
    next = Unit(Sub(next, Scale(t, Dot(next, t))));
    if (Norm(next) == 0)
    {
      next = r;
    }
    f.Transport[i + 1] = r = next;
  }
  return f;
}

//------------------------------------------------------------------------------
std::vector<Point> Smooth(const std::vector<Point>& p, double sigma)
{
  const size_t n = p.size();
  if (!(sigma > 0) || n < 3)
  {
    return p;
  }
  const bool closed = n >= 4 && p[0] == p[n - 1];
  const size_t m = closed ? n - 1 : n;
  std::vector<double> s(n, 0.0);
  for (size_t i = 1; i < n; ++i)
  {
    s[i] = s[i - 1] + Norm(Sub(p[i], p[i - 1]));
  }
  const double length = s[n - 1];
  // Each point stands for the length half-way to its neighbours (uneven spacing).
  std::vector<double> share(m, 0.0);
  for (size_t j = 0; j < m; ++j)
  {
    const double lo = j > 0 ? s[j - 1] : (closed ? s[m - 1] - length : s[0]);
    const double hi = j + 1 < n ? s[j + 1] : s[j];
    share[j] = 0.5 * (hi - lo);
  }
  if (!closed)
  {
    share[0] = share[m - 1] = 0; // the ends' own terms come from the reflections below
  }
  const double reach = 3 * sigma;
  auto weight = [sigma](double d) { return std::exp(-0.5 * d * d / (sigma * sigma)); };
  std::vector<Point> q(p);
  for (size_t i = 0; i < m; ++i)
  {
    if (!closed && (i == 0 || i == m - 1))
    {
      continue; // the ends stay
    }
    Point sum{ 0, 0, 0 };
    double total = 0;
    auto add = [&](const Point& x, double w)
    {
      sum = Add(sum, Scale(x, w));
      total += w;
    };
    if (closed)
    {
      // Around the loop both ways from i, as far as the reach, each point once.
      add(p[i], share[i]);
      size_t taken = 1;
      for (size_t k = 1; taken < m; ++k, ++taken)
      {
        const size_t j = (i + k) % m;
        const double d = std::fmod(s[j] - s[i] + length, length);
        if (d > reach)
        {
          break;
        }
        add(p[j], share[j] * weight(d));
      }
      for (size_t k = 1; taken < m; ++k, ++taken)
      {
        const size_t j = (i + m - k) % m;
        const double d = std::fmod(s[i] - s[j] + length, length);
        if (d > reach)
        {
          break;
        }
        add(p[j], share[j] * weight(d));
      }
    }
    else
    {
      auto from = [&](double a)
      { return size_t(std::lower_bound(s.begin(), s.begin() + m, a) - s.begin()); };
      for (size_t j = from(s[i] - reach); j < m && s[j] <= s[i] + reach; ++j)
      {
        add(p[j], share[j] * weight(std::abs(s[j] - s[i])));
      }
      // The branch continued past each end by its point reflection through it.
      for (size_t j = 0; j < m && s[i] + s[j] <= reach; ++j)
      {
        add(Sub(Scale(p[0], 2), p[j]), share[j] * weight(s[i] + s[j]));
      }
      for (size_t j = from(2 * length - s[i] - reach); j < m; ++j)
      {
        add(Sub(Scale(p[m - 1], 2), p[j]), share[j] * weight(2 * length - s[i] - s[j]));
      }
    }
    if (!closed)
    {
      // The ends themselves, each standing for half a step on both sides.
      const double e0 = s[1] - s[0], e1 = s[m - 1] - s[m - 2];
      add(p[0], e0 * weight(s[i]));
      add(p[m - 1], e1 * weight(length - s[i]));
    }
    if (total > 0)
    {
      q[i] = Scale(sum, 1 / total);
    }
  }
  if (closed)
  {
    q[n - 1] = q[0];
  }
  return q;
}

} // namespace measures
} // namespace centerlinevote
