# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
"""The benchmark programs run, and what they compare agrees: not their speed, which they only
print, but that the locators find the same hits, the signed distances match, and the channel
codes cross where the README says.

  TestBenchPrograms.py SWM_BENCH_RAYS SWM_BENCH_REMESH SWM_BENCH_CODE DATA_DIR
"""

import json
import os
import subprocess
import sys


def check(condition, message):
    if not condition:
        raise SystemExit(f"FAIL: {message}")


def run_json(*command):
    result = subprocess.run(command, capture_output=True, text=True, timeout=600)
    check(result.returncode == 0, f"{command[0]} exited {result.returncode}: {result.stderr}")
    return [json.loads(line) for line in result.stdout.splitlines() if line.startswith("{")]


def check_codes(code):
    trials = 400
    points = {p["ebn0_db"]: {(r["code"], r["list_size"]): r for r in p["readings"]}
              for p in run_json(code, "--trials", str(trials), "--json")}
    check(len(points) == 21, f"{len(points)} points")
    repeat, conv = ("repetition", 1), ("convolutional", 1)
    repeat_list, conv_list = ("repetition", 16), ("convolutional", 16)
    # Below its threshold the code loses more bits than repetition; above it, far fewer, and at
    # every point it decodes more payloads without an error.
    check(points[-1.0][conv]["ber"] > points[-1.0][repeat]["ber"], f"{points[-1.0]}")
    check(points[4.0][conv]["ber"] * 10 < points[4.0][repeat]["ber"], f"{points[4.0]}")
    wrong_verified = 0.0
    for point in points.values():
        check(point[conv]["payload_error"] <= point[repeat]["payload_error"], f"{point}")
        # The checksum choosing from a list of 16 never reads fewer payloads than the most
        # likely payload alone, and rarely passes a wrong one: about 16 x 2^-16 of the reads.
        for alone, listed in ((repeat, repeat_list), (conv, conv_list)):
            check(point[listed]["payload_error"] <= point[alone]["payload_error"], f"{point}")
            check(point[alone]["wrong_verified"] == 0.0, f"{point}")
            wrong_verified += point[listed]["wrong_verified"] * trials
    check(wrong_verified <= 8, f"{wrong_verified} wrong payloads verified")
    # About 1 dB of gain: at 2 dB the list reads at least half of the payloads the most likely
    # one loses.
    check(2 * points[2.0][conv_list]["payload_error"] <= points[2.0][conv]["payload_error"],
          f"{points[2.0]}")


def main(rays, remesh, code, data):
    check_codes(code)
    bunny = os.path.join(data, "bunny_libigl_3485v.off")
    runs = {r["locator"]: r for r in run_json(rays, bunny, "--rays", "2000", "--json")}
    check(set(runs) == {"swm::TriangleBVH", "vtkStaticCellLocator", "vtkCellLocator",
                        "vtkOBBTree"}, f"locators {sorted(runs)}")
    check(runs["swm::TriangleBVH"]["hits"] > 1900, f"BVH hits {runs['swm::TriangleBVH']}")
    for name in ("vtkStaticCellLocator", "vtkOBBTree"):
        check(runs[name]["ray_agreement"] == 1.0, f"{name} disagrees with the BVH: {runs[name]}")
    check(runs["vtkCellLocator"]["ray_agreement"] > 0.97, f"{runs['vtkCellLocator']}")
    check(runs["vtkStaticCellLocator"]["closest_agreement"] == 1.0,
          f"closest points disagree: {runs['vtkStaticCellLocator']}")
    check(runs["vtkOBBTree"]["microseconds_per_closest_point"] is None,
          "vtkOBBTree has no closest-point query to time")

    [report] = run_json(remesh, bunny, "--repeats", "1", "--vtk-every", "20", "--json")
    check(abs(report["output_points"] / report["points"] - 1.0) < 0.15, f"{report}")
    check(report["vtk_samples_evaluated"] * 20 >= report["grid_samples"], f"{report}")
    check(report["vtk_largest_band_difference_over_spacing"] < 1e-6,
          f"the band distances differ from VTK's: {report}")
    bad = subprocess.run([rays, os.path.join(data, "absent.off")], capture_output=True,
                         text=True, timeout=60)
    check(bad.returncode == 1 and "absent.off" in bad.stderr, f"missing mesh: {bad.stderr}")
    print("the benchmark programs agree with each other and with VTK")


if __name__ == "__main__":
    main(*sys.argv[1:5])
