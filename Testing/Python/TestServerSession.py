# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
"""A pvpython client drives the whole pipeline on a pvserver (one rank, or several under
mpiexec) with the plugin loaded on the server (remote=True), and gets what the builtin session
gets, bit for bit: the published mesh, the reference and the extraction's field data. With
several ranks, a mesh that RedistributeDataSet spread over them without global point ids is
refused with an error, not watermarked piece by piece (TestDistributedPipeline.py runs one with
them).

    pvpython TestServerSession.py PLUGIN DATA_DIR PVSERVER [MPIEXEC]
"""

import os
import socket
import subprocess
import sys
import time

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403


def check(condition, what):
    """An assertion that stays under python -O."""
    if not condition:
        raise AssertionError(what)


plugin, data, pvserver = sys.argv[1], sys.argv[2], sys.argv[3]
mpiexec = sys.argv[4] if len(sys.argv) > 4 else None
ranks = 2 if mpiexec else 1
mesh_path = os.path.join(data, "bunny_libigl_3485v.off")


def points_of(mesh):
    """Every coordinate of a mesh, as the doubles' exact bit patterns."""
    points = mesh.GetPoints()
    return [points.GetPoint(i) for i in range(mesh.GetNumberOfPoints())]


def field_values(mesh):
    """The field data's one-value arrays, by name, as strings of their exact values."""
    values = {}
    fields = mesh.GetFieldData()
    for i in range(fields.GetNumberOfArrays()):
        array = fields.GetAbstractArray(i)
        values[array.GetName()] = [array.GetVariantValue(j).ToString()
                                   for j in range(array.GetNumberOfValues())]
    return values


def run_pipeline():
    """Patches, embed, an attack and extraction, on the active connection."""
    reader = OFFMeshReader(FileName=mesh_path)
    patches = WatermarkPatches(Input=reader, PatchSize=1000)
    embed = SpectralWatermarkEmbed(Input=patches, Key="server key", Message="0xc0ffee",
                                   ChipRate=3, Strength=0.002)
    attack = MeshNoise(Input=OutputPort(embed, 0), Amplitude=0.001, Seed=4)
    extract = SpectralWatermarkExtract(Reference=OutputPort(embed, 1),
                                       Suspect=OutputPort(attack, 0),
                                       Key="server key", ExpectedMessage="0xc0ffee")
    extract.UpdatePipeline()
    published = servermanager.Fetch(embed, idx=0)
    reference = servermanager.Fetch(embed, idx=1)
    result = servermanager.Fetch(extract)
    return {
        "published": points_of(published),
        "reference": points_of(reference),
        "reference fields": field_values(reference),
        "extraction fields": field_values(result),
    }


def free_port():
    """A TCP port nobody listens on now."""
    with socket.socket() as probe:
        probe.bind(("localhost", 0))
        return probe.getsockname()[1]


def start_server(port):
    """pvserver on `port`, once it accepts connections."""
    command = [pvserver, "--force-offscreen-rendering", "--server-port=%d" % port]
    if mpiexec:
        command = [mpiexec, "-n", str(ranks)] + command
    # pvpython is an MPI process itself: its MPI variables would make mpiexec's ranks join it.
    environment = {name: value for name, value in os.environ.items()
                   if not name.startswith(("OMPI_", "PMIX_", "PMI_"))}
    environment.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    server = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              text=True, env=environment)
    deadline = time.time() + 120
    said = []
    for line in server.stdout:
        said.append(line)
        if "Accepting connection" in line:
            return server
        check(time.time() < deadline, "pvserver did not start")
    raise AssertionError("pvserver ended with status %d before it accepted a connection:\n%s"
                         % (server.wait(), "".join(said)))


# The builtin session first: what the server must reproduce.
LoadPlugin(plugin, remote=False, ns=globals())
expected = run_pipeline()
check(expected["extraction fields"]["BitErrors"] == ["0"], expected["extraction fields"])
check(expected["extraction fields"]["Verified"] == ["1"], expected["extraction fields"])
Disconnect()

port = free_port()
server = start_server(port)
try:
    Connect("localhost", port)
    check(servermanager.ActiveConnection.IsRemote(), "the session is not remote")
    LoadPlugin(plugin, remote=True, ns=globals())
    got = run_pipeline()
    for part in expected:
        check(got[part] == expected[part],
              "the server's %s differs from the builtin session's" % part)
    print("pvserver with %d rank(s): the same published mesh, reference and extraction, bit for "
          "bit (%d points, BitErrors %s)" % (ranks, len(got["published"]),
                                             got["extraction fields"]["BitErrors"][0]))

    if ranks > 1:
        # Spread over the ranks without global point ids, the mesh is refused: an error and
        # empty outputs on every rank, and no rank waits for another.
        spread = ExtractSurface(Input=RedistributeDataSet(Input=OFFMeshReader(FileName=mesh_path)))
        spread.UpdatePipeline()
        check(spread.GetDataInformation().GetNumberOfPoints() > len(expected["published"]),
              "RedistributeDataSet did not spread the mesh over the ranks")
        refused = WatermarkPatches(Input=spread, PatchSize=1000)
        refused.UpdatePipeline()
        check(refused.GetDataInformation().GetNumberOfPoints() == 0,
              "a mesh spread over the ranks was not refused")
        print("a mesh spread over %d ranks is refused" % ranks)
    Disconnect()
finally:
    # pvserver would wait for the client's process to end; the test is over, so it is stopped.
    server.terminate()
    try:
        server.wait(timeout=30)
    except subprocess.TimeoutExpired:
        server.kill()
        server.wait()
