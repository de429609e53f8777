# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
"""The plain-Python functions of the spectralwatermark package, end to end."""

import inspect
import os
import sys
import tempfile

import spectralwatermark as swm


def check(condition, what):
    """An assertion that stays under python -O."""
    if not condition:
        raise AssertionError(what)

# The helpers' defaults are the filters' own, stated once in their headers.
embed_defaults = inspect.signature(swm.embed).parameters
patches, embedder = swm.vtkWatermarkPatchFilter(), swm.vtkSpectralWatermarkEmbed()
for name, value in (("patch_size", patches.GetPatchSize()),
                    ("max_patches", patches.GetMaximumNumberOfPatches()),
                    ("chip_rate", embedder.GetChipRate()), ("strength", embedder.GetStrength()),
                    ("band_start", embedder.GetBandStart()),
                    ("threads", embedder.GetNumberOfThreads()),
                    ("carrier_size", swm.vtkWatermarkCarrier().GetTargetNumberOfPoints()),
                    ("method", ("spectralwatermark", "ohbuchi2002")[embedder.GetMethod()])):
    if embed_defaults[name].default != value:
        raise AssertionError("embed(%s=%r), but the filter's default is %r"
                             % (name, embed_defaults[name].default, value))
if inspect.signature(swm.distortion).parameters["msdm2"].default != \
        bool(swm.vtkMeshDistortion().GetComputeMSDM2()):
    raise AssertionError("distortion(msdm2=...) differs from vtkMeshDistortion's default")

data = sys.argv[1]
bunny = swm.read_mesh(os.path.join(data, "bunny_libigl_3485v.off"))
check(bunny.GetNumberOfPoints() == 3485, 'bunny.GetNumberOfPoints() == 3485')

watermarked, reference = swm.embed(bunny, key="python key", message="0xbadc0ffee",
                                   patch_size=500, chip_rate=3, strength=0.002)
check(watermarked.GetNumberOfPoints() == 3485, 'watermarked.GetNumberOfPoints() == 3485')
check(reference.GetFieldData().GetArray("WatermarkMessageLength").GetValue(0) == 36, 'reference.GetFieldData().GetArray("WatermarkMessageLength").GetValue(0) == 36')

measured = swm.distortion(reference, watermarked)
check(0 < measured["mrms"] < 0.001, measured)
check(measured["hausdorff"] >= measured["mrms"], 'measured["hausdorff"] >= measured["mrms"]')
check(measured["vertex_snr_db"] > 40, measured)
check(0 < measured["msdm2"] < 1, measured)

# Through a chain of attacks, then a wrong key.
attacked = swm.attack(swm.attack(watermarked, "noise", amplitude=0.002, seed=3),
                      "similarity", seed=5)
found = swm.extract(reference, attacked, key="python key", expected="0xbadc0ffee")
check(found["message"] == "0xbadc0ffee", found)
check(found["bit_errors"] == 0 and found["detected"] and found["verified"], found)
channel = found["channel"]
check(0.1 < channel["gain"] < 1 and channel["capacity_bits"] > 36 and channel["eb_n0_db"] > 0,
      channel)
check(found["list_rank"] == 0, found)
alone = swm.extract(reference, attacked, key="python key", list_size=1)
check(alone["message"] == found["message"] and alone["list_rank"] == 0, alone)
# The bound of a list of 16 pays H_16 = 1 + 1/2 + ... + 1/16 for the payloads it could have tried.
harmonic = sum(1 / r for r in range(1, 17))
check(abs(found["false_alarm_probability"] / alone["false_alarm_probability"] / harmonic - 1)
      < 1e-6, (found, alone))
try:
    swm.extract(reference, attacked, key="python key", list_size=0)
    check(False, "list_size=0 was accepted")
except ValueError as error:
    check("list_size" in str(error), error)
wrong = swm.extract(reference, attacked, key="other key")
check("channel" not in wrong, wrong)
check(not wrong["detected"] and not wrong["verified"] and wrong["list_rank"] == -1, wrong)

# A target visibility instead of a strength: met to 0.5%, and the reference records the strength.
targeted, targeted_reference = swm.embed(bunny, key="python key", message="0xbadc0ffee",
                                         target_mrms=0.00019)
mrms = swm.distortion(bunny, targeted, msdm2=False)["mrms"]
check(abs(mrms / 0.00019 - 1) < 0.005, mrms)
check(targeted_reference.GetFieldData().GetArray("WatermarkStrength").GetValue(0) != 0.001,
      "the reference records the strength the target took")
# Through a carrier of about 1,000 vertices: the reference is the carrier, the published mesh
# keeps the bunny's vertices, and it reads back.
carried, carrier = swm.embed(bunny, key="python key", message="0xbadc0ffee", carrier_size=1000,
                             target_mrms=0.0005)
check(carried.GetNumberOfPoints() == 3485, carried.GetNumberOfPoints())
check(950 <= carrier.GetNumberOfPoints() <= 1050, carrier.GetNumberOfPoints())
found = swm.extract(carrier, carried, key="python key", expected="0xbadc0ffee")
check(found["bit_errors"] == 0 and found["verified"], found)
remeshed = swm.attack(watermarked, "simplify", ratio=0.5)
found = swm.extract(reference, remeshed, key="python key", expected="0xbadc0ffee")
check(found["bit_errors"] <= 2, found)
check(swm.distortion(reference, remeshed, msdm2=False)["vertex_snr_db"] is None, 'swm.distortion(reference, remeshed, msdm2=False)["vertex_snr_db"] is None')

# The paper's method: the reference records it, and extraction follows it.
# Two centres of the default layout, one spacing apart, as the paper's two seeds.
default_centers = reference.GetFieldData().GetArray("PatchCenterIds")
seeds = (default_centers.GetValue(0), default_centers.GetValue(1))
paper_marked, paper_reference = swm.embed(bunny, key="python key", message="0xbadc0ffee",
                                          patch_size=500, chip_rate=3, strength=0.002,
                                          method="ohbuchi2002", seeds=seeds)
check(paper_reference.GetFieldData().GetArray("WatermarkMethod").GetValue(0) == 1,
      "the reference records the paper's method")
paper_centers = paper_reference.GetFieldData().GetArray("PatchCenterIds")
check((paper_centers.GetValue(0), paper_centers.GetValue(1)) == seeds,
      "the paper's seeds are the first two centres")
found = swm.extract(paper_reference, swm.attack(paper_marked, "similarity", seed=6),
                    key="python key", expected="0xbadc0ffee")
check(found["bit_errors"] == 0 and found["detected"], found)
try:
    swm.extract(paper_reference, paper_marked, key="python key", method="spectralwatermark")
    raise AssertionError("a reference of the paper's method was read with ours")
except swm.SpectralWatermarkError as error:
    check("read with the method that made it" in str(error), error)

# One choice of the paper at a time: both seeds as centres alone, and the layout's contiguous
# chips with the rest ours; the reference records the layout's (format version 5).
mixed_marked, mixed_reference = swm.embed(bunny, key="python key", message="0xbadc0ffee",
                                          patch_size=500, chip_rate=3, strength=0.002, seeds=seeds,
                                          paper_choices=["seed-direction", "chip-interleaving"])
mixed_fields = mixed_reference.GetFieldData()
check(mixed_fields.GetArray("WatermarkFormatVersion").GetValue(0) == 5, "version 5")
mixed_centers = mixed_fields.GetArray("PatchCenterIds")
check((mixed_centers.GetValue(0), mixed_centers.GetValue(1)) == seeds,
      "seed-direction alone makes the seeds the first two centres")
found = swm.extract(mixed_reference, swm.attack(mixed_marked, "similarity", seed=6),
                    key="python key", expected="0xbadc0ffee", paper_choices="trimmed-squares")
check(found["bit_errors"] == 0 and found["verified"], found)
try:
    swm.extract(reference, watermarked, key="python key", paper_choices="chip-interleaving")
    raise AssertionError("a layout's choice was changed at extraction")
except swm.SpectralWatermarkError as error:
    check("chosen at embedding" in str(error), error)

# Writing refuses to replace a file unless asked.
folder = tempfile.mkdtemp(prefix="swm-python-")
path = os.path.join(folder, "w.ply")
swm.write_mesh(watermarked, path)
try:
    swm.write_mesh(watermarked, path)
    raise AssertionError("an existing file was overwritten")
except swm.SpectralWatermarkError as error:
    check("exists" in str(error), error)
swm.write_mesh(watermarked, path, overwrite=True)

# Errors are exceptions, never empty results.
for call, kind in ((lambda: swm.read_mesh(os.path.join(folder, "missing.ply")),
                    swm.SpectralWatermarkError),
                   (lambda: swm.attack(bunny, "melt"), ValueError),
                   (lambda: swm.attack(bunny, "noise", loudness=3), ValueError),
                   (lambda: swm.embed(bunny, key="", message="0x1"), swm.SpectralWatermarkError),
                   (lambda: swm.embed(bunny, key="k", message="0x1", method="ohbuchi"),
                    swm.SpectralWatermarkError),
                   (lambda: swm.attack("not a mesh", "noise"), TypeError)):
    try:
        call()
        raise AssertionError("no error from a bad call")
    except kind:
        pass

# Attacks by the attack table's names and ranges, as on the command line.
gaussian = swm.attack(watermarked, "noise", amplitude=0.002, distribution="gaussian", seed=4)
if swm.distortion(watermarked, gaussian, msdm2=False)["mrms"] <= 0:
    raise AssertionError("the Gaussian noise moved nothing")
moved = swm.attack(bunny, "similarity", min_scale=1, max_scale=1, translation=0.25, seed=2)
if moved.GetNumberOfPoints() != bunny.GetNumberOfPoints():
    raise AssertionError("a similarity changed the vertex count")
for call, reason in ((lambda: swm.attack(bunny, "noise", ratio=0.5),
                      "its parameters are amplitude, distribution and seed"),
                     (lambda: swm.attack(bunny, "simplify", ratio=1.5),
                      "must be between 0 and 0.999"),
                     (lambda: swm.attack(bunny, "noise", distribution="pink"),
                      "is uniform or gaussian"),
                     (lambda: swm.attack(bunny, "smooth", iterations=2.5), "whole number")):
    try:
        call()
        raise AssertionError("no error for a bad attack parameter: " + reason)
    except ValueError as error:
        if reason not in str(error):
            raise AssertionError("%r does not say %r" % (str(error), reason))
if "--type remesh" not in swm.attack.__doc__:
    raise AssertionError("attack's docstring lacks the attack table")
# Errors carry VTK's message, not its file, line and object address.
try:
    swm.read_mesh(os.path.join(folder, "missing.ply"))
except swm.SpectralWatermarkError as error:
    if "ERROR: In" in str(error) or " (0x" in str(error) or "no such file" not in str(error):
        raise AssertionError("an undecorated message was expected: %s" % error)
print("read, embed, attack, extract, distortion and write work from Python")

# In pvpython, ParaView sources work where meshes do.
try:
    from paraview import simple
except ImportError:
    simple = None
if simple is not None:
    source = simple.OpenDataFile(path)  # the watermarked bunny written above, as a proxy
    found = swm.extract(reference, source, key="python key", expected="0xbadc0ffee",
                        align=False)
    check(found["bit_errors"] == 0 and found["detected"], found)
    check(swm.distortion(bunny, source, msdm2=False)["mrms"] > 0, 'swm.distortion(bunny, source, msdm2=False)["mrms"] > 0')
    print("ParaView sources are accepted")
