# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
"""The spectralwatermark package imports beside `import vtk` and its patch filter runs on a
bundled mesh."""

import os
import sys

from spectralwatermark import vtkMeshFileReader, vtkWatermarkPatchFilter


def check(condition, what):
    """An assertion that stays under python -O."""
    if not condition:
        raise AssertionError(what)

data = sys.argv[1]
reader = vtkMeshFileReader()
reader.SetFileName(os.path.join(data, "bunny_libigl_3485v.off"))
patches = vtkWatermarkPatchFilter()
patches.SetInputConnection(reader.GetOutputPort())
patches.SetPatchSize(300)
patches.Update()
mesh = patches.GetOutput()

check(mesh.GetNumberOfPoints() == 3485, mesh.GetNumberOfPoints())
sizes = mesh.GetFieldData().GetArray("PatchSizes")
centers = mesh.GetFieldData().GetArray("PatchCenterIds")
check(sizes is not None and centers is not None, 'sizes is not None and centers is not None')
count = sizes.GetNumberOfTuples()
check(count >= 8, count)
check(all(sizes.GetValue(p) >= 300 for p in range(count)), 'all(sizes.GetValue(p) >= 300 for p in range(count))')
# The patches partition the bunny: every vertex is in one.
ids = mesh.GetPointData().GetArray("PatchId")
members = sum(1 for i in range(ids.GetNumberOfTuples()) if ids.GetValue(i) >= 0)
check(members == 3485 and sum(sizes.GetValue(p) for p in range(count)) == 3485, members)
# Beside the VTK application's own module: the two share one VTK.
import vtk  # noqa: E402

copy = vtk.vtkPolyData()
copy.DeepCopy(mesh)
check(copy.GetPointData().GetArray("PatchId") is not None, "PatchId through vtk.vtkPolyData")
print("spectralwatermark imported from", os.path.dirname(sys.modules["spectralwatermark"].__file__))
print(count, "patches of 300 vertices")
