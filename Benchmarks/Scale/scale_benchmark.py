# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
"""Embedding and extraction as meshes grow: time, memory, the reference's size and the bit
errors after simplification to 1% and to 10% of the vertices. `spectral-watermark bench --only
scale` runs it.

    python3 scale_benchmark.py --cli CLI --source MESH --steps 2 3 4 --work DIR --out DIR
        [--threads 2] [--baseline-up-to 1000000] [--suspects 1|2]
    python3 scale_benchmark.py --from-raw DIR/scale-raw.json --out DIR

Each case is SOURCE after STEPS Loop subdivisions, made with `CLI attack` (never committed).
Every command runs as a new process under `/usr/bin/time -v`, so its wall time and peak resident
memory include reading and writing the files. Per case:
- `embed` at the geometric protocol (`--target-mrms 0.019`), with the default carrier; for cases
  of at most --baseline-up-to vertices, also with `--carrier-size 0` (the mesh's own patches);
- the two suspects: simplified to 1%, then 0.1% noise and a similarity transform; and simplified
  to 10%, then 30% cropped;
- `extract` of each, against the reference, with the expected message (64 bits);
- `metrics` (MRMS) of the published mesh, outside the embedding's time.
It writes scale.md, scale.png and scale-raw.json to --out, and exits with status 1 when a case
watermarked through its carrier lost a bit.
"""

import argparse
import json
import math
import os
import re
import subprocess
import sys
import time

KEY = "scale benchmark key"
MESSAGE = "0x5ca1ab1e0ddba11f"
ATTACKS = (
    ("simplify 1% + noise 0.1% + similarity",
     ["--type", "simplify", "--ratio", "0.99", "--type", "noise", "--amplitude", "0.001",
      "--type", "similarity", "--seed", "7"]),
    ("simplify 10% + crop 30%",
     ["--type", "simplify", "--ratio", "0.9", "--type", "crop", "--fraction", "0.3",
      "--seed", "3"]),
)


def timed(command):
    """Runs a command under /usr/bin/time -v: its standard output, wall seconds and peak MiB."""
    result = subprocess.run(["/usr/bin/time", "-v"] + command, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, universal_newlines=True)
    if result.returncode != 0:
        # The subcommand and its last words, without this machine's paths.
        said = [line for line in result.stderr.splitlines()
                if line.strip() and not line.startswith("\t") and "Command " not in line]
        raise RuntimeError("%s failed (status %d)%s" % (
            command[1] if len(command) > 1 else command[0], result.returncode,
            ": " + said[-1].strip() if said else ""))
    wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): ([\d:.]+)", result.stderr)
    peak = re.search(r"Maximum resident set size \(kbytes\): (\d+)", result.stderr)
    seconds = 0.0
    for part in wall.group(1).split(":"):
        seconds = 60.0 * seconds + float(part)
    return result.stdout, seconds, int(peak.group(1)) / 1024.0


def run_case(cli, mesh, vertices, work, name, threads, carrier, attacks, metrics_up_to):
    """Embeds `mesh` (carrier=False: with --carrier-size 0) and reads the suspects; the MRMS
    is measured up to `metrics_up_to` vertices (`metrics` holds both meshes whole)."""
    published = os.path.join(work, name + "-published.ply")
    reference = os.path.join(work, name + "-reference.vtp")
    command = [cli, "embed", mesh, published, "--reference", reference, "--key", KEY,
               "--message", MESSAGE, "--target-mrms", "0.019", "--threads", str(threads),
               "--no-metrics", "--force"]
    if not carrier:
        command += ["--carrier-size", "0"]
    out, seconds, mib = timed(command)
    carried = re.search(r"carrier: (\d+) vertices", out)
    patches = re.search(r"patches: (\d+) of", out)
    displacement = re.search(r"RMS vertex displacement ([\d.]+)%", out)
    case = {
        "method": "carrier" if carrier else "own patches",
        "embed seconds": seconds, "embed MiB": mib,
        "carrier vertices": int(carried.group(1)) if carried else None,
        "patches": int(patches.group(1)),
        "reference MB": os.path.getsize(reference) / 1e6,
        "RMS vertex displacement %": float(displacement.group(1)),
        "MRMS %": None,
    }
    if vertices <= metrics_up_to:
        metrics, _, _ = timed([cli, "metrics", mesh, published, "--json", "--no-msdm2",
                               "--threads", str(threads)])
        case["MRMS %"] = 100.0 * json.loads(metrics)["mrms"]
    case["suspects"] = []
    for label, attack in attacks:
        suspect = os.path.join(work, name + "-suspect.ply")
        try:
            _, attack_seconds, _ = timed([cli, "attack", published, suspect, "--force"] + attack)
            out, seconds, mib = timed([cli, "extract", suspect, "--reference", reference,
                                       "--key", KEY, "--expect", MESSAGE, "--json",
                                       "--threads", str(threads)])
        except (RuntimeError, ValueError, AttributeError) as failure:
            # A suspect that could not be made or read is a result too: it is reported.
            case["suspects"].append({"attack": label, "error": str(failure), "bit errors": None})
            continue
        finally:
            if os.path.exists(suspect):
                os.remove(suspect)
        read = json.loads(out)
        case["suspects"].append({
            "attack": label, "attack seconds": attack_seconds,
            "extract seconds": seconds, "extract MiB": mib,
            "bit errors": read["bit_errors"], "detected": read["detected"],
            "verified": read["verified"],
        })
    return case


def save(raw, out):
    with open(os.path.join(out, "scale-raw.json"), "w") as f:
        json.dump(raw, f, indent=1, sort_keys=True)
        f.write("\n")


def measure(args, raw):
    """Runs every case of args.steps, adding each to `raw` and saving it as it ends."""
    if not os.access("/usr/bin/time", os.X_OK):
        sys.exit("scale_benchmark.py: /usr/bin/time is missing (Debian's package `time`, which "
                 "Utilities/setup.sh installs); it measures each step's time and memory")
    os.makedirs(args.work, exist_ok=True)
    for steps in args.steps:
        mesh = os.path.join(args.work, "loop%d.ply" % steps)
        subdivide = []
        for _ in range(steps):
            subdivide += ["--type", "subdivide", "--scheme", "loop"]
        out, _, _ = timed([args.cli, "attack", args.source, mesh, "--force"] + subdivide)
        vertices = int(re.findall(r"-> (\d+) vertices", out)[-1])
        print("%s after %d Loop steps: %d vertices" % (raw["source"], steps, vertices),
              flush=True)
        entry = {"steps": steps, "vertices": vertices, "runs": []}
        methods = [True] + ([False] if vertices <= args.baseline_up_to else [])
        raw["cases"].append(entry)
        for carrier in methods:
            try:
                run = run_case(args.cli, mesh, vertices, args.work, "loop%d" % steps,
                               args.threads, carrier, ATTACKS[:args.suspects],
                               args.metrics_up_to)
            except (RuntimeError, ValueError, AttributeError) as failure:
                # An embedding that failed is reported, and the other cases still run.
                run = {"method": "carrier" if carrier else "own patches", "error": str(failure),
                       "suspects": []}
            finally:
                for suffix in ("-published.ply", "-reference.vtp", "-suspect.ply"):
                    leftover = os.path.join(args.work, "loop%d%s" % (steps, suffix))
                    if os.path.exists(leftover):
                        os.remove(leftover)
            print(json.dumps(run), flush=True)
            entry["runs"].append(run)
            save(raw, args.out)
        os.remove(mesh)


def fit_power(xs, ys):
    """a, b of y = a x^b by least squares in log-log; None below two points."""
    if len(xs) < 2:
        return None
    lx = [math.log(x) for x in xs]
    ly = [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    b = sum((x - mx) * (y - my) for x, y in zip(lx, ly)) / sum((x - mx) ** 2 for x in lx)
    return math.exp(my - b * mx), b


def report(raw, out):
    rows = []
    for case in raw["cases"]:
        for run in case["runs"]:
            rows.append((case, run))
    lines = [
        "# Scale",
        "",
        "Produced by Benchmarks/Scale/scale_benchmark.py, which `spectral-watermark bench "
        "--only scale` runs, on %s after Loop subdivision, %d threads, in the runs listed "
        "below; the raw runs are in scale-raw.json beside this report. Each time and peak memory is one process under "
        "`/usr/bin/time -v`, reading and writing its files included. Messages are 64 bits, "
        "embedded at the geometric protocol (`--target-mrms 0.019`); extraction aligns, "
        "resamples and reads each suspect against the reference." % (
            raw["source"], raw["threads"]),
        "",
        "| vertices | watermarked in | carrier | patches | embed (s) | embed peak (MiB) | "
        "reference (MB) | MRMS (% diag) | RMS vertex displacement (% diag) | suspect | "
        "extract (s) | extract peak (MiB) | bit errors | verified |",
        "|---:|---|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---|",
    ]
    for case, run in rows:
        if "error" in run:
            lines.append("| {:,} | {} | failed: {} |".format(case["vertices"], run["method"],
                                                            run["error"]) + " |" * 11)
            continue
        for i, suspect in enumerate(run["suspects"]):
            first = i == 0
            mrms = run.get("MRMS %")
            if "error" in suspect:
                read = "| %s | | | failed: %s | |" % (suspect["attack"], suspect["error"])
            else:
                read = "| %s | %.1f | %.0f | %d | %s |" % (
                    suspect["attack"], suspect["extract seconds"], suspect["extract MiB"],
                    suspect["bit errors"], "yes" if suspect["verified"] else "no")
            moved = run.get("RMS vertex displacement %")
            lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s " % (
                "{:,}".format(case["vertices"]) if first else "",
                run["method"] if first else "",
                ("{:,}".format(run["carrier vertices"]) if run["carrier vertices"] else "-")
                if first else "",
                run["patches"] if first else "",
                "%.1f" % run["embed seconds"] if first else "",
                "%.0f" % run["embed MiB"] if first else "",
                "%.1f" % run["reference MB"] if first else "",
                ("%.4f" % mrms if mrms is not None else "not measured") if first else "",
                ("%.4f" % moved if moved is not None else "-") if first else "") + read)
    lines += ["", "Runs:", ""]
    for run in raw.get("runs", []):
        lines.append("- %s, Loop steps %s%s%s" % (
            run["date"], ", ".join(str(s) for s in run["steps"]),
            ", %.1f min" % run["minutes"] if run.get("minutes") else "",
            ": " + run["note"] if run.get("note") else ""))
    carried = [(c, r) for c, r in rows if r["method"] == "carrier" and "error" not in r]
    lines += ["", "## Growth with n", ""]
    fits = [
        ("embed time", [r["embed seconds"] for _, r in carried], "s"),
        ("embed peak memory", [r["embed MiB"] for _, r in carried], "MiB"),
        ("extract time (1% suspect)",
         [r["suspects"][0].get("extract seconds") for _, r in carried], "s"),
    ]
    ns = [c["vertices"] for c, _ in carried]
    for what, ys, unit in fits:
        known = [(n, y) for n, y in zip(ns, ys) if y]
        fit = fit_power([n for n, _ in known], [y for _, y in known])
        if fit:
            lines.append("- %s through the carrier: %.3g n^%.2f %s, fitted over n = %s." % (
                what, fit[0], fit[1], unit, ", ".join("{:,}".format(n) for n, _ in known)))
    lines += ["", "![time and memory against n](scale.png)", ""]
    with open(os.path.join(out, "scale.md"), "w") as md:
        md.write("\n".join(lines))
    plot(carried, rows, os.path.join(out, "scale.png"))


def plot(carried, rows, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("warning: matplotlib is missing; scale.png was not drawn", file=sys.stderr)
        return
    figure, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
    for method, marker in (("carrier", "o"), ("own patches", "s")):
        runs = [(c["vertices"], r) for c, r in rows if r["method"] == method and "error" not in r]
        if not runs:
            continue
        ns = [n for n, _ in runs]
        read = [(n, r["suspects"][0]) for n, r in runs
                if r["suspects"] and "error" not in r["suspects"][0]]
        left.loglog(ns, [r["embed seconds"] for _, r in runs], marker + "-",
                    label="embed, " + method)
        left.loglog([n for n, _ in read], [s["extract seconds"] for _, s in read], marker + "--",
                    label="extract 1% suspect, " + method)
        right.loglog(ns, [r["embed MiB"] for _, r in runs], marker + "-",
                     label="embed, " + method)
        right.loglog([n for n, _ in read], [s["extract MiB"] for _, s in read], marker + "--",
                     label="extract, " + method)
    left.set_xlabel("vertices")
    left.set_ylabel("wall time (s)")
    right.set_xlabel("vertices")
    right.set_ylabel("peak resident memory (MiB)")
    for axis in (left, right):
        axis.grid(True, which="both", alpha=0.3)
        axis.legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(path, dpi=100)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cli", help="the spectral-watermark program")
    parser.add_argument("--source", help="the mesh to subdivide")
    parser.add_argument("--steps", type=int, nargs="+", default=[2, 3, 4])
    parser.add_argument("--work", help="folder for the meshes made (removed as it goes)")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--baseline-up-to", type=int, default=1000000,
                        help="also embed cases of at most this many vertices without a carrier")
    parser.add_argument("--suspects", type=int, choices=(1, 2), default=2,
                        help="1: the suspect simplified to 1% alone")
    parser.add_argument("--metrics-up-to", type=int, default=4000000,
                        help="measure the MRMS of cases of at most this many vertices")
    parser.add_argument("--add-to", help="raw runs of an earlier run to add these cases to")
    parser.add_argument("--from-raw", help="write the report from these raw runs")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    if args.from_raw:
        with open(args.from_raw) as f:
            raw = json.load(f)
    else:
        if not (args.cli and args.source and args.work):
            parser.error("--cli, --source and --work are needed to measure")
        raw = {"source": os.path.basename(args.source), "threads": args.threads, "cases": [],
               "runs": []}
        if args.add_to:
            with open(args.add_to) as f:
                raw = json.load(f)
            if (raw["source"], raw["threads"]) != (os.path.basename(args.source), args.threads):
                parser.error("--add-to holds runs on %s with %d threads, not on %s with %d" % (
                    raw["source"], raw["threads"], os.path.basename(args.source), args.threads))
        raw["runs"].append({"steps": args.steps, "date": time.strftime("%Y-%m-%d %H:%M")})
        start = time.time()
        measure(args, raw)
        raw["runs"][-1]["minutes"] = round((time.time() - start) / 60.0, 1)
        save(raw, args.out)
    report(raw, args.out)
    # A suspect that failed has no bit errors to count, and an embedding that failed no
    # suspects: both count as lost.
    lost = [(c["vertices"], s["attack"]) for c in raw["cases"] for r in c["runs"]
            for s in r["suspects"] if r["method"] == "carrier" and s["bit errors"] != 0]
    lost += [(c["vertices"], "embedding: " + r["error"]) for c in raw["cases"]
             for r in c["runs"] if r["method"] == "carrier" and "error" in r]
    for vertices, attack in lost:
        print("bits lost through the carrier: %d vertices, %s" % (vertices, attack),
              file=sys.stderr)
    return 1 if lost else 0


if __name__ == "__main__":
    sys.exit(main())
