# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
"""`spectral-watermark bench --quick`, part by part: the paper's cases lose no bit, and each
part's report is whole."""

import csv
import json
import os
import subprocess
import sys
import tempfile


def check(condition, what):
    """An assertion that stays under python -O."""
    if not condition:
        raise AssertionError(what)

program, = sys.argv[1:]


def bench(folder, *options):
    """Runs `bench --quick` with the options into the folder; its output goes to the log."""
    result = subprocess.run([program, "bench", "--quick", "--out", folder, *options], text=True,
                            capture_output=True, timeout=900)
    print(result.stdout)
    print(result.stderr, file=sys.stderr)
    check(result.returncode == 0, "bench --quick %s failed (status %d)"
          % (" ".join(options), result.returncode))


# The paper's part alone writes its own report, and nothing of the grid's.
paper_folder = tempfile.mkdtemp(prefix="swm-bench-paper-")
bench(paper_folder, "--only", "paper")
check(not os.path.exists(os.path.join(paper_folder, "benchmark.md")), "benchmark.md written")
with open(os.path.join(paper_folder, "paper.csv"), newline="") as f:
    paper = list(csv.DictReader(f))
# Each of the bunny's 4 cases (Fig. 7) with our method, which must lose no bit and align within
# 0.1% of the diagonal by the paper's own measure, and with the paper's, which must run. The
# horse's cases (Figs. 5 and 6) need --horse: the horse is not bundled.
check(len(paper) == 8, len(paper))
check({case["method"] for case in paper} == {"spectralwatermark", "ohbuchi2002"}, paper)
check({case["figure"] for case in paper} == {"Fig. 7"}, paper)
for case in paper:
    check(case["error"] == "", case)
    check(0.0 < float(case["equation9_error"]) < 1e-3, case)
    if case["method"] == "spectralwatermark":
        check(case["bit_errors"] == "0", case)
    else:
        check(0 <= int(case["bit_errors"]) <= 32, case)
# Table 1 (all pairs, dense and ours) and Table 2's smallest mesh (500, 1000, 1500 pairs), each
# to the solver's accuracy.
with open(os.path.join(paper_folder, "paper_spectra.csv"), newline="") as f:
    spectra = list(csv.DictReader(f))
check([(s["table"], s["pairs"]) for s in spectra]
      == [("Table 1", "2218"), ("Table 1", "2218"), ("Table 2", "500"), ("Table 2", "1000"),
          ("Table 2", "1500")], spectra)
for row in spectra:
    check(row["vertices"] == "2219" and float(row["residual"]) < 1e-8, row)
report = open(os.path.join(paper_folder, "paper.md")).read()
for heading in ("## Tables 1 and 2", "## Fig. 5", "## Figs. 6 and 7",
                "## Rows that this run could not have", "- **Figs. 5 and 6** need"):
    check(heading in report, heading)

# The grid's part alone.
folder = tempfile.mkdtemp(prefix="swm-bench-")
bench(folder, "--only", "grid")
check(not os.path.exists(os.path.join(folder, "paper.md")), "paper.md written")
with open(os.path.join(folder, "results.csv"), newline="") as f:
    rows = list(csv.DictReader(f))
protocols = {r["protocol"] for r in rows}
check(protocols == {"geometric", "perceptual"}, protocols)
check(len(rows) == 2 * 36, len(rows))

with open(os.path.join(folder, "embeddings.csv"), newline="") as f:
    embeddings = {r["protocol"]: r for r in csv.DictReader(f)}
geometric = float(embeddings["geometric"]["mrms_mean"])
check(0.00017 < geometric <= 0.0002, geometric)
perceptual = float(embeddings["perceptual"]["msdm2_mean"])
check(0.15 < perceptual < 0.25, perceptual)

summary = json.load(open(os.path.join(folder, "summary.json")))
check("paper_bits_lost" not in summary, summary)
report = open(os.path.join(folder, "benchmark.md")).read()
for heading in ("## Summary", "## Published figures on Venus"):
    check(heading in report, heading)
check("## The paper's experiments" not in report, "the paper's section without its part")
plots = [name for name in os.listdir(folder) if name.endswith(".png")]
check(len(plots) >= 10, plots)

# A report already there is not replaced without --force.
again = subprocess.run([program, "bench", "--quick", "--only", "paper", "--out", folder],
                       text=True, capture_output=True)
check(again.returncode == 1 and "--force" in again.stderr, again.stderr)
print("bench --quick: the paper's cases are clean, and each part's report is complete")
