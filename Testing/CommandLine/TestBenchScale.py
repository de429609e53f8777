# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
"""`spectral-watermark bench --only scale --quick`: the bundled bunny after two Loop steps,
watermarked through its carrier, reads its suspect (simplified to 1%, with noise and a
similarity) with no bit error, and the report is whole."""

import json
import os
import shutil
import subprocess
import sys
import tempfile


def check(condition, what):
    """An assertion that stays under python -O."""
    if not condition:
        raise AssertionError(what)

program, = sys.argv[1:]
folder = tempfile.mkdtemp(prefix="swm-bench-scale-")
try:
    result = subprocess.run([program, "bench", "--only", "scale", "--quick", "--out", folder],
                            text=True, capture_output=True, timeout=900)
    print(result.stdout)
    print(result.stderr, file=sys.stderr)
    check(result.returncode == 0, "bench --only scale --quick failed (status %d)"
          % result.returncode)
    with open(os.path.join(folder, "scale-raw.json")) as f:
        raw = json.load(f)
    case, = raw["cases"]
    check(case["vertices"] > 500000, case["vertices"])
    run, = case["runs"]
    check(run["method"] == "carrier", run["method"])
    # The default carrier: about 50,000 vertices, and a reference of a few megabytes.
    check(47500 <= run["carrier vertices"] <= 52500, run["carrier vertices"])
    check(run["reference MB"] < 10, run["reference MB"])
    # The geometric protocol is met on the carrier; the interpolated watermark keeps it.
    check(abs(run["MRMS %"] - 0.019) < 0.05 * 0.019, run["MRMS %"])
    check(run["embed seconds"] > 0 and run["embed MiB"] > 0, run)
    check(len(run["suspects"]) == 1, run["suspects"])
    for suspect in run["suspects"]:
        check(suspect["bit errors"] == 0, suspect)
        check(suspect["verified"], suspect)
    with open(os.path.join(folder, "scale.md")) as f:
        report = f.read()
    check("| {:,} | carrier | {:,} |".format(case["vertices"], run["carrier vertices"]) in report,
          report)
    check("simplify 1% + noise 0.1% + similarity" in report, report)
    check(os.path.getsize(os.path.join(folder, "scale.png")) > 1000, "scale.png not drawn")
    check(not os.listdir(os.path.join(folder, "scale-work")), "meshes left in scale-work")
    # A second part beside scale is refused: scale times processes alone.
    refused = subprocess.run([program, "bench", "--only", "scale", "--only", "paper", "--out",
                              folder], text=True, capture_output=True)
    check(refused.returncode != 0 and "runs alone" in refused.stderr, refused.stderr)
finally:
    shutil.rmtree(folder)
