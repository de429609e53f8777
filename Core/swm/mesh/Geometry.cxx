// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/mesh/Geometry.h"

#include <boost/random/sobol.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace swm
{

Matrix4 identityMatrix()
{
  return { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
}

Matrix4 multiply(const Matrix4& a, const Matrix4& b)
{
  Matrix4 c{};
  for (int r = 0; r < 4; ++r)
  {
    for (int k = 0; k < 4; ++k)
    {
      double sum = 0.0;
      for (int j = 0; j < 4; ++j)
      {
        sum += a[4 * r + j] * b[4 * j + k];
      }
      c[4 * r + k] = sum;
    }
  }
  return c;
}

Matrix4 inverse(const Matrix4& m)
{
  Eigen::Matrix3d linear;
  Eigen::Vector3d translation;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      linear(r, c) = m[4 * r + c];
    }
    translation[r] = m[4 * r + 3];
  }
  const Eigen::Matrix3d inverseLinear = linear.inverse();
  const Eigen::Vector3d inverseTranslation = -inverseLinear * translation;
  Matrix4 result = identityMatrix();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      result[4 * r + c] = inverseLinear(r, c);
    }
    result[4 * r + 3] = inverseTranslation[r];
  }
  return result;
}

Point3 transformPoint(const Matrix4& m, const Point3& p)
{
  return { m[0] * p[0] + m[1] * p[1] + m[2] * p[2] + m[3],
    m[4] * p[0] + m[5] * p[1] + m[6] * p[2] + m[7],
    m[8] * p[0] + m[9] * p[1] + m[10] * p[2] + m[11] };
}

Point3 transformVector(const Matrix4& m, const Point3& v)
{
  return { m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[4] * v[0] + m[5] * v[1] + m[6] * v[2],
    m[8] * v[0] + m[9] * v[1] + m[10] * v[2] };
}

double similarityScale(const Matrix4& m)
{
  const double det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
    m[2] * (m[4] * m[9] - m[5] * m[8]);
  return std::cbrt(det);
}

TriangleSoup triangulate(const PolygonList& polygons)
{
  TriangleSoup soup;
  for (Index p = 0; p < polygons.size(); ++p)
  {
    forEachFanTriangle(polygons, p,
      [&](Index, const std::array<Index, 3>& t)
      {
        soup.triangles.push_back(t);
        soup.polygon.push_back(p);
      });
  }
  return soup;
}

namespace
{
Eigen::Vector3d vec(const Point3& p)
{
  return { p[0], p[1], p[2] };
}
} // namespace

double triangleArea(const std::vector<Point3>& points, const std::array<Index, 3>& t)
{
  return 0.5 *
    (vec(points[t[1]]) - vec(points[t[0]])).cross(vec(points[t[2]]) - vec(points[t[0]])).norm();
}

Point3 triangleNormal(const std::vector<Point3>& points, const std::array<Index, 3>& t)
{
  const Eigen::Vector3d n =
    (vec(points[t[1]]) - vec(points[t[0]])).cross(vec(points[t[2]]) - vec(points[t[0]]));
  const double length = n.norm();
  if (!(length > 0.0))
  {
    return { 0.0, 0.0, 0.0 };
  }
  return { n[0] / length, n[1] / length, n[2] / length };
}

std::vector<Point3> vertexNormals(const std::vector<Point3>& points, const PolygonList& polygons)
{
  std::vector<Eigen::Vector3d> sums(points.size(), Eigen::Vector3d::Zero());
  for (Index p = 0; p < polygons.size(); ++p)
  {
    const Index begin = polygons.offsets[p];
    const Index count = polygons.offsets[p + 1] - begin;
    // Newell's method: twice the area times the unit normal, for any planar-ish polygon.
    Eigen::Vector3d newell = Eigen::Vector3d::Zero();
    for (Index k = 0; k < count; ++k)
    {
      const Point3& a = points[polygons.connectivity[begin + k]];
      const Point3& b = points[polygons.connectivity[begin + (k + 1) % count]];
      newell[0] += (a[1] - b[1]) * (a[2] + b[2]);
      newell[1] += (a[2] - b[2]) * (a[0] + b[0]);
      newell[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    for (Index k = 0; k < count; ++k)
    {
      sums[polygons.connectivity[begin + k]] += newell;
    }
  }
  std::vector<Point3> normals(points.size(), Point3{ 0.0, 0.0, 0.0 });
  for (size_t v = 0; v < points.size(); ++v)
  {
    const double length = sums[v].norm();
    if (length > 0.0)
    {
      normals[v] = { sums[v][0] / length, sums[v][1] / length, sums[v][2] / length };
    }
  }
  return normals;
}

double surfaceArea(const std::vector<Point3>& points, const TriangleSoup& soup)
{
  double total = 0.0;
  for (const auto& t : soup.triangles)
  {
    total += triangleArea(points, t);
  }
  return total;
}

double surfaceArea(const std::vector<Point3>& points, const PolygonList& polygons)
{
  double total = 0.0;
  for (Index p = 0; p < polygons.size(); ++p)
  {
    forEachFanTriangle(
      polygons, p, [&](Index, const std::array<Index, 3>& t) { total += triangleArea(points, t); });
  }
  return total;
}

double signedVolume(const std::vector<Point3>& points, const TriangleSoup& soup)
{
  // Tetrahedra from the centroid rather than the origin, for precision far from the origin.
  Point3 centre{ 0.0, 0.0, 0.0 };
  for (const Point3& p : points)
  {
    for (int a = 0; a < 3; ++a)
    {
      centre[a] += p[a] / static_cast<double>(points.size());
    }
  }
  double total = 0.0;
  for (const auto& t : soup.triangles)
  {
    Point3 u, v, w;
    for (int a = 0; a < 3; ++a)
    {
      u[a] = points[t[0]][a] - centre[a];
      v[a] = points[t[1]][a] - centre[a];
      w[a] = points[t[2]][a] - centre[a];
    }
    total += (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
               u[2] * (v[0] * w[1] - v[1] * w[0])) /
      6.0;
  }
  return total;
}

Index countBoundaryEdges(const PolygonList& polygons)
{
  std::vector<std::pair<Index, Index>> edges;
  edges.reserve(polygons.connectivity.size());
  for (Index p = 0; p < polygons.size(); ++p)
  {
    const Index begin = polygons.offsets[p];
    const Index end = polygons.offsets[p + 1];
    for (Index k = begin; k < end; ++k)
    {
      const Index a = polygons.connectivity[k];
      const Index b = polygons.connectivity[k + 1 < end ? k + 1 : begin];
      if (a != b)
      {
        edges.emplace_back(std::min(a, b), std::max(a, b));
      }
    }
  }
  std::sort(edges.begin(), edges.end());
  Index boundary = 0;
  for (size_t i = 0; i < edges.size();)
  {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i])
    {
      ++j;
    }
    boundary += (j - i == 1) ? 1 : 0;
    i = j;
  }
  return boundary;
}

std::vector<SurfaceSample> sampleSurface(
  const std::vector<Point3>& points, const TriangleSoup& soup, Index count)
{
  std::vector<double> cumulative(soup.triangles.size() + 1, 0.0);
  for (size_t t = 0; t < soup.triangles.size(); ++t)
  {
    cumulative[t + 1] = cumulative[t] + triangleArea(points, soup.triangles[t]);
  }
  const double total = cumulative.back();
  std::vector<SurfaceSample> samples;
  if (!(total > 0.0) || count <= 0)
  {
    return samples;
  }
  samples.reserve(static_cast<size_t>(count));
  boost::random::sobol sequence(3);
  const double scale = std::ldexp(1.0, -64);
  for (Index i = 0; i < count; ++i)
  {
    const double u = static_cast<double>(sequence()) * scale;
    double r = static_cast<double>(sequence()) * scale;
    double s = static_cast<double>(sequence()) * scale;
    const double target = u * total;
    const size_t t = static_cast<size_t>(std::min<std::ptrdiff_t>(
      std::upper_bound(cumulative.begin(), cumulative.end(), target) - cumulative.begin() - 1,
      static_cast<std::ptrdiff_t>(soup.triangles.size()) - 1));
    if (r + s > 1.0)
    {
      r = 1.0 - r;
      s = 1.0 - s;
    }
    const auto& tri = soup.triangles[t];
    SurfaceSample sample;
    for (int a = 0; a < 3; ++a)
    {
      sample.position[a] = points[tri[0]][a] + r * (points[tri[1]][a] - points[tri[0]][a]) +
        s * (points[tri[2]][a] - points[tri[0]][a]);
    }
    sample.normal = triangleNormal(points, tri);
    sample.triangle = static_cast<Index>(t);
    samples.push_back(sample);
  }
  return samples;
}

Moments moments(const std::vector<SurfaceSample>& samples, const std::vector<char>* keep)
{
  Moments m;
  for (size_t i = 0; i < samples.size(); ++i)
  {
    if (!keep || (*keep)[i])
    {
      m.centroid += vec(samples[i].position);
      ++m.count;
    }
  }
  if (m.count == 0)
  {
    return m;
  }
  m.centroid /= static_cast<double>(m.count);
  for (size_t i = 0; i < samples.size(); ++i)
  {
    if (!keep || (*keep)[i])
    {
      const Eigen::Vector3d d = vec(samples[i].position) - m.centroid;
      m.covariance += d * d.transpose();
    }
  }
  m.covariance /= static_cast<double>(m.count);
  return m;
}

BoundingBox boundingBox(const std::vector<Point3>& points)
{
  const double inf = std::numeric_limits<double>::infinity();
  BoundingBox box{ { inf, inf, inf }, { -inf, -inf, -inf } };
  for (const Point3& p : points)
  {
    for (int a = 0; a < 3; ++a)
    {
      box.low[a] = std::min(box.low[a], p[a]);
      box.high[a] = std::max(box.high[a], p[a]);
    }
  }
  return box;
}

double BoundingBox::longestSide() const
{
  return std::max(
    { this->high[0] - this->low[0], this->high[1] - this->low[1], this->high[2] - this->low[2] });
}

double boundingBoxDiagonal(const std::vector<Point3>& points)
{
  if (points.empty())
  {
    return 0.0;
  }
  const BoundingBox box = boundingBox(points);
  return (vec(box.high) - vec(box.low)).norm();
}

} // namespace swm
