// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
// The paper's report, Documentation/paper.md when committed: its experiments row by row.
#include "Report.h"

#include "BenchSupport.h"
#include "ReportTable.h"

#include "swm/Method.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace swmbench
{

namespace
{

using Align = ReportTable::Align;

std::string bitErrors(const Extraction& found)
{
  return std::to_string(found.bitErrors) + " of " + std::to_string(found.bits) +
    (found.error.empty() ? "" : " (" + found.error + ")");
}

ReportTable spectraTable(const PaperResults& paper, bool markdown)
{
  ReportTable table(
    { { "table" }, { "mesh" }, { "vertices", Align::Right }, { "pairs", Align::Right },
      { "solver" }, { markdown ? "seconds here" : "seconds", Align::Right },
      { markdown ? "residual / norm of K" : "residual", Align::Right },
      { markdown ? "the paper's seconds" : "paper_seconds", Align::Right } });
  for (const SpectrumTiming& t : paper.spectra)
  {
    table.addRow({ t.table, t.mesh, std::to_string(t.vertices), std::to_string(t.pairs), t.solver,
      number(t.seconds, "%.2f"), number(t.residual, "%.1e"),
      std::isnan(t.paperSeconds) ? (markdown ? "not quoted" : "")
                                 : number(t.paperSeconds, "%.0f") });
  }
  return table;
}

ReportTable domainTable(const PaperResults& paper, bool markdown)
{
  ReportTable table({ { "method" }, { "beta", Align::Right }, { "vertices", Align::Right },
    { "patches", Align::Right }, { markdown ? "chip rate" : "chip_rate", Align::Right },
    { markdown ? "MRMS (% diag)" : "mrms", Align::Right }, { "MSDM2", Align::Right },
    { markdown ? "bit errors, untouched" : "bit_errors", Align::Right },
    { markdown ? "embed (s)" : "embed_seconds", Align::Right } });
  for (const DomainEmbedding& d : paper.domain)
  {
    table.addRow({ d.method, number(d.strength, "%g"), std::to_string(d.vertices),
      std::to_string(d.patches), std::to_string(d.chipRate),
      number(markdown ? 100.0 * d.mrms : d.mrms, markdown ? "%.4f" : "%.6g"),
      number(d.msdm2, "%.3f"), markdown ? bitErrors(d.found) : std::to_string(d.found.bitErrors),
      number(d.embedSeconds, "%.2f") });
  }
  return table;
}

ReportTable casesTable(const PaperResults& paper, bool markdown)
{
  if (!markdown)
  {
    ReportTable table({ { "figure" }, { "case" }, { "method" }, { "suspect_vertices" }, { "bits" },
      { "bit_errors" }, { "detected" }, { "alignment_error" }, { "equation9_error" },
      { "equation9_hit_fraction" }, { "seconds" }, { "paper" }, { "error" } });
    for (const PaperCase& c : paper.cases)
    {
      table.addRow({ c.figure, c.name, c.method, std::to_string(c.vertices),
        std::to_string(c.found.bits), std::to_string(c.found.bitErrors),
        c.found.detected ? "1" : "0", number(c.found.alignmentError, "%.3e"),
        number(c.found.equation9Error, "%.3e"), number(c.found.equation9HitFraction, "%.4f"),
        number(c.found.seconds, "%.2f"), c.paperResult, c.found.error });
    }
    return table;
  }
  // Each case beside itself under the other method: both methods run the cases in one order.
  std::vector<const PaperCase*> ours;
  std::vector<const PaperCase*> theirs;
  for (const PaperCase& c : paper.cases)
  {
    (c.method == swm::methodName(swm::Method::SpectralWatermark) ? ours : theirs).push_back(&c);
  }
  const auto pair = [](const std::string& a, const std::string& b)
  { return a == b ? a : a + " / " + b; };
  ReportTable table({ { "figure" }, { "case" }, { "suspect vertices", Align::Right },
    { "bit errors", Align::Right }, { "detected" }, { "eq. 9 error", Align::Right },
    { "eq. 9 rays that hit", Align::Right }, { "fit's own error", Align::Right },
    { "seconds", Align::Right }, { "the paper" } });
  for (size_t i = 0; i < ours.size() && i < theirs.size(); ++i)
  {
    const PaperCase& a = *ours[i];
    const PaperCase& b = *theirs[i];
    const auto both = [&](const auto& cell) { return pair(cell(a.found), cell(b.found)); };
    table.addRow({ a.figure, a.name, pair(std::to_string(a.vertices), std::to_string(b.vertices)),
      both([](const Extraction& f) { return bitErrors(f); }),
      both([](const Extraction& f) { return std::string(f.detected ? "yes" : "no"); }),
      both([](const Extraction& f) { return number(f.equation9Error, "%.2e"); }),
      both([](const Extraction& f) { return number(f.equation9HitFraction, "%.3f"); }),
      both([](const Extraction& f) { return number(f.alignmentError, "%.2e"); }),
      both([](const Extraction& f) { return number(f.seconds, "%.1f"); }),
      a.paperResult.empty() ? "not quoted" : a.paperResult });
  }
  return table;
}

/// What the run could not have, said rather than silently left out.
void writeLeftOut(std::ostream& md, const Settings& settings)
{
  md << "## Rows that this run could not have\n\n";
  if (settings.horse.empty())
  {
    md << "- **Figs. 5 and 6** need the paper's Cyberware horse, which is not bundled since its "
          "terms of use are unknown (Data/SOURCES.md says where it comes from); `--horse FILE` "
          "runs them.\n";
  }
  if (settings.quick)
  {
    md << "- **Table 2's meshes of 7,565 and 18,957 vertices** are left out under `--quick`.\n";
  }
  md << "- **The paper's remesher, MeshToSS**, which fits a subdivision surface and samples it "
        "anew, is not available. The Fig. 6 remeshing rows use implicit remeshing at the mesh's "
        "own resolution (vtkMeshAttack's ImplicitRemeshing: the signed distance sampled on a "
        "grid and its zero level set extracted again, so that every vertex moves and the "
        "connectivity is new), then quadric simplification to the vertex count. The coarse "
        "remeshing rows go straight to the count on a grid that coarse, which loses shape as "
        "well as connectivity (the eq. 9 error shows how much). Simplification alone keeps its "
        "own rows.\n"
        "- **The paper's manual coarse alignment** cannot be repeated by hand here. Its rows "
        "start the fine step from the exact inverse of the similarity transform applied (the "
        "best a manual alignment can do), beside the automatic coarse step.\n"
        "- **The paper's own figures** are quoted only where this project has them (the "
        "column \"the paper\" and Table 2's one time); the others read \"not quoted\", since no "
        "copy of the paper's tables is kept here.\n\n";
}

std::string markdown(const Settings& settings, const PaperResults& paper)
{
  std::ostringstream md;
  md << "# The paper's experiments, row by row\n\n"
     << "Produced by `" << settings.commandLine << "`" << (settings.quick ? " (quick mode)" : "")
     << ". Ohbuchi, Mukaiyama and Takahashi, \"A Frequency-Domain Approach to Watermarking 3D "
        "Shapes\", Computer Graphics Forum 21(3), 2002, section 3, with our method "
        "(`spectralwatermark`, the default) and with the paper's as written (`ohbuchi2002`, see "
        "the README's \"The paper's method\"). paper.csv, paper_spectra.csv and paper_fig5.csv "
        "beside this report hold every number.\n\n";
  nlohmann::json unused;
  md << "## Summary\n\n" << paperSummary(paper, unused) << "\n";
  md << "## Tables 1 and 2: eigen-solve times\n\n"
     << "On this machine, at one thread (the paper's Athlon 1.6 GHz had one core), on the "
        "bundled 34,835-vertex bunny simplified to the paper's sizes by quadric decimation (the "
        "paper's meshes are not available), the Kirchhoff matrix of its largest component. Table "
        "1 computes every pair but the highest by a dense solver (Eigen's Householder "
        "tridiagonalisation and implicit QR; the paper's was Householder and Jacobi) and by ours "
        "(spectrum slicing by shift-invert Lanczos, where the paper used ARPACK's Arnoldi); Table "
        "2 the lowest 500, 1,000 and 1,500 pairs by the solver the filters use, which is dense "
        "where a Krylov space of twice the pairs would fill the matrix, and slicing otherwise "
        "(swm::AutomaticSpectrumSolver). Each residual is the worst "
        "||K v - lambda v|| over the norm of K.\n\n"
     << spectraTable(paper, true).markdown() << "\n";
  md << "## Fig. 5: the horse as one domain\n\n";
  if (paper.domain.empty())
  {
    md << "Left out: it needs the horse (below).\n\n";
  }
  else
  {
    md << "The horse simplified to 8,485 vertices, one domain, 32 bits at chip rate 15: 480 "
          "coefficients, within the lowest 500 that the paper used of the 1,000 pairs it "
          "computed (the time of those 1,000 is the Fig. 5 row above). Distortion against the "
          "simplified horse; bits read back from the watermarked mesh, untouched, through "
          "alignment and extraction.\n\n"
       << domainTable(paper, true).markdown() << "\n";
  }
  md << "## Figs. 6 and 7: the attacks\n\n"
     << "Fig. 6: the horse, 5 patches of at least 7,000 vertices, 32 bits, chip rate 10, beta "
        "0.001. Fig. 7: the bunny simplified to 13,990 vertices, 34 patches of 310, 32 bits, "
        "chip rate 2, beta 0.002, attacked in the paper's order. Both repeat each bit, as the "
        "paper does. Each cell gives our method's value, then the paper's method's where they "
        "differ (a / b); the two watermarked meshes differ, so a crop leaves them different "
        "vertex counts. The eq. 9 error is the paper's measure of the fit, for both: the mean "
        "distance from each reference triangle's barycentre to the plane of the suspect "
        "triangle that its normal ray hits, over the rays that hit, over the reference's "
        "diagonal. The fit's own error is what the method's alignment minimised, over the "
        "diagonal: ours, the RMS of the kept distances; the paper's, eq. 9 over every ray, where "
        "a ray that misses costs the search radius (0.05 of the diagonal), so that a crop "
        "raises it.\n\n"
     << casesTable(paper, true).markdown() << "\n";
  writeLeftOut(md, settings);
  return md.str();
}

} // namespace

std::string paperSummary(const PaperResults& paper, nlohmann::json& summary)
{
  std::ostringstream md;
  for (const swm::Method method : { swm::Method::SpectralWatermark, swm::Method::Ohbuchi2002 })
  {
    const std::string name = swm::methodName(method);
    const std::string suffix = method == swm::Method::SpectralWatermark ? "" : "_" + name;
    int cases = 0;
    int clean = 0;
    int lost = 0;
    for (const PaperCase& c : paper.cases)
    {
      if (c.method == name)
      {
        ++cases;
        clean += c.found.bitErrors == 0 ? 1 : 0;
        lost += c.found.bitErrors;
      }
    }
    md << "- The paper's experiments with the method " << name << ": " << clean << " of " << cases
       << " cases read with no bit error.\n";
    summary["paper_cases" + suffix] = cases;
    summary["paper_cases_clean" + suffix] = clean;
    summary["paper_bits_lost" + suffix] = lost;
  }
  const int missing = shortfall(paper);
  md << "- Bits our method lost beyond the paper's method, case by case: " << missing
     << (missing == 0 ? " (our floor: none)" : " (below our floor, which is none)") << ".\n";
  summary["paper_shortfall"] = missing;
  return md.str();
}

void writePaperReport(const Settings& settings, const PaperResults& paper)
{
  const std::filesystem::path out(settings.out);
  writeText(out / "paper.csv", casesTable(paper, false).csv());
  writeText(out / "paper_spectra.csv", spectraTable(paper, false).csv());
  writeText(out / "paper_fig5.csv", domainTable(paper, false).csv());
  writeText(out / "paper.md", markdown(settings, paper));
  std::printf("wrote %s\n", (out / "paper.md").string().c_str());
}

} // namespace swmbench
