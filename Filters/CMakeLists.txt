# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkConnectivityResample
  vtkMeshAlignPowell
  vtkMeshAttack
  vtkMeshDistortion
  vtkSpectralWatermarkEmbed
  vtkSpectralWatermarkExtract
  vtkSpectralWatermarkKeyedAlgorithm
  vtkWatermarkCarrier
  vtkWatermarkCarrierTransfer
  vtkWatermarkPatchFilter)

vtk_module_add_module(SpectralWatermark::Filters
  CLASSES         ${classes}
  SOURCES         swmAttackTable.cxx swmReference.cxx
  PRIVATE_HEADERS swmAttackTable.h swmReference.h)
# The core's library is a build-time dependency only: the installed headers do not include it.
vtk_module_link(SpectralWatermark::Filters PRIVATE "$<BUILD_INTERFACE:swm_core>")
vtk_module_compile_options(SpectralWatermark::Filters PRIVATE ${swm_warning_flags})
