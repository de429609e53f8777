# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
"""The plugin loads in pvpython and its proxies run: the OFF reader, Watermark Patches,
Spectral Watermark Embed, the extraction's three, and Watermark Carrier with its transfer."""

import os
import sys

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkCommonMath import vtkMatrix4x4
from vtkmodules.vtkCommonTransforms import vtkTransform


def check(condition, what):
    """An assertion that stays under python -O."""
    if not condition:
        raise AssertionError(what)

plugin, data = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())

# The reader is registered for .off files, so OpenDataFile picks it.
elephant = OpenDataFile(os.path.join(data, "elephant_cgal_2775v.off"))
check(elephant.GetXMLName() == "OFFMeshReader", elephant.GetXMLName())
elephant.UpdatePipeline()
info = elephant.GetDataInformation()
check(info.GetNumberOfPoints() == 2775, info.GetNumberOfPoints())

bunny = OFFMeshReader(FileName=os.path.join(data, "bunny_libigl_3485v.off"))
patches = WatermarkPatches(Input=bunny)
patches.PatchSize = 300
patches.SeedIds = [10, 2000]
patches.UpdatePipeline()
mesh = servermanager.Fetch(patches)
centers = mesh.GetFieldData().GetArray("PatchCenterIds")
check(centers is not None, 'centers is not None')
check(centers.GetNumberOfTuples() >= 8, centers.GetNumberOfTuples())
check(centers.GetValue(0) == 10, centers.GetValue(0))
# The patches partition the bunny, so no vertex is outside them (-1).
check(patches.PointData["PatchId"].GetRange() == (0.0, centers.GetNumberOfTuples() - 1.0), 'patches.PointData["PatchId"].GetRange() == (0.0, centers.GetNumberOfTuples() - 1.0)')
print(centers.GetNumberOfTuples(), "patches through the ParaView proxy")

# Spectral Watermark Embed, with both output ports.
embed = SpectralWatermarkEmbed(Input=patches)
embed.Key = "pvpython key"
embed.Message = "0xc0ffee"
embed.ChipRate = 3
embed.Strength = 0.002
embed.UpdatePipeline()
watermarked = servermanager.Fetch(embed, idx=0)
reference = servermanager.Fetch(embed, idx=1)
check(watermarked.GetNumberOfPoints() == 3485, 'watermarked.GetNumberOfPoints() == 3485')
check(watermarked.GetPointData().GetArray("PatchId") is None, "the published mesh leaks PatchId")
check(watermarked.GetFieldData().GetArray("PatchCenterIds") is None, 'watermarked.GetFieldData().GetArray("PatchCenterIds") is None')
check(reference.GetFieldData().GetArray("WatermarkMessageLength").GetValue(0) == 24, 'reference.GetFieldData().GetArray("WatermarkMessageLength").GetValue(0) == 24')
moved = sum(1 for i in range(3485) if watermarked.GetPoint(i) != reference.GetPoint(i))
check(moved == 3485, moved)  # every vertex is in a patch, and every patch vertex moves
print("Spectral Watermark Embed moved", moved, "vertices; reference has",
      reference.GetFieldData().GetNumberOfArrays(), "field arrays")

# The paper's method through the proxies: both seeds become patch centres (here two of the
# default layout's, one spacing apart), the reference records the method, and extraction
# follows it; naming ours fails.
seeds = [centers.GetValue(0), centers.GetValue(1)]
paper_patches = WatermarkPatches(Input=bunny, PatchSize=300, SeedIds=seeds, Method="Ohbuchi2002")
paper_embed = SpectralWatermarkEmbed(Input=paper_patches, Key="pvpython key",
                                     Message="0xc0ffee", ChipRate=3, Strength=0.002,
                                     Method="Ohbuchi2002")
paper_embed.UpdatePipeline()
paper_reference = servermanager.Fetch(paper_embed, idx=1)
paper_centers = paper_reference.GetFieldData().GetArray("PatchCenterIds")
check([paper_centers.GetValue(0), paper_centers.GetValue(1)] == seeds,
      "the paper's seeds are the first two centres")
check(paper_reference.GetFieldData().GetArray("WatermarkMethod").GetValue(0) == 1,
      "the reference records the paper's method")
paper_extract = SpectralWatermarkExtract(Reference=OutputPort(paper_embed, 1),
                                         Suspect=OutputPort(paper_embed, 0),
                                         Key="pvpython key", ExpectedMessage="0xc0ffee")
paper_extract.UpdatePipeline()
paper_fields = servermanager.Fetch(paper_extract, idx=0).GetFieldData()
check(paper_fields.GetArray("BitErrors").GetValue(0) == 0, "the paper's method lost bits")
check(paper_extract.Method == "From Reference", paper_extract.Method)
paper_extract.Method = "SpectralWatermark"
paper_extract.UpdatePipeline()
check(servermanager.Fetch(paper_extract, idx=0).GetFieldData().GetArray("BitErrors") is None,
      "a reference of the paper's method was read with ours")
# One choice of the paper alone, through the PaperChoices properties.
mixed_embed = SpectralWatermarkEmbed(Input=paper_patches,
                                     Key="pvpython key", Message="0xc0ffee", ChipRate=3,
                                     Strength=0.002, PaperChoices="synthesis-window")
mixed_embed.UpdatePipeline()
mixed_fields = servermanager.Fetch(mixed_embed, idx=1).GetFieldData()
check(mixed_fields.GetArray("WatermarkFormatVersion").GetValue(0) == 5, "version 5")
mixed_extract = SpectralWatermarkExtract(Reference=OutputPort(mixed_embed, 1),
                                         Suspect=OutputPort(mixed_embed, 0), Key="pvpython key",
                                         ExpectedMessage="0xc0ffee", PaperChoices="patch-weights")
mixed_extract.UpdatePipeline()
check(servermanager.Fetch(mixed_extract, idx=0).GetFieldData().GetArray("BitErrors").GetValue(0)
      == 0, "a paper choice lost bits")
for proxy in (mixed_extract, mixed_embed):
    Delete(proxy)
print("the paper's method works through the proxies")
for proxy in (paper_extract, paper_embed, paper_patches):
    Delete(proxy)  # they hold the key, which the saved state below must not

# An attack from Watermarking/Attacks, then Spectral Watermark Extract with named inputs.
noisy = MeshNoise(Input=OutputPort(embed, 0))
noisy.Amplitude = 0.002
noisy.Seed = 7
extract = SpectralWatermarkExtract(Reference=OutputPort(embed, 1), Suspect=noisy)
extract.Key = "pvpython key"
extract.ExpectedMessage = "0xc0ffee"
extract.UpdatePipeline()
suspect = servermanager.Fetch(extract, idx=0)
fields = suspect.GetFieldData()
check(fields.GetAbstractArray("Message").GetValue(0) == "0xc0ffee", fields.GetAbstractArray("Message").GetValue(0))
check(fields.GetArray("Detected").GetValue(0) == 1, 'fields.GetArray("Detected").GetValue(0) == 1')
check(fields.GetArray("BitErrors").GetValue(0) == 0, 'fields.GetArray("BitErrors").GetValue(0) == 0')
check(fields.GetArray("Verified").GetValue(0) == 1, 'fields.GetArray("Verified").GetValue(0) == 1')
check(extract.ListSize == 16, extract.ListSize)
check(fields.GetArray("ListRank").GetValue(0) == 0, 'fields.GetArray("ListRank").GetValue(0) == 0')
check(suspect.GetPointData().GetArray("WatermarkResidual") is not None, 'suspect.GetPointData().GetArray("WatermarkResidual") is not None')
bits = servermanager.Fetch(extract, idx=1)
# A row per payload bit: the 24 of the message, then the 16 of its checksum.
check(bits.IsA("vtkTable") and bits.GetNumberOfRows() == 24 + 16, bits.GetNumberOfRows())
check(bits.GetColumnByName("Confidence") is not None, 'bits.GetColumnByName("Confidence") is not None')
extract.Key = "wrong key"
extract.UpdatePipeline()
check(servermanager.Fetch(extract, idx=0).GetFieldData().GetArray("Detected").GetValue(0) == 0, 'servermanager.Fetch(extract, idx=0).GetFieldData().GetArray("Detected").GetValue(0) == 0')
print("Spectral Watermark Extract read 0xc0ffee through noise; a wrong key is not detected")

# Mesh Align Powell and Connectivity Resample after a similarity transform.
moved = MeshSimilarityTransform(Input=OutputPort(embed, 0))
moved.Seed = 4
moved.UpdatePipeline()
attack_matrix = servermanager.Fetch(moved).GetFieldData().GetArray("AttackMatrix")
# The paper's manual mode, CoarseMode Initial: a start near the answer (the attack undone, then
# a turn of 2 degrees) converges; a start far from it (the identity, against a random rotation)
# is the fine step's start, not silently replaced by the moments' coarse step, so it fails.
undo = vtkMatrix4x4()
undo.DeepCopy([attack_matrix.GetValue(k) for k in range(16)])
undo.Invert()
nudge = vtkTransform()
nudge.RotateZ(2.0)
near = vtkMatrix4x4()
vtkMatrix4x4.Multiply4x4(nudge.GetMatrix(), undo, near)
started = MeshAlignPowell(Suspect=moved, Reference=OutputPort(embed, 1))
started.CoarseMode = "Initial"
for start, converges in (([near.GetElement(r, c) for r in range(4) for c in range(4)], True),
                         ([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], False)):
    started.InitialTransform = start
    started.UpdatePipeline()
    error = servermanager.Fetch(started).GetFieldData().GetArray("AlignmentError").GetValue(0)
    check((error < 1e-3) == converges,
          "an Initial start %s the answer ended at alignment error %g"
          % ("near" if converges else "far from", error))
print("CoarseMode Initial converges from a start near the answer and keeps a far one")
aligned = MeshAlignPowell(Suspect=moved, Reference=OutputPort(embed, 1))
aligned.AlignPerPatch = 1
resampled = ConnectivityResample(Reference=OutputPort(embed, 1), Suspect=aligned)
extract2 = SpectralWatermarkExtract(Reference=OutputPort(embed, 1), Suspect=resampled)
extract2.Key = "pvpython key"
extract2.ExpectedMessage = "0xc0ffee"
extract2.UpdatePipeline()
fields = servermanager.Fetch(extract2, idx=0).GetFieldData()
check(fields.GetArray("BitErrors").GetValue(0) == 0, 'fields.GetArray("BitErrors").GetValue(0) == 0')
alignment = servermanager.Fetch(aligned).GetFieldData()
check(alignment.GetArray("PatchAlignmentMatrices").GetNumberOfTuples() == 16 * centers.GetNumberOfTuples(), 'alignment.GetArray("PatchAlignmentMatrices").GetNumberOfTuples() == 16 * centers.GetNumberOfTuples()')
print("Mesh Align Powell and Connectivity Resample recover the message after a similarity transform")

# The newer attacks and Mesh Distortion on the watermarked bunny.
sinc = MeshWindowedSincSmoothing(Input=OutputPort(embed, 0))
sinc.PassBand = 0.1
sinc.UpdatePipeline()
check(sinc.GetDataInformation().GetNumberOfPoints() == 3485, 'sinc.GetDataInformation().GetNumberOfPoints() == 3485')
remeshed = MeshImplicitRemeshing(Input=OutputPort(embed, 0))
remeshed.RemeshVertexRatio = 0.5
remeshed.UpdatePipeline()
count = remeshed.GetDataInformation().GetNumberOfPoints()
check(0.4 * 3485 < count < 0.6 * 3485, count)
distortion = MeshDistortion(Reference=OutputPort(embed, 1), Distorted=OutputPort(embed, 0))
distortion.UpdatePipeline()
measured = servermanager.Fetch(distortion, idx=0)
mrms = measured.GetFieldData().GetArray("MRMS").GetValue(0)
msdm2 = measured.GetFieldData().GetArray("MSDM2").GetValue(0)
check(0 < mrms < 0.001, mrms)
check(0 < msdm2 < 1, msdm2)
check(measured.GetPointData().GetScalars().GetName() == "MSDM2", 'measured.GetPointData().GetScalars().GetName() == "MSDM2"')
metrics = servermanager.Fetch(distortion, idx=1)
check(metrics.IsA("vtkTable") and metrics.GetColumnByName("Metric") is not None, 'metrics.IsA("vtkTable") and metrics.GetColumnByName("Metric") is not None')
print("Mesh Distortion: MRMS %.5f%% of the diagonal, MSDM2 %.4f; remeshing gave %d vertices"
      % (100 * mrms, msdm2, count))

# The bit table opens in a spreadsheet, and the suspect is coloured by its residual.
controller = servermanager.vtkSMParaViewPipelineControllerWithRendering()
check(controller.GetPreferredViewType(extract2.SMProxy, 1) == "SpreadSheetView", 'controller.GetPreferredViewType(extract2.SMProxy, 1) == "SpreadSheetView"')
check(controller.GetPreferredViewType(distortion.SMProxy, 1) == "SpreadSheetView", 'controller.GetPreferredViewType(distortion.SMProxy, 1) == "SpreadSheetView"')
view = CreateRenderView()
display = Show(OutputPort(extract2, 0), view)
check(list(display.ColorArrayName) == ["POINTS", "WatermarkResidual"], display.ColorArrayName)
print("the bit table's view is a spreadsheet; the suspect is coloured by WatermarkResidual")

# A key file keeps the key out of the Python trace and of a saved state.
import tempfile  # noqa: E402

folder = tempfile.mkdtemp(prefix="swm-pv-")
key_file = os.path.join(folder, "watermark.key")
with open(key_file, "w") as f:
    f.write("pvpython key\n")
from paraview import smtrace  # noqa: E402

smtrace.start_trace()
from_file = SpectralWatermarkExtract(Reference=OutputPort(embed, 1), Suspect=resampled)
from_file.KeyFile = key_file
from_file.ExpectedMessage = "0xc0ffee"
from_file.UpdatePipeline()
trace = smtrace.stop_trace()
fields = servermanager.Fetch(from_file, idx=0).GetFieldData()
check(fields.GetArray("BitErrors").GetValue(0) == 0, 'fields.GetArray("BitErrors").GetValue(0) == 0')
state = os.path.join(folder, "state.pvsm")
# Every proxy that still holds the key in its Key field moves to the file.
Delete(extract)
Delete(extract2)
embed.Key = ""
embed.KeyFile = key_file
SaveState(state)
with open(state) as f:
    saved = f.read()
check("KeyFile" in trace and "pvpython key" not in trace, trace)
check(key_file in saved and "pvpython key" not in saved, 'key_file in saved and "pvpython key" not in saved')
from_file.KeyFile = os.path.join(folder, "absent.key")
try:
    from_file.UpdatePipeline()
except RuntimeError:
    pass
check(servermanager.Fetch(from_file, idx=0).GetNumberOfPoints() == 0, 'servermanager.Fetch(from_file, idx=0).GetNumberOfPoints() == 0')
print("with a key file, neither the trace nor the saved state holds the key")

# Watermark Carrier and Watermark Carrier Transfer: the bunny watermarked through a carrier of
# about 1,000 vertices, which the reference is; the published bunny keeps its 3,485 vertices,
# and aligned and resampled onto the carrier it reads without an error.
carrier = WatermarkCarrier(Input=bunny, TargetNumberOfPoints=1000)
carrier_embed = SpectralWatermarkEmbed(Input=WatermarkPatches(Input=carrier), Key="carrier key",
                                       Message="0xc0ffee", TargetMRMS=0.0005)
published = WatermarkCarrierTransfer(Mesh=bunny, Carrier=OutputPort(carrier_embed, 1),
                                     WatermarkedCarrier=OutputPort(carrier_embed, 0))
published.UpdatePipeline()
carrier_reference = servermanager.Fetch(carrier_embed, idx=1)
carrier_points = carrier_reference.GetNumberOfPoints()
check(950 <= carrier_points <= 1050, carrier_points)
check(carrier_reference.GetFieldData().GetArray("WatermarkCarrierOf").GetValue(0) == 3485,
      "WatermarkCarrierOf")
published_mesh = servermanager.Fetch(published)
original_mesh = servermanager.Fetch(bunny)
check(published_mesh.GetNumberOfPoints() == 3485, published_mesh.GetNumberOfPoints())
moved = sum(1 for i in range(3485) if published_mesh.GetPoint(i) != original_mesh.GetPoint(i))
check(moved == 3485, moved)
carried = SpectralWatermarkExtract(
    Reference=OutputPort(carrier_embed, 1), Key="carrier key", ExpectedMessage="0xc0ffee",
    Suspect=ConnectivityResample(Reference=OutputPort(carrier_embed, 1),
                                 Suspect=MeshAlignPowell(Suspect=published,
                                                         Reference=OutputPort(carrier_embed, 1))))
carried.UpdatePipeline()
fields = servermanager.Fetch(carried, idx=0).GetFieldData()
check(fields.GetArray("BitErrors").GetValue(0) == 0, fields.GetArray("BitErrors").GetValue(0))
check(fields.GetArray("Verified").GetValue(0) == 1, "the carried message is not verified")
print("Watermark Carrier:", carrier_points, "vertices carry the bunny's watermark")
