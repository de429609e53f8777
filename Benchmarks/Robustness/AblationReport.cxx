// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
// The ablation's report, Documentation/ablation.md when committed: what each departure buys.
#include "Report.h"

#include "BenchSupport.h"
#include "ReportTable.h"

#include "swm/Departures.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace swmbench
{

namespace
{

using Align = ReportTable::Align;

/// What a set of trials found, summed.
struct Tally
{
  int trials = 0;
  int clean = 0;
  int lost = 0;
  int detected = 0;
  int failed = 0; ///< the pipeline stopped with an error
  int bits = 0;   ///< read, over the trials
  /// The MRMS of the paper's cases (Figs. 6 and 7), which keep the paper's strength: what a
  /// departure costs in visibility. The grid's cells are at a fixed MRMS.
  std::vector<double> mrms;
  std::vector<double> embedSeconds;
  std::vector<double> extractSeconds;

  void add(const AblationTrial& t)
  {
    ++this->trials;
    this->clean += t.found.bitErrors == 0 ? 1 : 0;
    this->lost += t.found.bitErrors;
    this->detected += t.found.detected ? 1 : 0;
    this->failed += t.found.error.empty() ? 0 : 1;
    this->bits += t.found.bits;
    if (t.group.rfind("Fig.", 0) == 0)
    {
      this->mrms.push_back(t.mrms);
    }
    this->embedSeconds.push_back(t.embedSeconds);
    this->extractSeconds.push_back(t.found.seconds);
  }
};

/// The trials of one departure, each beside the default's trial of the same case and seed.
struct Comparison
{
  Tally ours;
  Tally paper;
  std::map<std::string, std::pair<int, int>> lostByGroup; ///< ours, the paper's choice
};

std::string caseKey(const AblationTrial& t)
{
  return t.group + "|" + t.attack + "|" + std::to_string(t.seed);
}

std::map<std::string, Comparison> compare(const std::vector<AblationTrial>& trials)
{
  std::map<std::string, const AblationTrial*> defaults;
  for (const AblationTrial& t : trials)
  {
    if (t.departure.empty())
    {
      defaults[caseKey(t)] = &t;
    }
  }
  std::map<std::string, Comparison> comparisons;
  for (const AblationTrial& t : trials)
  {
    const auto ours = defaults.find(caseKey(t));
    if (t.departure.empty() || ours == defaults.end())
    {
      continue;
    }
    Comparison& c = comparisons[t.departure];
    c.ours.add(*ours->second);
    c.paper.add(t);
    c.lostByGroup[t.group].first += ours->second->found.bitErrors;
    c.lostByGroup[t.group].second += t.found.bitErrors;
  }
  return comparisons;
}

std::string pair(int ours, int paper)
{
  return std::to_string(ours) + " / " + std::to_string(paper);
}

/// "N more things" or "N fewer things" for a signed count, or nothing for 0.
std::string difference(int count, const char* things)
{
  if (count == 0)
  {
    return "";
  }
  return std::to_string(std::abs(count)) + (count > 0 ? " more " : " fewer ") + things;
}

/**
 * Whether the departure pays on these cases, in words: a trial read whole counts first, then a
 * detection, then the bits lost (which a read beyond the channel's capacity inflates, most under
 * the convolutional code, whose errors come in bursts).
 */
std::string verdict(const Comparison& c)
{
  const int clean = c.paper.clean - c.ours.clean;
  const int detected = c.paper.detected - c.ours.detected;
  const int lost = c.paper.lost - c.ours.lost;
  if (clean == 0 && detected == 0 && lost == 0)
  {
    return "no difference on these cases";
  }
  std::string changes;
  for (const std::string& part : { difference(clean, "clean reads"),
         difference(detected, "detections"), difference(lost, "bits lost") })
  {
    if (!part.empty())
    {
      changes += (changes.empty() ? "" : ", ") + part;
    }
  }
  const int decisive = clean != 0 ? -clean : detected != 0 ? -detected : lost;
  return std::string(decisive > 0 ? "pays" : "does not pay") + ": the paper's choice gives " +
    changes;
}

/// Bits lost over bits read, over the trials.
double bitErrorRate(const Tally& t)
{
  return t.bits > 0 ? static_cast<double>(t.lost) / static_cast<double>(t.bits) : 0.0;
}

ReportTable summaryTable(const std::map<std::string, Comparison>& comparisons, bool markdown)
{
  ReportTable table(markdown
      ? std::vector<ReportTable::Column>{ { "departure" }, { "what it replaces" },
          { "trials", Align::Right }, { "clean (ours / paper's)", Align::Right },
          { "bits lost (ours / paper's)", Align::Right }, { "BER (ours / paper's)", Align::Right },
          { "detected (ours / paper's)", Align::Right },
          { "MRMS %, Figs. 6-7 (ours / paper's)", Align::Right },
          { "median extract s (ours / paper's)", Align::Right }, { "verdict" } }
      : std::vector<ReportTable::Column>{ { "departure" }, { "description" }, { "trials" },
          { "clean_ours" }, { "clean_paper" }, { "bits_lost_ours" }, { "bits_lost_paper" },
          { "ber_ours" }, { "ber_paper" }, { "detected_ours" }, { "detected_paper" },
          { "mrms_ours" }, { "mrms_paper" }, { "extract_seconds_ours" },
          { "extract_seconds_paper" }, { "embed_seconds_ours" }, { "embed_seconds_paper" } });
  for (const swm::Departure d : swm::allDepartures())
  {
    const std::string name = swm::departureName(d);
    const auto found = comparisons.find(name);
    if (found == comparisons.end())
    {
      if (markdown)
      {
        table.addRow({ name, swm::departureDescription(d), "0", "", "", "", "", "", "",
          d == swm::Departure::SeedDirection
            ? "not measured: it acts only on seeds the user gives, and no case gives any"
            : "not run" });
      }
      continue;
    }
    const Comparison& c = found->second;
    const double mrmsOurs = mean(c.ours.mrms);
    const double mrmsPaper = mean(c.paper.mrms);
    if (markdown)
    {
      table.addRow({ name, swm::departureDescription(d), std::to_string(c.ours.trials),
        pair(c.ours.clean, c.paper.clean), pair(c.ours.lost, c.paper.lost),
        number(bitErrorRate(c.ours), "%.4f") + " / " + number(bitErrorRate(c.paper), "%.4f"),
        pair(c.ours.detected, c.paper.detected),
        number(100.0 * mrmsOurs, "%.4f") + " / " + number(100.0 * mrmsPaper, "%.4f"),
        number(median(c.ours.extractSeconds), "%.2f") + " / " +
          number(median(c.paper.extractSeconds), "%.2f"),
        verdict(c) });
    }
    else
    {
      table.addRow({ name, swm::departureDescription(d), std::to_string(c.ours.trials),
        std::to_string(c.ours.clean), std::to_string(c.paper.clean), std::to_string(c.ours.lost),
        std::to_string(c.paper.lost), number(bitErrorRate(c.ours), "%.6f"),
        number(bitErrorRate(c.paper), "%.6f"), std::to_string(c.ours.detected),
        std::to_string(c.paper.detected), number(mrmsOurs, "%.6g"), number(mrmsPaper, "%.6g"),
        number(median(c.ours.extractSeconds), "%.3f"),
        number(median(c.paper.extractSeconds), "%.3f"), number(median(c.ours.embedSeconds), "%.3f"),
        number(median(c.paper.embedSeconds), "%.3f") });
    }
  }
  return table;
}

ReportTable groupTable(
  const std::map<std::string, Comparison>& comparisons, const std::vector<AblationTrial>& trials)
{
  std::vector<std::string> groups;
  for (const AblationTrial& t : trials)
  {
    if (std::find(groups.begin(), groups.end(), t.group) == groups.end())
    {
      groups.push_back(t.group);
    }
  }
  std::vector<ReportTable::Column> columns = { { "departure" } };
  for (const std::string& g : groups)
  {
    columns.push_back({ g, Align::Right });
  }
  ReportTable table(columns);
  for (const swm::Departure d : swm::allDepartures())
  {
    const auto found = comparisons.find(swm::departureName(d));
    if (found == comparisons.end())
    {
      continue;
    }
    std::vector<std::string> row = { swm::departureName(d) };
    for (const std::string& g : groups)
    {
      const auto lost = found->second.lostByGroup.find(g);
      row.push_back(lost == found->second.lostByGroup.end()
          ? ""
          : pair(lost->second.first, lost->second.second));
    }
    table.addRow(row);
  }
  return table;
}

ReportTable trialsTable(const std::vector<AblationTrial>& trials)
{
  ReportTable table({ { "departure" }, { "group" }, { "attack" }, { "seed" }, { "vertices" },
    { "mrms" }, { "embed_seconds" }, { "bit_errors" }, { "bits" }, { "detected" }, { "verified" },
    { "log10_false_alarm" }, { "equation9_error" }, { "extract_seconds" }, { "error" } });
  for (const AblationTrial& t : trials)
  {
    table.addRow({ t.departure.empty() ? "none" : t.departure, t.group, t.attack,
      std::to_string(t.seed), std::to_string(t.vertices), number(t.mrms, "%.6g"),
      number(t.embedSeconds, "%.3f"), std::to_string(t.found.bitErrors),
      std::to_string(t.found.bits), t.found.detected ? "1" : "0", t.found.verified ? "1" : "0",
      number(t.found.log10FalseAlarm, "%.3f"), number(t.found.equation9Error, "%.3e"),
      number(t.found.seconds, "%.3f"), t.found.error });
  }
  return table;
}

std::string markdown(const Settings& settings, const std::vector<AblationTrial>& trials)
{
  const std::map<std::string, Comparison> comparisons = compare(trials);
  std::set<int> seeds;
  std::set<std::string> cases;
  std::string groups;
  for (const AblationTrial& t : trials)
  {
    seeds.insert(t.seed);
    cases.insert(t.group + "|" + t.attack);
    if (groups.find(t.group) == std::string::npos)
    {
      groups += (groups.empty() ? "" : ", ") + t.group;
    }
  }
  std::ostringstream md;
  md << "# The ablation: what each departure from the paper buys\n\n"
     << "Generated by `" << settings.commandLine << "`; every trial is in `ablation.csv`, and "
     << "each departure's totals in `ablation_summary.csv`.\n\n"
     << "Each departure from Ohbuchi, Mukaiyama and Takahashi (2002) is replaced, alone, by the "
        "paper's choice (the filters' `PaperChoices`, the CLI's `--paper-choices`), everything "
        "else being the default; each case is read with the default and with that one choice "
        "changed, on "
     << cases.size() << " cases and " << seeds.size()
     << " seed(s) (the seed sets the key, the grid's message and the attacks' random draws). "
        "The departures of the layout and of the patches embed anew; those of the extraction "
        "read the default's suspects again.\n\n"
     << "The cases: the paper's Fig. 6 (the horse, 5 patches of 7,000, chip rate 10, beta "
        "0.001, remeshed by implicit remeshing at its own resolution and then simplified, as in "
        "`paper.md`) and Fig. 7 (the bunny at 13,990 vertices, 34 patches of 310, chip rate 2, "
        "beta 0.002), both at the paper's strength, so that their MRMS shows what a departure "
        "costs in visibility; and seven cells of the grid (Laplacian smoothing 30 and 50, 7-bit "
        "quantization, 90% simplification, Loop subdivision, implicit remeshing, a 30% crop "
        "plus a similarity) on the horse, the bunny (34,835 vertices) and spot (2,930), with "
        "the library's defaults (64 bits) at the geometric protocol's MRMS of 0.019% of the "
        "diagonal, so that every departure is compared at the same visibility. The paper's "
        "cases repeat each bit, so channel-code changes nothing there. This run's groups: "
     << groups << ".\n\n"
     << "Each cell gives the default's value, then the value with the paper's choice (a / b). "
        "A trial is clean when it reads every bit. The verdict weighs clean reads first, then "
        "detections, then bits lost: a read beyond the channel's capacity loses bits by the "
        "dozen, most under the convolutional code, whose errors come in bursts, so that the "
        "bits lost alone favour repetition where neither reads. The MRMS column is that of the "
        "paper's cases, at the paper's strength; the grid's cells are all at 0.019%.\n\n"
     << summaryTable(comparisons, true).markdown() << "\n"
     << "## Bits lost per group (ours / the paper's choice)\n\n"
     << groupTable(comparisons, trials).markdown() << "\n";
  return md.str();
}

} // namespace

void writeAblationReport(const Settings& settings, const std::vector<AblationTrial>& trials)
{
  const std::filesystem::path out(settings.out);
  writeText(out / "ablation.csv", trialsTable(trials).csv());
  writeText(out / "ablation_summary.csv", summaryTable(compare(trials), false).csv());
  writeText(out / "ablation.md", markdown(settings, trials));
  std::printf("wrote %s\n", (out / "ablation.md").string().c_str());
}

} // namespace swmbench
