// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/attacks/SignedDistance.h"

#include "swm/mesh/Geometry.h"
#include "swm/mesh/TriangleBVH.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace swm
{

namespace
{

Point3 add(const Point3& a, const Point3& b, double scale = 1.0)
{
  return { a[0] + scale * b[0], a[1] + scale * b[1], a[2] + scale * b[2] };
}

double angleAt(const Point3& corner, const Point3& a, const Point3& b)
{
  const Point3 u{ a[0] - corner[0], a[1] - corner[1], a[2] - corner[2] };
  const Point3 v{ b[0] - corner[0], b[1] - corner[1], b[2] - corner[2] };
  const double nu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  const double nv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(nu > 0.0) || !(nv > 0.0))
  {
    return 0.0;
  }
  const double c = (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / (nu * nv);
  return std::acos(std::clamp(c, -1.0, 1.0));
}

/// Pseudonormals of faces, edges and vertices.
struct Pseudonormals
{
  std::vector<Point3> face;
  std::vector<Point3> vertex;
  std::unordered_map<std::uint64_t, Point3> edge;
  Index vertexCount = 0;

  std::uint64_t key(Index a, Index b) const
  {
    const auto low = static_cast<std::uint64_t>(std::min(a, b));
    const auto high = static_cast<std::uint64_t>(std::max(a, b));
    return low * static_cast<std::uint64_t>(vertexCount) + high;
  }
};

Pseudonormals pseudonormals(const std::vector<Point3>& points, const TriangleSoup& soup)
{
  Pseudonormals normals;
  normals.vertexCount = static_cast<Index>(points.size());
  normals.face.resize(soup.triangles.size());
  normals.vertex.assign(points.size(), Point3{ 0.0, 0.0, 0.0 });
  normals.edge.reserve(soup.triangles.size() * 2);
  for (size_t f = 0; f < soup.triangles.size(); ++f)
  {
    const auto& t = soup.triangles[f];
    const Point3 n = triangleNormal(points, t);
    normals.face[f] = n;
    for (int k = 0; k < 3; ++k)
    {
      const Index corner = t[k];
      const double angle = angleAt(points[corner], points[t[(k + 1) % 3]], points[t[(k + 2) % 3]]);
      normals.vertex[corner] = add(normals.vertex[corner], n, angle);
      Point3& edge = normals.edge[normals.key(t[k], t[(k + 1) % 3])];
      edge = add(edge, n);
    }
  }
  return normals;
}

/// The grid over the mesh's bounding box grown by `padding` samples, without values yet; throws
/// swm::Error when it would exceed `maximumSamples`.
DistanceGrid emptyGrid(
  const std::vector<Point3>& points, double spacing, int padding, Index maximumSamples)
{
  const BoundingBox box = boundingBox(points);
  DistanceGrid grid;
  grid.spacing = spacing;
  double total = 1.0;
  for (int a = 0; a < 3; ++a)
  {
    grid.origin[a] = box.low[a] - padding * spacing;
    grid.dimensions[a] =
      static_cast<Index>(std::ceil((box.high[a] - box.low[a]) / spacing)) + 2 * padding + 1;
    total *= static_cast<double>(grid.dimensions[a]);
  }
  if (total > static_cast<double>(maximumSamples))
  {
    throw Error("the distance grid would have " + std::to_string(static_cast<long long>(total)) +
      " samples, more than the limit of " + std::to_string(maximumSamples) +
      "; use a coarser resolution");
  }
  grid.band = 1.5 * spacing;
  return grid;
}

/// The index of sample (i, j, k): x varies fastest.
Index sampleIndex(const DistanceGrid& grid, Index i, Index j, Index k)
{
  return i + grid.dimensions[0] * (j + grid.dimensions[1] * k);
}

/// 1 for the samples within `band` of a triangle's bounding box (a superset of those within
/// `band` of the surface), 0 elsewhere.
std::vector<char> bandSamples(
  const DistanceGrid& grid, const SurfaceMesh& mesh, const TriangleSoup& soup)
{
  const Index count = grid.dimensions[0] * grid.dimensions[1] * grid.dimensions[2];
  std::vector<char> inBand(static_cast<size_t>(count), 0);
  for (const auto& t : soup.triangles)
  {
    std::array<Index, 3> from{}, to{};
    for (int a = 0; a < 3; ++a)
    {
      const double lo =
        std::min({ mesh.points[t[0]][a], mesh.points[t[1]][a], mesh.points[t[2]][a] }) - grid.band;
      const double hi =
        std::max({ mesh.points[t[0]][a], mesh.points[t[1]][a], mesh.points[t[2]][a] }) + grid.band;
      from[a] =
        std::max<Index>(0, static_cast<Index>(std::floor((lo - grid.origin[a]) / grid.spacing)));
      to[a] = std::min<Index>(grid.dimensions[a] - 1,
        static_cast<Index>(std::ceil((hi - grid.origin[a]) / grid.spacing)));
    }
    for (Index k = from[2]; k <= to[2]; ++k)
    {
      for (Index j = from[1]; j <= to[1]; ++j)
      {
        for (Index i = from[0]; i <= to[0]; ++i)
        {
          inBand[sampleIndex(grid, i, j, k)] = 1;
        }
      }
    }
  }
  return inBand;
}

/// The pseudonormal of the closest feature: a corner has one non-zero weight, an edge two, a
/// face three.
Point3 featureNormal(const TriangleBVH::Closest& closest, const Pseudonormals& normals)
{
  int corners = 0;
  int only = 0;
  for (int c = 0; c < 3; ++c)
  {
    if (closest.weights[c] != 0.0)
    {
      ++corners;
      only = c;
    }
  }
  if (corners == 1)
  {
    return normals.vertex[closest.vertices[only]];
  }
  if (corners == 2)
  {
    const int missing = closest.weights[0] == 0.0 ? 0 : (closest.weights[1] == 0.0 ? 1 : 2);
    const auto found = normals.edge.find(
      normals.key(closest.vertices[(missing + 1) % 3], closest.vertices[(missing + 2) % 3]));
    if (found != normals.edge.end())
    {
      return found->second;
    }
  }
  return normals.face[closest.triangle];
}

/// Exact signed distances, capped at the band, at the band's samples; z slices in parallel.
void signBand(DistanceGrid& grid, const std::vector<char>& inBand, const SurfaceMesh& mesh,
  const TriangleSoup& soup, const Execution& execution)
{
  const TriangleBVH tree(mesh.points, mesh.polygons);
  const Pseudonormals normals = pseudonormals(mesh.points, soup);
  // Many scanned meshes (the Cyberware horse among them) face inwards; their pseudonormals
  // would sign the band inside out against the far samples and add offset surfaces.
  const double facing = signedVolume(mesh.points, soup) < 0.0 ? -1.0 : 1.0;
  Execution quiet = execution;
  quiet.progress = nullptr;
  parallelFor(grid.dimensions[2], quiet,
    [&](Index k)
    {
      for (Index j = 0; j < grid.dimensions[1]; ++j)
      {
        for (Index i = 0; i < grid.dimensions[0]; ++i)
        {
          const Index at = sampleIndex(grid, i, j, k);
          if (!inBand[at])
          {
            continue;
          }
          const Point3 p{ grid.origin[0] + i * grid.spacing, grid.origin[1] + j * grid.spacing,
            grid.origin[2] + k * grid.spacing };
          const TriangleBVH::Closest closest = tree.closestPoint(p);
          const double distance = std::min(closest.distance, grid.band);
          const Point3 normal = featureNormal(closest, normals);
          const double side = facing *
            ((p[0] - closest.point[0]) * normal[0] + (p[1] - closest.point[1]) * normal[1] +
              (p[2] - closest.point[2]) * normal[2]);
          grid.values[at] = static_cast<float>(side < 0.0 ? -distance : distance);
        }
      }
    });
}

/// The samples beyond the band get +band outside, -band inside: outside are those connected
/// to the grid's border without crossing the band (a flood fill from the border).
void signFarSamples(DistanceGrid& grid, const std::vector<char>& inBand)
{
  const Index nx = grid.dimensions[0];
  const Index ny = grid.dimensions[1];
  const Index nz = grid.dimensions[2];
  const Index count = nx * ny * nz;
  std::vector<char> outside(static_cast<size_t>(count), 0);
  std::vector<Index> stack;
  const auto seed = [&](Index at)
  {
    if (!inBand[at] && !outside[at])
    {
      outside[at] = 1;
      stack.push_back(at);
    }
  };
  for (Index k = 0; k < nz; ++k)
  {
    for (Index j = 0; j < ny; ++j)
    {
      for (Index i = 0; i < nx; ++i)
      {
        if (i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1)
        {
          seed(sampleIndex(grid, i, j, k));
        }
      }
    }
  }
  while (!stack.empty())
  {
    const Index at = stack.back();
    stack.pop_back();
    const Index i = at % nx;
    const Index j = (at / nx) % ny;
    const Index k = at / (nx * ny);
    if (i > 0)
      seed(at - 1);
    if (i + 1 < nx)
      seed(at + 1);
    if (j > 0)
      seed(at - nx);
    if (j + 1 < ny)
      seed(at + nx);
    if (k > 0)
      seed(at - nx * ny);
    if (k + 1 < nz)
      seed(at + nx * ny);
  }
  for (Index at = 0; at < count; ++at)
  {
    if (!inBand[at])
    {
      grid.values[at] = static_cast<float>(outside[at] ? grid.band : -grid.band);
    }
  }
}

} // namespace

DistanceGrid signedDistanceGrid(const SurfaceMesh& mesh, double spacing, int padding,
  Index maximumSamples, const Execution& execution)
{
  if (!(spacing > 0.0) || !std::isfinite(spacing))
  {
    throw Error("the grid spacing must be positive");
  }
  const TriangleSoup soup = triangulate(mesh.polygons);
  if (soup.triangles.empty() || mesh.points.empty())
  {
    throw Error("the signed distance needs a mesh with triangles");
  }
  DistanceGrid grid = emptyGrid(mesh.points, spacing, std::max(padding, 2), maximumSamples);
  const std::vector<char> inBand = bandSamples(grid, mesh, soup);
  grid.values.assign(inBand.size(), 0.0f);
  signBand(grid, inBand, mesh, soup, execution);
  signFarSamples(grid, inBand);
  return grid;
}

double remeshingSpacing(const SurfaceMesh& mesh, double vertexRatio)
{
  const double area = surfaceArea(mesh.points, mesh.polygons);
  const double wanted = vertexRatio * static_cast<double>(mesh.numberOfPoints());
  return std::sqrt(1.5 * area / wanted);
}

} // namespace swm
