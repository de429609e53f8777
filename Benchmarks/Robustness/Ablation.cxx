// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
// The ablation: each of our departures from the paper replaced, alone, by the paper's choice, on
// a fixed set of cases (issue 16, part 3).
#include "BenchSupport.h"
#include "Experiments.h"

#include "vtkSpectralWatermarkEmbed.h"
#include "vtkSpectralWatermarkExtract.h"

#include "vtkPolyData.h"

#include <cstdio>
#include <filesystem>
#include <memory>

namespace swmbench
{

std::vector<swm::Departure> ablatedDepartures()
{
  std::vector<swm::Departure> departures;
  for (const swm::Departure d : swm::allDepartures())
  {
    if (d != swm::Departure::SeedDirection)
    {
      departures.push_back(d);
    }
  }
  return departures;
}

namespace
{

/// Whether a departure acts at extraction only, so that the default's suspects serve it.
bool extractionOnly(swm::Departure d)
{
  return d == swm::Departure::ShapeResponse || d == swm::Departure::PatchWeights ||
    d == swm::Departure::TrimmedSquares || d == swm::Departure::GlobalAlignment;
}

/// A suspect of a group, and how the paper would align it.
struct Suspect
{
  std::string attack;
  vtkSmartPointer<vtkPolyData> mesh;
  /// The similarity undone, for the paper's manual alignment; null for the automatic one.
  std::shared_ptr<std::array<double, 16>> manual;
};

/// One embedding, and the suspects made from it.
struct Group
{
  std::string name;
  std::string key;
  std::string message;
  Watermarked watermarked;
  double mrms = 0.0;
  std::vector<Suspect> suspects;
};

/// The seven cells of the grid the issue names, with a similarity after the 30% crop.
std::vector<std::pair<std::string, std::vector<AttackStep>>> gridCells()
{
  return {
    { "Laplacian smoothing 30", { { "smooth", { { "iterations", "30" } } } } },
    { "Laplacian smoothing 50", { { "smooth", { { "iterations", "50" } } } } },
    { "quantization 7 bits", { { "quantize", { { "bits", "7" } } } } },
    { "simplification 90%", { { "simplify", { { "ratio", "0.9" } } } } },
    { "subdivision Loop", { { "subdivide", { { "scheme", "loop" } } } } },
    { "implicit remeshing 1x vertices", { FullRemesh } },
    { "cropping 30% + similarity", { crop("0.3"), Similarity } },
  };
}

/// The geometric protocol's MRMS (of the diagonal): every departure of a grid cell is compared at
/// the same visibility, as the grid compares methods.
constexpr double GeometricMRMS = 0.00019;

class AblationRun
{
public:
  AblationRun(const Settings& settings)
    : Settings_(settings)
  {
    if (!settings.horse.empty())
    {
      this->Horse = readMesh(settings.horse);
    }
    const vtkSmartPointer<vtkPolyData> full =
      readMesh((std::filesystem::path(settings.data) / "bunny_closed_34835v.off").string());
    this->Fig7Bunny = applyAttack(full, { simplifyTo(full, 13990) }, 1);
    for (const auto& [name, file] : gridModels())
    {
      if (name == "bunny" || name == "spot")
      {
        this->GridModels.emplace_back(
          name, readMesh((std::filesystem::path(settings.data) / file).string()));
      }
    }
    if (settings.quick)
    {
      this->GridModels.erase(this->GridModels.begin());
    }
  }

  /// Every group of one seed, embedded with `paperChoices`.
  std::vector<Group> groups(int seed, const std::string& paperChoices) const
  {
    const int threads = this->Settings_.threads;
    const std::string key = "ablation key " + std::to_string(seed);
    std::vector<Group> groups;
    groups.reserve(8); // `made` hands out pointers into it
    const auto made =
      [&](const std::string& name, vtkPolyData* original, Watermarked w, const std::string& message)
    {
      Group g;
      g.name = name;
      g.key = key;
      g.message = message;
      g.watermarked = w;
      g.mrms = measure(original, w.mesh, false, threads).mrms;
      groups.push_back(g);
      return &groups.back();
    };
    // The paper's cases keep its strengths and chip rates, and repeat each bit as it does.
    const auto paperCase = [&](const std::string& name, vtkPolyData* mesh, long long patchSize,
                             long long patches, const std::string& message, int chipRate,
                             double strength)
    {
      return made(name, mesh,
        embed(mesh, patchSize, patches, key, message, chipRate, strength, threads,
          vtkSpectralWatermarkEmbed::CHANNEL_CODE_REPETITION, swm::Method::SpectralWatermark,
          { paperChoices, 0.0 }),
        message);
    };
    if (this->Horse && !this->Settings_.quick)
    {
      // Fig. 6: 5 patches of 7000, chip rate 10, beta 0.001, remeshed as in the paper's part.
      Group* g = paperCase("Fig. 6 horse", this->Horse, 7000, 0, "0xdeadbeef", 10, 0.001);
      vtkPolyData* w = g->watermarked.mesh;
      const vtkSmartPointer<vtkPolyData> remeshed = applyAttack(w, { FullRemesh }, seed);
      const auto fromRemeshed =
        [&](const std::string& attack, double vertices, std::vector<AttackStep> more)
      {
        std::vector<AttackStep> steps = { simplifyTo(remeshed, vertices) };
        steps.insert(steps.end(), more.begin(), more.end());
        g->suspects.push_back({ attack, applyAttack(remeshed, steps, seed), nullptr });
      };
      fromRemeshed("remeshed to 8000", 8000, {});
      fromRemeshed("remeshed to 2000", 2000, {});
      fromRemeshed("remeshed to 8000, similarity", 8000, { Similarity });
      fromRemeshed(
        "remeshed to 30000, 30% cropped, similarity", 30000, { crop("0.3"), Similarity });
      Suspect manual = g->suspects.back();
      manual.attack += ", manual alignment";
      manual.manual = std::make_shared<std::array<double, 16>>(undoSimilarity(manual.mesh));
      g->suspects.push_back(manual);
    }
    {
      // Fig. 7: 34 patches of 310, chip rate 2, beta 0.002, in the paper's order.
      Group* g = paperCase("Fig. 7 bunny", this->Fig7Bunny, 310, 34, "0x5ca1ab1e", 2, 0.002);
      vtkPolyData* w = g->watermarked.mesh;
      g->suspects.push_back({ "simplified to 4990",
        applyAttack(w, { simplifyTo(this->Fig7Bunny, 4990) }, seed), nullptr });
      g->suspects.push_back({ "simplified to 5990, 25% cropped, similarity",
        applyAttack(w, { simplifyTo(this->Fig7Bunny, 5990), crop("0.25"), Similarity }, seed),
        nullptr });
    }
    std::vector<std::pair<std::string, vtkPolyData*>> models;
    if (this->Horse)
    {
      models.emplace_back("horse", this->Horse);
    }
    for (const auto& [name, mesh] : this->GridModels)
    {
      models.emplace_back(name, mesh);
    }
    for (const auto& [name, mesh] : models)
    {
      // The grid's defaults: patches, chip rate and code from the mesh, at the protocol's MRMS.
      const std::string message = randomMessage(seed);
      Group* g = made("grid " + name, mesh,
        embed(mesh, 0, 0, key, message, 0, 0.001, threads, this->Settings_.channelCode,
          swm::Method::SpectralWatermark, { paperChoices, GeometricMRMS }),
        message);
      for (const auto& [attack, steps] : gridCells())
      {
        g->suspects.push_back({ attack, applyAttack(g->watermarked.mesh, steps, seed), nullptr });
      }
    }
    return groups;
  }

  /// Reads every suspect of the groups with the extraction's `paperChoices`.
  void read(const std::vector<Group>& groups, const std::string& departure,
    const std::string& paperChoices, int seed, std::vector<AblationTrial>& trials) const
  {
    for (const Group& g : groups)
    {
      // A fresh filter per reading: it keeps the reference's spectra across the group's suspects.
      auto extract = vtkSmartPointer<vtkSpectralWatermarkExtract>::New();
      extract->SetKey(g.key.c_str());
      int lost = 0;
      for (const Suspect& s : g.suspects)
      {
        AlignmentChoice alignment;
        alignment.initialTransform = s.manual.get();
        alignment.paperChoices = paperChoices;
        AblationTrial t;
        t.departure = departure;
        t.group = g.name;
        t.attack = s.attack;
        t.seed = seed;
        t.vertices = s.mesh->GetNumberOfPoints();
        t.mrms = g.mrms;
        t.embedSeconds = g.watermarked.seconds;
        t.found = extractWatermark(
          g.watermarked.reference, s.mesh, extract, g.message, this->Settings_.threads, alignment);
        lost += t.found.bitErrors;
        trials.push_back(t);
      }
      std::printf("  seed %d, %-20s %-14s MRMS %.4f%%: %3d bits lost over %zu suspects\n", seed,
        departure.empty() ? "(default)" : departure.c_str(), g.name.c_str(), 100.0 * g.mrms, lost,
        g.suspects.size());
      std::fflush(stdout);
    }
  }

private:
  const Settings& Settings_;
  vtkSmartPointer<vtkPolyData> Horse;
  vtkSmartPointer<vtkPolyData> Fig7Bunny;
  std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>> GridModels;
};

} // namespace

std::vector<AblationTrial> runAblation(const Settings& settings)
{
  const AblationRun run(settings);
  std::vector<AblationTrial> trials;
  const int seeds = settings.quick ? 1 : settings.ablationSeeds;
  for (int seed = 1; seed <= seeds; ++seed)
  {
    // The default, then each departure of the extraction on the default's suspects.
    const std::vector<Group> ours = run.groups(seed, "");
    run.read(ours, "", "", seed, trials);
    for (const swm::Departure d : ablatedDepartures())
    {
      if (extractionOnly(d))
      {
        run.read(ours, swm::departureName(d), swm::departureName(d), seed, trials);
      }
    }
    // Each departure of the layout or the patches: embedded anew, attacked alike.
    for (const swm::Departure d : ablatedDepartures())
    {
      if (!extractionOnly(d))
      {
        run.read(run.groups(seed, swm::departureName(d)), swm::departureName(d), "", seed, trials);
      }
    }
  }
  return trials;
}

} // namespace swmbench
