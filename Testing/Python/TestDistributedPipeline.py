# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
"""The whole pipeline in pvbatch on two MPI ranks, with the mesh and the suspect spread over them
by RedistributeDataSet (after Generate Global Ids), gives the serial run's results bit for bit:
patches, embed, noise, alignment, resampling and extraction.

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

    def spread(source):
        """The source over every rank, as RedistributeDataSet leaves it, with global ids."""
        if ranks == 1:
            return source
        return pvs.ExtractSurface(Input=pvs.RedistributeDataSet(Input=global_ids(Input=source)))

    def points_of(proxy, port=0):
        mesh = servermanager.Fetch(proxy, idx=port)
        return [repr(mesh.GetPoint(i)) for i in range(mesh.GetNumberOfPoints())]

    def values_of(array):
        return [array.GetValue(i) for i in range(array.GetNumberOfValues())]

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
    embed = pvs.SpectralWatermarkEmbed(Input=patches, Key="mpi key",
                                                   Message="0xc0ffee", ChipRate=3,
                                                   Strength=0.002)
    noisy = pvs.MeshNoise(Input=pvs.OutputPort(embed, 0), Amplitude=0.001, Seed=3)
    suspect = spread(noisy)
    aligned = pvs.MeshAlignPowell(Suspect=suspect, Reference=pvs.OutputPort(embed, 1))
    resampled = pvs.ConnectivityResample(Suspect=aligned, Reference=pvs.OutputPort(embed, 1))
    extract = pvs.SpectralWatermarkExtract(Reference=pvs.OutputPort(embed, 1), Suspect=resampled,
                                       Key="mpi key", ExpectedMessage="0xc0ffee")
    extract.UpdatePipeline()
    result = {
        "ranks": ranks,
        "patch ids": values_of(servermanager.Fetch(patches).GetPointData().GetArray("PatchId")),
        "published": points_of(embed, 0),
        "reference": points_of(embed, 1),
        "reference fields": fields_of(embed, 1),
        "aligned": points_of(aligned),
        "resampled": points_of(resampled),
        "extraction fields": fields_of(extract),
    }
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
        if part != "ranks":
            check(spread[part] == serial[part],
                  "the two-rank run's %s differs from the serial run's" % part)
    print("2 ranks, mesh and suspect redistributed: the serial run's patches, published mesh, "
          "reference, alignment, resampling and extraction, bit for bit (%d points, BitErrors %s)"
          % (len(serial["published"]), serial["extraction fields"]["BitErrors"][0]))


if len(sys.argv) > 1 and sys.argv[1] == "--worker":
    worker(*sys.argv[2:5])
else:
    driver(*sys.argv[1:5])
