# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
"""Watermark one mesh with ParaView's batch engine, on one rank or many.

    mpiexec -n 4 pvbatch examples/pvbatch_embed.py \\
        --plugin build/lib/SpectralWatermark/SpectralWatermark.so \\
        --mesh Data/bunny_closed_34835v.off --key-file my.key --message 0xc0ffee \\
        --published published.vtp --reference reference.vtp

The ranks share the embedding's eigen-solves, one per patch (see the README's "Running on a
cluster"); the files are the same for any number of ranks. The key file is read on the first
rank. Exits non-zero when a filter fails.
"""

import argparse
import sys

from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--plugin", required=True)
parser.add_argument("--mesh", required=True)
parser.add_argument("--key-file", required=True)
parser.add_argument("--message", required=True)
parser.add_argument("--patch-size", type=int, default=0, help="0 chooses from the mesh")
parser.add_argument("--published", required=True, help="the watermarked mesh (.vtp)")
parser.add_argument("--reference", required=True, help="its reference (.vtp); keep it secret")
args = parser.parse_args()

LoadPlugin(args.plugin, remote=False, ns=globals())
mesh = OpenDataFile(args.mesh)
if mesh is None:
    sys.exit("cannot read %s" % args.mesh)
patches = WatermarkPatches(Input=mesh, PatchSize=args.patch_size)
embed = SpectralWatermarkEmbed(Input=patches, KeyFile=args.key_file, Message=args.message)
embed.UpdatePipeline()
if OutputPort(embed, 1).GetDataInformation().GetNumberOfPoints() == 0:
    sys.exit("the embedding failed (its error is above)")
# A mesh read on one rank gives its results on the first rank, where this script runs: its
# filter object holds them whole, field data and all, and VTK's writer saves them from there.
# (A mesh spread over the ranks would give each rank its own piece of them instead.) (ParaView's .vtp writer is
# for one rank only.)
for port, path in ((0, args.published), (1, args.reference)):
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(embed.GetClientSideObject().GetOutputDataObject(port))
    writer.SetFileName(path)
    if not writer.Write():
        sys.exit("cannot write %s" % path)
print("watermarked %s: %s and %s" % (args.mesh, args.published, args.reference))
