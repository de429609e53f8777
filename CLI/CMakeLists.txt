# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
# What every subcommand, and the benchmark's harness (Benchmarks/Robustness), share: errors,
# mesh files, VTK's messages, the installed data, and the reading of a suspect.
add_library(swm_command_support STATIC CommandSupport.cxx ProgressDisplay.cxx Reading.cxx)
target_include_directories(swm_command_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(swm_command_support
  PUBLIC
    SpectralWatermark::Filters
    SpectralWatermark::IO
    SpectralWatermark::Common
    VTK::CommonCore
    VTK::CommonExecutionModel
    CLI11::CLI11
  PRIVATE
    swm_core)
target_compile_definitions(swm_command_support
  PRIVATE SWM_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/Data")
target_compile_options(swm_command_support PRIVATE ${swm_warning_flags})

# The user's commands, one file each.
add_executable(spectral-watermark
  AttackCommand.cxx
  BatchCommand.cxx
  BatchExtractCommand.cxx
  BenchCommand.cxx
  DemoCommand.cxx
  EmbedCommand.cxx
  Embedding.cxx
  Manifest.cxx
  ExtractCommand.cxx
  MetricsCommand.cxx
  PatchesCommand.cxx
  main.cxx)
target_link_libraries(spectral-watermark
  PRIVATE
    swm_bench_robustness
    swm_command_support
    swm_core
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    CLI11::CLI11
    PkgConfig::Sodium
    nlohmann_json::nlohmann_json)
target_compile_definitions(spectral-watermark
  PRIVATE
    SWM_VERSION="${PROJECT_VERSION}"
    SWM_SOURCE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/Utilities/plot_benchmark.py"
    SWM_SOURCE_SCALE_SCRIPT="${PROJECT_SOURCE_DIR}/Benchmarks/Scale/scale_benchmark.py")
target_compile_options(spectral-watermark PRIVATE ${swm_warning_flags})
# Installed, the program finds the modules' libraries beside it, wherever the prefix is.
file(RELATIVE_PATH swm_bin_to_lib "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_LIBDIR}")
set_property(TARGET spectral-watermark APPEND PROPERTY INSTALL_RPATH "$ORIGIN/${swm_bin_to_lib}")
install(TARGETS spectral-watermark RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(FILES "${PROJECT_SOURCE_DIR}/Utilities/plot_benchmark.py"
  "${PROJECT_SOURCE_DIR}/Benchmarks/Scale/scale_benchmark.py"
  DESTINATION "${CMAKE_INSTALL_DATADIR}/SpectralWatermark")
# The bundled meshes: the demo and the benchmark read them.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/Data/"
  DESTINATION "${CMAKE_INSTALL_DATADIR}/SpectralWatermark/Data")
if (TARGET VTK::ParallelMPI)
  target_link_libraries(spectral-watermark PRIVATE VTK::ParallelMPI VTK::ParallelCore VTK::mpi)
  target_compile_definitions(spectral-watermark PRIVATE SWM_HAVE_MPI)
endif ()
