# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
"""What one pvbatch pipeline costs on 1 and on N MPI ranks, measured side by side, and the model
of time and memory that the README's "Running on a cluster" section fits to it.

    python3 cluster_benchmark.py --pvbatch PVBATCH --mpiexec MPIEXEC --plugin PLUGIN
        [--ranks 2] [--repeats 3] [--patch-size 3000] [--out REPORT.md] MESH [MESH ...]

For each mesh it runs, alternately (the machines are noisy), `pvbatch` and `MPIEXEC -n N pvbatch`
on this file as their worker. The worker reads the mesh, lays out patches, embeds, and extracts
twice from a noisy copy (the second time with other noise, so the reference's spectra come from
the cache), each stage with one thread per rank, and prints each stage's wall time on rank 0,
its peak memory and the patch sizes. The report gives the medians, the ratios, and the model.
"""

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time


def worker(plugin, mesh_path, patch_size, subdivisions, out_path):
    """One pipeline in this pvbatch; every stage's time on rank 0."""
    from paraview import servermanager
    import paraview.simple as pvs

    pvs.LoadPlugin(plugin, remote=False, ns=vars(pvs))
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    times = {}

    def timed(stage, proxy):
        start = time.perf_counter()
        proxy.UpdatePipeline()
        times[stage] = time.perf_counter() - start

    reader = (pvs.OFFMeshReader(FileName=mesh_path) if mesh_path.endswith(".off")
              else pvs.OpenDataFile(mesh_path))
    if subdivisions:
        reader = pvs.LoopSubdivision(Input=pvs.Triangulate(Input=pvs.Clean(Input=reader)),
                                     NumberofSubdivisions=subdivisions)
    timed("read", reader)
    patches = pvs.WatermarkPatches(Input=reader, PatchSize=patch_size)
    timed("patches", patches)
    embed = pvs.SpectralWatermarkEmbed(Input=patches, Key="cluster key", Message="0xc0ffee",
                                       NumberOfThreads=1)
    timed("embed", embed)
    noisy = pvs.MeshNoise(Input=pvs.OutputPort(embed, 0), Amplitude=0.0005, Seed=1)
    extract = pvs.SpectralWatermarkExtract(Reference=pvs.OutputPort(embed, 1), Suspect=noisy,
                                           Key="cluster key", ExpectedMessage="0xc0ffee",
                                           NumberOfThreads=1)
    timed("noise", noisy)
    timed("extract", extract)
    noisy.Seed = 2
    timed("noise again", noisy)
    timed("extract again", extract)
    fields = servermanager.Fetch(extract).GetFieldData()
    ids = servermanager.Fetch(patches).GetPointData().GetArray("PatchId")
    sizes = {}
    for i in range(ids.GetNumberOfValues()):
        sizes[ids.GetValue(i)] = sizes.get(ids.GetValue(i), 0) + 1
    result = {
        "ranks": ranks,
        "points": reader.GetDataInformation().GetNumberOfPoints(),
        "mesh KiB": reader.GetDataInformation().GetMemorySize(),
        "patch sizes": sorted((s for p, s in sizes.items() if p >= 0), reverse=True),
        "times": times,
        "bit errors": fields.GetArray("BitErrors").GetValue(0),
        "rank 0 peak MiB": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
    }
    with open(out_path, "w") as out:
        json.dump(result, out)


STAGES = ("patches", "embed", "extract", "extract again")
SIZES = (10**3, 10**6, 10**8)
RANK_COUNTS = (1, 8, 64, 512)
# An assumption, not a measurement: what one link of a cluster's network moves per second.
NETWORK_BYTES_PER_SECOND = 1.25e9


def run_worker(args, mesh, ranks, folder):
    out_path = os.path.join(folder, "run.json")
    launch = [args.mpiexec, "-n", str(ranks)] if ranks > 1 else []
    path, subdivisions = mesh
    command = launch + [args.pvbatch, "--force-offscreen-rendering", os.path.abspath(__file__),
                        "--worker", args.plugin, path, str(args.patch_size), str(subdivisions),
                        out_path]
    environment = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    start = time.perf_counter()
    subprocess.run(command, env=environment, check=True, timeout=3600,
                   stdout=subprocess.DEVNULL)
    with open(out_path) as result_file:
        result = json.load(result_file)
    result["process seconds"] = time.perf_counter() - start
    return result


def vertex_count(path):
    """Vertices of an OFF, OBJ or PLY file, from its header or its v lines."""
    with open(path, "rb") as mesh:
        if path.endswith(".obj"):
            return sum(1 for line in mesh if line.startswith(b"v "))
        header = []
        for line in mesh:
            header.append(line.decode("utf-8-sig", "replace").strip())
            if path.endswith(".off") and len([h for h in header if h and not h.startswith("#")]) == 2:
                return int(header[-1].split()[0]) if header[-1].split() else 0
            if line.startswith(b"element vertex"):
                return int(line.split()[2])
            if path.endswith(".off") and header[-1].upper().startswith("OFF") and len(header[-1]) > 3:
                return int(header[-1].split()[1])
    raise ValueError("no vertex count in " + path)


def measure_files(args, folder):
    """spectral-watermark batch over the bundled meshes, one rank: each file's seconds."""
    inputs = os.path.join(folder, "library")
    os.makedirs(inputs)
    counts = {}
    for name in sorted(os.listdir(args.data)):
        if name.endswith((".off", ".obj", ".ply")):
            os.symlink(os.path.join(args.data, name), os.path.join(inputs, name))
            counts[name] = vertex_count(os.path.join(args.data, name))
    output = os.path.join(folder, "published")
    subprocess.run([args.cli, "batch", inputs, output, "--key", "cluster key", "--message",
                    "0xc0ffee", "--threads", "1"], check=True, timeout=3600,
                   stdout=subprocess.DEVNULL)
    with open(os.path.join(output, "manifest.json")) as manifest_file:
        manifest = json.load(manifest_file)
    entries = manifest["files"] if isinstance(manifest, dict) else manifest
    files = []
    for entry in entries:
        name = os.path.basename(entry["input"])
        if entry["status"] == "ok":
            files.append({"name": name, "vertices": counts[name], "seconds": entry["seconds"],
                          "bytes": os.path.getsize(os.path.join(args.data, name))})
    return files


def through_origin(xs, ys):
    """The slope of y = slope * x that fits best (least squares)."""
    return sum(x * y for x, y in zip(xs, ys)) / sum(x * x for x in xs)


def line_fit(xs, ys):
    """y = a + b x by least squares."""
    mx, my = statistics.fmean(xs), statistics.fmean(ys)
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    return my - b * mx, b


def critical_share(sizes, ranks):
    """The share of the shared work on the busiest rank, as distributedFor() assigns patches
    (the costliest first onto the least loaded rank, the patch size as the cost)."""
    load = [0.0] * ranks
    for size in sorted(sizes, reverse=True):
        load[load.index(min(load))] += size
    return max(load) / sum(sizes) if sizes else 1.0


def power_fit(xs, ys):
    """y = c x^g by least squares on the logarithms."""
    import math
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    intercept, slope = line_fit(lx, ly)
    return math.exp(intercept), slope


def least_squares(rows, ys):
    """The x minimising |A x - y| for the rows of A (normal equations; a few unknowns)."""
    k = len(rows[0])
    normal = [[sum(r[i] * r[j] for r in rows) for j in range(k)] for i in range(k)]
    rhs = [sum(r[i] * y for r, y in zip(rows, ys)) for i in range(k)]
    for col in range(k):
        pivot = max(range(col, k), key=lambda r: abs(normal[r][col]))
        normal[col], normal[pivot] = normal[pivot], normal[col]
        rhs[col], rhs[pivot] = rhs[pivot], rhs[col]
        for r in range(k):
            if r != col and normal[col][col] != 0.0:
                factor = normal[r][col] / normal[col][col]
                normal[r] = [x - factor * y for x, y in zip(normal[r], normal[col])]
                rhs[r] -= factor * rhs[col]
    return [rhs[i] / normal[i][i] for i in range(k)]


def fitted_model(runs, ranks, files):
    """Least squares over every run of every mesh on 1 and on `ranks` ranks (see report())."""
    model = {"stages": {}}
    sizes = [mesh[1][0]["points"] for mesh in runs.values()]
    observations = []  # (n, f, run) for every run
    for mesh in runs.values():
        share = critical_share(mesh[1][0]["patch sizes"], ranks)
        for count, f in ((1, 1.0), (ranks, share)):
            observations += [(r["points"], f, r) for r in mesh[count]]
    for stage in ("embed", "extract"):
        a, b = least_squares([(n, n * f) for n, f, _ in observations],
                             [r["times"][stage] for _, _, r in observations])
        model["stages"][stage] = {"a": a, "b": b}
    layout = [statistics.median(r["times"]["patches"] for r in mesh[1]) for mesh in runs.values()]
    model["patches"] = power_fit(sizes, layout)
    # Rank 0's peak memory: a fixed part, what every rank holds, and the spectra, which the
    # ranks share.
    m0, held, shared = least_squares([(1.0, n, n * f) for n, f, _ in observations],
                                     [r["rank 0 peak MiB"] for _, _, r in observations])
    model["memory MiB"] = (m0, held)
    model["shared memory MiB per vertex"] = shared
    model["mesh bytes per vertex"] = through_origin(
        sizes, [m[1][0]["mesh KiB"] * 1024.0 for m in runs.values()])
    model["file seconds"] = power_fit([f["vertices"] for f in files], [f["seconds"] for f in files])
    model["file bytes per vertex"] = through_origin([f["vertices"] for f in files],
                                                    [f["bytes"] for f in files])
    return model


def predicted(model, n, ranks, patch_size):
    """Seconds of compute and of network, and GiB per rank, for the patches, one embedding and
    one extraction of an n-vertex mesh on `ranks` ranks, with equal patches of `patch_size`."""
    patches = max(1, n // patch_size)
    share = -(-patches // ranks) / patches  # the busiest rank's patches, over all of them
    c, g = model["patches"]
    compute = c * n ** g
    for stage in ("embed", "extract"):
        compute += model["stages"][stage]["a"] * n + model["stages"][stage]["b"] * n * share
    # Each of the two filters sends its inputs (one, then two) to every rank, down a binomial
    # tree of log2 N steps, and the embedding's displacements (24 bytes a vertex) come back to
    # every rank.
    steps = (ranks - 1).bit_length()
    sent = (3 * model["mesh bytes per vertex"] * steps + (24 if ranks > 1 else 0)) * n
    m0, m1 = model["memory MiB"]
    memory = m0 + m1 * n + model["shared memory MiB per vertex"] * n * share
    return compute, sent / NETWORK_BYTES_PER_SECOND, memory / 1024.0


def report(args, runs, files, model, command):
    ranks = args.ranks
    lines = ["# Running on a cluster: measured costs and the fitted model", "",
             "Command (absolute paths shortened to their last part): `python3 "
             "Benchmarks/Cluster/cluster_benchmark.py %s`" % command, "",
             ] + ([args.note, ""] if args.note else []) + [
             "Each row: medians of %d alternated runs of one pvbatch pipeline (patches, embed, "
             "noise, extract, other noise, extract again), the embedding and the extractions "
             "with one thread per rank and the patch layout with every core, on 1 and on %d MPI "
             "ranks of this machine (%d cores)." % (args.repeats, ranks, args.cores),
             "", "| mesh | vertices | patches | stage | 1 rank (s) | %d ranks (s) | ratio |" % ranks,
             "|---|---:|---:|---|---:|---:|---:|"]
    for name, mesh in runs.items():
        first = mesh[1][0]
        for stage in STAGES:
            one = statistics.median(r["times"][stage] for r in mesh[1])
            many = statistics.median(r["times"][stage] for r in mesh[ranks])
            lines.append("| %s | %d | %d | %s | %.2f | %.2f | %.2fx |" % (
                name, first["points"], len(first["patch sizes"]), stage, one, many, one / many))
        errors = {r["bit errors"] for m in mesh.values() for r in m}
        lines.append("| %s | | | bit errors, every run | %s | | |" % (
            name, ", ".join(str(e) for e in sorted(errors))))
    lines += ["", "Peak memory of rank 0 (one rank): " + ", ".join(
        "%s %.0f MiB" % (name, statistics.median(r["rank 0 peak MiB"] for r in mesh[1]))
        for name, mesh in runs.items()) + ".", ""]
    lines += ["`spectral-watermark batch` over the bundled meshes, one rank, one thread:", "",
              "| file | vertices | seconds |", "|---|---:|---:|"]
    lines += ["| %s | %d | %.2f |" % (f["name"], f["vertices"], f["seconds"]) for f in files]
    stages = model["stages"]
    sizes = [mesh[1][0]["points"] for mesh in runs.values()]
    c_file, g_file = model["file seconds"]
    c_layout, g_layout = model["patches"]
    m0, m1 = model["memory MiB"]
    lines += ["", "## The model", "",
              "On N ranks, for n vertices: the patch layout, which one rank does, takes "
              "%.3g n^%.2f s; the embedding and each extraction take a n + b n f s, where f is "
              "the busiest rank's share of the patches (1 on one rank, about 1/N with many "
              "patches) and a is the part every rank does alike (reading, the graph, the "
              "correlation, sending the inputs). a and b are fitted by least squares to every "
              "run above on 1 and %d ranks, with f from the patches each run had (a mesh of one "
              "patch has f = 1 on any number of ranks); the layout's power to the 1-rank "
              "medians." % (c_layout, g_layout, ranks), "",
              "On this machine the two ranks share two cores and one memory system: a rank "
              "waiting in MPI spins on its core (Open MPI's default), and two eigen-solves at "
              "once share the memory bandwidth. So b here is likely lower, and a higher, than "
              "ranks on nodes of their own give, and the predictions below pessimistic about "
              "sharing. The layout's power is fitted over %d to %d vertices only." % (
                  min(sizes), max(sizes)),
              "",
              "| stage | a (s per vertex) | b (s per vertex, shared) |", "|---|---:|---:|"]
    lines += ["| %s | %.3g | %.3g |" % (stage, stages[stage]["a"], stages[stage]["b"])
              for stage in ("embed", "extract")]
    lines += ["", "Memory of each rank: %.0f MiB + %.3g MiB per vertex that every rank holds "
              "(the whole mesh and what the filters make of it), + %.3g MiB per vertex times f "
              "(the spectra of the rank's own patches). A mesh sent to a rank: %.0f bytes per "
              "vertex; the network is assumed to move %.3g bytes per second per link (not "
              "measured)." % (m0, m1, model["shared memory MiB per vertex"],
                              model["mesh bytes per vertex"], NETWORK_BYTES_PER_SECOND),
              "", "Per file of `batch`: %.3g n^%.2f s (fitted over %d to %d vertices); %.0f "
              "bytes of mesh file per vertex." % (
                  c_file, g_file, min(f["vertices"] for f in files),
                  max(f["vertices"] for f in files), model["file bytes per vertex"]), "",
              "Predicted: patches, embedding and one extraction of one mesh, with patches of "
              "%d vertices (the default for large meshes):" % PATCH_SIZE_FOR_MODEL, "",
              "| vertices | ranks | compute (s) | network (s) | memory per rank (GiB) |",
              "|---:|---:|---:|---:|---:|"]
    for n in SIZES:
        for count in RANK_COUNTS:
            compute, network, memory = predicted(model, n, count, PATCH_SIZE_FOR_MODEL)
            lines.append("| %.0e | %d | %.3g | %.3g | %.3g |" % (n, count, compute, network,
                                                                 memory))
    lines += ["", "Predicted: `batch` over 10^4 files of n vertices each, on nodes of 16 cores "
              "(one rank a core, files handed out largest first, so the last file ends at most "
              "one file's time after the rest):", "",
              "| vertices per file | nodes | compute (s) | bytes read and written | file system "
              "throughput that keeps up |",
              "|---:|---:|---:|---:|---:|"]
    for n in (10**4, 10**5, 10**6):
        for nodes in (1, 8, 64):
            seconds = c_file * n ** g_file
            total = 10**4 * seconds / (nodes * 16) + seconds
            # The input, the published mesh and the reference.
            io = 10**4 * 3 * model["file bytes per vertex"] * n
            lines.append("| %.0e | %d | %.3g | %.3g GB | %.3g GB/s |" % (
                n, nodes, total, io / 1e9, io / 1e9 / total))
    return "\n".join(lines) + "\n"


PATCH_SIZE_FOR_MODEL = 10000


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--pvbatch")
    parser.add_argument("--mpiexec")
    parser.add_argument("--plugin")
    parser.add_argument("--cli", help="the spectral-watermark program")
    parser.add_argument("--data", help="the bundled meshes, for batch")
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--patch-size", type=int, default=0)
    parser.add_argument("--out", help="write the report here too")
    parser.add_argument("--raw", help="write every run's measurements here (JSON)")
    parser.add_argument("--from-raw", help="fit and report the measurements of an earlier --raw")
    parser.add_argument("--note", default="", help="a line for the report: where the meshes came from")
    parser.add_argument("meshes", nargs="*", help="MESH or MESH:SUBDIVISIONS (Loop steps)")
    args = parser.parse_args()
    if args.from_raw:
        with open(args.from_raw) as raw_file:
            raw = json.load(raw_file)
        runs = {name: {int(count): r for count, r in mesh.items()}
                for name, mesh in raw["runs"].items()}
        args.repeats, args.ranks = raw["repeats"], raw["ranks"]
        args.cores = raw.get("cores", os.cpu_count())
        args.note = args.note or raw.get("note", "")
        files = raw["files"]
        model = fitted_model(runs, args.ranks, files)
        text = report(args, runs, files, model, raw["command"] + "`, refitted with `--from-raw")
        print(text)
        if args.out:
            with open(args.out, "w") as out:
                out.write(text)
        return
    if not all((args.pvbatch, args.mpiexec, args.plugin, args.cli, args.data, args.meshes)):
        parser.error("--pvbatch, --mpiexec, --plugin, --cli, --data and a mesh are needed to "
                     "measure (or --from-raw)")
    command = " ".join(os.path.basename(a) if os.path.isabs(a) else a for a in sys.argv[1:])
    args.cores = os.cpu_count()
    runs = {}
    with tempfile.TemporaryDirectory(prefix="swm-cluster-") as folder:
        for spec in args.meshes:
            path, _, steps = spec.partition(":")
            mesh = (os.path.abspath(path), int(steps or 0))
            name = os.path.basename(path) + (" after %s Loop steps" % steps if steps else "")
            runs[name] = {1: [], args.ranks: []}
            for _ in range(args.repeats):
                for count in (1, args.ranks):
                    runs[name][count].append(run_worker(args, mesh, count, folder))
                    print(name, count, json.dumps(runs[name][count][-1]["times"]), flush=True)
        files = measure_files(args, folder)
    if args.raw:
        with open(args.raw, "w") as raw_file:
            json.dump({"command": command, "repeats": args.repeats, "ranks": args.ranks,
                       "cores": args.cores, "note": args.note,
                       "runs": runs, "files": files}, raw_file, indent=1)
    model = fitted_model(runs, args.ranks, files)
    text = report(args, runs, files, model, command)
    print(text)
    if args.out:
        with open(args.out, "w") as out:
            out.write(text)


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--worker":
        worker(sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5]), sys.argv[6])
    else:
        main()
