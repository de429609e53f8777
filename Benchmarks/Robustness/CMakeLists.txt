# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
# The robustness and speed benchmark behind `spectral-watermark bench`: its experiments, and the
# report they make.
# The published figures the report quotes are data, built into the program.
set(swm_literature_file "${CMAKE_CURRENT_SOURCE_DIR}/literature.json")
file(READ "${swm_literature_file}" swm_literature)
configure_file(Literature.cxx.in "${CMAKE_CURRENT_BINARY_DIR}/Literature.cxx" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${swm_literature_file}")

add_library(swm_bench_robustness STATIC
  Ablation.cxx
  AblationReport.cxx
  Attacks.cxx
  BenchSupport.cxx
  Benchmark.cxx
  Experiments.cxx
  PaperExperiments.cxx
  PaperReport.cxx
  PaperSpectra.cxx
  Report.cxx
  ReportTable.cxx
  Timing.cxx
  "${CMAKE_CURRENT_BINARY_DIR}/Literature.cxx")
target_include_directories(swm_bench_robustness
  PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(swm_bench_robustness
  PUBLIC
    swm_command_support
    swm_core
    SpectralWatermark::Filters
    SpectralWatermark::IO
    SpectralWatermark::Common
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    nlohmann_json::nlohmann_json)
target_compile_options(swm_bench_robustness PRIVATE ${swm_warning_flags})
