# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
"""Plain-Python entry points for the usual jobs: read, embed, extract, attack and measure.

Each function takes vtkPolyData or, in pvpython, ParaView sources (their output is fetched),
runs the module's VTK filters and returns VTK data objects or dictionaries, and
raises ``SpectralWatermarkError`` with VTK's message when a filter fails, so that a script
never carries on with an empty result::

    import spectralwatermark as swm
    mesh = swm.read_mesh("bunny.ply")
    watermarked, reference = swm.embed(mesh, key="secret", message="0xdeadbeef")
    attacked = swm.attack(watermarked, "noise", amplitude=0.003)
    print(swm.extract(reference, attacked, key="secret")["message"])
    print(swm.distortion(mesh, watermarked))
"""

import warnings

from .SpectralWatermarkCommon import vtkMessageCollector
from .SpectralWatermarkFilters import (
    vtkConnectivityResample,
    vtkMeshAlignPowell,
    vtkMeshAttack,
    vtkMeshDistortion,
    vtkSpectralWatermarkEmbed,
    vtkSpectralWatermarkExtract,
    vtkWatermarkCarrier,
    vtkWatermarkCarrierTransfer,
    vtkWatermarkPatchFilter,
)
from .SpectralWatermarkIO import vtkMeshFileReader, vtkMeshFileWriter


class SpectralWatermarkError(RuntimeError):
    """A filter of the pipeline reported an error."""


def _local(filter_class):
    """A filter of this package that works in this process alone. Under `mpiexec pvbatch` only
    the first rank runs the script, so a filter that gathered over the ranks (their default
    Controller) would wait for ranks that never call it."""
    filt = filter_class()
    filt.SetController(None)
    return filt


def _run(algorithm):
    """Update `algorithm` and everything upstream; VTK's errors become a SpectralWatermarkError
    and its warnings Python warnings, both with VTK's own text, as the command line prints it."""
    messages = vtkMessageCollector()
    succeeded = messages.Update(algorithm)
    for warning in filter(None, messages.GetWarnings().split("\n")):
        warnings.warn(warning, stacklevel=3)
    if not succeeded:
        raise SpectralWatermarkError("%s failed: %s" % (algorithm.GetClassName(),
                                                         messages.GetErrors()))
    return algorithm


def _polydata(mesh):
    """The vtkPolyData behind `mesh`: itself, or the output of a ParaView proxy (fetched to the
    client), so that pvpython scripts can pass their pipeline objects."""
    if hasattr(mesh, "SMProxy"):
        from paraview import servermanager
        mesh.UpdatePipeline()
        mesh = servermanager.Fetch(mesh)
    if mesh is None or not hasattr(mesh, "IsA") or not mesh.IsA("vtkPolyData"):
        raise TypeError("expected a vtkPolyData or a ParaView source of one, got %r" % (mesh,))
    return mesh


def _field(data, name):
    array = data.GetFieldData().GetAbstractArray(name)
    if array is None:
        return None
    if array.IsA("vtkStringArray"):
        return array.GetValue(0)
    return array.GetTuple1(0)


def read_mesh(path):
    """Read a .ply, .obj, .stl, .off, .vtp or .vtk mesh."""
    reader = vtkMeshFileReader()
    reader.SetFileName(str(path))
    _run(reader)
    return reader.GetOutput()


def write_mesh(mesh, path, overwrite=False):
    """Write a mesh by extension; an existing file is replaced only with `overwrite`."""
    writer = vtkMeshFileWriter()
    writer.SetFileName(str(path))
    writer.SetOverwrite(bool(overwrite))
    writer.SetInputData(_polydata(mesh))
    _run(writer)


# The filters' Method values by name (see swm::Method); None follows the reference.
_METHODS = {"spectralwatermark": 0, "ohbuchi2002": 1}


def _method(name, from_reference=False):
    if name is None and from_reference:
        return -1
    if str(name).lower() not in _METHODS:
        raise SpectralWatermarkError(
            "unknown method %r: the methods are %s" % (name, ", ".join(sorted(_METHODS))))
    return _METHODS[str(name).lower()]


def _paper_choices(choices):
    """The filters' PaperChoices: departure names separated by commas; the filters check them."""
    if choices is None:
        return ""
    if isinstance(choices, str):
        return choices
    return ",".join(str(c) for c in choices)


# The embed filter's ChannelCode values by name (see swm::ChannelCode).
_CODES = {"repetition": 0, "convolutional": 1}


def embed(mesh, key, message, patch_size=0, max_patches=0, chip_rate=0, strength=0.001,
          band_start=1, threads=0, method="spectralwatermark", seeds=None, target_mrms=None,
          code=None, paper_choices=None, carrier_size=50000):
    """Watermark `mesh`; returns (watermarked, reference). Keep the reference and the key.

    A mesh of more than twice carrier_size vertices is watermarked through a carrier of about
    that many, a simplification lying on it, which the
    reference then is (see the README's "Large meshes"); carrier_size=0 watermarks every mesh
    itself.

    target_mrms, a fraction of the bounding-box diagonal (0.00019 is the benchmark's geometric
    protocol), embeds at that visibility instead of at `strength`; the reference records the
    strength it took. patch_size=0 and chip_rate=0 choose the patches and the chip rate from the
    mesh.

    method="ohbuchi2002" follows the paper as written (see the README's "The paper's method");
    with `seeds`, two vertex ids, both are then the first two patch centres.

    code, "repetition" or "convolutional", is how the payload becomes the bits the chips carry;
    None keeps the filter's default. The reference records it.

    paper_choices, a list of departure names (or one string of them separated by commas, see the
    README's table of departures), follows the paper in those choices only; the reference
    records the layout's.
    """
    if code is not None and str(code).lower() not in _CODES:
        raise SpectralWatermarkError(
            "unknown code %r: the codes are %s" % (code, ", ".join(sorted(_CODES))))
    mesh = _polydata(mesh)
    carrier = _local(vtkWatermarkCarrier)
    carrier.SetInputData(mesh)
    carrier.SetTargetNumberOfPoints(carrier_size)
    carrier.SetNumberOfThreads(threads)
    patches = _local(vtkWatermarkPatchFilter)
    patches.SetInputConnection(carrier.GetOutputPort())
    patches.SetPatchSize(patch_size)
    patches.SetMaximumNumberOfPatches(max_patches)
    patches.SetMethod(_method(method))
    patches.SetPaperChoices(_paper_choices(paper_choices))
    patches.SetNumberOfThreads(threads)
    if seeds is not None:
        patches.SetSeedIds(*seeds)
    filt = _local(vtkSpectralWatermarkEmbed)
    filt.SetInputConnection(patches.GetOutputPort())
    filt.SetKey(key)
    filt.SetMessage(message)
    filt.SetChipRate(chip_rate)
    filt.SetStrength(strength)
    if target_mrms is not None:
        filt.SetTargetMRMS(target_mrms)
    filt.SetBandStart(band_start)
    filt.SetMethod(_method(method))
    filt.SetPaperChoices(_paper_choices(paper_choices))
    if code is not None:
        filt.SetChannelCode(_CODES[str(code).lower()])
    filt.SetNumberOfThreads(threads)
    transfer = _local(vtkWatermarkCarrierTransfer)
    transfer.SetMeshData(mesh)
    transfer.SetCarrierConnection(filt.GetOutputPort(1))
    transfer.SetWatermarkedCarrierConnection(filt.GetOutputPort(0))
    transfer.SetNumberOfThreads(threads)
    _run(transfer)
    return transfer.GetOutput(), filt.GetOutput(1)


def extract(reference, suspect, key, expected=None, align=True, resample=True, threads=0,
            method=None, paper_choices=None, list_size=None):
    """Read the watermark of `suspect` against `reference`.

    The suspect is first aligned to the reference and resampled onto its connectivity, as
    `spectral-watermark extract` does; pass align=False or resample=False when it is known to be
    in place or to share the reference's cells. Returns a dictionary with message, detected,
    verified (detected, and the message's checksum matches), alignment_ok (False when the
    alignment put much of the suspect off the reference, so that a failed read may be the
    alignment's fault), score, false_alarm_probability, list_rank (where in the decoder's list
    the payload whose checksum matched was found: 0 for the most likely, -1 for none) and, when
    `expected` is given,
    bit_errors and channel: the share of the embedded amplitude left (gain), the energy per
    message bit over the noise density (eb_n0_db) and the bits a Gaussian channel of that gain
    and noise carries over the band (capacity_bits; below the message's bits it is out of
    reach). The method is the one the reference records; naming the other one
    ("spectralwatermark" or "ohbuchi2002") is an error. paper_choices, as for embed(), follows
    the paper in the alignment's and the extraction's own choices (the layout's are the
    reference's). list_size (1 to 64; by default the filter's 16) is how many of the most likely
    payloads the decoder lists for the checksum to choose from; 1 reads the most likely alone.
    """
    method_value = _method(method, from_reference=True)
    reference = _polydata(reference)
    current = _polydata(suspect)
    keep = []  # the filters own the intermediate outputs
    alignment_ok = True
    if align:
        aligner = _local(vtkMeshAlignPowell)
        aligner.SetSuspectData(current)
        aligner.SetReferenceData(reference)
        aligner.SetMethod(method_value)
        aligner.SetPaperChoices(_paper_choices(paper_choices))
        aligner.SetNumberOfThreads(threads)
        _run(aligner)
        keep.append(aligner)
        current = aligner.GetOutput()
        alignment_ok = bool(_field(current, "AlignmentTrusted"))
    if resample and not vtkConnectivityResample.HasSameCells(reference, current):
        resampler = _local(vtkConnectivityResample)
        resampler.SetReferenceData(reference)
        resampler.SetSuspectData(current)
        _run(resampler)
        keep.append(resampler)
        current = resampler.GetOutput()
    filt = _local(vtkSpectralWatermarkExtract)
    filt.SetReferenceData(reference)
    filt.SetSuspectData(current)
    filt.SetKey(key)
    filt.SetMethod(method_value)
    filt.SetPaperChoices(_paper_choices(paper_choices))
    if expected:
        filt.SetExpectedMessage(expected)
    if list_size is not None:
        if not 1 <= int(list_size) <= 64:
            raise ValueError("list_size is 1 to 64, not %r" % (list_size,))
        filt.SetListSize(int(list_size))
    filt.SetNumberOfThreads(threads)
    _run(filt)
    out = filt.GetOutput(0)
    result = {
        "message": _field(out, "Message"),
        "detected": bool(_field(out, "Detected")),
        "verified": bool(_field(out, "Verified")),
        "alignment_ok": alignment_ok,
        "score": _field(out, "DetectionScore"),
        "false_alarm_probability": _field(out, "FalseAlarmProbability"),
        "list_rank": int(_field(out, "ListRank")),
    }
    if expected:
        result["bit_errors"] = int(_field(out, "BitErrors"))
        if out.GetFieldData().GetArray("ChannelGain"):
            result["channel"] = {
                "gain": _field(out, "ChannelGain"),
                "eb_n0_db": _field(out, "ChannelEbN0dB"),
                "capacity_bits": _field(out, "ChannelCapacityBits"),
            }
    return result


def attack(mesh, kind, **parameters):
    """Apply one attack of vtkMeshAttack, named as on the command line, with its parameters:
    ``attack(mesh, "simplify", ratio=0.5)``, ``attack(mesh, "noise", distribution="gaussian")``.
    Parameters not given take their defaults; write ``min_scale`` for ``--min-scale`` and
    ``lambda_`` for ``lambda``. An unknown attack or parameter, or a value outside its range,
    raises ValueError. The attacks, from the attack table the command line also reads:

"""
    filt = _local(vtkMeshAttack)
    problem = filt.SelectAttack(kind)
    if problem:
        raise ValueError(problem)
    for name, value in parameters.items():
        if isinstance(value, bool):
            raise ValueError("%s=%r: give a number or one of the parameter's names" % (name, value))
        problem = filt.SetAttackParameter(name.rstrip("_").replace("_", "-"), str(value))
        if problem:
            raise ValueError(problem)
    filt.SetInputData(_polydata(mesh))
    _run(filt)
    return filt.GetOutput()


attack.__doc__ += vtkMeshAttack.GetAttackTableHelp()


def distortion(reference, distorted, msdm2=True, threads=0):
    """MRMS and Hausdorff (relative to the reference's bounding-box diagonal), vertex SNR in dB
    (None unless both meshes have the same cells) and MSDM2 (None unless `msdm2`)."""
    filt = _local(vtkMeshDistortion)
    filt.SetReferenceData(_polydata(reference))
    filt.SetDistortedData(_polydata(distorted))
    filt.SetComputeMSDM2(bool(msdm2))
    filt.SetNumberOfThreads(threads)
    _run(filt)
    out = filt.GetOutput()
    return {
        "mrms": _field(out, "MRMS"),
        "hausdorff": _field(out, "Hausdorff"),
        "mrms_absolute": _field(out, "MRMSAbsolute"),
        "hausdorff_absolute": _field(out, "HausdorffAbsolute"),
        "vertex_snr_db": _field(out, "VertexSNR"),
        "msdm2": _field(out, "MSDM2"),
    }
