// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
// The paper's experiments (Ohbuchi, Mukaiyama and Takahashi 2002, section 3), case by case, with
// our method and with the paper's.
#include "BenchSupport.h"
#include "Experiments.h"

#include "vtkSpectralWatermarkEmbed.h"
#include "vtkSpectralWatermarkExtract.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkPolyData.h"

#include "swm/mesh/Geometry.h"
#include "swm/spectrum/Spectrum.h"
#include "swmVTKBridge.h"

#include <cstdio>
#include <filesystem>

namespace swmbench
{

AttackStep simplifyTo(vtkPolyData* mesh, double vertices)
{
  const double ratio = 1.0 - vertices / static_cast<double>(mesh->GetNumberOfPoints());
  return { "simplify", { { "ratio", exactText(ratio) } } };
}

const AttackStep FullRemesh{ "remesh", { { "vertex-ratio", "1" } } };

std::vector<AttackStep> remeshTo(vtkPolyData* remeshed, double vertices)
{
  return { FullRemesh, simplifyTo(remeshed, vertices) };
}

const AttackStep Similarity{ "similarity", {} };

AttackStep crop(const char* fraction)
{
  return { "crop", { { "fraction", fraction } } };
}

std::array<double, 16> undoSimilarity(vtkPolyData* attacked)
{
  vtkDataArray* matrix = attacked->GetFieldData()->GetArray("AttackMatrix");
  if (!matrix)
  {
    throw CommandError("the attack chain did not end with a similarity transform");
  }
  return swm::inverse(swm::bridge::getMatrix(matrix));
}

namespace
{

/// Implicit remeshing of `mesh` straight to about `vertices` vertices: the signed distance on a
/// grid coarse enough for that count. The level set's vertex count is not exactly proportional
/// to the grid's, so the ratio is corrected once by what a first try gave.
AttackStep coarseRemeshTo(vtkPolyData* mesh, double vertices)
{
  const auto remesh = [](double ratio) {
    return AttackStep{ "remesh", { { "vertex-ratio", exactText(ratio) } } };
  };
  const double ratio = vertices / static_cast<double>(mesh->GetNumberOfPoints());
  const double got =
    static_cast<double>(applyAttack(mesh, { remesh(ratio) }, 1)->GetNumberOfPoints());
  return remesh(got > 0.0 ? ratio * vertices / got : ratio);
}

/// What the paper reports for the two cases whose outcome this project quotes (the README's
/// "The paper's experiments"): the horse remeshed to 2,000 vertices, and the bunny simplified,
/// cropped and moved.
const char* const AllBitsRead = "32 of 32 bits read";

/// The paper's cases keep the paper's chip rates, of which 2 is too few for the convolutional
/// code: under both methods they repeat each bit, as the paper does.
constexpr int PaperChannelCode = vtkSpectralWatermarkEmbed::CHANNEL_CODE_REPETITION;

/// Runs the paper's cases one after another with one method, printing each.
class PaperRun
{
public:
  PaperRun(const Settings& settings, swm::Method method)
    : Threads(settings.threads)
    , Method(method)
  {
  }

  void run(const std::string& figure, const std::string& name, vtkPolyData* reference,
    vtkPolyData* suspect, const std::string& key, const std::string& message,
    const AlignmentChoice& alignment = {})
  {
    auto extract = vtkSmartPointer<vtkSpectralWatermarkExtract>::New();
    extract->SetKey(key.c_str());
    PaperCase c;
    c.figure = figure;
    c.name = name;
    c.method = swm::methodName(this->Method);
    c.vertices = suspect->GetNumberOfPoints();
    c.found = extractWatermark(reference, suspect, extract, message, this->Threads, alignment);
    std::printf("  %-72s %2d of %d bits wrong, eq. 9 error %.2e (%.1f s)%s%s\n", name.c_str(),
      c.found.bitErrors, c.found.bits, c.found.equation9Error, c.found.seconds,
      c.found.error.empty() ? "" : ": ", c.found.error.c_str());
    std::fflush(stdout);
    this->Cases.push_back(c);
  }

  /// The horse, 5 patches of 7000, 32 bits, chip rate 10, beta 0.001 (the paper's Fig. 6),
  /// remeshed as the paper did, and simplified as well.
  void horse(vtkPolyData* horse)
  {
    std::printf("the paper's horse: 5 patches of 7000, 32 bits, chip rate 10, beta 0.001 (%s)\n",
      swm::methodName(this->Method).c_str());
    const Watermarked h = embed(horse, 7000, 0, "horse key", "0xdeadbeef", 10, 0.001, this->Threads,
      PaperChannelCode, this->Method);
    const auto attacked = [&](const std::vector<AttackStep>& steps, int seed)
    { return applyAttack(h.mesh, steps, seed); };
    const auto read = [&](const char* figure, const std::string& name, vtkPolyData* suspect,
                        const AlignmentChoice& alignment = {})
    { this->run(figure, name, h.reference, suspect, "horse key", "0xdeadbeef", alignment); };
    // Remeshed once here for its vertex count; each chain below remeshes again, as an attacker
    // would, so that its seeds stay those of its own steps.
    const vtkSmartPointer<vtkPolyData> remeshed = applyAttack(h.mesh, { FullRemesh }, 1);
    const std::vector<AttackStep> remesh8000 = remeshTo(remeshed, 8000);
    const auto then = [](std::vector<AttackStep> steps, const std::vector<AttackStep>& more)
    {
      steps.insert(steps.end(), more.begin(), more.end());
      return steps;
    };
    read("Fig. 6", "horse remeshed to 8000 vertices", attacked(remesh8000, 1));
    read("Fig. 6", "horse remeshed to 2000 vertices", attacked(remeshTo(remeshed, 2000), 1));
    this->Cases.back().paperResult = AllBitsRead;
    read("Fig. 6", "horse remeshed to 8000, similarity transform",
      attacked(then(remesh8000, { Similarity }), 2));
    vtkSmartPointer<vtkPolyData> cropped =
      attacked(then(remeshTo(remeshed, 30000), { crop("0.3"), Similarity }), 3);
    read("Fig. 6", "horse remeshed to 30000, 30% cropped, similarity transform", cropped);
    const std::array<double, 16> manual = undoSimilarity(cropped);
    read("Fig. 6", "the same, started from the similarity undone (the paper's manual alignment)",
      cropped, { false, &manual, "" });
    read("coarse remeshing", "horse remeshed on a coarse grid to 8000 vertices",
      attacked({ coarseRemeshTo(h.mesh, 8000) }, 1));
    read("coarse remeshing", "horse remeshed on a coarse grid to 2000 vertices",
      attacked({ coarseRemeshTo(h.mesh, 2000) }, 1));
    read("simplification", "horse simplified to 8000 vertices",
      attacked({ simplifyTo(horse, 8000) }, 1));
    read("simplification", "horse simplified to 2000 vertices",
      attacked({ simplifyTo(horse, 2000) }, 1));
    read("simplification", "horse simplified to 8000, similarity transform",
      attacked({ simplifyTo(horse, 8000), Similarity }, 2));
    read("simplification", "horse simplified to 30000, 30% cropped, similarity transform",
      attacked({ simplifyTo(horse, 30000), crop("0.3"), Similarity }, 3));
    read("beyond the paper", "horse after one Loop subdivision",
      attacked({ { "subdivide", { { "scheme", "loop" } } } }, 1));
  }

  /// The bunny at 13,990 vertices, 34 patches of 310, 32 bits, chip rate 2, beta 0.002 (Fig. 7),
  /// attacked in the paper's order: simplification, crop, then the similarity.
  void bunny(vtkPolyData* bunny)
  {
    std::printf("the paper's bunny: 13,990 vertices, 34 patches of 310, 32 bits, chip rate 2, "
                "beta 0.002 (%s)\n",
      swm::methodName(this->Method).c_str());
    const Watermarked b = embed(bunny, 310, 34, "bunny key", "0x5ca1ab1e", 2, 0.002, this->Threads,
      PaperChannelCode, this->Method);
    const auto read =
      [&](const std::string& name, vtkPolyData* suspect, const AlignmentChoice& alignment = {})
    { this->run("Fig. 7", name, b.reference, suspect, "bunny key", "0x5ca1ab1e", alignment); };
    read("bunny simplified to 4990 vertices", applyAttack(b.mesh, { simplifyTo(bunny, 4990) }, 1));
    // A quarter of the area, which leaves about the paper's 4,737 of 5,990 vertices.
    vtkSmartPointer<vtkPolyData> cropped =
      applyAttack(b.mesh, { simplifyTo(bunny, 5990), crop("0.25"), Similarity }, 4);
    const std::string name = "bunny simplified to 5990, cropped to " +
      std::to_string(cropped->GetNumberOfPoints()) + " vertices, similarity transform";
    read(name, cropped);
    this->Cases.back().paperResult = AllBitsRead;
    read("the same, aligned patch by patch", cropped, { true, nullptr, "" });
    const std::array<double, 16> manual = undoSimilarity(cropped);
    read("the same, started from the similarity undone (the paper's manual alignment)", cropped,
      { false, &manual, "" });
  }

  /// The paper's Fig. 5: `horse` as one domain, 32 bits, chip rate 15 (480 of the lowest 500
  /// coefficients), at beta 0.001 and 0.005, read back untouched.
  void domain(vtkPolyData* horse)
  {
    for (const double strength : { 0.001, 0.005 })
    {
      DomainEmbedding d;
      d.method = swm::methodName(this->Method);
      d.strength = strength;
      d.vertices = horse->GetNumberOfPoints();
      d.chipRate = 15;
      const Watermarked w = embed(horse, d.vertices, 1, "horse key", "0xdeadbeef", d.chipRate,
        strength, this->Threads, PaperChannelCode, this->Method);
      d.embedSeconds = w.seconds;
      auto* sizes =
        vtkIdTypeArray::SafeDownCast(w.reference->GetFieldData()->GetArray("PatchSizes"));
      d.patches = sizes ? sizes->GetNumberOfValues() : 0;
      const Distortion distortion = measure(horse, w.mesh, true, this->Threads);
      d.mrms = distortion.mrms;
      d.msdm2 = distortion.msdm2;
      auto extract = vtkSmartPointer<vtkSpectralWatermarkExtract>::New();
      extract->SetKey("horse key");
      d.found = extractWatermark(w.reference, w.mesh, extract, "0xdeadbeef", this->Threads);
      std::printf("  one domain of %lld vertices, beta %g (%s): MRMS %.4f%%, MSDM2 %.3f, %d of "
                  "%d bits wrong\n",
        d.vertices, strength, d.method.c_str(), 100.0 * d.mrms, d.msdm2, d.found.bitErrors,
        d.found.bits);
      std::fflush(stdout);
      this->Domain.push_back(d);
    }
  }

  std::vector<PaperCase> Cases;
  std::vector<DomainEmbedding> Domain;

private:
  const int Threads;
  const swm::Method Method;
};

} // namespace

PaperResults runPaper(const Settings& settings)
{
  PaperResults results;
  vtkSmartPointer<vtkPolyData> horse;
  vtkSmartPointer<vtkPolyData> domain;
  if (settings.horse.empty())
  {
    std::printf("the paper's horse (Figs. 5 and 6): left out (not bundled, since its terms of "
                "use are unknown; --horse FILE runs it)\n");
  }
  else
  {
    horse = readMesh(settings.horse);
    domain = applyAttack(horse, { simplifyTo(horse, 8485) }, 1);
  }
  // The bunny of Fig. 7, made once for both methods.
  vtkSmartPointer<vtkPolyData> full =
    readMesh((std::filesystem::path(settings.data) / "bunny_closed_34835v.off").string());
  vtkSmartPointer<vtkPolyData> bunny = applyAttack(full, { simplifyTo(full, 13990) }, 1);
  for (const swm::Method method : { swm::Method::SpectralWatermark, swm::Method::Ohbuchi2002 })
  {
    PaperRun paper(settings, method);
    if (horse)
    {
      paper.horse(horse);
      std::printf("the paper's Fig. 5 (%s)\n", swm::methodName(method).c_str());
      paper.domain(domain);
    }
    paper.bunny(bunny);
    results.cases.insert(results.cases.end(), paper.Cases.begin(), paper.Cases.end());
    results.domain.insert(results.domain.end(), paper.Domain.begin(), paper.Domain.end());
  }
  std::printf("the paper's Tables 1 and 2: eigen-solves at one thread\n");
  results.spectra = runPaperSpectra(settings);
  if (domain)
  {
    // Fig. 5 computed 1,000 pairs and used the lowest 500.
    results.spectra.push_back(timeSpectrum("Fig. 5",
      "horse simplified to 8485 vertices, one domain", domain, 1000, swm::defaultSpectrumSolver()));
  }
  return results;
}

} // namespace swmbench
