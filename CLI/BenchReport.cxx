#include "Bench.h"
#include "CommandSupport.h"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

extern char** environ;

namespace swmcli
{
namespace bench
{

double median(std::vector<double> values)
{
  if (values.empty())
  {
    return std::nan("");
  }
  std::sort(values.begin(), values.end());
  const size_t half = values.size() / 2;
  return values.size() % 2 ? values[half] : 0.5 * (values[half - 1] + values[half]);
}

double mean(const std::vector<double>& values)
{
  if (values.empty())
  {
    return std::nan("");
  }
  double sum = 0.0;
  for (const double v : values)
  {
    sum += v;
  }
  return sum / static_cast<double>(values.size());
}

namespace
{

namespace fs = std::filesystem;

/// A CSV field, quoted when it holds a separator or a quote.
std::string csv(const std::string& text)
{
  if (text.find_first_of(",\"\n") == std::string::npos)
  {
    return text;
  }
  std::string quoted = "\"";
  for (const char c : text)
  {
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return quoted + "\"";
}

std::string number(double value, const char* format = "%.4g")
{
  if (std::isnan(value))
  {
    return "";
  }
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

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
  int failures = 0;
  int detected = 0;
  std::string firstError;

  double meanBER() const { return mean(ber); }
  double maximumBER() const
  {
    return ber.empty() ? 0.0 : *std::max_element(ber.begin(), ber.end());
  }
};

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
      Row r;
      r.model = t.model;
      r.protocol = t.protocol;
      r.family = t.family;
      r.level = t.level;
      r.strength = t.strength;
      found = index.emplace(key, rows.size()).first;
      rows.push_back(r);
    }
    Row& r = rows[found->second];
    r.ber.push_back(static_cast<double>(t.found.bitErrors) / std::max(1, t.found.bits));
    r.attackMRMS.push_back(t.attackMRMS);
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

void write(const fs::path& path, const std::string& text)
{
  std::ofstream stream(path);
  stream << text;
  if (!stream)
  {
    throw CommandError("cannot write " + path.string());
  }
}

/// The plotting script: installed beside the bundled data, or in the source tree.
std::string plotScript()
{
  std::error_code status;
  const fs::path executable = fs::read_symlink("/proc/self/exe", status);
  if (!status)
  {
    const fs::path installed =
      executable.parent_path().parent_path() / "share" / "SpectralWatermark" / "plot_benchmark.py";
    if (fs::exists(installed, status))
    {
      return installed.string();
    }
  }
  return SWM_SOURCE_PLOT_SCRIPT;
}

} // namespace

void writeReport(const Settings& settings, const std::vector<PaperCase>& paper,
  const GridResults& grid, const nlohmann::json& timing)
{
  const fs::path out(settings.out);
  const std::vector<Row> rows = aggregate(grid);
  nlohmann::json summary;
  summary["command"] = settings.commandLine;
  summary["quick"] = settings.quick;
  summary["seeds"] = settings.seeds;
  summary["models"] = settings.models;

  // Raw trials, aggregated rows, embeddings and paper cases as CSV.
  std::ostringstream trials;
  trials << "model,protocol,seed,attack,level,bits,bit_errors,ber,detected,score,attack_mrms,"
            "seconds,error\n";
  for (const Trial& t : grid.trials)
  {
    trials << csv(t.model) << "," << t.protocol << "," << t.seed << "," << csv(t.family) << ","
           << csv(t.level) << "," << t.found.bits << "," << t.found.bitErrors << ","
           << number(static_cast<double>(t.found.bitErrors) / std::max(1, t.found.bits)) << ","
           << (t.found.detected ? 1 : 0) << "," << number(t.found.score) << ","
           << number(t.attackMRMS) << "," << number(t.found.seconds, "%.3f") << ","
           << csv(t.found.error) << "\n";
  }
  std::ostringstream results;
  results << "model,protocol,attack,level,strength,seeds,ber_mean,ber_max,detected_share,"
             "failures,attack_mrms_mean,watermark_mrms_mean,watermark_msdm2_mean\n";
  std::map<std::string, const Embedding*> embeddingOf;
  for (const Embedding& e : grid.embeddings)
  {
    embeddingOf[e.model + "|" + e.protocol] = &e;
  }
  for (const Row& r : rows)
  {
    const Embedding* e = embeddingOf[r.model + "|" + r.protocol];
    results << csv(r.model) << "," << r.protocol << "," << csv(r.family) << "," << csv(r.level)
            << "," << number(r.strength) << "," << r.ber.size() << "," << number(r.meanBER()) << ","
            << number(r.maximumBER()) << ","
            << number(static_cast<double>(r.detected) / std::max<size_t>(1, r.ber.size())) << ","
            << r.failures << "," << number(mean(r.attackMRMS)) << ","
            << number(e ? mean(e->mrms) : std::nan("")) << ","
            << number(e ? mean(e->msdm2) : std::nan("")) << "\n";
  }
  std::ostringstream embeddings;
  embeddings << "model,protocol,vertices,patches,patch_size,chip_rate,beta,mrms_mean,mrms_max,"
                "msdm2_mean,embed_seconds,extract_seconds_cold,extract_seconds_warm\n";
  for (const Embedding& e : grid.embeddings)
  {
    embeddings << e.model << "," << e.protocol << "," << e.vertices << "," << e.patches << ","
               << e.patchSize << "," << e.chipRate << "," << number(e.strength) << ","
               << number(mean(e.mrms)) << ","
               << number(
                    e.mrms.empty() ? std::nan("") : *std::max_element(e.mrms.begin(), e.mrms.end()))
               << "," << number(mean(e.msdm2)) << "," << number(median(e.embedSeconds), "%.2f")
               << "," << number(median(e.coldExtractSeconds), "%.2f") << ","
               << number(median(e.warmExtractSeconds), "%.2f") << "\n";
  }
  std::ostringstream paperCSV;
  paperCSV << "case,suspect_vertices,bits,bit_errors,detected,seconds,error\n";
  int paperLost = 0;
  for (const PaperCase& c : paper)
  {
    paperCSV << csv(c.name) << "," << c.vertices << "," << c.found.bits << "," << c.found.bitErrors
             << "," << (c.found.detected ? 1 : 0) << "," << number(c.found.seconds, "%.2f") << ","
             << csv(c.found.error) << "\n";
    paperLost += c.found.bitErrors;
  }

  // The Markdown report.
  std::ostringstream md;
  md << "# Robustness benchmark\n\n";
  md << "Produced by `" << settings.commandLine << "`" << (settings.quick ? " (quick mode)" : "")
     << ". Every number below comes from that run; the CSV files beside this report hold them "
        "all.\n\n";
  md << "- Messages: 64 random bits per seed, with a key per seed; " << settings.seeds << " seed"
     << (settings.seeds > 1 ? "s" : "") << " per model and protocol.\n";
  md << "- Extraction is blind to the attack: every suspect is aligned (vtkMeshAlignPowell), "
        "resampled onto the reference when its cells differ (vtkConnectivityResample), then "
        "read (vtkSpectralWatermarkExtract), as `spectral-watermark extract` does. A pipeline "
        "error counts as 32 of the 64 bits lost, the chance level.\n";
  md << "- Geometric protocol: the strength is set so that MRMS is 0.019% of the bounding-box "
        "diagonal (the protocol's bound is 0.02%). Perceptual protocol: MSDM2 = 0.2.\n\n";

  md << "## Summary\n\n";
  if (!paper.empty())
  {
    int clean = 0;
    for (const PaperCase& c : paper)
    {
      clean += c.found.bitErrors == 0 ? 1 : 0;
    }
    md << "- The paper's experiments: " << clean << " of " << paper.size()
       << " cases read with no bit error.\n";
    summary["paper_cases"] = paper.size();
    summary["paper_cases_clean"] = clean;
    summary["paper_bits_lost"] = paperLost;
  }
  for (const std::string protocol : { "geometric", "perceptual" })
  {
    std::vector<double> all;
    std::vector<double> geometry;
    int levels = 0;
    int cleanLevels = 0;
    for (const Row& r : rows)
    {
      if (r.protocol != protocol)
      {
        continue;
      }
      ++levels;
      cleanLevels += r.maximumBER() == 0.0 ? 1 : 0;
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
          "quantization).\n";
    summary[protocol] = { { "cells", levels }, { "clean_cells", cleanLevels },
      { "mean_ber", mean(all) }, { "mean_ber_geometry_attacks", mean(geometry) } };
  }
  md << "\n";

  md << "## Where the bits are not all read\n\n";
  std::vector<const Row*> failing;
  for (const Row& r : rows)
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
  }
  else
  {
    md << "Worst first. BER is the share of the 64 bits read wrong; \"detected\" is the share "
          "of seeds whose mesh the detector still declares watermarked.\n\n";
    md << "| model | protocol | attack | level | mean BER | max BER | detected | attack MRMS "
          "(% diag) | pipeline errors |\n|---|---|---|---|---:|---:|---:|---:|---|\n";
    for (const Row* r : failing)
    {
      md << "| " << r->model << " | " << r->protocol << " | " << r->family << " | " << r->level
         << " | " << number(r->meanBER(), "%.3f") << " | " << number(r->maximumBER(), "%.3f")
         << " | " << r->detected << "/" << r->ber.size() << " | "
         << number(100.0 * mean(r->attackMRMS), "%.4f") << " | "
         << (r->failures ? std::to_string(r->failures) + ": " + r->firstError : "") << " |\n";
    }
    md << "\n";
  }

  if (!paper.empty())
  {
    md << "## The paper's experiments (Ohbuchi et al. 2002, section 4)\n\n";
    md << "| case | suspect vertices | bit errors | detected | seconds "
          "|\n|---|---:|---:|---|---:|\n";
    for (const PaperCase& c : paper)
    {
      md << "| " << c.name << " | " << c.vertices << " | " << c.found.bitErrors << " of "
         << c.found.bits << (c.found.error.empty() ? "" : " (" + c.found.error + ")") << " | "
         << (c.found.detected ? "yes" : "no") << " | " << number(c.found.seconds, "%.1f") << " |\n";
    }
    md << "\n";
  }

  if (!grid.embeddings.empty())
  {
    md << "## Watermark distortion and time per model\n\n";
    md << "Distortion of the watermarked mesh against the original, mean over seeds. Times are "
          "medians: extraction includes alignment and resampling; the first extraction of a "
          "reference also computes its spectra.\n\n";
    md << "| model | vertices | patches x size | chip rate | protocol | beta | MRMS (% diag) | "
          "MSDM2 | embed (s) | first extract (s) | later extracts (s) |\n"
          "|---|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|\n";
    for (const Embedding& e : grid.embeddings)
    {
      md << "| " << e.model << " | " << e.vertices << " | " << e.patches << " x " << e.patchSize
         << " | " << e.chipRate << " | " << e.protocol << " | " << number(e.strength, "%.3g")
         << " | " << number(100.0 * mean(e.mrms), "%.4f") << " | " << number(mean(e.msdm2), "%.3f")
         << " | " << number(median(e.embedSeconds), "%.2f") << " | "
         << number(median(e.coldExtractSeconds), "%.2f") << " | "
         << number(median(e.warmExtractSeconds), "%.2f") << " |\n";
    }
    md << "\n";

    std::vector<std::string> models;
    for (const Embedding& e : grid.embeddings)
    {
      if (std::find(models.begin(), models.end(), e.model) == models.end())
      {
        models.push_back(e.model);
      }
    }
    for (const std::string protocol : { "geometric", "perceptual" })
    {
      md << "## Mean BER per attack, " << protocol << " protocol\n\n| attack | level |";
      for (const std::string& m : models)
      {
        md << " " << m << " |";
      }
      md << " attack MRMS (% diag, mean) |\n|---|---|";
      for (size_t i = 0; i < models.size(); ++i)
      {
        md << "---:|";
      }
      md << "---:|\n";
      std::vector<std::pair<std::string, std::string>> order;
      for (const Row& r : rows)
      {
        if (r.protocol == protocol &&
          std::find(order.begin(), order.end(), std::make_pair(r.family, r.level)) == order.end())
        {
          order.emplace_back(r.family, r.level);
        }
      }
      for (const auto& [family, level] : order)
      {
        md << "| " << family << " | " << level << " |";
        std::vector<double> attackDistortion;
        for (const std::string& m : models)
        {
          const auto found = std::find_if(rows.begin(), rows.end(),
            [&](const Row& r) {
              return r.model == m && r.protocol == protocol && r.family == family &&
                r.level == level;
            });
          if (found == rows.end())
          {
            md << " |";
            continue;
          }
          md << " " << number(found->meanBER(), "%.3f") << " |";
          attackDistortion.insert(
            attackDistortion.end(), found->attackMRMS.begin(), found->attackMRMS.end());
        }
        md << " " << number(100.0 * mean(attackDistortion), "%.4f") << " |\n";
      }
      md << "\n";
    }
  }

  md << "## Published figures on Venus, a different model\n\n";
  md << "The benchmark's own results page gives these BERs for the two methods it evaluates, on "
        "the Venus model, 64 bits, mean of 5 trials. **They are not on our models**, and that "
        "benchmark measured perceptual distortion with MSDM (Lavoue et al. 2006), not MSDM2. "
        "They are quoted for scale only.\n\n";
  md << "| attack | Cho (perceptual) | Wang (perceptual) | Cho (geometric) | Wang (geometric) |\n"
        "|---|---:|---:|---:|---:|\n"
        "| noise 0.05 / 0.1 / 0.3 / 0.5% | .01 .03 .13 .28 | 0 .01 .08 .16 | 0 .01 .10 .24 | .02 "
        ".15 .29 .40 |\n"
        "| smoothing 5 / 10 / 30 / 50 | .10 .23 .38 .45 | 0 .01 .07 .14 | .06 .16 .34 .42 | .06 "
        ".18 .39 .51 |\n"
        "| quantization 11 / 10 / 9 / 8 / 7 | 0 .04 .14 .26 .46 | 0 .01 .01 .05 .17 | 0 .02 .06 "
        ".18 .41 | .01 .17 .27 .39 .53 |\n"
        "| subdivision midpoint / sqrt3 / Loop | .04 .14 .16 | 0 0 0 | .02 .09 .09 | 0 .01 .01 |\n"
        "| average over the geometry attacks | 0.18 | 0.05 | 0.14 | 0.24 |\n"
        "| watermark MRMS (% diag) | 0.0080 | 0.069 | 0.012 | 0.018 |\n"
        "| watermark MSDM | 0.19 | 0.14 | 0.29 | 0.09 |\n\n";
  md << "Sources: K. Wang, G. Lavoue, F. Denis, A. Baskurt, X. He, \"A Benchmark for 3D Mesh "
        "Watermarking\", Shape Modeling International 2010, and its results page "
        "<https://projet.liris.cnrs.fr/meshben/results_venus.html>. Cho: J.-W. Cho, R. Prost, "
        "H.-Y. Jung, \"An oblivious watermarking for 3-D polygonal meshes using distribution of "
        "vertex norms\", IEEE Trans. Signal Processing 55(1), 2007. Wang: K. Wang, G. Lavoue, "
        "F. Denis, A. Baskurt, \"Robust and blind mesh watermarking based on volume moments\", "
        "Computers & Graphics 35(1), 2011. Both are blind methods; ours is informed (extraction "
        "has the original), which is why it can afford alignment and resampling.\n\n";

  if (!timing.is_null())
  {
    md << "## Timings of the paper's horse case\n\n| threads | embed (s) | extract (s) |\n"
          "|---:|---:|---:|\n";
    for (const auto& row : timing["rows"])
    {
      md << "| " << row["threads"].get<int>() << " | "
         << number(row["embed_seconds"].get<double>(), "%.2f") << " | "
         << number(row["extract_seconds"].get<double>(), "%.2f") << " |\n";
    }
    md << "\n";
    summary["timing"] = timing;
  }

  // Plots, one per attack family.
  std::set<std::string> families;
  for (const Row& r : rows)
  {
    families.insert(r.family);
  }
  if (!rows.empty())
  {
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

  write(out / "trials.csv", trials.str());
  write(out / "results.csv", results.str());
  write(out / "embeddings.csv", embeddings.str());
  write(out / "paper.csv", paperCSV.str());
  write(out / "benchmark.md", md.str());
  write(out / "summary.json", summary.dump(2) + "\n");
  if (!timing.is_null())
  {
    write(out / "timing.json", timing.dump(2) + "\n");
  }
  if (!rows.empty())
  {
    // Run without a shell, so that no folder name is ever interpreted.
    const char* python = std::getenv("SWM_PYTHON") ? std::getenv("SWM_PYTHON") : "/usr/bin/python3";
    const std::string script = plotScript();
    const std::string folder = out.string();
    std::vector<char*> arguments = { const_cast<char*>(python), const_cast<char*>(script.c_str()),
      const_cast<char*>(folder.c_str()), nullptr };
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
        python, script.c_str());
    }
  }
  std::printf("wrote %s\n", (out / "benchmark.md").string().c_str());
}

} // namespace bench
} // namespace swmcli
