# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
vtk_module_add_module(SpectralWatermark::Common
  CLASSES         vtkMessageCollector vtkSpectralWatermarkAlgorithm
  SOURCES         swmControllerDistribution.cxx swmPieceMerge.cxx swmVTKBridge.cxx
  PRIVATE_HEADERS swmControllerDistribution.h swmPieceMerge.h swmVTKBridge.h)
# The core's library is a build-time dependency only: the installed headers do not include it.
vtk_module_link(SpectralWatermark::Common PRIVATE "$<BUILD_INTERFACE:swm_core>")
vtk_module_compile_options(SpectralWatermark::Common PRIVATE ${swm_warning_flags})
