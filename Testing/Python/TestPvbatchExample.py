# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
"""examples/pvbatch_embed.py as the README runs it, on one rank and under `MPIEXEC -n 2`: the
two runs write the same published mesh and reference, byte for byte, and the command-line
program reads the message back from them with no bit error.

    python3 TestPvbatchExample.py PVBATCH MPIEXEC PLUGIN CLI EXAMPLE MESH
"""

import hashlib
import json
import os
import subprocess
import sys
import tempfile


def check(condition, what):
    """An assertion that stays under python -O."""
    if not condition:
        raise AssertionError(what)


pvbatch, mpiexec, plugin, cli, example, mesh = sys.argv[1:7]
environment = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
with tempfile.TemporaryDirectory(prefix="swm-pvbatch-example-") as folder:
    key_file = os.path.join(folder, "example.key")
    with open(key_file, "w") as f:
        f.write("pvbatch example key\n")
    digests = []
    for launch in ([], [mpiexec, "-n", "2"]):
        ranks = 2 if launch else 1
        published = os.path.join(folder, "published%d.vtp" % ranks)
        reference = os.path.join(folder, "reference%d.vtp" % ranks)
        run = subprocess.run(launch + [pvbatch, "--force-offscreen-rendering", example,
                                       "--plugin", plugin, "--mesh", mesh, "--key-file", key_file,
                                       "--message", "0xc0ffee", "--patch-size", "1000",
                                       "--published", published, "--reference", reference],
                             env=environment, text=True, capture_output=True, timeout=600)
        check(run.returncode == 0, (ranks, run.stdout, run.stderr))
        digests.append([hashlib.sha256(open(p, "rb").read()).hexdigest()
                        for p in (published, reference)])
        read = subprocess.run([cli, "extract", published, "--reference", reference, "--key-file",
                               key_file, "--expect", "0xc0ffee", "--json"],
                              text=True, capture_output=True, timeout=600)
        check(read.returncode == 0, read.stderr)
        found = json.loads(read.stdout)
        check(found["bit_errors"] == 0 and found["detected"] and found["verified"], found)
    check(digests[0] == digests[1], "the two-rank run wrote other files: %s" % digests)
print("examples/pvbatch_embed.py: the same files on 1 and 2 ranks, read back with 0 bit errors")
