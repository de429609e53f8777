# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
# The VTK-free core, grouped by what the pipeline does. It is one shared library, so that the
# VTK modules, the command-line program and the tests of one process share one copy of it.
add_library(swm_core SHARED
  swm/Departures.cxx
  swm/Method.cxx
  swm/Parallel.cxx
  swm/alignment/Alignment.cxx
  swm/alignment/Resampling.cxx
  swm/attacks/Attacks.cxx
  swm/attacks/SignedDistance.cxx
  swm/mesh/Dijkstra.cxx
  swm/mesh/Geometry.cxx
  swm/mesh/MeshGraph.cxx
  swm/mesh/TriangleBVH.cxx
  swm/mesh/UniformGrid.cxx
  swm/multiresolution/Carrier.cxx
  swm/metrics/MSDM2.cxx
  swm/metrics/SurfaceDistance.cxx
  swm/patches/PatchLayout.cxx
  swm/spectrum/Kirchhoff.cxx
  swm/spectrum/Spectrum.cxx
  swm/spectrum/SpectrumCache.cxx
  swm/spectrum/SpectrumSlicing.cxx
  swm/watermark/ChannelCode.cxx
  swm/watermark/ChannelMeasurement.cxx
  swm/watermark/ChipSequence.cxx
  swm/watermark/Embedding.cxx
  swm/watermark/Extraction.cxx
  swm/watermark/KeyFile.cxx
  swm/watermark/Message.cxx
  swm/watermark/WatermarkLayout.cxx)
set_target_properties(swm_core PROPERTIES
  OUTPUT_NAME SpectralWatermarkCore
  EXPORT_NAME Core
  VERSION "${PROJECT_VERSION}")
target_include_directories(swm_core PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
find_package(Threads REQUIRED)
find_package(NLopt REQUIRED CONFIG)
# Only code built here includes the core's headers, so its usage requirements stay in the build.
target_link_libraries(swm_core
  PUBLIC "$<BUILD_INTERFACE:Eigen3::Eigen>" "$<BUILD_INTERFACE:Threads::Threads>"
  PRIVATE Spectra::Spectra PkgConfig::Sodium NLopt::nlopt)
target_compile_options(swm_core PRIVATE ${swm_warning_flags})
# Installed beside the modules' libraries, which find it through their $ORIGIN RUNPATH, and in
# their export set (as SpectralWatermark::Core), which must name every library they link. Its
# headers are not installed: the modules' public headers do not include them.
install(TARGETS swm_core
  EXPORT  SpectralWatermark
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
