// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/patches/PatchLayout.h"

#include "swm/mesh/Dijkstra.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>
#include <set>
#include <tuple>

namespace swm
{

std::vector<Index> PatchLayout::patchIds(Index numberOfVertices) const
{
  std::vector<Index> ids(numberOfVertices, -1);
  for (Index p = 0; p < this->size(); ++p)
  {
    for (const Index v : this->vertices[p])
    {
      ids[v] = p;
    }
  }
  return ids;
}

namespace
{

/// What one try of a lattice spacing holds per vertex, about: a Dijkstra workspace (41 bytes),
/// the lattice's two nearest centres (16) and its queue. A second try at once added 90 to 99
/// bytes a vertex to the peak on 0.8 M and 3.1 M vertices (issue-18-layout.md).
constexpr double LayoutBytesPerVertex = 100.0;
/// The most the tries that run at once may hold together.
constexpr double LayoutWorkspaceBudget = 4.0 * (1 << 30);

struct Component
{
  std::vector<Index> vertices; // ascending
};

std::vector<Component> connectedComponents(const MeshGraph& graph)
{
  Index count = 0;
  const std::vector<Index> label = graph.componentLabels(&count);
  std::vector<Component> components(count);
  for (Index v = 0; v < graph.numberOfVertices(); ++v)
  {
    components[label[v]].vertices.push_back(v);
  }
  return components;
}

Index vertexNearestMean(const std::vector<Point3>& points, const std::vector<Index>& vertices)
{
  Point3 mean{ 0.0, 0.0, 0.0 };
  for (const Index v : vertices)
  {
    for (int a = 0; a < 3; ++a)
    {
      mean[a] += points[v][a];
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    mean[a] /= static_cast<double>(vertices.size());
  }
  Index best = vertices.front();
  double bestDistance = std::numeric_limits<double>::infinity();
  for (const Index v : vertices)
  {
    double d = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      d += (points[v][a] - mean[a]) * (points[v][a] - mean[a]);
    }
    if (d < bestDistance)
    {
      bestDistance = d;
      best = v;
    }
  }
  return best;
}

/// Surface radius of the disc of `size` vertices grown at `center`.
double discRadius(Dijkstra& dijkstra, Index center, Index size)
{
  Index settled = 0;
  double radius = 0.0;
  dijkstra.run({ center },
    [&](Index, double d)
    {
      radius = d;
      return ++settled < size;
    });
  return radius;
}

/**
 * Lays the centre lattice over one component. Every vertex tracks its two nearest centres;
 * the next centre is the vertex, at least `spacing` from every centre, whose distances to its
 * two nearest centres are closest to `spacing`: the apex of an equilateral triangle over an
 * existing pair where one exists, and a step along the front where none does.
 */
class LatticeBuilder
{
public:
  /// `report` gets the share of the component's vertices reached so far.
  LatticeBuilder(Dijkstra& dijkstra, double spacing, Index componentSize, const ShareReport& report)
    : Search(dijkstra)
    , Spacing(spacing)
    , ComponentSize(componentSize)
    , Report(report)
    , Nearest(dijkstra.graph().numberOfVertices(), Unset)
    , SecondNearest(dijkstra.graph().numberOfVertices(), Unset)
  {
  }

  std::vector<Index> build(Index first, Index second)
  {
    this->add(first);
    if (second >= 0)
    {
      this->add(second);
    }
    while (!this->Queue.empty())
    {
      const auto [score, v] = this->Queue.top();
      this->Queue.pop();
      if (this->Nearest[v] >= this->Spacing && score == this->score(v))
      {
        this->add(v);
        if (!this->Report(static_cast<double>(this->Reached) / this->ComponentSize))
        {
          throw Aborted();
        }
      }
    }
    return this->Centers;
  }

private:
  static constexpr double Unset = std::numeric_limits<double>::infinity();

  double score(Index v) const
  {
    return std::abs(this->Nearest[v] - this->Spacing) +
      std::abs(std::min(this->SecondNearest[v], 2.0 * this->Spacing) - this->Spacing);
  }

  void add(Index center)
  {
    this->Centers.push_back(center);
    // Candidates lie within 2 spacings of their two nearest centres.
    this->Search.run(
      { center },
      [&](Index v, double d)
      {
        this->Reached += this->Nearest[v] == Unset;
        if (d < this->Nearest[v])
        {
          this->SecondNearest[v] = this->Nearest[v];
          this->Nearest[v] = d;
        }
        else if (d < this->SecondNearest[v])
        {
          this->SecondNearest[v] = d;
        }
        if (this->Nearest[v] >= this->Spacing)
        {
          this->Queue.emplace(this->score(v), v);
        }
        return true;
      },
      2.05 * this->Spacing);
  }

  Dijkstra& Search;
  const double Spacing;
  const Index ComponentSize;
  const ShareReport& Report;
  Index Reached = 0;
  std::vector<double> Nearest;
  std::vector<double> SecondNearest;
  std::vector<Index> Centers;
  using Entry = std::pair<double, Index>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> Queue;
};

/// Settles all cells of `centers`; returns the vertex count of each cell.
std::vector<Index> voronoiCells(Dijkstra& dijkstra, const std::vector<Index>& centers)
{
  std::vector<Index> cellSize(centers.size(), 0);
  dijkstra.run(centers,
    [&](Index v, double)
    {
      ++cellSize[dijkstra.source(v)];
      return true;
    });
  return cellSize;
}

/**
 * Drops centres whose cells are too small for a patch. Each round removes every short cell that
 * is smaller than all its short neighbours (later centres lose ties), so that a neighbour that
 * gains its vertices may become large enough. `report` gets the share of the work done.
 */
std::vector<Index> pruneShortCells(
  Dijkstra& dijkstra, std::vector<Index> centers, Index patchSize, const ShareReport& report)
{
  const MeshGraph& graph = dijkstra.graph();
  // The number of rounds is not known ahead; each reports half of what is left.
  for (double share = 0.0; !centers.empty(); share = 0.5 * (1.0 + share))
  {
    if (!report(share))
    {
      throw Aborted();
    }
    const std::vector<Index> cellSize = voronoiCells(dijkstra, centers);
    const auto rank = [&](Index c) { return std::make_pair(cellSize[c], -c); };
    std::vector<char> remove(centers.size(), 0);
    bool anyShort = false;
    for (size_t c = 0; c < centers.size(); ++c)
    {
      remove[c] = cellSize[c] < patchSize;
      anyShort = anyShort || remove[c];
    }
    if (!anyShort)
    {
      break;
    }
    for (const Index v : dijkstra.settledOrder())
    {
      const Index cv = dijkstra.source(v);
      for (const MeshGraph::Neighbour& w : graph.neighbours(v))
      {
        const Index cw = dijkstra.source(w.vertex);
        if (cw == cv || cw < 0 || cellSize[cv] >= patchSize || cellSize[cw] >= patchSize)
        {
          continue;
        }
        // Of two short neighbours, only the smaller may go this round.
        if (rank(cv) > rank(cw))
        {
          remove[cv] = 0;
        }
      }
    }
    std::vector<Index> kept;
    for (size_t c = 0; c < centers.size(); ++c)
    {
      if (!remove[c])
      {
        kept.push_back(centers[c]);
      }
    }
    centers.swap(kept);
  }
  return centers;
}

/// The surface (graph) distance between the two seeds.
double seedDistance(Dijkstra& dijkstra, const Index (&seeds)[2])
{
  dijkstra.run({ seeds[0] }, [&](Index v, double) { return v != seeds[1]; });
  return dijkstra.distance(seeds[1]);
}

/// What one component's lattice starts from, whatever the spacing tried.
struct LatticeStart
{
  Index component = -1;
  /// The first centre.
  Index first = -1;
  /// The vertex the first edge points to: the second seed, or the vertex farthest from `first`.
  Index towards = -1;
  /// The seeds are the first two centres, `spacing` apart; otherwise the spacing is a factor
  /// times `spacing`, the radius of a patch's disc at `first`.
  bool seedsAreCenters = false;
  double spacing = 0.0;
  /// The shortest path from `towards` back to `first`, with each vertex's distance from `first`.
  std::vector<std::pair<Index, double>> path;
  /// Every vertex's distance from `first` (unbounded off the component), kept for the user's
  /// second seed when a spacing may pass it; empty otherwise.
  std::vector<double> fromFirst;
};

/// The lattice starts of all components large enough for a patch, in component order.
std::vector<LatticeStart> latticeStarts(const std::vector<Point3>& points, Dijkstra& dijkstra,
  const std::vector<Component>& components, const std::vector<Index>& order, Index seedComponent,
  const PatchOptions& options)
{
  std::vector<LatticeStart> starts;
  for (const Index c : order)
  {
    const Component& component = components[c];
    if (static_cast<Index>(component.vertices.size()) < options.patchSize)
    {
      continue;
    }
    LatticeStart start;
    start.component = c;
    start.first =
      c == seedComponent ? options.seeds[0] : vertexNearestMean(points, component.vertices);
    start.seedsAreCenters = options.seedsAreCenters && c == seedComponent;
    start.spacing = start.seedsAreCenters ? seedDistance(dijkstra, options.seeds)
                                          : discRadius(dijkstra, start.first, options.patchSize);
    if (!(start.spacing > 0.0))
    {
      throw Error("the mesh has a patch of " + std::to_string(options.patchSize) +
        " vertices with no extent: its points coincide");
    }
    // Distances from the first seed, and the farthest vertex (ties go to the lowest id).
    Index farthest = start.first;
    dijkstra.run({ start.first },
      [&](Index v, double d)
      {
        if (d > dijkstra.distance(farthest) || (d == dijkstra.distance(farthest) && v < farthest))
        {
          farthest = v;
        }
        return true;
      });
    start.towards = c == seedComponent ? options.seeds[1] : farthest;
    for (Index v = start.towards; v >= 0; v = dijkstra.parent(v))
    {
      start.path.emplace_back(v, dijkstra.distance(v));
    }
    if (c == seedComponent && !start.seedsAreCenters)
    {
      start.fromFirst.assign(dijkstra.graph().numberOfVertices(), Dijkstra::Unbounded);
      for (const Index v : dijkstra.settledOrder())
      {
        start.fromFirst[v] = dijkstra.distance(v);
      }
    }
    starts.push_back(std::move(start));
  }
  return starts;
}

/**
 * The second centre of a component's lattice at `spacing`: the second seed when the seeds are
 * centres, else the vertex one spacing out along the shortest path towards it; -1 when that
 * path is shorter than the spacing.
 */
Index secondCenter(const LatticeStart& start, double spacing)
{
  if (start.seedsAreCenters)
  {
    return start.towards;
  }
  const double towardsDistance = start.path.front().second;
  if (towardsDistance >= spacing)
  {
    // The path runs towards the first seed, so its last vertex that far is the nearest one.
    Index second = -1;
    for (const auto& [v, d] : start.path)
    {
      if (d >= spacing)
      {
        second = v;
      }
    }
    return second;
  }
  return -1;
}

/// Lays the centre lattices of all components large enough for a patch, in component order;
/// `report` gets the share of their vertices reached.
std::vector<Index> layLattices(Dijkstra& dijkstra, const std::vector<Component>& components,
  const std::vector<LatticeStart>& starts, Index seedComponent, double spacingFactor,
  double* firstSpacing, const ShareReport& report)
{
  Index total = 0;
  for (const LatticeStart& start : starts)
  {
    total += static_cast<Index>(components[start.component].vertices.size());
  }
  std::vector<Index> centers;
  Index before = 0;
  for (const LatticeStart& start : starts)
  {
    const Index size = static_cast<Index>(components[start.component].vertices.size());
    const double spacing = start.seedsAreCenters ? start.spacing : spacingFactor * start.spacing;
    Index second = secondCenter(start, spacing);
    if (second < 0 && !start.seedsAreCenters && start.component == seedComponent)
    {
      // The second seed is nearer than one spacing: take the vertex one spacing out from the
      // first seed that lies nearest to it.
      const std::vector<double>& fromFirst = start.fromFirst;
      dijkstra.run({ start.towards },
        [&](Index v, double)
        {
          if (fromFirst[v] >= spacing && fromFirst[v] < Dijkstra::Unbounded)
          {
            second = v;
            return false;
          }
          return true;
        });
    }
    if (centers.empty())
    {
      *firstSpacing = spacing;
    }
    const ShareReport componentReport = [&](double share)
    { return report((before + share * size) / total); };
    LatticeBuilder lattice(dijkstra, spacing, size, componentReport);
    const std::vector<Index> componentCenters = lattice.build(start.first, second);
    centers.insert(centers.end(), componentCenters.begin(), componentCenters.end());
    before += size;
  }
  return centers;
}

} // namespace

PatchLayout growPatches(const MeshGraph& graph, const std::vector<Index>& centers, Index patchSize)
{
  const Index n = graph.numberOfVertices();
  for (const Index c : centers)
  {
    if (c < 0 || c >= n)
    {
      throw Error("patch centre " + std::to_string(c) + " is not a vertex of the mesh (it has " +
        std::to_string(n) + ")");
    }
  }
  if (std::set<Index>(centers.begin(), centers.end()).size() != centers.size())
  {
    throw Error("the patch centres repeat a vertex");
  }
  PatchLayout layout;
  layout.centers = centers;
  layout.vertices.resize(centers.size());
  Dijkstra dijkstra(graph);
  dijkstra.run(centers,
    [&](Index v, double)
    {
      std::vector<Index>& patch = layout.vertices[dijkstra.source(v)];
      if (static_cast<Index>(patch.size()) < patchSize)
      {
        patch.push_back(v);
      }
      return true;
    });
  return layout;
}

namespace
{

/// Checks the options against the mesh; returns the seeds' component, or -1 without seeds.
Index checkOptions(const MeshGraph& graph, Index numberOfPoints, const PatchOptions& options)
{
  const Index n = graph.numberOfVertices();
  if (options.patchSize < 3)
  {
    throw Error(
      "the patch size must be at least 3 vertices, not " + std::to_string(options.patchSize));
  }
  if (options.maximumNumberOfPatches < 0)
  {
    throw Error("the maximum number of patches cannot be negative");
  }
  if (numberOfPoints != n)
  {
    throw Error("the graph and the point list disagree on the number of vertices");
  }
  if (options.seeds[0] < 0 && options.seeds[1] < 0)
  {
    return -1;
  }
  for (const Index s : options.seeds)
  {
    if (s < 0 || s >= n)
    {
      throw Error("seed vertex " + std::to_string(s) + " is not a vertex of the mesh (ids run " +
        "from 0 to " + std::to_string(n - 1) + ")");
    }
  }
  if (options.seeds[0] == options.seeds[1])
  {
    throw Error("the two seed vertices must differ");
  }
  const std::vector<Index> label = graph.componentLabels();
  if (label[options.seeds[0]] != label[options.seeds[1]])
  {
    throw Error("the two seed vertices lie on different connected components");
  }
  if (graph.degree(options.seeds[0]) == 0)
  {
    throw Error("seed vertex " + std::to_string(options.seeds[0]) + " belongs to no polygon");
  }
  return label[options.seeds[0]];
}

/// The components in the order patches are laid: the seeded one first, then by decreasing
/// size; labels already follow lowest ids, and the sort is stable.
std::vector<Index> layingOrder(const std::vector<Component>& components, Index seedComponent)
{
  std::vector<Index> order(components.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
    [&](Index a, Index b)
    {
      if ((a == seedComponent) != (b == seedComponent))
      {
        return a == seedComponent;
      }
      return components[a].vertices.size() > components[b].vertices.size();
    });
  return order;
}

/// A mesh smaller than one patch: each component with a polygon is a patch, centred on the
/// first seed or on the vertex nearest its mean.
PatchLayout wholeComponents(const std::vector<Point3>& points, const MeshGraph& graph,
  const std::vector<Component>& components, const std::vector<Index>& order, Index seedComponent,
  Index usable, const PatchOptions& options)
{
  PatchLayout layout;
  for (const Index c : order)
  {
    const Component& component = components[c];
    if (component.vertices.size() < 3)
    {
      continue;
    }
    const Index center =
      c == seedComponent ? options.seeds[0] : vertexNearestMean(points, component.vertices);
    layout.centers.push_back(center);
  }
  if (options.maximumNumberOfPatches > 0 && layout.size() > options.maximumNumberOfPatches)
  {
    layout.centers.resize(options.maximumNumberOfPatches);
  }
  PatchLayout grown = growPatches(graph, layout.centers, usable);
  layout.vertices = std::move(grown.vertices);
  layout.warnings.push_back("the mesh has " + std::to_string(usable) +
    " vertices in its polygons, fewer than the patch size " + std::to_string(options.patchSize) +
    "; each connected component is one patch");
  return layout;
}

} // namespace

Index automaticPatchSize(const MeshGraph& graph, Index wholeDomain)
{
  Index largest = 0;
  for (const Component& c : connectedComponents(graph))
  {
    largest = std::max(largest, static_cast<Index>(c.vertices.size()));
  }
  return std::max<Index>(3, std::min(largest, wholeDomain));
}

PatchLayout buildPatches(const std::vector<Point3>& points, const MeshGraph& graph,
  const PatchOptions& options, const Execution& execution)
{
  const Index seedComponent = checkOptions(graph, static_cast<Index>(points.size()), options);
  std::vector<Component> components = connectedComponents(graph);
  const std::vector<Index> order = layingOrder(components, seedComponent);
  Index usable = 0;
  for (const Component& c : components)
  {
    if (c.vertices.size() >= 3)
    {
      usable += static_cast<Index>(c.vertices.size());
    }
  }
  if (usable == 0)
  {
    throw Error("the mesh has no polygons with at least three distinct vertices");
  }
  const bool spacingFromSeeds = options.seedsAreCenters && seedComponent >= 0;
  if (spacingFromSeeds &&
    (options.maximumNumberOfPatches == 1 ||
      static_cast<Index>(components[seedComponent].vertices.size()) < 2 * options.patchSize))
  {
    throw Error("the seed vertices cannot both be patch centres: " +
      std::string(options.maximumNumberOfPatches == 1
          ? "at most one patch is asked for"
          : "their connected component has fewer than two patches' vertices"));
  }
  if (usable < options.patchSize)
  {
    return wholeComponents(points, graph, components, order, seedComponent, usable, options);
  }

  // Graph distances overestimate surface distances by a mesh-dependent amount, so the best
  // spacing for a given disc radius varies; try a few and keep the one that fits most patches
  // (ties keep the wider spacing). The seeds, when they are centres, fix the spacing: one try.
  const std::vector<double> factors = spacingFromSeeds
    ? std::vector<double>{ 2.0 }
    : std::vector<double>{ 2.0, 1.95, 1.9, 1.85, 1.8, 1.75, 1.7 };
  std::vector<LatticeStart> starts;
  {
    Dijkstra dijkstra(graph);
    starts = latticeStarts(points, dijkstra, components, order, seedComponent, options);
  }
  if (execution.progress && !execution.progress(0.0))
  {
    throw Aborted();
  }
  // The tries are independent, each on its own thread with its own workspace; fewer run at once
  // where their workspaces would not fit in LayoutWorkspaceBudget.
  const double workspaceBytes =
    LayoutBytesPerVertex * static_cast<double>(graph.numberOfVertices());
  Execution tries = execution;
  tries.threads = static_cast<int>(std::max(
    1.0, std::min<double>(resolvedThreadCount(execution), LayoutWorkspaceBudget / workspaceBytes)));
  tries.progress = [&](double share)
  { return !execution.progress || execution.progress(0.9 * share); };
  std::vector<std::vector<Index>> candidates(factors.size());
  std::vector<double> spacings(factors.size(), 0.0);
  parallelForWithShares(static_cast<Index>(factors.size()), tries,
    [&](Index i, const ShareReport& report)
    {
      Dijkstra dijkstra(graph);
      const ShareReport latticeShare = [&](double share) { return report(0.8 * share); };
      const ShareReport pruneShare = [&](double share) { return report(0.8 + 0.2 * share); };
      candidates[i] = pruneShortCells(dijkstra,
        layLattices(
          dijkstra, components, starts, seedComponent, factors[i], &spacings[i], latticeShare),
        options.patchSize, pruneShare);
    });
  PatchLayout layout;
  std::vector<Index> centers;
  for (size_t i = 0; i < factors.size(); ++i)
  {
    if (candidates[i].size() > centers.size())
    {
      centers.swap(candidates[i]);
      layout.latticeSpacing = spacings[i];
    }
  }
  if (spacingFromSeeds &&
    (centers.size() < 2 || centers[0] != options.seeds[0] || centers[1] != options.seeds[1]))
  {
    throw Error("the seed vertices " + std::to_string(options.seeds[0]) + " and " +
      std::to_string(options.seeds[1]) + " cannot both be patch centres: a patch of " +
      std::to_string(options.patchSize) +
      " vertices does not fit in the cell of each (choose seeds farther apart, or a smaller "
      "patch size)");
  }
  const Index kept = options.maximumNumberOfPatches > 0
    ? std::min<Index>(options.maximumNumberOfPatches, static_cast<Index>(centers.size()))
    : static_cast<Index>(centers.size());
  if (!options.partition)
  {
    centers.resize(kept);
  }
  // Whole cells are those of every centre laid, so that the cells kept under a maximum are no
  // larger than without one: the surface of the centres left out carries nothing.
  PatchLayout grown =
    growPatches(graph, centers, options.partition ? graph.numberOfVertices() : options.patchSize);
  grown.centers.resize(kept);
  grown.vertices.resize(kept);
  layout.centers = std::move(grown.centers);
  layout.vertices = std::move(grown.vertices);
  if (layout.centers.empty())
  {
    layout.warnings.push_back(
      "no patch of " + std::to_string(options.patchSize) + " vertices fits");
  }
  return layout;
}

} // namespace swm
