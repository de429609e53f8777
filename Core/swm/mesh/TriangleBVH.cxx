// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/mesh/TriangleBVH.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace swm
{

namespace
{

using Vector = std::array<double, 3>;

Vector subtract(const Point3& a, const Point3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

double dot(const Vector& a, const Vector& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vector cross(const Vector& a, const Vector& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

double squaredDistanceToBox(
  const Point3& p, const std::array<double, 3>& low, const std::array<double, 3>& high)
{
  double sum = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double d = p[a] < low[a] ? low[a] - p[a] : (p[a] > high[a] ? p[a] - high[a] : 0.0);
    sum += d * d;
  }
  return sum;
}

/// Whether the segment origin + t direction, t in [0, limit], meets the box (slab test).
bool segmentMeetsBox(const Point3& origin, const Vector& inverse, double limit,
  const std::array<double, 3>& low, const std::array<double, 3>& high, double slack)
{
  double enter = 0.0;
  double leave = limit;
  for (int a = 0; a < 3; ++a)
  {
    double t0 = (low[a] - slack - origin[a]) * inverse[a];
    double t1 = (high[a] + slack - origin[a]) * inverse[a];
    if (t0 > t1)
    {
      std::swap(t0, t1);
    }
    // NaN from 0 * inf (origin on a slab face, direction parallel) keeps the old bounds.
    enter = t0 > enter ? t0 : enter;
    leave = t1 < leave ? t1 : leave;
    if (enter > leave)
    {
      return false;
    }
  }
  return true;
}

} // namespace

double squaredDistanceToTriangle(const Point3& p, const Point3& a, const Point3& b, const Point3& c,
  std::array<double, 3>& weights)
{
  const Vector ab = subtract(b, a);
  const Vector ac = subtract(c, a);
  const Vector ap = subtract(p, a);
  const auto at = [&](double v, double w)
  {
    weights = { 1.0 - v - w, v, w };
    if (v + w == 1.0)
    {
      weights[0] = 0.0;
    }
    Vector q{ a[0] + v * ab[0] + w * ac[0], a[1] + v * ab[1] + w * ac[1],
      a[2] + v * ab[2] + w * ac[2] };
    const Vector d = subtract(p, q);
    return dot(d, d);
  };
  const double d1 = dot(ab, ap);
  const double d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    weights = { 1.0, 0.0, 0.0 };
    return dot(ap, ap);
  }
  const Vector bp = subtract(p, b);
  const double d3 = dot(ab, bp);
  const double d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    weights = { 0.0, 1.0, 0.0 };
    return dot(bp, bp);
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    return at(d1 / (d1 - d3), 0.0);
  }
  const Vector cp = subtract(p, c);
  const double d5 = dot(ab, cp);
  const double d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    weights = { 0.0, 0.0, 1.0 };
    return dot(cp, cp);
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    return at(0.0, d2 / (d2 - d6));
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    const double distance = at(1.0 - w, w);
    weights[0] = 0.0;
    return distance;
  }
  const double denominator = va + vb + vc;
  if (!(denominator != 0.0))
  {
    // Degenerate triangle: the nearest of its vertices will do.
    const double squared[3] = { dot(ap, ap), dot(bp, bp), dot(cp, cp) };
    const int nearest = static_cast<int>(std::min_element(squared, squared + 3) - squared);
    weights = { 0.0, 0.0, 0.0 };
    weights[nearest] = 1.0;
    return squared[nearest];
  }
  return at(vb / denominator, vc / denominator);
}

TriangleBVH::TriangleBVH(const std::vector<Point3>& points, const PolygonList& polygons)
  : Points(points)
  , Triangles(triangulate(polygons).triangles)
{
  this->Tolerance = 1e-10 * std::max(boundingBoxDiagonal(points), 1e-300);
  const Index n = static_cast<Index>(this->Triangles.size());
  if (n == 0)
  {
    return;
  }
  std::vector<Point3> centroid(n);
  std::vector<std::array<double, 3>> low(n), high(n);
  for (Index t = 0; t < n; ++t)
  {
    for (int a = 0; a < 3; ++a)
    {
      const double x = this->Points[this->Triangles[t][0]][a];
      const double y = this->Points[this->Triangles[t][1]][a];
      const double z = this->Points[this->Triangles[t][2]][a];
      low[t][a] = std::min({ x, y, z });
      high[t][a] = std::max({ x, y, z });
      centroid[t][a] = (x + y + z) / 3.0;
    }
  }
  std::vector<Index> order(n);
  std::iota(order.begin(), order.end(), 0);
  // Iterative median splits on the widest axis of the centroids; ties go by triangle index,
  // so the tree is the same on every run.
  struct Task
  {
    Index node;
    Index begin;
    Index end;
  };
  this->Nodes.reserve(static_cast<size_t>(2 * n / 4 + 2));
  this->Nodes.push_back({});
  std::vector<Task> tasks{ { 0, 0, n } };
  while (!tasks.empty())
  {
    const Task task = tasks.back();
    tasks.pop_back();
    Node node;
    node.low = { std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity() };
    node.high = { -node.low[0], -node.low[1], -node.low[2] };
    std::array<double, 3> centroidLow = node.low;
    std::array<double, 3> centroidHigh = node.high;
    for (Index i = task.begin; i < task.end; ++i)
    {
      const Index t = order[i];
      for (int a = 0; a < 3; ++a)
      {
        node.low[a] = std::min(node.low[a], low[t][a]);
        node.high[a] = std::max(node.high[a], high[t][a]);
        centroidLow[a] = std::min(centroidLow[a], centroid[t][a]);
        centroidHigh[a] = std::max(centroidHigh[a], centroid[t][a]);
      }
    }
    const Index count = task.end - task.begin;
    if (count <= 4)
    {
      node.first = task.begin;
      node.count = count;
      node.left = node.right = -1;
      this->Nodes[task.node] = node;
      continue;
    }
    int axis = 0;
    for (int a = 1; a < 3; ++a)
    {
      if (centroidHigh[a] - centroidLow[a] > centroidHigh[axis] - centroidLow[axis])
      {
        axis = a;
      }
    }
    const Index middle = task.begin + count / 2;
    std::nth_element(order.begin() + task.begin, order.begin() + middle, order.begin() + task.end,
      [&](Index x, Index y)
      {
        return centroid[x][axis] < centroid[y][axis] ||
          (centroid[x][axis] == centroid[y][axis] && x < y);
      });
    node.first = 0;
    node.count = 0;
    node.left = static_cast<Index>(this->Nodes.size());
    node.right = node.left + 1;
    this->Nodes.push_back({});
    this->Nodes.push_back({});
    this->Nodes[task.node] = node;
    tasks.push_back({ node.right, middle, task.end });
    tasks.push_back({ node.left, task.begin, middle });
  }
  // Store the triangles in leaf order, so that leaves index them directly.
  std::vector<std::array<Index, 3>> sorted(n);
  for (Index i = 0; i < n; ++i)
  {
    sorted[i] = this->Triangles[order[i]];
  }
  this->Triangles.swap(sorted);
  this->TriangleIds.swap(order);
}

bool TriangleBVH::intersectSegment(const Point3& from, const Point3& to, double& t) const
{
  return this->firstHit(from, to, t) >= 0;
}

bool TriangleBVH::intersectSegment(
  const Point3& from, const Point3& to, double& t, Point3& normal) const
{
  const Index hit = this->firstHit(from, to, t);
  if (hit < 0)
  {
    return false;
  }
  const Point3& a = this->Points[this->Triangles[hit][0]];
  const Vector n = cross(subtract(this->Points[this->Triangles[hit][1]], a),
    subtract(this->Points[this->Triangles[hit][2]], a));
  const double length = std::sqrt(dot(n, n));
  normal =
    length > 0.0 ? Point3{ n[0] / length, n[1] / length, n[2] / length } : Point3{ 0.0, 0.0, 0.0 };
  return true;
}

Index TriangleBVH::firstHit(const Point3& from, const Point3& to, double& t) const
{
  if (this->Nodes.empty())
  {
    return -1;
  }
  const Vector direction = subtract(to, from);
  const Vector inverse{ 1.0 / direction[0], 1.0 / direction[1], 1.0 / direction[2] };
  double best = 1.0 + 1e-12;
  Index found = -1;
  Index stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = this->Nodes[stack[--top]];
    if (!segmentMeetsBox(from, inverse, best, node.low, node.high, this->Tolerance))
    {
      continue;
    }
    if (node.count == 0)
    {
      stack[top++] = node.right;
      stack[top++] = node.left;
      continue;
    }
    for (Index i = node.first; i < node.first + node.count; ++i)
    {
      // Moller-Trumbore, with edges and vertices counted as inside (tolerance relative to
      // the triangle) so that a ray through a shared edge does not slip through.
      const Point3& a = this->Points[this->Triangles[i][0]];
      const Vector e1 = subtract(this->Points[this->Triangles[i][1]], a);
      const Vector e2 = subtract(this->Points[this->Triangles[i][2]], a);
      const Vector p = cross(direction, e2);
      const double det = dot(e1, p);
      if (std::abs(det) <= 1e-300)
      {
        continue;
      }
      const double inverseDet = 1.0 / det;
      const Vector s = subtract(from, a);
      const double u = dot(s, p) * inverseDet;
      if (u < -1e-9 || u > 1.0 + 1e-9)
      {
        continue;
      }
      const Vector q = cross(s, e1);
      const double v = dot(direction, q) * inverseDet;
      if (v < -1e-9 || u + v > 1.0 + 1e-9)
      {
        continue;
      }
      const double hit = dot(e2, q) * inverseDet;
      if (hit >= 0.0 && hit < best)
      {
        best = hit;
        found = i;
      }
    }
  }
  if (found >= 0)
  {
    t = std::min(best, 1.0);
  }
  return found;
}

double TriangleBVH::closestDistance(const Point3& p) const
{
  return this->closestPoint(p).distance;
}

TriangleBVH::Closest TriangleBVH::closestPoint(const Point3& p) const
{
  Closest closest;
  if (this->Nodes.empty())
  {
    return closest;
  }
  double best = std::numeric_limits<double>::infinity();
  Index bestLeafTriangle = -1;
  std::array<double, 3> bestWeights{};
  Index stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = this->Nodes[stack[--top]];
    if (squaredDistanceToBox(p, node.low, node.high) >= best)
    {
      continue;
    }
    if (node.count == 0)
    {
      // Visit the nearer child first, so that the bound tightens early.
      const Node& left = this->Nodes[node.left];
      const Node& right = this->Nodes[node.right];
      const bool leftFirst = squaredDistanceToBox(p, left.low, left.high) <=
        squaredDistanceToBox(p, right.low, right.high);
      stack[top++] = leftFirst ? node.right : node.left;
      stack[top++] = leftFirst ? node.left : node.right;
      continue;
    }
    for (Index i = node.first; i < node.first + node.count; ++i)
    {
      std::array<double, 3> weights;
      const double squared = squaredDistanceToTriangle(p, this->Points[this->Triangles[i][0]],
        this->Points[this->Triangles[i][1]], this->Points[this->Triangles[i][2]], weights);
      if (squared < best)
      {
        best = squared;
        bestLeafTriangle = i;
        bestWeights = weights;
      }
    }
  }
  if (bestLeafTriangle < 0)
  {
    return closest;
  }
  closest.distance = std::sqrt(best);
  closest.triangle = this->TriangleIds[bestLeafTriangle];
  closest.vertices = this->Triangles[bestLeafTriangle];
  closest.weights = bestWeights;
  for (int a = 0; a < 3; ++a)
  {
    closest.point[a] = 0.0;
    for (int corner = 0; corner < 3; ++corner)
    {
      closest.point[a] += bestWeights[corner] * this->Points[closest.vertices[corner]][a];
    }
  }
  return closest;
}

} // namespace swm
