// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swmTestMeshes_h
#define swmTestMeshes_h

// Synthetic meshes whose graphs and symmetries are known exactly.

#include "swm/Parallel.h"
#include "swm/Types.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace swm
{
namespace testing
{

/// An execution on `threads` threads whose progress goes on and is recorded in `reported`.
inline Execution recordingProgress(int threads, std::vector<double>& reported)
{
  Execution execution;
  execution.threads = threads;
  execution.progress = [&reported](double fraction)
  {
    reported.push_back(fraction);
    return true;
  };
  return execution;
}

/// An nx-by-ny grid of unit squares in the plane z = 0, each split into two triangles along
/// the same diagonal. Vertex (i, j) has id j * nx + i.
inline SurfaceMesh grid(Index nx, Index ny, bool quads = false)
{
  SurfaceMesh mesh;
  for (Index j = 0; j < ny; ++j)
  {
    for (Index i = 0; i < nx; ++i)
    {
      mesh.points.push_back({ static_cast<double>(i), static_cast<double>(j), 0.0 });
    }
  }
  for (Index j = 0; j + 1 < ny; ++j)
  {
    for (Index i = 0; i + 1 < nx; ++i)
    {
      const Index a = j * nx + i;
      const Index b = a + 1;
      const Index c = a + nx + 1;
      const Index d = a + nx;
      if (quads)
      {
        mesh.polygons.add({ a, b, c, d });
      }
      else
      {
        mesh.polygons.add({ a, b, c });
        mesh.polygons.add({ a, c, d });
      }
    }
  }
  return mesh;
}

/// A sphere of the given radius about the origin: an icosahedron whose triangles are split
/// into four `levels` times, every vertex pushed onto the sphere. 10 * 4^levels + 2 vertices.
inline SurfaceMesh icosphere(int levels, double radius = 1.0)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  SurfaceMesh mesh;
  const double corners[12][3] = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 },
    { 0, -1, t }, { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 },
    { -t, 0, -1 }, { -t, 0, 1 } };
  for (const auto& c : corners)
  {
    mesh.points.push_back({ c[0], c[1], c[2] });
  }
  std::vector<std::array<Index, 3>> faces = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 },
    { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 },
    { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 },
    { 8, 6, 7 }, { 9, 8, 1 } };
  for (int level = 0; level < levels; ++level)
  {
    std::map<std::pair<Index, Index>, Index> middle;
    const auto midpoint = [&](Index a, Index b)
    {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto found = middle.find(key);
      if (found != middle.end())
      {
        return found->second;
      }
      const Point3& p = mesh.points[a];
      const Point3& q = mesh.points[b];
      mesh.points.push_back({ 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2]) });
      const Index id = static_cast<Index>(mesh.points.size()) - 1;
      middle.emplace(key, id);
      return id;
    };
    std::vector<std::array<Index, 3>> finer;
    for (const auto& f : faces)
    {
      const Index ab = midpoint(f[0], f[1]);
      const Index bc = midpoint(f[1], f[2]);
      const Index ca = midpoint(f[2], f[0]);
      finer.push_back({ f[0], ab, ca });
      finer.push_back({ f[1], bc, ab });
      finer.push_back({ f[2], ca, bc });
      finer.push_back({ ab, bc, ca });
    }
    faces.swap(finer);
  }
  for (Point3& p : mesh.points)
  {
    const double norm = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (int a = 0; a < 3; ++a)
    {
      p[a] *= radius / norm;
    }
  }
  for (const auto& f : faces)
  {
    mesh.polygons.add({ f[0], f[1], f[2] });
  }
  return mesh;
}

/// A closed torus of nu-by-nv vertices (radii R > r), a regular triangulation with the
/// symmetries of the grid it wraps.
inline SurfaceMesh torus(Index nu, Index nv, double R = 3.0, double r = 1.0)
{
  const double pi = std::acos(-1.0);
  SurfaceMesh mesh;
  for (Index j = 0; j < nv; ++j)
  {
    for (Index i = 0; i < nu; ++i)
    {
      const double u = 2.0 * pi * static_cast<double>(i) / static_cast<double>(nu);
      const double v = 2.0 * pi * static_cast<double>(j) / static_cast<double>(nv);
      mesh.points.push_back({ (R + r * std::cos(v)) * std::cos(u),
        (R + r * std::cos(v)) * std::sin(u), r * std::sin(v) });
    }
  }
  for (Index j = 0; j < nv; ++j)
  {
    for (Index i = 0; i < nu; ++i)
    {
      const Index a = j * nu + i;
      const Index b = j * nu + (i + 1) % nu;
      const Index c = ((j + 1) % nv) * nu + (i + 1) % nu;
      const Index d = ((j + 1) % nv) * nu + i;
      mesh.polygons.add({ a, b, c });
      mesh.polygons.add({ a, c, d });
    }
  }
  return mesh;
}

/// The torus, each vertex lifted by 0.05 sin(0.37 i): irregular enough to break its symmetries,
/// whose repeated eigenvalues would make the watermark's band ambiguous.
inline SurfaceMesh irregularTorus(Index nu, Index nv)
{
  SurfaceMesh mesh = torus(nu, nv);
  for (Index i = 0; i < mesh.numberOfPoints(); ++i)
  {
    mesh.points[i][2] += 0.05 * std::sin(0.37 * static_cast<double>(i));
  }
  return mesh;
}

/// Two meshes side by side as one, the second shifted along x and renumbered after the first.
inline SurfaceMesh disjointUnion(const SurfaceMesh& first, const SurfaceMesh& second, double shift)
{
  SurfaceMesh mesh = first;
  const Index offset = first.numberOfPoints();
  for (Point3 p : second.points)
  {
    p[0] += shift;
    mesh.points.push_back(p);
  }
  for (Index f = 0; f < second.polygons.size(); ++f)
  {
    for (Index k = second.polygons.offsets[f]; k < second.polygons.offsets[f + 1]; ++k)
    {
      mesh.polygons.connectivity.push_back(second.polygons.connectivity[k] + offset);
    }
    mesh.polygons.offsets.push_back(static_cast<Index>(mesh.polygons.connectivity.size()));
  }
  return mesh;
}

/// A plain ASCII OFF file (no colours, comments or byte-order mark), for tests on real shapes.
inline SurfaceMesh readPlainOFF(const std::string& path)
{
  std::ifstream file(path);
  std::string keyword;
  Index vertices = 0;
  Index faces = 0;
  Index edges = 0;
  file >> keyword >> vertices >> faces >> edges;
  if (keyword != "OFF")
  {
    throw Error("not a plain OFF file: " + path);
  }
  SurfaceMesh mesh;
  mesh.points.resize(vertices);
  for (Point3& p : mesh.points)
  {
    file >> p[0] >> p[1] >> p[2];
  }
  for (Index f = 0; f < faces; ++f)
  {
    Index size = 0;
    file >> size;
    for (Index k = 0; k < size; ++k)
    {
      Index v = 0;
      file >> v;
      mesh.polygons.connectivity.push_back(v);
    }
    mesh.polygons.offsets.push_back(static_cast<Index>(mesh.polygons.connectivity.size()));
  }
  if (!file)
  {
    throw Error("truncated OFF file: " + path);
  }
  return mesh;
}

} // namespace testing
} // namespace swm

#endif
