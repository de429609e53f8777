// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "Report.h"

#include "BenchSupport.h"
#include "Literature.h"
#include "ReportTable.h"

#include "swm/Method.h"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

extern char** environ;

namespace swmbench
{

namespace
{

namespace fs = std::filesystem;
using Align = ReportTable::Align;

/// The trials of one model, protocol, attack and level, over the seeds.
struct Row
{
  std::string model;
  std::string protocol;
  std::string family;
  std::string level;
  double strength = 0.0;
  std::vector<double> ber;
  std::vector<double> attackMRMS;
  std::vector<double> ebN0dB;
  std::vector<double> capacityBits;
  int failures = 0;
  int detected = 0;
  std::string firstError;

  double meanBER() const { return mean(ber); }
  double maximumBER() const
  {
    return ber.empty() ? 0.0 : *std::max_element(ber.begin(), ber.end());
  }
};

double bitErrorRate(const Extraction& found)
{
  return static_cast<double>(found.bitErrors) / std::max(1, found.bits);
}

/// Rows in the order of the grid, models and protocols as run.
std::vector<Row> aggregate(const GridResults& grid)
{
  std::vector<Row> rows;
  std::map<std::string, size_t> index;
  for (const Trial& t : grid.trials)
  {
    const std::string key = t.model + "|" + t.protocol + "|" + t.family + "|" + t.level;
    auto found = index.find(key);
    if (found == index.end())
    {
      found = index.emplace(key, rows.size()).first;
      rows.push_back(
        { t.model, t.protocol, t.family, t.level, t.strength, {}, {}, {}, {}, 0, 0, {} });
    }
    Row& r = rows[found->second];
    r.ber.push_back(bitErrorRate(t.found));
    r.attackMRMS.push_back(t.attackMRMS);
    r.ebN0dB.push_back(t.found.ebN0dB);
    r.capacityBits.push_back(t.found.capacityBits);
    r.detected += t.found.detected ? 1 : 0;
    if (!t.found.error.empty())
    {
      ++r.failures;
      if (r.firstError.empty())
      {
        r.firstError = t.found.error;
      }
    }
  }
  return rows;
}

bool isGeometryAttack(const std::string& family)
{
  // The benchmark's "geometry attacks" average: uniform noise, smoothing and quantization.
  return family == "noise (uniform)" || family == "Laplacian smoothing" || family == "quantization";
}

std::string slug(const std::string& text)
{
  std::string s;
  for (const char c : text)
  {
    if (std::isalnum(static_cast<unsigned char>(c)))
    {
      s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    else if (!s.empty() && s.back() != '-')
    {
      s += '-';
    }
  }
  while (!s.empty() && s.back() == '-')
  {
    s.pop_back();
  }
  return s;
}

/// Everything the report is made of, and the summary it gives summary.json.
struct ReportData
{
  const Settings& settings;
  const PaperResults& paper;
  const GridResults& grid;
  const nlohmann::json& timing;
  const std::vector<NullTrial>& null;
  std::vector<Row> rows;
  nlohmann::json summary;
};

// The CSV files: the raw trials, the aggregated rows, the embeddings and the unmarked meshes.

ReportTable trialsTable(const ReportData& d)
{
  ReportTable table({ { "model" }, { "protocol" }, { "seed" }, { "attack" }, { "level" },
    { "bits" }, { "bit_errors" }, { "ber" }, { "detected" }, { "score" }, { "attack_mrms" },
    { "channel_gain" }, { "eb_n0_db" }, { "capacity_bits" }, { "part_gain" }, { "seconds" },
    { "error" } });
  for (const Trial& t : d.grid.trials)
  {
    std::string parts;
    for (const double g : t.found.partGain)
    {
      parts += (parts.empty() ? "" : " ") + number(g, "%.3f");
    }
    table.addRow({ t.model, t.protocol, std::to_string(t.seed), t.family, t.level,
      std::to_string(t.found.bits), std::to_string(t.found.bitErrors),
      number(bitErrorRate(t.found)), t.found.detected ? "1" : "0", number(t.found.score),
      number(t.attackMRMS), number(t.found.channelGain, "%.4f"), number(t.found.ebN0dB, "%.2f"),
      number(t.found.capacityBits, "%.1f"), parts, number(t.found.seconds, "%.3f"),
      t.found.error });
  }
  return table;
}

ReportTable resultsTable(const ReportData& d)
{
  std::map<std::string, const Embedding*> embeddingOf;
  for (const Embedding& e : d.grid.embeddings)
  {
    embeddingOf[e.model + "|" + e.protocol] = &e;
  }
  ReportTable table({ { "model" }, { "protocol" }, { "attack" }, { "level" }, { "strength" },
    { "seeds" }, { "ber_mean" }, { "ber_max" }, { "detected_share" }, { "failures" },
    { "attack_mrms_mean" }, { "watermark_mrms_mean" }, { "watermark_msdm2_mean" } });
  for (const Row& r : d.rows)
  {
    const Embedding* e = embeddingOf[r.model + "|" + r.protocol];
    table.addRow({ r.model, r.protocol, r.family, r.level, number(r.strength),
      std::to_string(r.ber.size()), number(r.meanBER()), number(r.maximumBER()),
      number(static_cast<double>(r.detected) / std::max<size_t>(1, r.ber.size())),
      std::to_string(r.failures), number(mean(r.attackMRMS)),
      number(e ? mean(e->mrms) : std::nan("")), number(e ? mean(e->msdm2) : std::nan("")) });
  }
  return table;
}

ReportTable embeddingsTable(const ReportData& d)
{
  ReportTable table({ { "model" }, { "protocol" }, { "vertices" }, { "patches" },
    { "smallest_patch" }, { "largest_patch" }, { "chip_rate" }, { "beta" }, { "mrms_mean" },
    { "mrms_max" }, { "msdm2_mean" }, { "embed_seconds" }, { "extract_seconds_cold" },
    { "extract_seconds_warm" } });
  for (const Embedding& e : d.grid.embeddings)
  {
    const double largest =
      e.mrms.empty() ? std::nan("") : *std::max_element(e.mrms.begin(), e.mrms.end());
    table.addRow({ e.model, e.protocol, std::to_string(e.vertices), std::to_string(e.patches),
      std::to_string(e.smallestPatch), std::to_string(e.largestPatch), std::to_string(e.chipRate),
      number(e.strength), number(mean(e.mrms)), number(largest), number(mean(e.msdm2)),
      number(median(e.embedSeconds), "%.2f"), number(median(e.coldExtractSeconds), "%.2f"),
      number(median(e.warmExtractSeconds), "%.2f") });
  }
  return table;
}

ReportTable nullTable(const ReportData& d)
{
  ReportTable table({ { "model" }, { "seed" }, { "attack" }, { "level" }, { "detected" },
    { "verified" }, { "score" }, { "log10_false_alarm" }, { "seconds" }, { "error" } });
  for (const NullTrial& t : d.null)
  {
    table.addRow({ t.model, std::to_string(t.seed), t.family, t.level, t.found.detected ? "1" : "0",
      t.found.verified ? "1" : "0", number(t.found.score), number(t.found.log10FalseAlarm),
      number(t.found.seconds, "%.3f"), t.found.error });
  }
  return table;
}

/// What the unmarked meshes of a model gave.
struct NullCounts
{
  int trials = 0;
  int detected = 0;
  int verified = 0;
  int belowPercent = 0; ///< P <= 0.01
  int belowTenth = 0;   ///< P <= 0.1
  int errors = 0;
  double smallest = 0.0; ///< log10 P
};

/// The counts per model, in the order run, then "all".
std::vector<std::pair<std::string, NullCounts>> countNull(const std::vector<NullTrial>& trials)
{
  std::vector<std::pair<std::string, NullCounts>> models;
  NullCounts all;
  for (const NullTrial& t : trials)
  {
    if (models.empty() || models.back().first != t.model)
    {
      models.push_back({ t.model, {} });
    }
    for (NullCounts* c : { &models.back().second, &all })
    {
      ++c->trials;
      c->detected += t.found.detected ? 1 : 0;
      c->verified += t.found.verified ? 1 : 0;
      c->belowPercent += t.found.log10FalseAlarm <= -2.0 ? 1 : 0;
      c->belowTenth += t.found.log10FalseAlarm <= -1.0 ? 1 : 0;
      c->errors += t.found.error.empty() ? 0 : 1;
      c->smallest = std::min(c->smallest, t.found.log10FalseAlarm);
    }
  }
  models.push_back({ "all", all });
  return models;
}

// The Markdown report, section by section. Each writes its section, blank line included.

void writeIntroduction(std::ostream& md, const Settings& settings)
{
  md << "# Robustness benchmark\n\n";
  md << "Produced by `" << settings.commandLine << "`" << (settings.quick ? " (quick mode)" : "")
     << ". Every number below comes from that run; the CSV files beside this report hold them "
        "all.\n\n";
  md << "- Messages: 64 random bits per seed, with a key per seed; " << settings.seeds << " seed"
     << (settings.seeds > 1 ? "s" : "") << " per model and protocol.\n";
  md << "- Embedding uses the library's defaults, as `spectral-watermark embed` does: patches and "
        "chip rate chosen from the mesh, and a 16-bit checksum after the message (so 80 bits are "
        "embedded; BER counts the 64 of the message). Channel code: "
     << (settings.channelCode == 1 ? "the rate-1/2 convolutional code, decoded by soft Viterbi"
            : settings.channelCode == 0
            ? "repetition"
            : "automatic (the rate-1/2 convolutional code, decoded by soft Viterbi, where the band "
              "holds it, and repetition elsewhere)")
     << ".\n";
  md << "- Extraction is informed (it has the reference) but does not know the attack: every "
        "suspect is aligned (vtkMeshAlignPowell), "
        "resampled onto the reference when its cells differ (vtkConnectivityResample), then "
        "read (vtkSpectralWatermarkExtract), as `spectral-watermark extract` does. A pipeline "
        "error counts as 32 of the 64 bits lost, the chance level.\n";
  md << "- Geometric protocol: the strength is set so that MRMS is 0.019% of the bounding-box "
        "diagonal (the protocol's bound is 0.02%). Perceptual protocol: MSDM2 = 0.2.\n\n";
}

/// The paper's clean cases and, per protocol, the clean cells and mean BERs; they go into the
/// summary too.
void writeSummary(std::ostream& md, ReportData& d)
{
  md << "## Summary\n\n";
  if (!d.paper.cases.empty())
  {
    md << paperSummary(d.paper, d.summary);
  }
  if (!d.null.empty())
  {
    const NullCounts all = countNull(d.null).back().second;
    md << "- Unmarked meshes read with the right key: " << all.detected << " of " << all.trials
       << " detected, " << all.verified << " verified; " << all.belowPercent
       << " had a false-alarm probability of 0.01 or less.\n";
  }
  for (const std::string protocol : { "geometric", "perceptual" })
  {
    std::vector<double> all;
    std::vector<double> geometry;
    int levels = 0;
    int cleanLevels = 0;
    int outOfReach = 0; // not clean, and the channel's capacity is below the message
    for (const Row& r : d.rows)
    {
      if (r.protocol != protocol)
      {
        continue;
      }
      ++levels;
      cleanLevels += r.maximumBER() == 0.0 ? 1 : 0;
      outOfReach += r.maximumBER() > 0.0 && mean(r.capacityBits) < 64.0 ? 1 : 0;
      all.insert(all.end(), r.ber.begin(), r.ber.end());
      if (isGeometryAttack(r.family))
      {
        geometry.insert(geometry.end(), r.ber.begin(), r.ber.end());
      }
    }
    if (levels == 0)
    {
      continue;
    }
    md << "- " << protocol << " protocol: BER 0 on every seed at " << cleanLevels << " of "
       << levels << " (model, attack, level) cells; mean BER " << number(mean(all), "%.4f")
       << " over all of them, " << number(mean(geometry), "%.4f")
       << " over the benchmark's geometry attacks (uniform noise, Laplacian smoothing, "
          "quantization). Of the "
       << levels - cleanLevels << " cells not read cleanly, " << outOfReach
       << " had a channel capacity below the message's 64 bits.\n";
    d.summary[protocol] = { { "cells", levels }, { "clean_cells", cleanLevels },
      { "cells_out_of_reach", outOfReach }, { "mean_ber", mean(all) },
      { "mean_ber_geometry_attacks", mean(geometry) } };
  }
  md << "\n";
}

void writeFailures(std::ostream& md, const ReportData& d)
{
  md << "## Where the bits are not all read\n\n";
  std::vector<const Row*> failing;
  for (const Row& r : d.rows)
  {
    if (r.maximumBER() > 0.0)
    {
      failing.push_back(&r);
    }
  }
  std::stable_sort(failing.begin(), failing.end(),
    [](const Row* a, const Row* b) { return a->meanBER() > b->meanBER(); });
  if (failing.empty())
  {
    md << "None: every attack at every level left all 64 bits readable, on every seed.\n\n";
    return;
  }
  md << "Worst first. BER is the share of the 64 bits read wrong; \"detected\" is the share "
        "of seeds whose mesh the detector still declares watermarked. Eb/N0 and capacity measure "
        "the channel on the band's coefficients with the message known (mean over seeds; see "
        "swm::measureChannel()): the energy per message bit over the noise density, which no "
        "code reads below -1.59 dB, and the bits that a Gaussian channel of the measured gain "
        "and noise carries over the band with any code. Below 64 bits, the message is out of "
        "reach at this band and strength.\n\n";
  ReportTable table({ { "model" }, { "protocol" }, { "attack" }, { "level" },
    { "mean BER", Align::Right }, { "max BER", Align::Right }, { "detected", Align::Right },
    { "attack MRMS (% diag)", Align::Right }, { "Eb/N0 (dB)", Align::Right },
    { "capacity (bits)", Align::Right }, { "pipeline errors" } });
  for (const Row* r : failing)
  {
    table.addRow({ r->model, r->protocol, r->family, r->level, number(r->meanBER(), "%.3f"),
      number(r->maximumBER(), "%.3f"),
      std::to_string(r->detected) + "/" + std::to_string(r->ber.size()),
      number(100.0 * mean(r->attackMRMS), "%.4f"), number(mean(r->ebN0dB), "%.2f"),
      number(mean(r->capacityBits), "%.0f"),
      r->failures ? std::to_string(r->failures) + ": " + r->firstError : "" });
  }
  md << table.markdown() << "\n";
}

void writePaperCases(std::ostream& md, const ReportData& d)
{
  if (d.paper.cases.empty())
  {
    return;
  }
  md << "## The paper's experiments (Ohbuchi et al. 2002, section 3)\n\n"
     << "Case by case, with both methods, beside the paper's own figures, and its eigen-solve "
        "times: [paper.md](paper.md), made by the same run.\n\n";
}

/// The unmarked meshes per model: detections, verified messages, and how often the stated
/// false-alarm probability P fell at or below 0.01 and 0.1 (under the null, at most that share).
void writeNullTrials(std::ostream& md, ReportData& d)
{
  if (d.null.empty())
  {
    return;
  }
  md << "## Unmarked meshes, read with the right key\n\n"
     << "Each model's original, never watermarked, under every attack of the grid (seeds 1000 + "
        "seed), read through the same pipeline against a reference of that model watermarked at "
        "the geometric protocol's strength, with that reference's key and message. None may be "
        "detected (at P <= 1e-6) or verified; if the stated false-alarm probability P is honest, "
        "at most a share alpha of them has P <= alpha, up to chance: the meshes of one model share "
        "a "
        "key and a reference, so they are not independent draws.\n\n";
  ReportTable table(
    { { "model" }, { "unmarked meshes", Align::Right }, { "detected", Align::Right },
      { "verified", Align::Right }, { "P <= 0.01", Align::Right }, { "P <= 0.1", Align::Right },
      { "smallest P", Align::Right }, { "pipeline errors", Align::Right } });
  const std::vector<std::pair<std::string, NullCounts>> models = countNull(d.null);
  const NullCounts& all = models.back().second;
  for (const auto& [model, c] : models)
  {
    table.addRow({ model, std::to_string(c.trials), std::to_string(c.detected),
      std::to_string(c.verified), std::to_string(c.belowPercent), std::to_string(c.belowTenth),
      "10^" + number(c.smallest, "%.2f"), std::to_string(c.errors) });
  }
  md << table.markdown() << "\n";
  d.summary["null"] = { { "trials", all.trials }, { "detected", all.detected },
    { "verified", all.verified }, { "below_percent", all.belowPercent },
    { "below_tenth", all.belowTenth }, { "smallest_log10_false_alarm", all.smallest },
    { "pipeline_errors", all.errors } };
}

void writeEmbeddings(std::ostream& md, const ReportData& d)
{
  md << "## Watermark distortion and time per model\n\n";
  md << "Distortion of the watermarked mesh against the original, mean over seeds. Times are "
        "medians: extraction includes alignment and resampling; the first extraction of a "
        "reference also computes its spectra.\n\n";
  ReportTable table(
    { { "model" }, { "vertices", Align::Right }, { "patches: vertices", Align::Right },
      { "chip rate", Align::Right }, { "protocol" }, { "beta", Align::Right },
      { "MRMS (% diag)", Align::Right }, { "MSDM2", Align::Right }, { "embed (s)", Align::Right },
      { "first extract (s)", Align::Right }, { "later extracts (s)", Align::Right } });
  for (const Embedding& e : d.grid.embeddings)
  {
    table.addRow({ e.model, std::to_string(e.vertices),
      std::to_string(e.patches) + ": " + std::to_string(e.smallestPatch) +
        (e.largestPatch > e.smallestPatch ? " to " + std::to_string(e.largestPatch) : ""),
      std::to_string(e.chipRate), e.protocol, number(e.strength, "%.3g"),
      number(100.0 * mean(e.mrms), "%.4f"), number(mean(e.msdm2), "%.3f"),
      number(median(e.embedSeconds), "%.2f"), number(median(e.coldExtractSeconds), "%.2f"),
      number(median(e.warmExtractSeconds), "%.2f") });
  }
  md << table.markdown() << "\n";
}

/// Mean BER per attack and level (rows) and model (columns), for one protocol.
void writeBERTable(std::ostream& md, const ReportData& d, const std::string& protocol)
{
  std::vector<std::string> models;
  for (const Embedding& e : d.grid.embeddings)
  {
    if (std::find(models.begin(), models.end(), e.model) == models.end())
    {
      models.push_back(e.model);
    }
  }
  std::vector<ReportTable::Column> columns = { { "attack" }, { "level" } };
  for (const std::string& m : models)
  {
    columns.push_back({ m, Align::Right });
  }
  columns.push_back({ "attack MRMS (% diag, mean)", Align::Right });
  ReportTable table(columns);
  std::vector<std::pair<std::string, std::string>> order;
  for (const Row& r : d.rows)
  {
    if (r.protocol == protocol &&
      std::find(order.begin(), order.end(), std::make_pair(r.family, r.level)) == order.end())
    {
      order.emplace_back(r.family, r.level);
    }
  }
  for (const auto& [orderedFamily, orderedLevel] : order)
  {
    // C++17 lambdas cannot capture structured bindings (clang refuses).
    const std::string& family = orderedFamily;
    const std::string& level = orderedLevel;
    std::vector<std::string> cells = { family, level };
    std::vector<double> attackDistortion;
    for (const std::string& m : models)
    {
      const auto found = std::find_if(d.rows.begin(), d.rows.end(),
        [&](const Row& r) {
          return r.model == m && r.protocol == protocol && r.family == family && r.level == level;
        });
      cells.push_back(found == d.rows.end() ? "" : number(found->meanBER(), "%.3f"));
      if (found != d.rows.end())
      {
        attackDistortion.insert(
          attackDistortion.end(), found->attackMRMS.begin(), found->attackMRMS.end());
      }
    }
    cells.push_back(number(100.0 * mean(attackDistortion), "%.4f"));
    table.addRow(cells);
  }
  if (table.rows() > 0)
  {
    md << "## Mean BER per attack, " << protocol << " protocol\n\n" << table.markdown() << "\n";
  }
}

/// The published figures of other methods, from literature.json, with their sources.
void writeLiterature(std::ostream& md)
{
  const nlohmann::json& figures = literature();
  md << "## " << figures["title"].get<std::string>() << "\n\n"
     << figures["note"].get<std::string>() << "\n\n";
  std::vector<ReportTable::Column> columns;
  for (const auto& heading : figures["columns"])
  {
    columns.push_back({ heading.get<std::string>(), columns.empty() ? Align::Left : Align::Right });
  }
  ReportTable table(columns);
  for (const auto& row : figures["rows"])
  {
    table.addRow(row.get<std::vector<std::string>>());
  }
  md << table.markdown() << "\n";
  for (const auto& citation : figures["citations"])
  {
    md << citation["for"].get<std::string>() << ": " << citation["reference"].get<std::string>()
       << ". ";
  }
  md << figures["remark"].get<std::string>() << "\n\n";
}

void writeTimings(std::ostream& md, const nlohmann::json& timing)
{
  md << "## Timings of the paper's horse case\n\n"
     << "On " << timing["case"].get<std::string>() << ".\n\n";
  ReportTable table({ { "threads", Align::Right }, { "embed (s)", Align::Right },
    { "extract (s)", Align::Right } });
  for (const auto& row : timing["rows"])
  {
    table.addRow({ std::to_string(row["threads"].get<int>()),
      number(row["embed_seconds"].get<double>(), "%.2f"),
      number(row["extract_seconds"].get<double>(), "%.2f") });
  }
  md << table.markdown() << "\n";
}

/// A plot per attack family of the grid, in the grid's order.
void writePlotLinks(std::ostream& md, const std::vector<Row>& rows)
{
  std::set<std::string> families;
  for (const Row& r : rows)
  {
    families.insert(r.family);
  }
  md << "## Plots\n\n";
  for (const GridAttack& a : gridAttacks())
  {
    if (families.erase(a.family))
    {
      md << "![" << a.family << "](ber-" << slug(a.family) << ".png)\n";
    }
  }
  md << "\n";
}

std::string markdownReport(ReportData& d)
{
  std::ostringstream md;
  writeIntroduction(md, d.settings);
  writeSummary(md, d);
  if (!d.rows.empty())
  {
    writeFailures(md, d);
  }
  writePaperCases(md, d);
  writeNullTrials(md, d);
  if (!d.grid.embeddings.empty())
  {
    writeEmbeddings(md, d);
    writeBERTable(md, d, "geometric");
    writeBERTable(md, d, "perceptual");
  }
  writeLiterature(md);
  if (!d.timing.is_null())
  {
    writeTimings(md, d.timing);
    d.summary["timing"] = d.timing;
  }
  if (!d.rows.empty())
  {
    writePlotLinks(md, d.rows);
  }
  return md.str();
}

/// Draws the plots with the plotting script, run without a shell so that no folder name is
/// ever interpreted. A failure leaves the tables complete and says so.
void drawPlots(const Settings& settings)
{
  const char* python = std::getenv("SWM_PYTHON") ? std::getenv("SWM_PYTHON") : "/usr/bin/python3";
  const std::string folder = settings.out;
  std::vector<char*> arguments = { const_cast<char*>(python),
    const_cast<char*>(settings.plotScript.c_str()), const_cast<char*>(folder.c_str()), nullptr };
  pid_t child = 0;
  int status = -1;
  if (posix_spawn(&child, python, nullptr, nullptr, arguments.data(), environ) == 0)
  {
    waitpid(child, &status, 0);
  }
  if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0))
  {
    std::fprintf(stderr,
      "warning: the plots were not drawn (%s %s failed); the tables and CSV files are "
      "complete\n",
      python, settings.plotScript.c_str());
  }
}

} // namespace

void writeReport(const Settings& settings, const BenchmarkResults& results)
{
  if (settings.paper)
  {
    writePaperReport(settings, results.paper);
  }
  if (!(settings.grid || settings.null || settings.timing))
  {
    return;
  }
  ReportData d{ settings, results.paper, results.grid, results.timing, results.null,
    aggregate(results.grid), {} };
  d.summary["command"] = settings.commandLine;
  d.summary["quick"] = settings.quick;
  d.summary["seeds"] = settings.seeds;
  d.summary["models"] = settings.models;
  const std::string report = markdownReport(d);

  const fs::path out(settings.out);
  writeText(out / "trials.csv", trialsTable(d).csv());
  writeText(out / "results.csv", resultsTable(d).csv());
  writeText(out / "embeddings.csv", embeddingsTable(d).csv());
  writeText(out / "null.csv", nullTable(d).csv());
  writeText(out / "benchmark.md", report);
  writeText(out / "summary.json", d.summary.dump(2) + "\n");
  if (!results.timing.is_null())
  {
    writeText(out / "timing.json", results.timing.dump(2) + "\n");
  }
  if (!d.rows.empty())
  {
    drawPlots(settings);
  }
  std::printf("wrote %s\n", (out / "benchmark.md").string().c_str());
}

} // namespace swmbench
