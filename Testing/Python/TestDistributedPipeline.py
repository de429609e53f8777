# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
"""The whole pipeline in pvbatch on two MPI ranks, with the mesh and the suspect spread over them
by RedistributeDataSet (after Generate Global Ids), gives the serial run's results bit for bit:
patches, embed, noise, alignment, resampling and extraction; and every output that keeps a
spread input's points comes back spread in that input's pieces; and multiblock data, which
runs per block on one rank, is refused on two without a hang.

    python3 TestDistributedPipeline.py PVBATCH MPIEXEC PLUGIN MESH
runs the serial pvbatch and `MPIEXEC -n 2 pvbatch` on this same file (as its worker) and
compares what they write.
"""

import json
import os
import subprocess
import sys
import tempfile


def check(condition, what):
    """An assertion that stays under python -O."""
    if not condition:
        raise AssertionError(what)


def worker(plugin, mesh_path, out_path):
    """Runs the pipeline in this pvbatch; spreads the data when there are several ranks."""
    from paraview import servermanager
    import paraview.simple as pvs

    pvs.LoadPlugin(plugin, remote=False, ns=vars(pvs))
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()

    # "Generate Global Ids" is GenerateGlobalIds in ParaView 5.11, and may be renamed later.
    global_ids = getattr(pvs, "GenerateGlobalIds", None) or getattr(pvs, "GlobalPointAndCellIds")

    def spread(source, with_new_ids=True):
        """The source over every rank, as RedistributeDataSet leaves it, with global ids."""
        if ranks == 1:
            return source
        numbered = global_ids(Input=source) if with_new_ids else source
        return pvs.ExtractSurface(Input=pvs.RedistributeDataSet(Input=numbered))

    spread_outputs = []  # outputs that came back in pieces on more than one rank
    whole_outputs = ["cleaned patches"]  # outputs of a mesh that every rank holds whole

    def by_global_id(mesh, value_of, name):
        """Each point's value under its global id (its serial index on one rank, or for an output
        that is whole on the first rank); every copy of a point that two ranks' pieces share must
        agree."""
        ids = mesh.GetPointData().GetGlobalIds()
        if ranks == 1 or name in whole_outputs:
            return [value_of(i) for i in range(mesh.GetNumberOfPoints())]
        check(ids is not None, "%s: the pieces lost their global ids" % name)
        values = {}
        for i in range(mesh.GetNumberOfPoints()):
            gid = int(ids.GetTuple1(i))
            check(values.setdefault(gid, value_of(i)) == value_of(i),
                  "%s: two pieces disagree on point %d" % (name, gid))
        check(sorted(values) == list(range(len(values))), "%s: global ids missing" % name)
        if mesh.GetNumberOfPoints() > len(values):
            spread_outputs.append(name)
        return [values[gid] for gid in range(len(values))]

    def points_of(proxy, port=0, name="output"):
        mesh = servermanager.Fetch(proxy, idx=port)
        return by_global_id(mesh, lambda i: repr(mesh.GetPoint(i)), name)

    def values_of(proxy, array_name, name):
        mesh = servermanager.Fetch(proxy)
        array = mesh.GetPointData().GetArray(array_name)
        return by_global_id(mesh, lambda i: array.GetValue(i), name)

    def fields_of(proxy, port=0):
        fields = servermanager.Fetch(proxy, idx=port).GetFieldData()
        values = {}
        for i in range(fields.GetNumberOfArrays()):
            array = fields.GetAbstractArray(i)
            values[array.GetName()] = [array.GetVariantValue(j).ToString()
                                       for j in range(array.GetNumberOfValues())]
        return values

    reader = pvs.OFFMeshReader(FileName=mesh_path)
    source = spread(reader)
    if ranks > 1:
        source.UpdatePipeline()
        pieces = source.GetDataInformation().GetNumberOfPoints()
        check(pieces > reader.GetDataInformation().GetNumberOfPoints(),
              "the mesh was not spread over the ranks (%d points)" % pieces)
    patches = pvs.WatermarkPatches(Input=source, PatchSize=1000)
    # ParaView's Clean, piece invariant by default, gives every rank a copy of the whole mesh:
    # that is the mesh, not pieces of it.
    cleaned = pvs.WatermarkPatches(Input=pvs.Clean(Input=reader), PatchSize=1000)
    embed = pvs.SpectralWatermarkEmbed(Input=patches, Key="mpi key",
                                                   Message="0xc0ffee", ChipRate=3,
                                                   Strength=0.002)
    noisy = pvs.MeshNoise(Input=pvs.OutputPort(embed, 0), Amplitude=0.001, Seed=3)
    # The noisy mesh comes back in the published mesh's pieces, with its global ids (the serial
    # order); new ids for those pieces would number them by rank instead.
    suspect = spread(noisy, with_new_ids=False)
    aligned = pvs.MeshAlignPowell(Suspect=suspect, Reference=pvs.OutputPort(embed, 1))
    resampled = pvs.ConnectivityResample(Suspect=aligned, Reference=pvs.OutputPort(embed, 1))
    extract = pvs.SpectralWatermarkExtract(Reference=pvs.OutputPort(embed, 1), Suspect=resampled,
                                       Key="mpi key", ExpectedMessage="0xc0ffee")
    extract.UpdatePipeline()
    # Composite data: per block on one rank; refused on several, where ranks holding different
    # blocks would wait on each other; and the same filter on the merged surface runs again.
    blocks = pvs.GroupDatasets(Input=[reader])
    per_block = pvs.WatermarkPatches(Input=blocks, PatchSize=1000)
    per_block.UpdatePipeline()
    blocks_points = per_block.GetDataInformation().GetNumberOfPoints()
    check(blocks_points == (0 if ranks > 1 else reader.GetDataInformation().GetNumberOfPoints()),
          "patches of a multiblock input on %d ranks: %d points" % (ranks, blocks_points))
    per_block.Input = pvs.ExtractSurface(Input=pvs.MergeBlocks(Input=blocks))
    per_block.UpdatePipeline()
    check(per_block.GetDataInformation().GetNumberOfPoints() > 0, "the merged blocks failed")
    result = {
        "ranks": ranks,
        "patch ids": values_of(patches, "PatchId", "patches"),
        "cleaned patch ids": values_of(cleaned, "PatchId", "cleaned patches"),
        "published": points_of(embed, 0, "published"),
        "reference": points_of(embed, 1, "reference"),
        "reference fields": fields_of(embed, 1),
        "aligned": points_of(aligned, name="aligned"),
        "resampled": points_of(resampled, name="resampled"),
        "residual": values_of(extract, "WatermarkResidual", "residual"),
        "extraction fields": fields_of(extract),
    }
    # Every output that keeps a spread input's points goes back to the ranks in pieces.
    check(ranks == 1 or sorted(spread_outputs) == sorted(
        ["patches", "published", "reference", "aligned", "resampled", "residual"]),
        "outputs left whole on one rank: %s were spread" % spread_outputs)
    result["spread outputs"] = len(spread_outputs)
    with open(out_path, "w") as out:
        json.dump(result, out)


def driver(pvbatch, mpiexec, plugin, mesh_path):
    """The serial run and the two-rank run, compared."""
    environment = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    with tempfile.TemporaryDirectory(prefix="swm-mpi-") as folder:
        results = []
        for launch in ([], [mpiexec, "-n", "2"]):
            out_path = os.path.join(folder, "ranks%d.json" % (len(launch) and 2 or 1))
            command = launch + [pvbatch, "--force-offscreen-rendering", os.path.abspath(__file__),
                                "--worker", plugin, mesh_path, out_path]
            run = subprocess.run(command, env=environment, timeout=900)
            check(run.returncode == 0, "%s ended with status %d" % (command, run.returncode))
            with open(out_path) as results_file:
                results.append(json.load(results_file))
    serial, spread = results
    check(serial["ranks"] == 1 and spread["ranks"] == 2, (serial["ranks"], spread["ranks"]))
    check(serial["extraction fields"]["BitErrors"] == ["0"], serial["extraction fields"])
    for part in serial:
        if part not in ("ranks", "spread outputs"):
            check(spread[part] == serial[part],
                  "the two-rank run's %s differs from the serial run's" % part)
    print("2 ranks, mesh and suspect redistributed: the serial run's patches, published mesh, "
          "reference, alignment, resampling and extraction, bit for bit (%d points, BitErrors %s),"
          " %d outputs back in the input's pieces"
          % (len(serial["published"]), serial["extraction fields"]["BitErrors"][0],
             spread["spread outputs"]))


if len(sys.argv) > 1 and sys.argv[1] == "--worker":
    worker(*sys.argv[2:5])
else:
    driver(*sys.argv[1:5])
