#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
"""Compares two runs of the benchmark's grid: per model and protocol, the (attack, level) cells
read with no bit error on every seed, and the bits lost over all of them.

  compare_trials.py BEFORE_trials.csv BEFORE_NAME AFTER_trials.csv AFTER_NAME > comparison.md
"""

import collections
import csv
import sys


def cells(path):
    """(model, protocol) -> (clean cells, cells, bits lost)."""
    found = collections.defaultdict(lambda: collections.defaultdict(list))
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            found[(row["model"], row["protocol"])][(row["attack"], row["level"])].append(
                int(row["bit_errors"]))
    return {key: (sum(1 for errors in cell.values() if max(errors) == 0), len(cell),
                  sum(sum(errors) for errors in cell.values()))
            for key, cell in found.items()}


def main(before_path, before_name, after_path, after_name):
    before, after = cells(before_path), cells(after_path)
    print(f"| model | protocol | clean cells, {before_name} | clean cells, {after_name} "
          f"| bits lost, {before_name} | bits lost, {after_name} |")
    print("|---|---|---:|---:|---:|---:|")
    totals = collections.defaultdict(lambda: [0, 0, 0, 0, 0])
    for key in sorted(set(before) | set(after)):
        b, a = before.get(key, (0, 0, 0)), after.get(key, (0, 0, 0))
        print(f"| {key[0]} | {key[1]} | {b[0]} of {b[1]} | {a[0]} of {a[1]} | {b[2]} | {a[2]} |")
        total = totals[key[1]]
        for i, value in enumerate((b[0], a[0], b[1], b[2], a[2])):
            total[i] += value
    for protocol, t in sorted(totals.items()):
        print(f"| all | {protocol} | {t[0]} of {t[2]} | {t[1]} of {t[2]} | {t[3]} | {t[4]} |")


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(*sys.argv[1:])
