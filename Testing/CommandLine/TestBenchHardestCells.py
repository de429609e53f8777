# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
"""The grid's hardest cells on one bundled model: `spectral-watermark bench --only grid` with
the 50% crop, Loop subdivision and 50 Laplacian smoothing steps, at the geometric protocol and
seed 1, as the full benchmark runs them.

The target is BER 0 in every cell. Where a model does not reach it yet, the bound is the loss
measured in the committed report's run (Documentation/trials.csv) plus 4 bits of slack for other
compilers and libraries, so that a regression fails while the gap stays visible here."""

import csv
import os
import subprocess
import sys
import tempfile

CELLS = ("cropping 50%", "subdivision Loop", "Laplacian smoothing 50")

# The cells that lose bits yet, with the bits of 64 lost in the committed report's run; a missing
# entry is the target, 0 bits lost.
MEASURED_LOSS = {
    ("spot", "subdivision Loop"): 28,
}
SLACK = 4
# The cells read with no bit error but not detected yet (the elephant's 50% crop scores 1.36);
# every other cell read with no bit error must be detected.
NOT_DETECTED_YET = {("elephant", "cropping 50%")}


def check(condition, what):
    """An assertion that stays under python -O."""
    if not condition:
        raise AssertionError(what)


program, data, model = sys.argv[1:]
folder = tempfile.mkdtemp(prefix="swm-bench-hardest-")
command = [program, "bench", "--only", "grid", "--models", model, "--seeds", "1",
           "--protocols", "geometric", "--data", data, "--out", folder, "--attacks", *CELLS]
result = subprocess.run(command, text=True, capture_output=True, timeout=1500)
print(result.stdout)
print(result.stderr, file=sys.stderr)
check(result.returncode == 0, "bench failed (status %d)" % result.returncode)

with open(os.path.join(folder, "trials.csv"), newline="") as f:
    trials = list(csv.DictReader(f))
check(len(trials) == len(CELLS), trials)
failures = []
for trial in trials:
    cell = trial["attack"] + " " + trial["level"]
    check(cell in CELLS, cell)
    check(trial["error"] == "", trial)
    lost = int(trial["bit_errors"])
    at_target = (model, cell) not in MEASURED_LOSS
    bound = 0 if at_target else MEASURED_LOSS[(model, cell)] + SLACK
    print("%s, %s: %d of 64 bits lost (bound %d), detected %s"
          % (model, cell, lost, bound, trial["detected"]))
    if lost > bound:
        failures.append("%s: %d bits lost, more than %d" % (cell, lost, bound))
    if at_target and (model, cell) not in NOT_DETECTED_YET and trial["detected"] != "1":
        failures.append("%s: not detected" % cell)
check(not failures, "; ".join(failures))
